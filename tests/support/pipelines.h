// The four ways Versor draws a scene, for the tests that check a picture in each: both tangent
// paths (the quaternion one and the reference TBN one) through both lighting paths.
#pragma once

#include <utility>

#include "versor/render/frame/render_paths.h"

namespace versor::test {

inline constexpr std::pair<render::TangentPath, render::LightingPath> kAllPipelines[] = {
    {render::TangentPath::quat, render::LightingPath::forward},
    {render::TangentPath::tbn, render::LightingPath::forward},
    {render::TangentPath::quat, render::LightingPath::deferred},
    {render::TangentPath::tbn, render::LightingPath::deferred}};

}  // namespace versor::test
