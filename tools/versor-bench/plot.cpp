#include "plot.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "versor/error.h"

namespace versor::bench {

namespace {

// A round step giving about five ticks up to `max`.
double tick_step(double max) {
  const double raw = max / 5.0, magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * magnitude) return m * magnitude;
  return 10.0 * magnitude;
}

}  // namespace

void write_svg_plot(const std::filesystem::path& file, const std::string& title,
                    const std::string& x_label, const std::string& y_label,
                    const std::vector<double>& xs, const std::vector<PlotSeries>& series) {
  constexpr double w = 640, h = 400, left = 70, right = 160, top = 40, bottom = 50;
  double x_max = 1e-9, y_max = 1e-9;
  for (double x : xs) x_max = std::max(x_max, x);
  for (const PlotSeries& s : series)
    for (double v : s.values) y_max = std::max(y_max, v);
  const double x_step = tick_step(x_max), y_step = tick_step(y_max);
  x_max = std::ceil(x_max / x_step) * x_step;
  y_max = std::ceil(y_max / y_step) * y_step;
  const auto px = [&](double x) { return left + x / x_max * (w - left - right); };
  const auto py = [&](double y) { return h - bottom - y / y_max * (h - top - bottom); };
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << w / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">" << title
      << "</text>\n";
  for (double x = 0; x <= x_max + 1e-9; x += x_step) {
    svg << "<line x1=\"" << px(x) << "\" y1=\"" << py(0) << "\" x2=\"" << px(x) << "\" y2=\""
        << py(y_max) << "\" stroke=\"#eee\"/>\n<text x=\"" << px(x) << "\" y=\"" << py(0) + 16
        << "\" text-anchor=\"middle\">" << x << "</text>\n";
  }
  for (double y = 0; y <= y_max + 1e-9; y += y_step) {
    svg << "<line x1=\"" << px(0) << "\" y1=\"" << py(y) << "\" x2=\"" << px(x_max) << "\" y2=\""
        << py(y) << "\" stroke=\"#eee\"/>\n<text x=\"" << px(0) - 6 << "\" y=\"" << py(y) + 4
        << "\" text-anchor=\"end\">" << y << "</text>\n";
  }
  svg << "<line x1=\"" << px(0) << "\" y1=\"" << py(0) << "\" x2=\"" << px(x_max) << "\" y2=\""
      << py(0) << "\" stroke=\"black\"/>\n<line x1=\"" << px(0) << "\" y1=\"" << py(0) << "\" x2=\""
      << px(0) << "\" y2=\"" << py(y_max) << "\" stroke=\"black\"/>\n"
      << "<text x=\"" << (px(0) + px(x_max)) / 2 << "\" y=\"" << h - 12
      << "\" text-anchor=\"middle\">" << x_label << "</text>\n"
      << "<text x=\"18\" y=\"" << (py(0) + py(y_max)) / 2 << "\" text-anchor=\"middle\" "
      << "transform=\"rotate(-90 18 " << (py(0) + py(y_max)) / 2 << ")\">" << y_label
      << "</text>\n";
  for (size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& s = series[k];
    svg << "<polyline fill=\"none\" stroke=\"" << s.color << "\" stroke-width=\"2\" points=\"";
    for (size_t i = 0; i < xs.size() && i < s.values.size(); ++i)
      svg << px(xs[i]) << "," << py(s.values[i]) << " ";
    svg << "\"/>\n";
    for (size_t i = 0; i < xs.size() && i < s.values.size(); ++i)
      svg << "<circle cx=\"" << px(xs[i]) << "\" cy=\"" << py(s.values[i]) << "\" r=\"3\" fill=\""
          << s.color << "\"/>\n";
    const double ly = top + 20 + 20 * double(k);
    svg << "<line x1=\"" << w - right + 15 << "\" y1=\"" << ly << "\" x2=\"" << w - right + 40
        << "\" y2=\"" << ly << "\" stroke=\"" << s.color << "\" stroke-width=\"2\"/>\n<text x=\""
        << w - right + 46 << "\" y=\"" << ly + 4 << "\">" << s.name << "</text>\n";
  }
  svg << "</svg>\n";
  std::ofstream out(file);
  out << svg.str();
  if (!out) throw Error("cannot write the plot " + file.string());
}

}  // namespace versor::bench
