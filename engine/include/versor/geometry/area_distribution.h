// Choosing surface points uniformly by area from a surface bake: each baked texel is weighted by
// the world area it covers (a texel of one UV size covers more of a large triangle than of a
// small one, and a UV sphere's texels shrink towards its poles), and a random 32-bit number picks
// a texel through the cumulative weights. The GPU picks the same way (shaders/surface_sampling.glsl
// over the same tables), so that the CPU can check every pick.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace versor {

struct AreaDistribution {
  std::vector<uint32_t> texels;  // the covered texels (area > 0), in texel order
  // Per covered texel, the share of the whole area up to and including it, in 2^-32 units (a
  // 32-bit fraction): texel k is chosen by the random bits b with cumulative[k-1] <= b <
  // cumulative[k]. The last is 2^32 - 1; a pick beyond it takes the last texel.
  std::vector<uint32_t> cumulative;
  double total_area = 0.0;  // world units squared
};

// From the bake's per-texel areas (row by row); texels with an area that is zero, negative or not
// finite are never chosen. An empty distribution when no texel has an area.
AreaDistribution area_distribution(std::span<const float> texel_areas);

// The index into `distribution.texels` that the 32 random bits `bits` choose.
// Precondition: a distribution with at least one texel.
uint32_t pick_texel(const AreaDistribution& distribution, uint32_t bits);

}  // namespace versor
