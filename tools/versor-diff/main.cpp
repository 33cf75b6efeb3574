// versor-diff: compares two images with Versor's tolerant golden-image metric.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "command_line.h"
#include "image_metric.h"
#include "versor/error.h"
#include "versor/gpu/image_file.h"

namespace {

constexpr const char* kUsage = R"(usage: versor-diff EXPECTED.png ACTUAL.png [options]

Compares ACTUAL with EXPECTED pixel by pixel. A pixel fails when one of its R, G, B, A bytes
differs by more than the channel tolerance; the images match when at most the given fraction of
pixels fail. Prints one line with the metric.

options:
  --diff FILE.png          write a picture of the differences (red: failing, yellow: within
                           tolerance, dimmed: equal)
  --tolerance N            channel tolerance, 0..255 (default 5)
  --max-failing PERCENT    largest share of failing pixels, percent (default 0.1)
  --help                   show this text

exit status: 0 the images match, 1 they do not, 2 an image could not be read or written,
             3 bad arguments
)";

[[noreturn]] void usage_error(const std::string& message) {
  versor::cli::usage_error("versor-diff", message, 3);
}

double parse_number(const std::string& option, const std::string& text, double lo, double hi) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(value >= lo && value <= hi)) {
    usage_error(option + " wants a number between " + std::to_string(lo) + " and " +
                std::to_string(hi) + ", got '" + text + "'");
  }
  return value;
}

}  // namespace

int main(int argc, char** argv) {
  std::string expected_path, actual_path, diff_path;
  versor::image_metric::Tolerance tolerance;
  versor::cli::for_each_argument(
      argc, argv, "versor-diff", kUsage, 3, [&](const std::string& arg, auto value) {
        if (arg == "--diff") {
          diff_path = value();
        } else if (arg == "--tolerance") {
          tolerance.channel_tolerance = static_cast<uint32_t>(parse_number(arg, value(), 0, 255));
        } else if (arg == "--max-failing") {
          tolerance.max_failing_fraction = parse_number(arg, value(), 0, 100) / 100.0;
        } else if (!arg.empty() && arg[0] == '-') {
          usage_error("unknown option '" + arg + "'");
        } else if (expected_path.empty()) {
          expected_path = arg;
        } else if (actual_path.empty()) {
          actual_path = arg;
        } else {
          usage_error("too many images: '" + arg + "'");
        }
      });
  if (actual_path.empty()) usage_error("needs two images");
  return versor::cli::run_reporting_errors("versor-diff", [&]() -> int {
    const versor::gpu::RgbaImage expected = versor::gpu::read_png(expected_path);
    const versor::gpu::RgbaImage actual = versor::gpu::read_png(actual_path);
    const auto comparison = versor::image_metric::compare(expected, actual, tolerance);
    if (!comparison.same_size) {
      std::printf("FAIL %s is %ux%u but %s is %ux%u\n", expected_path.c_str(), expected.width,
                  expected.height, actual_path.c_str(), actual.width, actual.height);
    } else {
      std::printf("%s\n", comparison.summary(tolerance).c_str());
    }
    if (!diff_path.empty()) {
      versor::gpu::write_png(diff_path,
                             versor::image_metric::difference_image(expected, actual, tolerance));
    }
    return comparison.passed ? 0 : 1;
  });
}
