// Synthetic sequences (sequence.hpp): random tracks, the state of a hand at
// an instant with its label, rendering, and the events table.

#include "handloco/synth/sequence.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include "handloco/synth/arm_pose.hpp"
#include "handloco/synth/kinematics.hpp"
#include "handloco/synth/random.hpp"

namespace handloco::synth {

namespace {

constexpr double kTau = 2.0 * std::numbers::pi;

Eigen::Quaterniond about(const Eigen::Vector3d& axis, double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, axis.normalized()));
}

double ease(double u) {
  u = std::clamp(u, 0.0, 1.0);
  return u * u * (3.0 - 2.0 * u);
}

std::int64_t from_ms(double ms) { return std::llround(ms) * 1'000'000; }

Pose interpolate(const Pose& a, const Pose& b, double w) {
  Pose p;
  p.position = a.position + w * (b.position - a.position);
  p.orientation = a.orientation.slerp(w, b.orientation).normalized();
  return p;
}

Eigen::Vector3d random_direction(Rng& rng, double max_elevation_deg) {
  const double azimuth = rng.uniform(0.0, kTau);
  const double elevation = rng.uniform(-max_elevation_deg, max_elevation_deg) * std::numbers::pi / 180.0;
  return {std::cos(elevation) * std::cos(azimuth), std::sin(elevation), std::cos(elevation) * std::sin(azimuth)};
}

// Keeps a wrist inside the reach volume around the (right-hand form) head.
Eigen::Vector3d within_reach(const Eigen::Vector3d& p, const Pose& head) {
  return head.position + ReachVolume{}.clamp(p - head.position);
}

// Wrist targets for a hold.
Pose wrist_target(WristMotion motion, const Pose& from, const Pose& head, Rng& rng) {
  Pose to = from;
  switch (motion) {
    case WristMotion::Hold:
      break;
    case WristMotion::Translate:  // a fist moves the viewpoint: 10-30 cm, turning little
      to.position = within_reach(from.position + rng.uniform(0.10, 0.30) * random_direction(rng, 30.0), head);
      to.orientation = (about(random_direction(rng, 90.0), rng.uniform(-5.0, 5.0)) * from.orientation).normalized();
      break;
    case WristMotion::Rotate: {  // a pointing hand turns it: 25-70 degrees of yaw
      const double yaw = rng.uniform(25.0, 70.0) * (rng.chance(0.5) ? 1.0 : -1.0);
      to.orientation = (about(Eigen::Vector3d::UnitY(), yaw) * about(Eigen::Vector3d::UnitX(), rng.uniform(-10.0, 10.0)) *
                        from.orientation)
                           .normalized();
      to.position = within_reach(from.position + 0.01 * random_direction(rng, 90.0), head);
      break;
    }
    case WristMotion::Drift:
      to.position = within_reach(from.position + rng.uniform(0.0, 0.05) * random_direction(rng, 90.0), head);
      to.orientation = (about(random_direction(rng, 90.0), rng.uniform(-10.0, 10.0)) * from.orientation).normalized();
      break;
    case WristMotion::Reposition:
      to = sample_wrist(head, rng);
      break;
  }
  return to;
}

WristMotion motion_for(GestureClass c, Rng& rng) {
  if (c == GestureClass::Fist) return WristMotion::Translate;
  if (c == GestureClass::Pointing) return WristMotion::Rotate;
  return rng.chance(0.3) ? WristMotion::Reposition : WristMotion::Drift;
}

// A family's pose; for the main hand, redrawn (up to 8 times) until the rule
// labels it, so that holds are not wasted on ambiguous poses.
void draw_pose(Segment& s, bool want_label, Rng& rng) {
  for (int attempt = 0; attempt < 8; ++attempt) {
    s.pose = sample_pose(s.family, rng);
    s.label = std::string(family_label(s.family, s.pose));
    if (!want_label || s.label != kExcludedLabel) return;
  }
}

