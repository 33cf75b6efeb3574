#include "versor/scene/environment_image.h"

#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "versor/error.h"

namespace versor {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

}  // namespace

vec3 environment_direction(const EnvironmentImage& image, float x, float y) {
  const float phi = ((x + 0.5f) / float(image.width) - 0.5f) * 2.0f * kPi;
  const float theta = (y + 0.5f) / float(image.height) * kPi;
  return vec3(std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi));
}

vec2 environment_texel(const EnvironmentImage& image, vec3 d) {
  const float u = std::atan2(d.x, -d.z) * (0.5f / kPi) + 0.5f;
  const float v = std::acos(std::clamp(d.y, -1.0f, 1.0f)) / kPi;
  return vec2(u * float(image.width) - 0.5f, v * float(image.height) - 0.5f);
}

EnvironmentImage procedural_sky(uint32_t width, vec3 towards_sun) {
  EnvironmentImage sky{"procedural sky", width, width / 2, {}};
  sky.radiance.resize(size_t(sky.width) * sky.height);
  const vec3 zenith(0.18f, 0.36f, 0.80f), horizon(0.85f, 0.90f, 0.98f);
  const vec3 ground_near(0.42f, 0.38f, 0.34f), ground_far(0.20f, 0.18f, 0.16f);
  const vec3 sun = glm::normalize(towards_sun);
  for (uint32_t y = 0; y < sky.height; ++y) {
    for (uint32_t x = 0; x < sky.width; ++x) {
      const vec3 d = environment_direction(sky, float(x), float(y));
      const vec3 sky_colour = glm::mix(horizon, zenith, std::pow(std::max(d.y, 0.0f), 0.6f));
      const vec3 ground_colour =
          glm::mix(ground_near, ground_far, std::pow(std::max(-d.y, 0.0f), 0.5f));
      // A soft band where sky meets ground, so that the horizon is not a hard step.
      vec3 c = glm::mix(ground_colour, sky_colour, glm::smoothstep(-0.03f, 0.03f, d.y));
      const float glow = std::pow(std::max(glm::dot(d, sun), 0.0f), 64.0f);
      c += vec3(3.0f, 2.7f, 2.2f) * glow;
      sky.radiance[size_t(y) * sky.width + x] = c;
    }
  }
  return sky;
}

EnvironmentImage uniform_environment(vec3 radiance, uint32_t width) {
  EnvironmentImage image{"uniform environment", width, width / 2, {}};
  image.radiance.assign(size_t(image.width) * image.height, radiance);
  return image;
}

EnvironmentImage load_hdr_environment(const std::filesystem::path& file) {
  const std::string where = file.string();
  int width = 0, height = 0, channels = 0;
  float* pixels = stbi_loadf(where.c_str(), &width, &height, &channels, 3);
  if (!pixels) {
    throw Error(where + ": cannot read it as a Radiance HDR image (" +
                (stbi_failure_reason() ? stbi_failure_reason() : "unknown reason") + ")");
  }
  EnvironmentImage image{file.filename().string(), uint32_t(width), uint32_t(height), {}};
  image.radiance.resize(size_t(width) * size_t(height));
  bool finite = true;
  for (size_t i = 0; i < image.radiance.size(); ++i) {
    image.radiance[i] = vec3(pixels[3 * i], pixels[3 * i + 1], pixels[3 * i + 2]);
    finite = finite && std::isfinite(pixels[3 * i]) && std::isfinite(pixels[3 * i + 1]) &&
             std::isfinite(pixels[3 * i + 2]);
  }
  stbi_image_free(pixels);
  if (!stbi_is_hdr(where.c_str()))
    throw Error(where + ": not a Radiance HDR file (an 8-bit image holds no light levels)");
  if (width != 2 * height)
    throw Error(where + ": " + std::to_string(width) + "x" + std::to_string(height) +
                " is not an equirectangular image (twice as wide as high)");
  if (!finite) throw Error(where + ": holds values that are not finite");
  return image;
}

}  // namespace versor
