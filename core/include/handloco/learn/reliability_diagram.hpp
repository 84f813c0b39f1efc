#pragma once
// The reliability diagram of a Calibration: per confidence bin, how often the
// top class was right against how sure the model was (the diagonal is a
// calibrated model), with each bin's share of the frames beneath, and ECE / MCE
// in the title. `handloco eval --reliability-png` draws it.

#include <string>

#include "handloco/io/png.hpp"
#include "handloco/learn/calibration.hpp"

namespace handloco {

RgbImage render_reliability_diagram(const Calibration& calibration, const std::string& title);

}  // namespace handloco