struct ClassMixes {
  std::array<FamilyMix, 3> by_class;  // fist, pointing, unknown
  explicit ClassMixes(const FamilyMix& mix) {
    for (std::size_t i = 0; i < mix.families.size(); ++i) {
      FamilyMix& m = by_class[static_cast<std::size_t>(family_info(mix.families[i]).target)];
      m.families.push_back(mix.families[i]);
      m.weights.push_back(mix.weights[i]);
    }
  }
  bool has(GestureClass c) const { return !by_class[static_cast<std::size_t>(c)].families.empty(); }
  Family draw(GestureClass c, Rng& rng) const { return by_class[static_cast<std::size_t>(c)].draw(rng); }
};

// The main hand: active gestures (fist, pointing) alternate with releases
// and hard negatives; sometimes one active gesture follows another directly.
GestureClass next_class(GestureClass current, const ClassMixes& mixes, Rng& rng) {
  const bool fist = mixes.has(GestureClass::Fist), pointing = mixes.has(GestureClass::Pointing);
  const bool unknown = mixes.has(GestureClass::Unknown);
  const auto active = [&] {
    if (fist && pointing) return rng.chance(0.5) ? GestureClass::Fist : GestureClass::Pointing;
    return fist ? GestureClass::Fist : GestureClass::Pointing;
  };
  if (!fist && !pointing) return GestureClass::Unknown;
  if (!unknown) return active();
  if (current == GestureClass::Unknown) return rng.chance(0.75) ? active() : GestureClass::Unknown;
  if (rng.chance(0.3) && fist && pointing) {
    return current == GestureClass::Fist ? GestureClass::Pointing : GestureClass::Fist;
  }
  return GestureClass::Unknown;
}

HandTrack random_track(Hand hand, bool main, const SequenceOptions& o, const Pose& head, std::int64_t duration_ns,
                       Rng& rng) {
  HandTrack track;
  track.hand = hand;
  track.main = main;
  track.skeleton = sample_skeleton(rng, o.size);
  for (float& phase : track.sway_phase) phase = rng.uniformf(0.0f, static_cast<float>(kTau));
  const Pose head_rf = hand == Hand::Left ? mirrored(head) : head;  // tracks are built as right hands

  const ClassMixes mixes(main ? o.mix : FamilyMix::balanced(parse_families("unknown")));
  GestureClass current = GestureClass::Unknown;
  Pose wrist = sample_wrist(head_rf, rng);
  std::int64_t t = 0;
  while (t < duration_ns) {
    Segment s;
    const bool first = track.segments.empty();
    if (first) {
      s.family = main ? Family::Relaxed : mixes.draw(GestureClass::Unknown, rng);
    } else {
      current = main ? next_class(current, mixes, rng) : GestureClass::Unknown;
      s.family = mixes.has(current) ? mixes.draw(current, rng) : mixes.draw(GestureClass::Unknown, rng);
    }
    current = family_info(s.family).target;
    draw_pose(s, main, rng);
    s.start_ns = t;
    s.transition_ns = first ? 0 : from_ms(main ? rng.uniform(100.0, 300.0) : rng.uniform(150.0, 400.0));
    const bool active = current != GestureClass::Unknown;
    const double hold_ms = active ? rng.uniform(1000.0, 3500.0) : (main ? rng.uniform(600.0, 2500.0) : rng.uniform(800.0, 3000.0));
    s.end_ns = std::min(duration_ns, s.hold_start_ns() + from_ms(hold_ms));
    s.motion = motion_for(current, rng);
    s.wrist_from = wrist;
    s.wrist_to = wrist_target(s.motion, wrist, head_rf, rng);
    wrist = s.wrist_to;
    t = s.end_ns;
    track.segments.push_back(s);
  }

  // Dropouts: a Poisson process, each lasting dropout_min_s..max_s.
  if (o.noise.dropouts_per_second > 0.0) {
    double at = 0.0;
    const double end = static_cast<double>(duration_ns) * 1e-9;
    while (true) {
      at += -std::log(1.0 - rng.uniform()) / o.noise.dropouts_per_second;
      if (at >= end) break;
      const double length = rng.uniform(o.noise.dropout_min_s, o.noise.dropout_max_s);
      const std::int64_t start = std::llround(at * 1e9);
      const std::int64_t stop = std::min<std::int64_t>(duration_ns, std::llround((at + length) * 1e9));
      track.dropouts.push_back({start, stop});
      at += length;
    }
  }
  return track;
}

