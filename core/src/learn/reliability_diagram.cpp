#include "handloco/learn/reliability_diagram.hpp"

#include <iomanip>
#include <sstream>
#include <limits>
#include <vector>

#include "handloco/io/plot.hpp"

namespace handloco {

RgbImage render_reliability_diagram(const Calibration& calibration, const std::string& title) {
  // Accuracy and frame share as steps across each bin (a bar's top); an empty
  // bin breaks the accuracy line rather than drawing a misleading 0.
  std::vector<double> step_x, accuracy, frame_share, dot_x, dot_y;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const ReliabilityBin& bin : calibration.bins) {
    const bool seen = bin.frames > 0;
    const double share =
        calibration.frames > 0 ? static_cast<double>(bin.frames) / static_cast<double>(calibration.frames) : 0.0;
    for (double x : {bin.lower, bin.upper}) {
      step_x.push_back(x);
      accuracy.push_back(seen ? bin.accuracy : nan);
      frame_share.push_back(share);
    }
    if (seen) {
      dot_x.push_back(bin.mean_confidence);
      dot_y.push_back(bin.accuracy);
    }
  }
  plot::LineChart chart;
  std::ostringstream heading;
  heading << std::fixed << std::setprecision(4) << title << "  (ECE " << calibration.ece << ", MCE "
          << calibration.mce << ", " << calibration.frames << " frames)";
  chart.title = heading.str();
  chart.x_label = "top-class probability";
  chart.y_label = "accuracy / share of frames";
  chart.x_min = 0.0;
  chart.x_max = 1.0;
  chart.y_min = 0.0;
  chart.y_max = 1.0;
  chart.height = 620;
  chart.legend_at_left = true;  // a model's frames crowd the top right (sure and right)
  chart.series.emplace_back("calibrated", std::vector<double>{0.0, 1.0}, std::vector<double>{0.0, 1.0},
                            colors::kGrey, 1);
  chart.series.emplace_back("accuracy per bin", step_x, accuracy, plot::kPalette[0], 3);
  plot::Series dots("accuracy at the bin's mean probability", dot_x, dot_y, plot::kPalette[3], 4);
  dots.points = true;
  chart.series.push_back(std::move(dots));
  chart.series.emplace_back("share of frames", step_x, frame_share, plot::kPalette[1], 2);
  return plot::render_line_chart(chart);
}

}  // namespace handloco
