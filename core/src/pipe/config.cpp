// The configuration file; config.hpp has the format, docs/comfort.md the keys.

#include "handloco/pipe/config.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "handloco/io/input_error.hpp"
#include "handloco/io/json_document.hpp"

namespace handloco {
namespace {

using json = nlohmann::json;
using ordered = nlohmann::ordered_json;

// The line of a key path in the text: each component is searched as "name":
// after the previous one. Good for what people write by hand; 0 if not found.
std::int64_t line_of_key(std::string_view text, const std::vector<std::string>& path) {
  if (text.empty() || path.empty()) return 0;
  std::size_t at = 0;
  for (const std::string& key : path) {
    const std::string quoted = "\"" + key + "\"";
    for (;;) {
      at = text.find(quoted, at);
      if (at == std::string_view::npos) return 0;
      std::size_t after = at + quoted.size();
      while (after < text.size() && (text[after] == ' ' || text[after] == '\t' || text[after] == '\r' ||
                                     text[after] == '\n')) {
        ++after;
      }
      if (after < text.size() && text[after] == ':') {
        at = after + 1;
        break;
      }
      at += quoted.size();  // the name as a value, not a key: look further
    }
  }
  return 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n');
}

// Walks the document with key paths for the messages.
class Reader {
 public:
  Reader(std::string source, std::string_view text) : source_(std::move(source)), text_(text) {}

  [[noreturn]] void fail(const std::vector<std::string>& path, const std::string& what) const {
    std::string dotted;
    for (const std::string& key : path) dotted += (dotted.empty() ? "" : ".") + key;
    throw InputError(source_, line_of_key(text_, path), (dotted.empty() ? "" : dotted + ": ") + what);
  }

  // `j` must be an object with only `known` keys.
  void object(const json& j, const std::vector<std::string>& path, std::initializer_list<std::string_view> known) const {
    if (!j.is_object()) fail(path, "must be an object, got " + j.dump());
    for (const auto& [key, value] : j.items()) {
      if (std::find(known.begin(), known.end(), key) == known.end()) {
        std::string list;
        for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
        std::vector<std::string> at = path;
        at.push_back(key);
        fail(at, "unknown key (known here: " + list + ")");
      }
    }
  }

  static const json* find(const json& j, std::string_view key) {
    auto it = j.find(key);
    return it == j.end() ? nullptr : &*it;
  }

  void boolean(const json& parent, const std::vector<std::string>& path, std::string_view key, bool& out) const {
    const json* j = find(parent, key);
    if (j == nullptr) return;
    if (!j->is_boolean()) fail(with(path, key), "must be true or false, got " + j->dump());
    out = j->get<bool>();
  }

  // A number in [min, max], or (min, max] when min_exclusive.
  void number(const json& parent, const std::vector<std::string>& path, std::string_view key, double& out,
              double min, double max, bool min_exclusive = false) const {
    const json* j = find(parent, key);
    if (j == nullptr) return;
    if (!j->is_number()) fail(with(path, key), "must be a number, got " + j->dump());
    const double x = j->get<double>();
    const bool low_ok = min_exclusive ? x > min : x >= min;
    if (!std::isfinite(x) || !low_ok || x > max) {
      std::ostringstream range;
      range << "must be " << (min_exclusive ? "> " : ">= ") << min << " and <= " << max << ", got " << j->dump();
      fail(with(path, key), range.str());
    }
    out = x;
  }

  template <typename T, typename Parse>
  void name(const json& parent, const std::vector<std::string>& path, std::string_view key, T& out, Parse parse,
            const char* choices) const {
    const json* j = find(parent, key);
    if (j == nullptr) return;
    if (!j->is_string()) fail(with(path, key), std::string("must be one of ") + choices + ", got " + j->dump());
    const auto value = parse(j->get<std::string>());
    if (!value) fail(with(path, key), std::string("must be one of ") + choices + ", got " + j->dump());
    out = *value;
  }

