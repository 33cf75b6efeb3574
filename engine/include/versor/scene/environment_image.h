// Light from every direction, as an equirectangular image of linear radiance (+y up; u = 0.5
// looks down -z, u grows towards +x; v = 0 is straight up): the built-in procedural sky, or a
// Radiance HDR file. The GPU prefilters it (render/environment.h).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "versor/math/quaternion.h"

namespace versor {

struct EnvironmentImage {
  std::string name;
  uint32_t width = 0, height = 0;
  std::vector<vec3> radiance;  // width * height, top row first, linear
};

// A deterministic sky: blue at the zenith brightening to a pale horizon, a warm grey ground below
// it, a soft glow around the sun direction (unit, towards the sun). width x width / 2 texels.
EnvironmentImage procedural_sky(uint32_t width = 512, vec3 towards_sun = vec3(0.4f, 0.75f, 0.53f));

// One flat radiance in every direction (for tests with an analytic answer).
EnvironmentImage uniform_environment(vec3 radiance, uint32_t width = 64);

// Reads an equirectangular Radiance HDR (.hdr) file. Throws versor::Error naming the file when it
// cannot be read or decoded, is not twice as wide as high, or holds values that are not finite.
EnvironmentImage load_hdr_environment(const std::filesystem::path& file);

// The direction at the centre of texel (x, y), and the texel coordinates of a direction.
vec3 environment_direction(const EnvironmentImage& image, float x, float y);
vec2 environment_texel(const EnvironmentImage& image, vec3 direction);

}  // namespace versor
