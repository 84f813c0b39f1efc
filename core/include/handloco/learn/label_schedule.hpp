#pragma once
// Guided recording (`handloco xr --record-labelled`): a schedule of prompts the operator
// follows with the steering hand ("make a FIST", "POINT", "anything else", "relax"), and
// the label each frame gets, so an operator builds a personal data set (the reference's
// was 4,312 frames) and fine-tunes the shipped model with `handloco train --init`.
//
// Labels: a prompt's first `settle_s` seconds are "excluded" (the hand is still changing
// shape: training and evaluation skip them), and "relax" is excluded throughout (a
// resting hand is often half curled: neither a clean fist nor a clean "unknown").

#include <optional>
#include <string>
#include <vector>

namespace handloco {

struct LabelPrompt {
  std::string text;   // shown in the headset, upper case
  std::string label;  // "fist", "pointing", "unknown" or "excluded"
  double seconds = 0.0;
};

struct LabelScheduleParams {
  int rounds = 6;           // each: FIST, relax, POINT, relax, ANYTHING ELSE, relax
  double hold_s = 4.0;      // each gesture prompt
  double relax_s = 2.0;
  double settle_s = 0.5;    // excluded at the start of each prompt
};

// Where the schedule is at one instant.
struct LabelCue {
  const LabelPrompt* prompt = nullptr;
  std::string label;         // what this frame is labelled ("excluded" while settling)
  double remaining_s = 0.0;  // of this prompt, for the countdown shown
  int index = 0;             // of the prompt, 0-based
};

class LabelSchedule {
 public:
  // Throws std::invalid_argument for rounds < 1 or times not positive and finite
  // (settle_s: 0 <= settle_s < hold_s).
  explicit LabelSchedule(const LabelScheduleParams& params = {});

  // The cue `t` seconds after the recording began; nullopt before 0 and at or after the
  // end (the guided recording is over).
  std::optional<LabelCue> at(double t) const;
  double total_seconds() const { return total_s_; }
  const std::vector<LabelPrompt>& prompts() const { return prompts_; }

 private:
  std::vector<LabelPrompt> prompts_;
  double settle_s_ = 0.0;
  double total_s_ = 0.0;
};

}  // namespace handloco
