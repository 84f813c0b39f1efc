#include "handloco/learn/label_schedule.hpp"

#include <cmath>
#include <stdexcept>

namespace handloco {

LabelSchedule::LabelSchedule(const LabelScheduleParams& p) : settle_s_(p.settle_s) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (p.rounds < 1) throw std::invalid_argument("label schedule: rounds must be >= 1");
  if (!positive(p.hold_s) || !positive(p.relax_s)) {
    throw std::invalid_argument("label schedule: hold and relax times must be positive");
  }
  if (!std::isfinite(p.settle_s) || p.settle_s < 0.0 || p.settle_s >= p.hold_s) {
    throw std::invalid_argument("label schedule: the settle time must be in [0, hold)");
  }
  for (int round = 0; round < p.rounds; ++round) {
    for (const auto& [text, label] : {std::pair{"MAKE A FIST", "fist"}, std::pair{"POINT", "pointing"},
                                      std::pair{"ANYTHING ELSE", "unknown"}}) {
      prompts_.push_back({text, label, p.hold_s});
      prompts_.push_back({"RELAX", "excluded", p.relax_s});
    }
  }
  for (const LabelPrompt& prompt : prompts_) total_s_ += prompt.seconds;
}

std::optional<LabelCue> LabelSchedule::at(double t) const {
  if (!(t >= 0.0) || t >= total_s_) return std::nullopt;
  double start = 0.0;
  for (std::size_t i = 0; i < prompts_.size(); ++i) {
    const double end = start + prompts_[i].seconds;
    if (t < end || i + 1 == prompts_.size()) {
      LabelCue cue;
      cue.prompt = &prompts_[i];
      cue.index = static_cast<int>(i);
      cue.remaining_s = end - t;
      cue.label = t - start < settle_s_ ? "excluded" : prompts_[i].label;
      return cue;
    }
    start = end;
  }
  return std::nullopt;
}

}  // namespace handloco
