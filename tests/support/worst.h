// The worst error seen so far, NaN-aware: std::max(worst, NaN) keeps `worst`, which would let a
// NaN result pass every tolerance; here a NaN (or infinity) makes the worst infinite.
#pragma once

#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace versor::test {

template <class T>
T worst_of(T worst, std::initializer_list<T> values) {
  for (T v : values) worst = std::isfinite(v) ? std::max(worst, v) : T(INFINITY);
  return worst;
}

}  // namespace versor::test
