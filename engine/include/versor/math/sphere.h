// A bounding sphere, and a sphere moved by a spatial. A spatial's scale is uniform, so a sphere
// stays a sphere: its centre goes through the spatial (one rotation, one multiply, one add) and
// its radius is multiplied by the scale. A matrix with scale in it must instead find its largest
// axis scale (the longest of its three columns) to bound the radius, and only a similarity keeps
// that bound tight.
#pragma once

#include "versor/math/spatial.h"

namespace versor {

struct Sphere {
  vec3 centre{0.0f};
  float radius = 0.0f;
};

// The sphere `s` maps `local` to: rotate(q, c * scale) + position, radius * scale.
inline Sphere moved(const Spatial& s, const Sphere& local) {
  return {s.apply_point(local.centre), local.radius * s.scale};
}

}  // namespace versor
