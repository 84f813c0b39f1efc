// handloco tune-filter: choose the gesture filter's parameters by measurement
// on labelled captures (latency, false activations, flicker for a grid of
// settings, against the raw per-frame classification). The settings are
// measured as the pipe runs them: with the config's interlock holding onsets
// (on by default); the raw per-frame argmax is the reference design, without.

#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "command.hpp"
#include "handloco/io/atomic_file.hpp"
#include "handloco/pipe/config.hpp"
#include "handloco/replay/filter_sweep.hpp"
#include "handloco/io/input_error.hpp"
#include "handloco/pipe/model_file.hpp"
#include "path_option.hpp"

namespace handloco::app {
namespace {

struct TuneFlags {
  std::vector<std::filesystem::path> captures;
  std::vector<std::filesystem::path> events;
  std::filesystem::path model;
  std::filesystem::path config;
  std::filesystem::path out;
  std::string hand = "right";
};

std::string number(const std::optional<double>& x) {
  if (!x) return "";
  std::ostringstream s;
  s << std::setprecision(6) << *x;
  return s.str();
}

std::string describe(const GestureMetricsSummary& m) {
  std::ostringstream s;
  s << "latency median " << (m.latency_median_ms ? number(m.latency_median_ms) + " ms" : "-") << ", p95 "
    << (m.latency_p95_ms ? number(m.latency_p95_ms) + " ms" : "-") << ", missed " << m.missed_activations << "/"
    << m.gesture_onsets << "; false activations " << m.false_activations << " ("
    << (m.false_activations_per_min ? number(m.false_activations_per_min) : "-") << "/min); flicker "
    << m.flicker_changes << " (" << (m.flicker_per_s ? number(m.flicker_per_s) : "-") << "/s)";
  return s.str();
}

}  // namespace

void add_tune_filter_command(CLI::App& app, Action& action) {
  auto flags = std::make_shared<TuneFlags>();
  auto* cmd = app.add_subcommand("tune-filter",
                                 "Measure the gesture filter on labelled captures over a grid of settings "
                                 "(activation latency, false activations, flicker vs raw per-frame argmax), with the "
                                 "config's interlock holding onsets as the pipe does, and name the best; writes every "
                                 "trial to --out as CSV");
  add_path_option(cmd, "--capture", flags->captures, "labelled capture CSV v1 (repeat for several sessions)")
      ->option_text("FILE... REQUIRED")
      ->required();
  add_path_option(cmd, "--model", flags->model, "model JSON (handloco-model/1)")->option_text("FILE REQUIRED")->required();
  add_path_option(cmd, "--events", flags->events,
                  "`handloco synth --events` file of each capture, in the same order: latencies from the exact "
                  "onsets rather than from the first frame of each label")
      ->option_text("FILE...");
  add_path_option(cmd, "--config", flags->config,
                  "config JSON: the filter settings not swept, the frame gap, the interlock (off: "
                  "{\"interlock\": {\"enabled\": false}})")
      ->option_text("FILE (default: the built-in defaults)");
  cmd->add_option("--hand", flags->hand, "the hand whose rows are measured")
      ->check(CLI::IsMember({"left", "right"}, CLI::ignore_case))
      ->option_text("left|right (default: right)");
  add_path_option(cmd, "--out", flags->out, "CSV of every trial")->option_text("FILE");
  cmd->callback([&action, flags] {
    action = [flags] {
      const PipelineParams base = flags->config.empty() ? default_config() : load_config(flags->config);
      const GestureModel model = load_model(flags->model);
      const auto sessions = classify_captures(flags->captures, model, *hand_from_name(CLI::detail::to_lower(flags->hand)),
                                              base.untracked_wrist_is_low_confidence, flags->events, base.interlock);
      std::size_t frames = 0;
      for (const auto& s : sessions) frames += s.frames.size();
      if (frames == 0) throw InputError(flags->captures.front().string(), 0, "no frames of the " + flags->hand + " hand");

      GestureFilterParams raw_params = base.filter;
      raw_params.enabled = false;
      // The reference design: per-frame argmax, no filter and no interlock.
      const GestureMetricsSummary raw =
          measure_filter(sessions, raw_params, base.timing.max_frame_gap_ms, /*apply_interlock=*/false);
      const GestureMetricsSummary configured = measure_filter(sessions, [&] {
        GestureFilterParams p = base.filter;
        p.enabled = true;
        return p;
      }(), base.timing.max_frame_gap_ms);
      const auto trials = sweep_filter(sessions, base.filter, FilterGrid{}, base.timing.max_frame_gap_ms);
      const FilterTrial* best = best_trial(trials);
      std::size_t meeting = 0;
      for (const auto& t : trials) meeting += t.meets_targets ? 1 : 0;

      std::cout << "tune-filter: " << frames << " frames in " << sessions.size() << " capture(s); latency from "
                << (flags->events.empty() ? "each label's first frame" : "the events' onsets") << "; interlock "
                << (base.interlock.enabled ? "on (it holds the filter's onsets)" : "off") << "\n"
                << "  raw argmax:  " << describe(raw) << "\n"
                << "  configured:  " << describe(configured) << "\n"
                << "  " << meeting << " of " << trials.size() << " settings meet the targets (median <= 70 ms, "
                << "<= 0.1 false activations/min, no flicker, none missed)\n";
      if (best != nullptr) {
        const GestureFilterParams& p = best->params;
        std::cout << "  best: enter " << p.enter_probability << ", exit " << p.exit_probability << ", dwell "
                  << p.dwell_ms << " ms, exit dwell " << p.exit_dwell_ms << " ms, averaging "
                  << p.probability_time_constant_ms << " ms: " << describe(best->metrics) << "\n";
      }
      if (!flags->out.empty()) {
        AtomicOutputFile out(flags->out);
        out.stream() << "enter_probability,exit_probability,dwell_ms,exit_dwell_ms,probability_time_constant_ms,"
                        "latency_median_ms,latency_p95_ms,onsets,missed,false_activations,false_activations_per_min,"
                        "flicker_changes,mode_flicker_per_s,wrong_activations,meets_targets\n";
        for (const FilterTrial& t : trials) {
          const GestureMetricsSummary& m = t.metrics;
          out.stream() << t.params.enter_probability << ',' << t.params.exit_probability << ',' << t.params.dwell_ms
                       << ',' << t.params.exit_dwell_ms << ',' << t.params.probability_time_constant_ms << ','
                       << number(m.latency_median_ms) << ',' << number(m.latency_p95_ms) << ',' << m.gesture_onsets
                       << ',' << m.missed_activations << ',' << m.false_activations << ','
                       << number(m.false_activations_per_min) << ',' << m.flicker_changes << ','
                       << number(m.flicker_per_s) << ',' << m.wrong_activations << ',' << (t.meets_targets ? 1 : 0)
                       << '\n';
        }
        out.commit();
        std::cout << "  trials -> " << flags->out.string() << "\n";
      }
      return kExitOk;
    };
  });
}

}  // namespace handloco::app
