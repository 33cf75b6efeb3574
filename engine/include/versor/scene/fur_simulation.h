// Fur grown from a baked surface: the settings, the strands a seed grows (where and how each is
// shaped), and the CPU twin of the GPU simulation (shaders/fur_step.comp.glsl), which the tests
// hold the GPU to. Strand s picks its root texel by area (area_distribution.h) and its length and
// curl from random_bits(seed, s, draw), so that a seed grows the same fur on the CPU and the GPU.
//
// A strand is a chain of points, the root on the surface. Its rest shape lies in the root's
// *current* surface frame (the baked quaternion): a line leaning from the normal towards the
// tangent by `lean`, wound into a helix of radius `curl` (a share of its length), its tip drawn
// towards its clump's leader by `clumping`. Each step moves every point by Verlet integration
// (gravity, damping), pulls it a share `stiffness` of the way to its rest point, then puts it at
// its segment's length from the point before (follow the leader, Mueller et al. 2012), so that
// the lengths hold whatever the forces and the root's motion.
#pragma once

#include <cstdint>
#include <vector>

#include "versor/math/quaternion.h"
#include "versor/scene/baked_surface_view.h"
#include "versor/scene/scene.h"

namespace versor {

struct FurSettings {
  uint32_t strands = 20000;
  uint32_t segments = 6;        // points per strand: segments + 1, the root first
  float length = 0.08f;         // world units
  float length_jitter = 0.25f;  // each length is length * (1 +- up to this), uniformly
  float curl = 0.0f;            // helix radius, a share of the length (0: straight)
  float curl_turns = 1.5f;      // turns of the helix from root to tip
  float lean = 0.35f;           // radians from the normal towards the tangent
  float clumping = 0.0f;        // 0-1: the share of the way a tip is drawn to its leader's tip
  uint32_t clumps = 200;        // leaders (the first strands); the others join the nearest
  vec3 gravity{0.0f, -9.81f, 0.0f};
  float damping = 6.0f;    // velocity falls by exp(-damping) per second
  float stiffness = 0.3f;  // 0-1: share of the way to the rest point each step
  uint32_t seed = 1;
  float time_step = 1.0f / 60.0f;  // seconds; the simulation runs in steps of this
};

// Settings for a surface of `size` (the diagonal of its box, world units): 40,000 strands a 25th
// of the size long, the rest FurSettings' defaults. Precondition: size > 0.
FurSettings fur_for_size(float size);
// fur_for_size for instance `instance` of `scene`: its mesh's box diagonal times its node's scale.
// Precondition: instance < scene.instances.size().
FurSettings fur_for_instance(const Scene& scene, uint32_t instance);

// What a strand keeps from its growth.
struct Strand {
  uint32_t texel = 0;           // the baked texel of its root
  uint32_t leader = 0;          // the strand its tip clumps to (itself for a leader)
  float length = 0.0f;          // world units
  float curl_phase = 0.0f;      // radians
  float segment_length = 0.0f;  // the rest shape's distance between neighbouring points
};

// The strands `settings` grow on `surface`: roots by area, leaders the first settings.clumps
// strands, every other strand joining the leader whose root is nearest to its own on the bake.
// Preconditions: a distribution with at least one texel; settings.segments >= 1.
std::vector<Strand> grow_strands(const FurSettings& settings, const BakedSurfaceView& surface);

// Point `point` (0: the root) of a strand's rest shape on the surface as baked in `surface`
// (its frame and position now), without clumping: the helix about the leaning axis.
vec3 strand_rest_point(const FurSettings& settings, const Strand& strand,
                       const BakedSurfaceView& surface, uint32_t point);

struct StrandPoint {
  vec3 position{0.0f};
  vec3 previous{0.0f};  // one step before
};

// The CPU twin: every strand's points, grown then stepped as the GPU steps them.
class FurSimulation {
 public:
  // Grows `strands` (from grow_strands) into their rest shapes on `surface`. The view's storage
  // must outlive the simulation, and may be changed between steps (a new pose).
  FurSimulation(const FurSettings& settings, std::vector<Strand> strands,
                const BakedSurfaceView& surface);

  // One time step from the surface as it is now.
  void step();

  // Strand s's points are points()[s * (segments + 1) ...], the root first.
  const std::vector<StrandPoint>& points() const { return points_; }
  const std::vector<Strand>& strands() const { return strands_; }
  uint64_t steps() const { return steps_; }

 private:
  // Point `point` of strand s's rest shape with its tip drawn towards its leader's.
  vec3 clumped_rest_point(uint32_t s, uint32_t point) const;
  void update(bool grow);

  FurSettings settings_;
  std::vector<Strand> strands_;
  BakedSurfaceView surface_;
  std::vector<StrandPoint> points_;
  uint64_t steps_ = 0;
};

}  // namespace versor
