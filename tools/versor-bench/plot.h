// A line chart as an SVG file, for docs/PERFORMANCE.md (no plotting library needed).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace versor::bench {

struct PlotSeries {
  std::string name;
  std::string color;           // an SVG colour, e.g. "#1b9e77"
  std::vector<double> values;  // one per x
};

// Writes the series against xs (both axes from 0). Throws versor::Error naming the file when it
// cannot be written.
void write_svg_plot(const std::filesystem::path& file, const std::string& title,
                    const std::string& x_label, const std::string& y_label,
                    const std::vector<double>& xs, const std::vector<PlotSeries>& series);

}  // namespace versor::bench
