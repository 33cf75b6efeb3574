// Random numbers that the CPU and the GPU draw alike: the same seed, item and draw number give the
// same bits on both, so that what a seed emits is reproducible and a CPU twin can check the GPU's
// choices exactly. The PCG hash of Jarzynski and Olano ("Hash Functions for GPU Rendering", JCGT
// 2020), chained over the three inputs.
#ifndef VERSOR_SHARED_RANDOM_H
#define VERSOR_SHARED_RANDOM_H

#include "prelude.h"

VERSOR_SHARED_BEGIN

VERSOR_SHARED_FUNCTION uint random_hash(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

// Draw `k` of item `item` (a particle, a strand) for `seed`: 32 random bits.
VERSOR_SHARED_FUNCTION uint random_bits(uint seed, uint item, uint k) {
  return random_hash(random_hash(random_hash(seed) ^ item) + k);
}

// The top 24 bits as a float in [0, 1), exact in float on both sides.
VERSOR_SHARED_FUNCTION float random_unit(uint bits) {
  return float(bits >> 8u) * (1.0f / 16777216.0f);
}

VERSOR_SHARED_END

#endif
