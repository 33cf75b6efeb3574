#include "versor/geometry/area_distribution.h"

#include <algorithm>
#include <cmath>

namespace versor {

AreaDistribution area_distribution(std::span<const float> texel_areas) {
  AreaDistribution d;
  for (size_t i = 0; i < texel_areas.size(); ++i) {
    const float a = texel_areas[i];
    if (std::isfinite(a) && a > 0.0f) {
      d.texels.push_back(uint32_t(i));
      d.total_area += double(a);
    }
  }
  d.cumulative.reserve(d.texels.size());
  double running = 0.0;
  for (const uint32_t t : d.texels) {
    running += double(texel_areas[t]);
    // The running share of the total, rounded to the nearest 2^-32 and kept below 2^32.
    const double scaled = std::round(running / d.total_area * 4294967296.0);
    d.cumulative.push_back(uint32_t(std::min(scaled, 4294967295.0)));
  }
  if (!d.cumulative.empty()) d.cumulative.back() = 0xFFFFFFFFu;
  return d;
}

uint32_t pick_texel(const AreaDistribution& distribution, uint32_t bits) {
  // The first texel whose cumulative share is above the bits; the shader's binary search is the
  // same loop.
  uint32_t lo = 0, hi = uint32_t(distribution.cumulative.size()) - 1;
  while (lo < hi) {
    const uint32_t mid = (lo + hi) / 2;
    if (distribution.cumulative[mid] > bits)
      hi = mid;
    else
      lo = mid + 1;
  }
  return lo;
}

}  // namespace versor