  // An array of exactly out.size() finite numbers, each within +-limit.
  template <std::size_t N>
  void numbers(const json& parent, const std::vector<std::string>& path, std::string_view key,
               std::array<double, N>& out, double limit) const {
    const json* j = find(parent, key);
    if (j == nullptr) return;
    const std::string want = "must be an array of " + std::to_string(N) + " numbers, got ";
    if (!j->is_array() || j->size() != N) fail(with(path, key), want + j->dump());
    for (std::size_t i = 0; i < N; ++i) {
      const json& x = (*j)[i];
      if (!x.is_number() || !std::isfinite(x.get<double>()) || std::abs(x.get<double>()) > limit) {
        fail(with(path, key), want + j->dump());
      }
      out[i] = x.get<double>();
    }
  }

  static std::vector<std::string> with(std::vector<std::string> path, std::string_view key) {
    path.emplace_back(key);
    return path;
  }

 private:
  std::string source_;
  std::string_view text_;
};

constexpr double kMaxMs = 60'000.0;

void read_one_euro(const Reader& r, const json& parent, const std::vector<std::string>& path, std::string_view key,
                   OneEuroParams& p) {
  const json* j = Reader::find(parent, key);
  if (j == nullptr) return;
  const auto at = Reader::with(path, key);
  r.object(*j, at, {"min_cutoff_hz", "beta", "derivative_cutoff_hz"});
  r.number(*j, at, "min_cutoff_hz", p.min_cutoff_hz, 0.0, 1000.0, true);
  r.number(*j, at, "beta", p.beta, 0.0, 1e6);
  r.number(*j, at, "derivative_cutoff_hz", p.derivative_cutoff_hz, 0.0, 1000.0, true);
}

ordered one_euro_json(const OneEuroParams& p) {
  ordered j;
  j["min_cutoff_hz"] = p.min_cutoff_hz;
  j["beta"] = p.beta;
  j["derivative_cutoff_hz"] = p.derivative_cutoff_hz;
  return j;
}

}  // namespace

PipelineParams default_config() {
  PipelineParams p;
  p.hand = Hand::Right;
  p.handover_ms = 1000.0;
  p.timing.max_frame_gap_ms = 100.0;
  p.untracked_wrist_is_low_confidence = false;

  // Measured with `handloco tune-filter` on the synthesizer's sequences and a
  // model trained on synthetic frames (docs/comfort.md, "Choosing the filter
  // defaults"); to be re-measured with the bundled model and real recordings.
  // The interlock (interlock.hpp): motion only where the finger states agree
  // with the MLP; thresholds from the synthesizer (docs/interlock.md).
  p.interlock.enabled = true;

  p.filter.enabled = true;
  p.filter.enter_probability = 0.9;
  p.filter.exit_probability = 0.4;
  p.filter.dwell_ms = 30.0;
  p.filter.exit_dwell_ms = 0.0;
  p.filter.resume_window_ms = 1000.0;
  p.filter.probability_time_constant_ms = 0.0;

  p.smoothing.enabled = true;
  p.smoothing.position = {1.0, 20.0, 1.0};
  p.smoothing.orientation = {1.0, 2.0, 1.0};

  // locomotion: the reference design's mapping, pivoting about the head.
  p.locomotion.pivot_about_head = true;
  // Home: two short still fists (home.hpp); measured never to fire on the
  // synthesizer's random sessions or the demo (docs/locomotion.md).
  p.home.enabled = true;

  p.comfort.enabled = true;
  p.comfort.max_linear_speed_mps = 1.4;
  p.comfort.max_linear_acceleration_mps2 = 5.0;
  p.comfort.max_angular_speed_dps = 60.0;
  p.comfort.decelerate_on_stop = true;
  return p;
}

nlohmann::ordered_json config_to_json(const PipelineParams& p) {
  ordered j;
  j["format"] = std::string(kConfigFormat);
  j["hand"] = std::string(hand_choice_name(p.hand));
  j["handover_ms"] = p.handover_ms;
  j["timing"] = ordered{{"max_frame_gap_ms", p.timing.max_frame_gap_ms}};
  j["quality"] = ordered{{"untracked_wrist_is_low_confidence", p.untracked_wrist_is_low_confidence}};

  ordered interlock;
  interlock["enabled"] = p.interlock.enabled;
  interlock["fist_min_flexion_deg"] = p.interlock.fist_min_flexion_deg;
  interlock["fist_min_middle_joint_deg"] = p.interlock.fist_min_middle_joint_deg;
  interlock["pointing_index_max_flexion_deg"] = p.interlock.pointing_index_max_flexion_deg;
  interlock["pointing_others_min_flexion_deg"] = p.interlock.pointing_others_min_flexion_deg;
  interlock["dwell_ms"] = p.interlock.dwell_ms;
  j["interlock"] = interlock;

  ordered filter;
  filter["enabled"] = p.filter.enabled;
  filter["enter_probability"] = p.filter.enter_probability;
  filter["exit_probability"] = p.filter.exit_probability;
  filter["dwell_ms"] = p.filter.dwell_ms;
  filter["exit_dwell_ms"] = p.filter.exit_dwell_ms;
  filter["resume_window_ms"] = p.filter.resume_window_ms;
  filter["probability_time_constant_ms"] = p.filter.probability_time_constant_ms;
  j["gesture_filter"] = filter;

  ordered smoothing;
  smoothing["enabled"] = p.smoothing.enabled;
  smoothing["position"] = one_euro_json(p.smoothing.position);
  smoothing["orientation"] = one_euro_json(p.smoothing.orientation);
  j["smoothing"] = smoothing;

  const LocomotionParams& l = p.locomotion;
  ordered loco;
  loco["direction"] = std::string(direction_name(l.direction));
  loco["rotation_frame"] = std::string(rotation_frame_name(l.rotation_frame));
  loco["rotation_axes"] = std::string(rotation_axes_name(l.rotation_axes));
  loco["fist_mode"] = std::string(fist_mode_name(l.fist_mode));
  loco["translation_gain"] = l.translation_gain;
  loco["rotation_gain"] = l.rotation_gain;
  ordered speed;
  speed["enabled"] = l.speed_gain.enabled;
  speed["slow_speed_mps"] = l.speed_gain.slow_speed_mps;
  speed["fast_speed_mps"] = l.speed_gain.fast_speed_mps;
  speed["slow_factor"] = l.speed_gain.slow_factor;
  speed["fast_factor"] = l.speed_gain.fast_factor;
  speed["slow_angular_speed_dps"] = l.speed_gain.slow_angular_speed_dps;
  speed["fast_angular_speed_dps"] = l.speed_gain.fast_angular_speed_dps;
  speed["slow_angular_factor"] = l.speed_gain.slow_angular_factor;
  speed["fast_angular_factor"] = l.speed_gain.fast_angular_factor;
  loco["speed_gain"] = speed;
  loco["pivot_about_head"] = l.pivot_about_head;
  loco["level_horizon"] = l.level_horizon;
  ordered collision;
  collision["enabled"] = p.collision.enabled;
  collision["radius_m"] = p.collision.radius_m;
  collision["margin_m"] = p.collision.margin_m;
  loco["collision"] = collision;
  loco["rotation_pivot"] = std::string(rotation_pivot_name(p.orbit.pivot));
  loco["orbit"] = ordered{{"cone_half_angle_deg", p.orbit.cone_half_angle_deg}, {"max_range_m", p.orbit.max_range_m}};
  const HomeParams& h = p.home;
  ordered home{{"enabled", h.enabled},
               {"max_fist_ms", h.max_fist_ms},
               {"window_ms", h.window_ms},
               {"max_wrist_travel_m", h.max_wrist_travel_m},
               {"glide_ms", h.glide_ms},
               {"min_median_fist_probability", h.min_median_fist_probability}};
  if (p.home.view) {
    const Pose& v = *p.home.view;
    home["view"] = ordered{{"position", {v.position.x(), v.position.y(), v.position.z()}},
                           {"orientation", {v.orientation.x(), v.orientation.y(), v.orientation.z(), v.orientation.w()}}};
  } else {
    home["view"] = nullptr;  // the start view
  }
  loco["home"] = home;
  j["locomotion"] = loco;

  const ComfortParams& c = p.comfort;
  ordered comfort;
  comfort["enabled"] = c.enabled;
  comfort["max_linear_speed_mps"] = c.max_linear_speed_mps;
  comfort["max_linear_acceleration_mps2"] = c.max_linear_acceleration_mps2;
  comfort["max_angular_speed_dps"] = c.max_angular_speed_dps;
  comfort["decelerate_on_stop"] = c.decelerate_on_stop;
  ordered vignette;
  vignette["enabled"] = c.vignette.enabled;
  vignette["start_linear_speed_mps"] = c.vignette.start_linear_speed_mps;
  vignette["full_linear_speed_mps"] = c.vignette.full_linear_speed_mps;
  vignette["start_angular_speed_dps"] = c.vignette.start_angular_speed_dps;
  vignette["full_angular_speed_dps"] = c.vignette.full_angular_speed_dps;
  comfort["vignette"] = vignette;
  j["comfort"] = comfort;
  return j;
}

std::string config_text(const PipelineParams& params) { return config_to_json(params).dump(2) + "\n"; }

PipelineParams parse_config(const json& doc, const std::string& source_name, std::string_view text) {
  const Reader r(source_name, text);
  PipelineParams p = default_config();
  r.object(doc, {},
           {"format", "hand", "handover_ms", "timing", "quality", "interlock", "gesture_filter", "smoothing", "locomotion",
            "comfort"});
  if (const json* f = Reader::find(doc, "format")) {
    if (!f->is_string() || f->get<std::string>() != kConfigFormat) {
      r.fail({"format"}, "unsupported " + f->dump() + "; this build reads \"" + std::string(kConfigFormat) + "\"");
    }
  }
  r.name(doc, {}, "hand", p.hand, hand_choice_from_name, "\"left\", \"right\", \"either\"");
  r.number(doc, {}, "handover_ms", p.handover_ms, 0.0, kMaxMs);

  if (const json* t = Reader::find(doc, "timing")) {
    r.object(*t, {"timing"}, {"max_frame_gap_ms"});
    r.number(*t, {"timing"}, "max_frame_gap_ms", p.timing.max_frame_gap_ms, 0.0, 10'000.0, true);
  }
  if (const json* q = Reader::find(doc, "quality")) {
    r.object(*q, {"quality"}, {"untracked_wrist_is_low_confidence"});
    r.boolean(*q, {"quality"}, "untracked_wrist_is_low_confidence", p.untracked_wrist_is_low_confidence);
  }
  if (const json* i = Reader::find(doc, "interlock")) {
    const std::vector<std::string> at{"interlock"};
    r.object(*i, at, {"enabled", "fist_min_flexion_deg", "fist_min_middle_joint_deg", "pointing_index_max_flexion_deg",
                      "pointing_others_min_flexion_deg", "dwell_ms"});
    r.boolean(*i, at, "enabled", p.interlock.enabled);
    r.number(*i, at, "fist_min_flexion_deg", p.interlock.fist_min_flexion_deg, 0.0, 360.0);
    r.number(*i, at, "fist_min_middle_joint_deg", p.interlock.fist_min_middle_joint_deg, 0.0, 360.0);
    r.number(*i, at, "pointing_index_max_flexion_deg", p.interlock.pointing_index_max_flexion_deg, 0.0, 360.0);
    r.number(*i, at, "pointing_others_min_flexion_deg", p.interlock.pointing_others_min_flexion_deg, 0.0, 360.0);
    r.number(*i, at, "dwell_ms", p.interlock.dwell_ms, 0.0, 10'000.0);
  }
  if (const json* g = Reader::find(doc, "gesture_filter")) {
    const std::vector<std::string> at{"gesture_filter"};
    r.object(*g, at, {"enabled", "enter_probability", "exit_probability", "dwell_ms", "exit_dwell_ms",
                      "resume_window_ms", "probability_time_constant_ms"});
    r.boolean(*g, at, "enabled", p.filter.enabled);
    r.number(*g, at, "enter_probability", p.filter.enter_probability, 0.0, 1.0, true);
    r.number(*g, at, "exit_probability", p.filter.exit_probability, 0.0, 1.0);
    r.number(*g, at, "dwell_ms", p.filter.dwell_ms, 0.0, 10'000.0);
    r.number(*g, at, "exit_dwell_ms", p.filter.exit_dwell_ms, 0.0, 10'000.0);
    r.number(*g, at, "resume_window_ms", p.filter.resume_window_ms, 0.0, kMaxMs);
    r.number(*g, at, "probability_time_constant_ms", p.filter.probability_time_constant_ms, 0.0, 1000.0);
  }
  if (p.filter.exit_probability > p.filter.enter_probability) {
    r.fail({"gesture_filter", "exit_probability"},
           "must be <= enter_probability (" + json(p.filter.enter_probability).dump() + "), got " +
               json(p.filter.exit_probability).dump());
  }
  if (const json* s = Reader::find(doc, "smoothing")) {
    const std::vector<std::string> at{"smoothing"};
    r.object(*s, at, {"enabled", "position", "orientation"});
    r.boolean(*s, at, "enabled", p.smoothing.enabled);
    read_one_euro(r, *s, at, "position", p.smoothing.position);
    read_one_euro(r, *s, at, "orientation", p.smoothing.orientation);
  }
  if (const json* l = Reader::find(doc, "locomotion")) {
    const std::vector<std::string> at{"locomotion"};
    LocomotionParams& lp = p.locomotion;
    r.object(*l, at, {"direction", "rotation_frame", "rotation_axes", "fist_mode", "translation_gain", "rotation_gain",
                      "speed_gain", "pivot_about_head", "level_horizon", "collision", "rotation_pivot", "orbit",
                      "home"});
    r.name(*l, at, "rotation_pivot", p.orbit.pivot, rotation_pivot_from_name, "\"head\", \"pointed\"");
    r.name(*l, at, "direction", lp.direction, direction_from_name, "\"viewpoint\", \"world\"");
    r.name(*l, at, "rotation_frame", lp.rotation_frame, rotation_frame_from_name, "\"tracking\", \"reference\"");
    r.name(*l, at, "rotation_axes", lp.rotation_axes, rotation_axes_from_name, "\"full\", \"yaw\", \"yaw_pitch\"");
    r.name(*l, at, "fist_mode", lp.fist_mode, fist_mode_from_name, "\"translate\", \"translate_yaw\"");
    r.number(*l, at, "translation_gain", lp.translation_gain, 0.0, 100.0, true);
    r.number(*l, at, "rotation_gain", lp.rotation_gain, 0.0, 100.0, true);
    r.boolean(*l, at, "pivot_about_head", lp.pivot_about_head);
    r.boolean(*l, at, "level_horizon", lp.level_horizon);
    if (const json* s = Reader::find(*l, "speed_gain")) {
      const std::vector<std::string> sat{"locomotion", "speed_gain"};
      SpeedGainParams& sg = lp.speed_gain;
      r.object(*s, sat, {"enabled", "slow_speed_mps", "fast_speed_mps", "slow_factor", "fast_factor",
                         "slow_angular_speed_dps", "fast_angular_speed_dps", "slow_angular_factor",
                         "fast_angular_factor"});
      r.boolean(*s, sat, "enabled", sg.enabled);
      r.number(*s, sat, "slow_speed_mps", sg.slow_speed_mps, 0.0, 100.0);
      r.number(*s, sat, "fast_speed_mps", sg.fast_speed_mps, 0.0, 100.0, true);
      r.number(*s, sat, "slow_factor", sg.slow_factor, 0.0, 100.0, true);
      r.number(*s, sat, "fast_factor", sg.fast_factor, 0.0, 100.0, true);
      r.number(*s, sat, "slow_angular_speed_dps", sg.slow_angular_speed_dps, 0.0, 36'000.0);
      r.number(*s, sat, "fast_angular_speed_dps", sg.fast_angular_speed_dps, 0.0, 36'000.0, true);
      r.number(*s, sat, "slow_angular_factor", sg.slow_angular_factor, 0.0, 100.0, true);
      r.number(*s, sat, "fast_angular_factor", sg.fast_angular_factor, 0.0, 100.0, true);
    }
    if (const json* c = Reader::find(*l, "collision")) {
      const std::vector<std::string> cat{"locomotion", "collision"};
      r.object(*c, cat, {"enabled", "radius_m", "margin_m"});
      r.boolean(*c, cat, "enabled", p.collision.enabled);
      r.number(*c, cat, "radius_m", p.collision.radius_m, 0.0, 10.0, true);
      r.number(*c, cat, "margin_m", p.collision.margin_m, 0.0, 1000.0);
    }
    if (const json* o = Reader::find(*l, "orbit")) {
      const std::vector<std::string> oat{"locomotion", "orbit"};
      r.object(*o, oat, {"cone_half_angle_deg", "max_range_m"});
      r.number(*o, oat, "cone_half_angle_deg", p.orbit.cone_half_angle_deg, 0.0, 45.0, true);
      r.number(*o, oat, "max_range_m", p.orbit.max_range_m, 0.0, 1000.0, true);
    }
    if (const json* h = Reader::find(*l, "home")) {
      const std::vector<std::string> hat{"locomotion", "home"};
      r.object(*h, hat,
               {"enabled", "max_fist_ms", "window_ms", "max_wrist_travel_m", "glide_ms", "min_median_fist_probability",
                "view"});
      if (const json* v = Reader::find(*h, "view"); v != nullptr && !v->is_null()) {
        const std::vector<std::string> vat{"locomotion", "home", "view"};
        r.object(*v, vat, {"position", "orientation"});
        std::array<double, 3> position{0.0, 0.0, 0.0};
        std::array<double, 4> orientation{0.0, 0.0, 0.0, 1.0};
        r.numbers(*v, vat, "position", position, 1e6);
        r.numbers(*v, vat, "orientation", orientation, 1e6);
        const double norm = std::hypot(orientation[0], orientation[1], orientation[2]) + std::abs(orientation[3]);
        if (!(norm > 1e-6)) r.fail(Reader::with(vat, "orientation"), "must be a rotation quaternion [x, y, z, w], not zero");
        Pose view;
        view.position = Eigen::Vector3d(position[0], position[1], position[2]);
        view.orientation = Eigen::Quaterniond(orientation[3], orientation[0], orientation[1], orientation[2]).normalized();
        p.home.view = view;
      } else if (v != nullptr) {
        p.home.view.reset();
      }
      r.boolean(*h, hat, "enabled", p.home.enabled);
      r.number(*h, hat, "max_fist_ms", p.home.max_fist_ms, 0.0, 10'000.0, true);
      r.number(*h, hat, "window_ms", p.home.window_ms, 0.0, 10'000.0, true);
      r.number(*h, hat, "max_wrist_travel_m", p.home.max_wrist_travel_m, 0.0, 1.0, true);
      r.number(*h, hat, "glide_ms", p.home.glide_ms, 0.0, 60'000.0, true);
      r.number(*h, hat, "min_median_fist_probability", p.home.min_median_fist_probability, 0.0, 1.0, true);
    }
    const SpeedGainParams& sg = lp.speed_gain;
    if (sg.fast_speed_mps <= sg.slow_speed_mps) {
      r.fail({"locomotion", "speed_gain", "fast_speed_mps"},
             "must be > slow_speed_mps (" + json(sg.slow_speed_mps).dump() + "), got " + json(sg.fast_speed_mps).dump());
    }
    if (sg.fast_angular_speed_dps <= sg.slow_angular_speed_dps) {
      r.fail({"locomotion", "speed_gain", "fast_angular_speed_dps"},
             "must be > slow_angular_speed_dps (" + json(sg.slow_angular_speed_dps).dump() + "), got " +
                 json(sg.fast_angular_speed_dps).dump());
    }
  }
  if (const json* c = Reader::find(doc, "comfort")) {
    const std::vector<std::string> at{"comfort"};
    ComfortParams& cp = p.comfort;
    r.object(*c, at, {"enabled", "max_linear_speed_mps", "max_linear_acceleration_mps2", "max_angular_speed_dps",
                      "decelerate_on_stop", "vignette"});
    r.boolean(*c, at, "enabled", cp.enabled);
    r.number(*c, at, "max_linear_speed_mps", cp.max_linear_speed_mps, 0.0, 100.0, true);
    r.number(*c, at, "max_linear_acceleration_mps2", cp.max_linear_acceleration_mps2, 0.0, 1000.0, true);
    r.number(*c, at, "max_angular_speed_dps", cp.max_angular_speed_dps, 0.0, 36'000.0, true);
    r.boolean(*c, at, "decelerate_on_stop", cp.decelerate_on_stop);
    if (const json* v = Reader::find(*c, "vignette")) {
      const std::vector<std::string> vat{"comfort", "vignette"};
      VignetteParams& vp = cp.vignette;
      r.object(*v, vat, {"enabled", "start_linear_speed_mps", "full_linear_speed_mps", "start_angular_speed_dps",
                         "full_angular_speed_dps"});
      r.boolean(*v, vat, "enabled", vp.enabled);
      r.number(*v, vat, "start_linear_speed_mps", vp.start_linear_speed_mps, 0.0, 100.0);
      r.number(*v, vat, "full_linear_speed_mps", vp.full_linear_speed_mps, 0.0, 100.0, true);
      r.number(*v, vat, "start_angular_speed_dps", vp.start_angular_speed_dps, 0.0, 36'000.0);
      r.number(*v, vat, "full_angular_speed_dps", vp.full_angular_speed_dps, 0.0, 36'000.0, true);
    }
    const VignetteParams& vp = cp.vignette;
    if (vp.full_linear_speed_mps <= vp.start_linear_speed_mps) {
      r.fail({"comfort", "vignette", "full_linear_speed_mps"}, "must be > start_linear_speed_mps (" +
                                                                   json(vp.start_linear_speed_mps).dump() + "), got " +
                                                                   json(vp.full_linear_speed_mps).dump());
    }
    if (vp.full_angular_speed_dps <= vp.start_angular_speed_dps) {
      r.fail({"comfort", "vignette", "full_angular_speed_dps"}, "must be > start_angular_speed_dps (" +
                                                                    json(vp.start_angular_speed_dps).dump() +
                                                                    "), got " + json(vp.full_angular_speed_dps).dump());
    }
  }
  // Everything validate() checks has been checked above with key paths; this is a backstop.
  try {
    validate(p);
  } catch (const std::invalid_argument& e) {
    r.fail({}, e.what());
  }
  return p;
}

PipelineParams load_config(const std::filesystem::path& path) {
  const JsonDocument document = read_json_document(path, "config");
  return parse_config(document.json, path.string(), document.text);
}

}  // namespace handloco
