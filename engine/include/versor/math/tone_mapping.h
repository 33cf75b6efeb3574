// Tone mapping: how a linear scene colour of any brightness becomes a displayable one in [0, 1],
// after the exposure scales it. The shaders apply the same curves (shaders/tone_mapping.glsl)
// where a frame's colour leaves them; these are the tests' oracle and the documentation's.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include <glm/vec3.hpp>

namespace versor {

// Values as VERSOR_TONE_MAPPING_* (shaders/shared/view.h).
enum class ToneMapping : uint8_t {
  linear,   // the colour clamped to [0, 1]: bright highlights clip
  neutral,  // Khronos PBR Neutral: base colours kept up to 0.76, highlights rolled off to white
  aces,     // ACES filmic as Narkowicz's fitted curve (2015): more contrast, darker mid-tones
};

// "linear", "neutral", "aces", as --tone-mapping takes them.
const char* to_string(ToneMapping curve);
std::optional<ToneMapping> tone_mapping_from_name(std::string_view name);
inline constexpr ToneMapping kToneMappings[] = {ToneMapping::linear, ToneMapping::neutral,
                                                ToneMapping::aces};

// Khronos PBR Neutral (the Khronos 3D Commerce specification): below 0.76 a colour keeps its hue
// and value (less a small offset near black), above it the peak channel is compressed toward 1
// and the colour desaturated toward white as it is.
glm::vec3 pbr_neutral(glm::vec3 color);
// x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14) per channel, clamped to [0, 1].
glm::vec3 aces_fitted(glm::vec3 color);
// The colour times 2^exposure_ev, then `curve`.
glm::vec3 tone_map(glm::vec3 color, float exposure_ev, ToneMapping curve);

// The inverses, for a colour in [0, 1] (a picture's, read back): the linear colour the curve maps
// to it (clipped values come back at the clip: 1 for linear, about 7.2 for ACES, a large finite
// peak for neutral, whose peak is kept below 1 by 1e-4), divided by 2^exposure_ev.
// KHR_materials_transmission reads the opaque scene's picture through them (shaders/
// tone_mapping.glsl is the twin).
glm::vec3 inverse_pbr_neutral(glm::vec3 mapped);
glm::vec3 inverse_aces_fitted(glm::vec3 mapped);
glm::vec3 inverse_tone_map(glm::vec3 mapped, float exposure_ev, ToneMapping curve);

}  // namespace versor