void add_sway(const HandTrack& track, double t_s, HandPose& pose, Pose& wrist) {
  const auto& ph = track.sway_phase;
  const float a = track.sway_angle_deg;
  for (std::size_t i = 0; i < kLongFingerCount; ++i) {
    const float s = a * static_cast<float>(std::sin(kTau * 0.4 * t_s + ph[i]));
    FingerAngles& f = pose.fingers[i];
    f.mcp_flexion += s;
    f.pip_flexion += 0.8f * s;
    f.dip_flexion += 0.5f * s;
  }
  const float s = a * static_cast<float>(std::sin(kTau * 0.33 * t_s + ph[4]));
  pose.thumb.cmc_flexion += s;
  pose.thumb.ip_flexion += s;
  pose = clamped(pose);

  const double p = track.sway_position_m;
  wrist.position += p * Eigen::Vector3d(std::sin(kTau * 0.23 * t_s + ph[5]), std::sin(kTau * 0.31 * t_s + ph[6]),
                                        std::sin(kTau * 0.17 * t_s + ph[7]));
  const double r = track.sway_rotation_deg;
  wrist.orientation = (about(Eigen::Vector3d::UnitX(), r * std::sin(kTau * 0.27 * t_s + ph[6])) *
                       about(Eigen::Vector3d::UnitY(), r * std::sin(kTau * 0.21 * t_s + ph[7])) * wrist.orientation)
                          .normalized();
}

}  // namespace

std::string_view motion_name(WristMotion m) {
  switch (m) {
    case WristMotion::Hold: return "hold";
    case WristMotion::Translate: return "translate";
    case WristMotion::Rotate: return "rotate";
    case WristMotion::Drift: return "drift";
    case WristMotion::Reposition: return "reposition";
  }
  return "hold";
}

Sequence random_sequence(const SequenceOptions& o) {
  if (!(o.duration_s > 0.0)) throw std::invalid_argument("sequence duration must be positive");
  if (!(o.rate_hz > 0.0)) throw std::invalid_argument("rate must be positive");
  if (o.hands.empty()) throw std::invalid_argument("no hands to synthesize");
  if (o.mix.families.empty()) throw std::invalid_argument("no gesture families to draw from");
  Sequence seq;
  seq.rate_hz = o.rate_hz;
  seq.duration_ns = std::llround(o.duration_s * 1e9);
  Rng head_rng = Rng::derived(o.seed, 100);
  seq.head = sample_head(head_rng);
  for (std::size_t i = 0; i < o.hands.size(); ++i) {
    Rng rng = Rng::derived(o.seed, 10 + static_cast<std::uint64_t>(o.hands[i]));
    seq.hands.push_back(random_track(o.hands[i], o.hands[i] == o.main_hand, o, seq.head, seq.duration_ns, rng));
  }
  std::ostringstream d;
  d << "handloco synth: random sequence, seed " << o.seed << ", " << o.duration_s << " s at " << o.rate_hz << " Hz";
  seq.description = d.str();
  return seq;
}

HandState state_at(const HandTrack& track, std::int64_t t) {
  HandState st;
  const auto& segs = track.segments;
  // The last segment that has started.
  const auto it = std::upper_bound(segs.begin(), segs.end(), t,
                                   [](std::int64_t v, const Segment& s) { return v < s.start_ns; });
  const std::size_t k = it == segs.begin() ? 0 : static_cast<std::size_t>(it - segs.begin()) - 1;
  const Segment& s = segs[k];
  st.segment = k;
  std::string_view label = s.label;
  if (k > 0 && t < s.hold_start_ns()) {
    const Segment& prev = segs[k - 1];
    const std::int64_t into = t - s.start_ns;
    const double u = static_cast<double>(into) / static_cast<double>(s.transition_ns);
    st.pose = blend(prev.pose, s.pose, static_cast<float>(ease(u)));
    st.wrist = s.wrist_from;
    const std::int64_t quarter4 = 4 * into;
    label = quarter4 < s.transition_ns ? std::string_view(prev.label)
                                       : (quarter4 < 3 * s.transition_ns ? kExcludedLabel : std::string_view(s.label));
  } else {
    st.pose = s.pose;
    const std::int64_t hold = s.end_ns - s.hold_start_ns();
    const double v = hold > 0 ? static_cast<double>(t - s.hold_start_ns()) / static_cast<double>(hold) : 1.0;
    st.wrist = interpolate(s.wrist_from, s.wrist_to, ease(v));
  }
  add_sway(track, static_cast<double>(t) * 1e-9, st.pose, st.wrist);
  // The rule has the last word: a swayed or blended pose it labels otherwise is excluded.
  if (label != kExcludedLabel && label_of(st.pose) != label) label = kExcludedLabel;
  for (const Dropout& d : track.dropouts) {
    if (t >= d.start_ns && t < d.end_ns) {
      st.lost = true;
      label = kExcludedLabel;
    }
  }
  st.label = label;
  return st;
}

