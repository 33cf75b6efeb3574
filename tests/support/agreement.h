// How close two pictures of one scene must be when Versor draws it two ways that should agree:
// the quaternion pipeline against the reference one (NORMAL/TANGENT + matrices), deferred against
// forward, the compact vertex stream against float vertices, a level of detail against the mesh.
#pragma once

#include "image_metric.h"

namespace versor::test {

// At most 0.25% of the pixels may differ by more than 5/255 (the golden metric's channel
// tolerance). The ways round differently at highlights and silhouettes: per-vertex tangent-space
// light and view vectors (quaternion path) against per-fragment world-space ones (reference); the
// deferred picture rounds the normal to the 32-bit orientation target (up to 0.29 degrees) and
// the base colour to 8 bits, and computes the light vectors per pixel where the forward pass
// interpolates them. Measured worst over the shared models at 320x240, quaternion against
// reference: 0.099% (WaterBottle).
inline constexpr image_metric::Tolerance kAgreement{5, 0.0025};

}  // namespace versor::test
