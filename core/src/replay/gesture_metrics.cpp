// Label-based measures of a mode stream; gesture_metrics.hpp has the definitions.

#include "handloco/replay/gesture_metrics.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "handloco/io/input_error.hpp"

namespace handloco {
namespace {

bool scored(LabelKind label) {
  return label == LabelKind::Fist || label == LabelKind::Pointing || label == LabelKind::Unknown;
}

Mode expected_mode(LabelKind label) {
  if (label == LabelKind::Fist) return Mode::Translation;
  if (label == LabelKind::Pointing) return Mode::Rotation;
  return Mode::Fixed;
}

std::size_t needed_changes(Mode entry, Mode expected) {
  if (entry == expected) return 0;
  if (entry == Mode::Fixed || expected == Mode::Fixed) return 1;
  return 2;  // through Fixed: the filter never jumps straight between modes
}

nlohmann::json optional_number(const std::optional<double>& x) { return x ? nlohmann::json(*x) : nlohmann::json(); }

}  // namespace

std::optional<LabelKind> label_kind_from_name(std::string_view label) {
  if (label.empty()) return LabelKind::None;
  if (label == "fist") return LabelKind::Fist;
  if (label == "pointing") return LabelKind::Pointing;
  if (label == "unknown") return LabelKind::Unknown;
  if (label == "excluded") return LabelKind::Excluded;
  return std::nullopt;
}

std::optional<double> median_of(std::vector<double> values) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

std::optional<double> nearest_rank_percentile(std::vector<double> values, double percent) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(percent / 100.0 * static_cast<double>(values.size())));
  return values[std::clamp<std::size_t>(rank, 1, values.size()) - 1];
}

std::vector<GestureOnset> read_gesture_onsets(const std::filesystem::path& path, std::optional<Hand> hand) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), 0, "cannot open events file");
  constexpr std::string_view kHeader = "kind,hand,index,family,label,start_ns,onset_ns,hold_start_ns,end_ns,motion";
  std::string line;
  std::int64_t number = 0;
  const auto fail = [&](const std::string& what) { throw InputError(path.string(), number, what); };
  if (!std::getline(in, line)) fail("empty events file");
  ++number;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != kHeader) fail("header is not `" + std::string(kHeader) + "`");
  std::vector<GestureOnset> onsets;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream cells_in(line);
    for (std::string cell; std::getline(cells_in, cell, ',');) cells.push_back(cell);
    if (line.back() == ',') cells.emplace_back();
    if (cells.size() != 10) fail("expected 10 fields, got " + std::to_string(cells.size()));
    const auto integer = [&](std::size_t i, const char* name) {
      std::int64_t v = 0;
      const std::string& c = cells[i];
      const auto [end, error] = std::from_chars(c.data(), c.data() + c.size(), v);
      if (error != std::errc{} || end != c.data() + c.size()) fail(std::string(name) + " `" + c + "` is not an integer");
      return v;
    };
    const auto row_hand = hand_from_name(cells[1]);
    if (!row_hand) fail("hand `" + cells[1] + "` is neither left nor right");
    if (cells[0] != "segment" && cells[0] != "dropout") fail("kind `" + cells[0] + "` is neither segment nor dropout");
    const std::int64_t onset = integer(6, "onset_ns");
    const std::int64_t end = integer(8, "end_ns");
    const std::int64_t start = integer(5, "start_ns");
    if (end < start) fail("end_ns is before start_ns");
    if (cells[0] != "segment" || (hand && *row_hand != *hand)) continue;
    if (end <= onset) continue;  // the session ended inside the transition: no onset to measure
    if (cells[4] == "fist") onsets.push_back({onset, end, Mode::Translation});
    if (cells[4] == "pointing") onsets.push_back({onset, end, Mode::Rotation});
  }
  std::sort(onsets.begin(), onsets.end(),
            [](const GestureOnset& a, const GestureOnset& b) { return a.onset_ns < b.onset_ns; });
  return onsets;
}

void GestureMetrics::set_onsets(std::vector<GestureOnset> onsets) {
  onsets_ = std::move(onsets);
  onset_latency_ms_.assign(onsets_.size(), std::nullopt);
  onset_seen_.assign(onsets_.size(), false);
  next_onset_ = 0;
  use_onsets_ = true;
}