Pose head_at(const Sequence& seq, std::int64_t t_ns) {
  const double t = static_cast<double>(t_ns) * 1e-9;
  Pose h = seq.head;
  h.position += Eigen::Vector3d(0.01 * std::sin(kTau * 0.11 * t), 0.005 * std::sin(kTau * 0.07 * t),
                                0.01 * std::sin(kTau * 0.09 * t));
  h.orientation = (about(Eigen::Vector3d::UnitY(), 3.0 * std::sin(kTau * 0.05 * t)) * h.orientation).normalized();
  return h;
}

std::int64_t frame_count(const Sequence& seq) {
  std::int64_t n = static_cast<std::int64_t>(std::floor(static_cast<double>(seq.duration_ns) * 1e-9 * seq.rate_hz)) + 2;
  while (n > 0 && frame_time_ns(n - 1, seq.rate_hz) >= seq.duration_ns) --n;
  return n;
}

void render_sequence(const Sequence& seq, const TrackerNoise& noise, std::uint64_t noise_seed, const RowSink& sink) {
  std::vector<TrackerNoiseState> states(seq.hands.size(), TrackerNoiseState(noise));
  std::vector<Rng> rngs;
  for (std::size_t i = 0; i < seq.hands.size(); ++i) rngs.push_back(Rng::derived(noise_seed, 200 + i));
  const double dt = 1.0 / seq.rate_hz;
  const std::int64_t n = frame_count(seq);
  for (std::int64_t k = 0; k < n; ++k) {
    const std::int64_t t = frame_time_ns(k, seq.rate_hz);
    const Pose head = head_at(seq, t);
    for (std::size_t i = 0; i < seq.hands.size(); ++i) {
      const HandTrack& track = seq.hands[i];
      const HandState st = state_at(track, t);
      CaptureRow row;
      row.head = head;
      row.label = std::string(st.label);
      if (st.lost) {
        row.frame.t_ns = t;
        row.frame.hand = track.hand;
        make_dropout(row.frame);
        sink(row, std::nullopt);
        continue;
      }
      row.frame = place_hand(pose_right_hand(track.skeleton, st.pose), st.wrist, track.hand, t);
      states[i].apply(row.frame, dt, rngs[i]);
      sink(row, track.segments[st.segment].family);
    }
  }
}

std::string events_csv(const Sequence& seq) {
  std::ostringstream o;
  o << "kind,hand,index,family,label,start_ns,onset_ns,hold_start_ns,end_ns,motion\n";
  for (const HandTrack& track : seq.hands) {
    for (std::size_t i = 0; i < track.segments.size(); ++i) {
      const Segment& s = track.segments[i];
      o << "segment," << hand_name(track.hand) << ',' << i << ',' << family_info(s.family).name << ',' << s.label << ','
        << s.start_ns << ',' << s.onset_ns() << ',' << s.hold_start_ns() << ',' << s.end_ns << ','
        << motion_name(s.motion) << '\n';
    }
    for (std::size_t i = 0; i < track.dropouts.size(); ++i) {
      const Dropout& d = track.dropouts[i];
      o << "dropout," << hand_name(track.hand) << ',' << i << ",," << kExcludedLabel << ',' << d.start_ns << ','
        << d.start_ns << ',' << d.start_ns << ',' << d.end_ns << ",\n";
    }
  }
  return o.str();
}

}  // namespace handloco::synth
