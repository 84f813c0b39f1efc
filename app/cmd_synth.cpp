// handloco synth: synthetic hand captures (independent frames, random
// sequences, the scripted demo) from the kinematic hand of core/synth.

#include <algorithm>
#include <array>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "command.hpp"
#include "handloco/io/atomic_file.hpp"
#include "handloco/synth/demo.hpp"
#include "handloco/synth/locomotion_scripts.hpp"
#include "handloco/synth/derived_orientations.hpp"
#include "handloco/synth/frames.hpp"
#include "handloco/synth/sequence.hpp"
#include "path_option.hpp"

namespace handloco::app {
namespace {

struct SynthFlags {
  std::filesystem::path out;
  std::optional<std::int64_t> frames;
  std::optional<double> sequence_s;
  bool demo = false;
  std::string script;  // a locomotion script (synth/locomotion_scripts.hpp); empty: none
  std::uint64_t seed = 1;
  double rate_hz = 90.0;
  std::string hands = "left,right";
  std::string main_hand;  // empty: right if written, else the one hand written
  std::string families;
  bool no_noise = false;
  double depth_noise_m = 0.0;
  double depth_compression = 0.0;
  std::optional<double> proportion_sd;
  bool derive_orientations = false;
  std::filesystem::path events;
};

std::vector<Hand> parse_hands(const std::string& list) {
  std::vector<Hand> hands;
  std::stringstream ss(list);
  std::string name;
  while (std::getline(ss, name, ',')) {
    const auto h = hand_from_name(name);
    if (!h) throw std::invalid_argument("'" + name + "' is not a hand (left or right)");
    for (Hand seen : hands) {
      if (seen == *h) throw std::invalid_argument("hand '" + name + "' given twice");
    }
    hands.push_back(*h);
  }
  if (hands.empty()) throw std::invalid_argument("no hand given");
  return hands;
}

// CLI11 check: the message on failure, "" when valid.
template <typename Parse>
std::function<std::string(const std::string&)> parses(Parse parse) {
  return [parse](const std::string& value) {
    try {
      parse(value);
      return std::string();
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
  };
}

std::string family_list() {
  std::string s;
  for (const synth::FamilyInfo& info : synth::kFamilies) {
    s += "  " + std::string(info.name) + std::string(16 - std::min<std::size_t>(15, info.name.size()), ' ') +
         std::string(synth::class_label(info.target)) + (info.hard_negative ? ", hard negative" : "") +
         (info.in_default_mix ? "" : ", only when named") + ": " +
         std::string(info.description) + "\n";
  }
  return s;
}

int run(const SynthFlags& f) {
  const std::vector<Hand> hands = parse_hands(f.hands);
  const synth::FamilyMix mix =
      f.families.empty() ? synth::FamilyMix::all() : synth::FamilyMix::balanced(synth::parse_families(f.families));
  synth::TrackerNoise noise = f.no_noise ? synth::TrackerNoise::none() : synth::TrackerNoise{};
  // One camera's depth: a finger's collapse (its tip) is the larger share, each joint a third of it.
  noise.depth_finger_sd_m = static_cast<float>(f.depth_noise_m);
  noise.depth_joint_sd_m = static_cast<float>(f.depth_noise_m / 3.0);
  noise.depth_compression = static_cast<float>(f.depth_compression);
  // A setting as the metadata line writes it (the shortest decimal that reads back).
  const auto text = [](double value) {
    std::ostringstream out;
    out << value;
    return out.str();
  };
  std::vector<std::pair<std::string, std::string>> settings = {
      {"seed", std::to_string(f.demo ? synth::kDemoNoiseSeed : f.seed)},
      {"rate_hz", text(f.rate_hz)},
      {"noise", f.no_noise ? "none" : "default"}};
  if (f.depth_noise_m > 0.0) settings.emplace_back("depth_noise_m", text(f.depth_noise_m));
  if (f.depth_compression > 0.0) settings.emplace_back("depth_compression", text(f.depth_compression));
  if (f.derive_orientations) settings.emplace_back("orientations", "derived from 21 joint positions");
  // Proportions as wide as another hand model's (Monado's phalanges are up to a quarter
  // shorter than the reference hand's): each bone's factor truncated at 2.5 SD.
  synth::SizeVariation size;
  if (f.proportion_sd) {
    size.proportion_sd = static_cast<float>(*f.proportion_sd);
    size.proportion_limit = static_cast<float>(2.5 * *f.proportion_sd);
    settings.emplace_back("proportion_sd", text(*f.proportion_sd));
  }
  // What a position-only source and the converter make of each hand, after the tracker's noise.
  const auto as_delivered = [&f](const synth::RowSink& sink) -> synth::RowSink {
    if (!f.derive_orientations) return sink;
    return [&sink](const CaptureRow& row, std::optional<synth::Family> family) {
      CaptureRow converted = row;
      derive_as_position_only(converted.frame);
      sink(converted, family);
    };
  };

  synth::CaptureCounts counts;
  std::optional<synth::Sequence> sequence;
  if (f.frames) {
    synth::FrameSynthOptions o;
    o.seed = f.seed;
    o.frames = *f.frames;
    o.rate_hz = f.rate_hz;
    o.hands = hands;
    o.mix = mix;
    o.noise = noise;
    o.size = size;
    o.noise.dropouts_per_second = 0.0;
    settings.emplace_back("mode", "frames");
    settings.emplace_back("families", f.families.empty() ? "all" : f.families);
    counts = synth::write_synth_capture(f.out, synth::synth_metadata("handloco synth: independent frames", settings),
                                [&](const synth::RowSink& sink) { synthesize_frames(o, as_delivered(sink)); });
  } else {
    if (f.demo) {
      sequence = synth::demo_sequence(f.rate_hz);
      settings.emplace_back("mode", "demo");
    } else if (!f.script.empty()) {
      sequence = synth::locomotion_script(*synth::locomotion_script_from_name(f.script), f.rate_hz);
      settings.emplace_back("mode", "script " + f.script);
    } else {
      synth::SequenceOptions o;
      o.seed = f.seed;
      o.duration_s = *f.sequence_s;
      o.rate_hz = f.rate_hz;
      o.hands = hands;
      const bool has_right = std::find(hands.begin(), hands.end(), Hand::Right) != hands.end();
      o.main_hand = !f.main_hand.empty() ? *hand_from_name(f.main_hand) : (has_right ? Hand::Right : hands.front());
      o.mix = mix;
      o.noise = noise;
      o.size = size;
      sequence = synth::random_sequence(o);
      settings.emplace_back("mode", "sequence");
      settings.emplace_back("main_hand", std::string(hand_name(o.main_hand)));
      settings.emplace_back("families", f.families.empty() ? "all" : f.families);
    }
    const std::uint64_t noise_seed = f.demo ? synth::kDemoNoiseSeed : f.seed;
    const synth::TrackerNoise render_noise = noise;
    counts = synth::write_synth_capture(f.out, synth::synth_metadata(sequence->description, settings),
                                [&](const synth::RowSink& sink) {
                                  synth::render_sequence(*sequence, render_noise, noise_seed, as_delivered(sink));
                                });
    if (!f.events.empty()) write_file_atomically(f.events, synth::events_csv(*sequence));
  }

  std::cout << "synth: " << counts.rows << " rows (";
  bool first = true;
  for (const auto& [label, n] : counts.by_label) {
    std::cout << (first ? "" : ", ") << label << ' ' << n;
    first = false;
  }
  std::cout << ") -> " << f.out.string();
  if (f.derive_orientations) std::cout << " (orientations, palm and metacarpals derived from 21 positions)";
  if (sequence && !f.events.empty()) std::cout << ", events -> " << f.events.string();
  std::cout << '\n';
  return kExitOk;
}

}  // namespace

void add_synth_command(CLI::App& app, Action& action) {
  auto flags = std::make_shared<SynthFlags>();
  auto* cmd = app.add_subcommand(
      "synth",
      "Synthesize labelled hand captures (capture CSV v1, space: stage) from the kinematic hand calibrated on "
      "real Quest poses: independent frames (--frames), a random session (--sequence) or the scripted demo "
      "(--demo). See docs/synthesizer.md.");
  add_path_option(cmd, "--out", flags->out, "output capture file (written as FILE.partial, then renamed)")
      ->option_text("FILE REQUIRED")
      ->required();
  auto* frames = cmd->add_option("--frames", flags->frames, "independent frames: N frames, one row per hand each")
                     ->check(CLI::PositiveNumber)
                     ->option_text("N");
  auto* sequence = cmd->add_option("--sequence", flags->sequence_s,
                                   "a random session this long: gestures with transitions, the main hand's fist "
                                   "translating and pointing turning, the other hand doing unknown things")
                       ->check(CLI::Range(0.001, 86400.0))
                       ->option_text("SECONDS");
  auto* demo = cmd->add_flag("--demo", flags->demo,
                             "the scripted 30 s demo session (assets/captures/demo.capture.csv; --seed, --hands "
                             "and --families do not apply)");
  auto* script = cmd->add_option("--script", flags->script,
                                 "a scripted session for the aids that need a map: teleport (aim at the floor 4 m "
                                 "ahead, hold, squeeze) or ramp-walk (16 fist strokes forward); the right hand only, "
                                 "docs/synthesizer.md")
                     ->check(CLI::IsMember({"teleport", "ramp-walk"}))
                     ->option_text("teleport|ramp-walk");
  frames->excludes(sequence)->excludes(demo)->excludes(script);
  sequence->excludes(demo)->excludes(script);
  demo->excludes(script);
  cmd->add_option("--seed", flags->seed, "random seed: the same seed and options give identical files")
      ->option_text("S (default: 1)");
  cmd->add_option("--rate", flags->rate_hz, "frame rate of the timestamps")
      ->check(CLI::Range(1.0, 1000.0))
      ->option_text("HZ (default: 90)");
  cmd->add_option("--hands", flags->hands, "hands to write, comma-separated, in row order")
      ->check(parses(parse_hands))
      ->option_text("left,right (default)");
  cmd->add_option("--main-hand", flags->main_hand,
                  "--sequence: the locomotion hand (fist, pointing, hard negatives); the other only does unknown "
                  "things")
      ->check(CLI::IsMember({"left", "right"}))
      ->option_text("left|right (default: right, or the only hand written)");
  cmd->add_option("--families", flags->families,
                  "gesture families to draw, comma-separated: names below, or fist, pointing, unknown (all unknown "
                  "families), hard-negatives; classes are balanced")
      ->check(parses([](const std::string& s) { synth::parse_families(s); }))
      ->option_text("LIST (default: every family but those drawn only when named)");
  cmd->add_flag("--no-noise", flags->no_noise, "no tracker noise: exact poses, every joint valid, no dropouts");
  cmd->add_option("--depth-noise", flags->depth_noise_m,
                  "depth noise along stage Z, as a single camera sees a hand (MediaPipe): a finger's tip moves by "
                  "this standard deviation (metres), its joints in proportion, every joint by a third of it more")
      ->check(CLI::Range(0.0, 0.1))
      ->option_text("METRES (default: 0, none)");
  cmd->add_option("--depth-compression", flags->depth_compression,
                  "depth compression along stage Z, as a single camera's network can underestimate depth: each "
                  "frame, every joint's offset from the wrist along Z is scaled by a factor drawn from [1 - F, 1]")
      ->check(CLI::Range(0.0, 0.9))
      ->option_text("F (default: 0, none)");
  cmd->add_option("--proportions", flags->proportion_sd,
                  "how far each bone (and the palm's width and length) may stray from the reference hand's "
                  "proportions: times 1 + N(0, SD), truncated at 2.5 SD")
      ->check(CLI::Range(0.0, 0.2))
      ->option_text("SD (default: 0.04, truncated at 0.1)");
  cmd->add_flag("--derive-orientations", flags->derive_orientations,
                "write each hand as a position-only source (MediaPipe) and `import --derive-orientations` give it: "
                "the 21 joints such a source has keep their positions, the palm, the finger metacarpals and every "
                "orientation are derived from them (docs/importers.md)");
  add_path_option(cmd, "--events", flags->events,
                  "--sequence/--demo: also write the segments' exact times (onsets) and dropouts as CSV")
      ->option_text("FILE");
  cmd->footer("Gesture families (class; hard negatives are drawn twice as often):\n" + family_list());

  // Runs inside parsing, so these usage errors exit 2 like CLI11's own.
  cmd->callback([&action, flags] {
    if (!flags->frames && !flags->sequence_s && !flags->demo && flags->script.empty()) {
      throw CLI::RequiredError("one of --frames N, --sequence SECONDS, --demo or --script NAME");
    }
    if (flags->frames && !flags->events.empty()) {
      throw CLI::ValidationError("--events", "needs --sequence, --demo or --script");
    }
    if ((flags->demo || !flags->script.empty()) && flags->proportion_sd) {
      throw CLI::ValidationError("--proportions", "a scripted session's hand is the reference hand (no --demo or --script with it)");
    }
    action = [flags] { return run(*flags); };
  });
}

}  // namespace handloco::app