void GestureMetrics::add_onset_latency(std::int64_t t_ns, Mode mode, Mode before) {
  // Onsets whose segment ended before this frame are settled (reached or missed).
  while (next_onset_ < onsets_.size() && onsets_[next_onset_].end_ns <= t_ns) ++next_onset_;
  for (std::size_t i = next_onset_; i < onsets_.size() && onsets_[i].onset_ns <= t_ns; ++i) {
    const bool first = !onset_seen_[i];
    onset_seen_[i] = true;
    if (onset_latency_ms_[i] || mode != onsets_[i].expected) continue;
    // Already in the mode before the onset (it engaged early): no delay.
    const bool early = first && before == onsets_[i].expected;
    onset_latency_ms_[i] = early ? 0.0 : static_cast<double>(t_ns - onsets_[i].onset_ns) * 1e-6;
  }
}

void GestureMetrics::close(std::int64_t end_ns) {
  if (!open_) return;
  const Stretch& s = *open_;
  const double seconds = static_cast<double>(end_ns - s.start_ns) * 1e-9;
  if (scored(s.label)) {
    totals_.scored_seconds += seconds;
    const std::size_t needed = needed_changes(s.entry, expected_mode(s.label));
    if (s.changes > needed) totals_.flicker_changes += s.changes - needed;
    if (s.label == LabelKind::Unknown) {
      totals_.unknown_seconds += seconds;
    } else if (!use_onsets_) {
      ++totals_.gesture_onsets;
      if (s.latency_ms) {
        totals_.latencies_ms.push_back(*s.latency_ms);
      } else {
        ++totals_.missed_activations;
      }
    }
  }
  open_.reset();
}

void GestureMetrics::add(std::int64_t t_ns, LabelKind label, Mode mode, bool usable) {
  const Mode before = any_ ? last_mode_ : Mode::Fixed;
  if (!open_ || open_->label != label) {
    close(t_ns);
    open_ = Stretch{label, t_ns, before, 0, std::nullopt};
  }
  last_t_ns_ = t_ns;
  if (!usable) {
    ++totals_.gated_frames;
    return;
  }
  if (use_onsets_) add_onset_latency(t_ns, mode, before);
  Stretch& s = *open_;
  const bool changed = mode != before;
  if (changed) ++s.changes;
  if (changed && mode != Mode::Fixed) {
    if (label == LabelKind::Unknown) ++totals_.false_activations;
    if ((label == LabelKind::Fist || label == LabelKind::Pointing) && mode != expected_mode(label)) {
      ++totals_.wrong_activations;
    }
  }
  if ((label == LabelKind::Fist || label == LabelKind::Pointing) && !s.latency_ms && mode == expected_mode(label)) {
    s.latency_ms = std::max(0.0, static_cast<double>(t_ns - s.start_ns) * 1e-6);
  }
  last_t_ns_ = t_ns;
  last_mode_ = mode;
  any_ = true;
}

void GestureMetrics::end_session(std::int64_t t_ns) {
  close(t_ns);
  last_t_ns_ = t_ns;
  last_mode_ = Mode::Fixed;
  any_ = false;
}

GestureMetricsSummary GestureMetrics::summary() const {
  GestureMetrics copy = *this;
  copy.close(copy.last_t_ns_);
  GestureMetricsSummary s = copy.totals_;
  if (use_onsets_) {
    s.gesture_onsets = onsets_.size();
    for (const auto& latency : onset_latency_ms_) {
      if (latency) {
        s.latencies_ms.push_back(*latency);
      } else {
        ++s.missed_activations;
      }
    }
  }
  s.latency_median_ms = median_of(s.latencies_ms);
  s.latency_p95_ms = nearest_rank_percentile(s.latencies_ms, 95.0);
  if (s.unknown_seconds > 0.0) s.false_activations_per_min = static_cast<double>(s.false_activations) / (s.unknown_seconds / 60.0);
  if (s.scored_seconds > 0.0) s.flicker_per_s = static_cast<double>(s.flicker_changes) / s.scored_seconds;
  return s;
}

nlohmann::json GestureMetrics::to_json() const {
  const GestureMetricsSummary s = summary();
  nlohmann::json j;
  j["activation_latency_ms"] = {{"median", optional_number(s.latency_median_ms)},
                                {"p95", optional_number(s.latency_p95_ms)},
                                {"onsets", s.gesture_onsets},
                                {"missed", s.missed_activations}};
  j["false_activations"] = s.false_activations;
  j["unknown_seconds"] = s.unknown_seconds;
  j["false_activations_per_min"] = optional_number(s.false_activations_per_min);
  j["wrong_activations"] = s.wrong_activations;
  j["flicker_changes"] = s.flicker_changes;
  j["scored_seconds"] = s.scored_seconds;
  j["mode_flicker_per_s"] = optional_number(s.flicker_per_s);
  j["gated_frames"] = s.gated_frames;
  return j;
}

}  // namespace handloco
