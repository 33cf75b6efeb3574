// One scene drawn the three ways that should agree with each other (tests/support/agreement.h):
// the quaternion forward frame, the reference TBN forward frame and the quaternion deferred
// frame, with the two comparisons that hold the other two to the first.
#pragma once

#include "agreement.h"
#include "image_metric.h"
#include "versor/render/frame/offscreen_renderer.h"

namespace versor::test {

struct PathPictures {
  gpu::RgbaImage quat, tbn, deferred;
  image_metric::Comparison tangents;  // the TBN frame against the quaternion one, by kAgreement
  image_metric::Comparison lighting;  // the deferred frame against the forward one, by kAgreement
};

// `scene` (uploaded as `gpu_scene`) drawn by `renderer` the three ways, and compared.
inline PathPictures draw_paths(render::OffscreenRenderer& renderer, render::GpuScene& gpu_scene,
                               const Scene& scene) {
  PathPictures p;
  p.quat = renderer.render(gpu_scene, scene, nullptr, render::TangentPath::quat);
  p.tbn = renderer.render(gpu_scene, scene, nullptr, render::TangentPath::tbn);
  p.deferred = renderer.render(gpu_scene, scene, nullptr, render::TangentPath::quat,
                               render::LightingPath::deferred);
  p.tangents = image_metric::compare(p.tbn, p.quat, kAgreement);
  p.lighting = image_metric::compare(p.quat, p.deferred, kAgreement);
  return p;
}

}  // namespace versor::test
