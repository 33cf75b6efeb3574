// Tone mapping as the frame applies it, against the CPU curves (versor/math/tone_mapping.h): a
// square lit only by an ambient light brighter than 1 under the Phong model has the linear colour
// base colour x ambient, and the background its flat colour; each pixel must be the curve of
// that colour times 2^EV, sRGB-encoded, in all four pipelines and for every curve. Linear clips
// the bright square to white where the others keep its hue: the curves are drawn at all.
#include <gtest/gtest.h>

#include <string>

#include "flat_square.h"
#include "gpu_test.h"
#include "pipelines.h"
#include "srgb.h"
#include "versor/math/tone_mapping.h"
#include "versor/render/frame/offscreen_renderer.h"

namespace versor::render {
namespace {

using ToneMappingTest = test::GpuTest;

// The square's linear colour (base colour x ambient) and the background's.
const vec3 kBase(0.9f, 0.45f, 0.15f);
constexpr float kAmbient = 2.5f;
const vec3 kBackgroundColour(1.6f, 0.7f, 0.05f);

Scene bright_square() {
  return test::flat_square({}, kBase, kAmbient);
}

void expect_pixel(const gpu::RgbaImage& image, uint32_t x, uint32_t y, vec3 linear,
                  const std::string& what) {
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(image.pixel(x, y)[c], test::srgb_255(linear[c]), 1.5f) << what << " channel " << c;
}

TEST_F(ToneMappingTest, PixelsAreTheCurveOfTheLinearColour) {
  const Scene scene = bright_square();
  OffscreenRenderer renderer(context(), {65, 65});
  GpuScene gpu(context(), scene);
  for (auto [kind, path] : test::kAllPipelines) {
    for (ToneMapping curve : kToneMappings) {
      for (float ev : {0.0f, -1.0f, 1.5f}) {
        ViewOptions view;
        view.background = kBackgroundColour;
        view.tone_mapping = curve;
        view.exposure_ev = ev;
        const gpu::RgbaImage image = renderer.render(gpu, scene, nullptr, kind, path, {}, view);
        const std::string what = to_string(kind) + " " + to_string(path) + " " + to_string(curve) +
                                 " EV " + std::to_string(ev);
        expect_pixel(image, 32, 32, tone_map(kBase * kAmbient, ev, curve), what + ", square");
        expect_pixel(image, 1, 1, tone_map(kBackgroundColour, ev, curve), what + ", background");
      }
    }
  }
}

TEST_F(ToneMappingTest, LinearClipsWhatTheCurvesKeep) {
  const Scene scene = bright_square();
  OffscreenRenderer renderer(context(), {65, 65});
  GpuScene gpu(context(), scene);
  ViewOptions view;
  const uint8_t* clipped = nullptr;
  const gpu::RgbaImage linear =
      renderer.render(gpu, scene, nullptr, TangentPath::quat, LightingPath::forward, {}, view);
  clipped = linear.pixel(32, 32);
  // 0.9 x 2.5 and 0.45 x 2.5 both clip to 255: the square's red and green are lost.
  EXPECT_EQ(clipped[0], 255);
  EXPECT_EQ(clipped[1], 255);
  for (ToneMapping curve : {ToneMapping::neutral, ToneMapping::aces}) {
    view.tone_mapping = curve;
    const gpu::RgbaImage mapped =
        renderer.render(gpu, scene, nullptr, TangentPath::quat, LightingPath::forward, {}, view);
    EXPECT_GT(mapped.pixel(32, 32)[0], mapped.pixel(32, 32)[1] + 10)
        << to_string(curve) << " keeps the square orange";
  }
}

}  // namespace
}  // namespace versor::render
