#include "capture_timeline.hpp"

#include <algorithm>
#include <map>

#include "handloco/io/capture_reader.hpp"

namespace handloco::replay_runtime {
namespace {

// The two samples around t: {i, i} on an exact hit, {i, i + 1} strictly
// between, nullopt outside the range.
template <typename T, typename TimeOf>
std::optional<std::pair<std::size_t, std::size_t>> bracket(const std::vector<T>& samples, std::int64_t t,
                                                           TimeOf time_of) {
  if (samples.empty() || t < time_of(samples.front()) || t > time_of(samples.back())) return std::nullopt;
  const auto it = std::lower_bound(samples.begin(), samples.end(), t,
                                   [&](const T& s, std::int64_t value) { return time_of(s) < value; });
  const auto i = static_cast<std::size_t>(it - samples.begin());
  if (time_of(samples[i]) == t) return std::pair{i, i};
  return std::pair{i - 1, i};  // i > 0: t > front's time
}

float fraction(std::int64_t ta, std::int64_t tb, std::int64_t t) {
  return static_cast<float>(static_cast<double>(t - ta) / static_cast<double>(tb - ta));
}

}  // namespace

JointPose interpolate_joint(const JointPose& a, const JointPose& b, float u) {
  JointPose out;
  out.flags = a.flags & b.flags;
  if (out.position_valid()) out.position = a.position + (b.position - a.position) * u;
  if (out.orientation_valid()) out.orientation = a.orientation.slerp(u, b.orientation).normalized();
  out.radius = a.radius + (b.radius - a.radius) * u;  // NaN (unknown) stays NaN
  return out;
}

CaptureTimeline CaptureTimeline::load(const std::filesystem::path& path) {
  CaptureReader reader(path);
  std::vector<HandFrame> left, right;
  std::map<std::int64_t, std::pair<bool, Pose>> heads;  // t -> (from the right hand, pose)
  CaptureRow row;
  while (reader.next(row)) {
    (row.frame.hand == Hand::Left ? left : right).push_back(row.frame);
    if (!row.head) continue;
    const bool from_right = row.frame.hand == Hand::Right;
    auto [it, inserted] = heads.try_emplace(row.frame.t_ns, from_right, *row.head);
    if (!inserted && from_right && !it->second.first) it->second = {true, *row.head};
  }
  std::vector<std::pair<std::int64_t, Pose>> head;
  head.reserve(heads.size());
  for (const auto& [t, entry] : heads) head.emplace_back(t, entry.second);
  return CaptureTimeline(std::move(left), std::move(right), std::move(head));
}

CaptureTimeline::CaptureTimeline(std::vector<HandFrame> left, std::vector<HandFrame> right,
                                 std::vector<std::pair<std::int64_t, Pose>> head)
    : hands_{std::move(left), std::move(right)}, head_(std::move(head)) {
  const auto extend = [&](std::int64_t t) {
    first_ = empty_ ? t : std::min(first_, t);
    last_ = empty_ ? t : std::max(last_, t);
    empty_ = false;
  };
  for (const auto& frames : hands_) {
    if (!frames.empty()) {
      extend(frames.front().t_ns);
      extend(frames.back().t_ns);
    }
  }
  if (!head_.empty()) {
    extend(head_.front().first);
    extend(head_.back().first);
  }
}

HandFrame CaptureTimeline::hand(Hand which, std::int64_t t_ns) const {
  const auto& frames = hands_[static_cast<std::size_t>(which)];
  HandFrame out;
  out.hand = which;
  out.t_ns = t_ns;
  const auto b = bracket(frames, t_ns, [](const HandFrame& f) { return f.t_ns; });
  if (!b) return out;  // inactive, every joint invalid
  const HandFrame& fa = frames[b->first];
  const HandFrame& fb = frames[b->second];
  if (b->first == b->second) {
    out = fa;
    return out;
  }
  out.active = fa.active && fb.active;
  if (!out.active) return out;
  const float u = fraction(fa.t_ns, fb.t_ns, t_ns);
  for (std::size_t j = 0; j < kJointCount; ++j) out.joints[j] = interpolate_joint(fa.joints[j], fb.joints[j], u);
  return out;
}

std::optional<Pose> CaptureTimeline::head(std::int64_t t_ns) const {
  const auto b = bracket(head_, t_ns, [](const auto& s) { return s.first; });
  if (!b) return std::nullopt;
  const Pose& a = head_[b->first].second;
  if (b->first == b->second) return a;
  const Pose& c = head_[b->second].second;
  const double u = static_cast<double>(t_ns - head_[b->first].first) /
                   static_cast<double>(head_[b->second].first - head_[b->first].first);
  Pose out;
  out.position = a.position + (c.position - a.position) * u;
  out.orientation = a.orientation.slerp(u, c.orientation).normalized();
  return out;
}

}  // namespace handloco::replay_runtime
