#include "versor/scene/fur_simulation.h"

#include <cassert>
#include <cmath>

#include "shared/fur.h"
#include "shared/random.h"

namespace versor {

namespace {

constexpr float kTurn = 6.28318531f;

// The rest shape in the root's tangent space (z: the normal, x: the tangent), `u` from 0 (root)
// to 1 (tip): shaders/fur_step.comp.glsl's rest_local is its twin.
vec3 rest_local(const FurSettings& s, float length, float phase, float u) {
  const vec3 axis(std::sin(s.lean), 0.0f, std::cos(s.lean));
  const vec3 across(std::cos(s.lean), 0.0f, -std::sin(s.lean));
  const vec3 side(0.0f, 1.0f, 0.0f);
  const float a = phase + kTurn * s.curl_turns * u;
  return length * (u * axis + s.curl * ((std::cos(a) - std::cos(phase)) * across +
                                        (std::sin(a) - std::sin(phase)) * side));
}

}  // namespace

FurSettings fur_for_size(float size) {
  FurSettings s;
  s.strands = 40000;
  s.length = size / 25.0f;
  return s;
}

FurSettings fur_for_instance(const Scene& scene, uint32_t instance) {
  const Instance& i = scene.instances[instance];
  const Bounds box = bounds(scene.meshes[i.mesh]);
  return fur_for_size(glm::length(box.max - box.min) * i.node_to_world.scale);
}

std::vector<Strand> grow_strands(const FurSettings& settings, const BakedSurfaceView& surface) {
  assert(surface.distribution && !surface.distribution->texels.empty() && settings.segments >= 1);
  const AreaDistribution& d = *surface.distribution;
  std::vector<Strand> strands(settings.strands);
  for (uint32_t s = 0; s < settings.strands; ++s) {
    const auto draw = [&](uint32_t k) {
      return shader::random_unit(shader::random_bits(settings.seed, s, k));
    };
    Strand& strand = strands[s];
    strand.texel =
        d.texels[pick_texel(d, shader::random_bits(settings.seed, s, VERSOR_FUR_DRAW_TEXEL))];
    strand.length = settings.length *
                    (1.0f + settings.length_jitter * (2.0f * draw(VERSOR_FUR_DRAW_LENGTH) - 1.0f));
    strand.curl_phase = kTurn * draw(VERSOR_FUR_DRAW_CURL_PHASE);
    strand.segment_length = glm::length(
        rest_local(settings, strand.length, strand.curl_phase, 1.0f / float(settings.segments)) -
        rest_local(settings, strand.length, strand.curl_phase, 0.0f));
  }
  // Clumps: the first strands lead; every other joins the leader nearest on the bake.
  const uint32_t leaders = std::min(std::max(settings.clumps, 1u), settings.strands);
  for (uint32_t s = 0; s < settings.strands; ++s) {
    if (s < leaders) {
      strands[s].leader = s;
      continue;
    }
    const vec3 root(surface.position[strands[s].texel]);
    float best = INFINITY;
    for (uint32_t l = 0; l < leaders; ++l) {
      const vec3 d3 = vec3(surface.position[strands[l].texel]) - root;
      const float d2 = glm::dot(d3, d3);
      if (d2 < best) best = d2, strands[s].leader = l;
    }
  }
  return strands;
}

vec3 strand_rest_point(const FurSettings& settings, const Strand& strand,
                       const BakedSurfaceView& surface, uint32_t point) {
  const float u = float(point) / float(settings.segments);
  return vec3(surface.position[strand.texel]) +
         surface.frame(strand.texel)
             .from_tangent(rest_local(settings, strand.length, strand.curl_phase, u));
}

FurSimulation::FurSimulation(const FurSettings& settings, std::vector<Strand> strands,
                             const BakedSurfaceView& surface)
    : settings_(settings),
      strands_(std::move(strands)),
      surface_(surface),
      points_(strands_.size() * (settings.segments + 1)) {
  update(true);
}

vec3 FurSimulation::clumped_rest_point(uint32_t s, uint32_t point) const {
  const vec3 own = strand_rest_point(settings_, strands_[s], surface_, point);
  if (settings_.clumping <= 0.0f || strands_[s].leader == s) return own;
  const vec3 leader = strand_rest_point(settings_, strands_[strands_[s].leader], surface_, point);
  const float u = float(point) / float(settings_.segments);
  return own + (settings_.clumping * u) * (leader - own);
}

void FurSimulation::update(bool grow) {
  const uint32_t n = settings_.segments + 1;
  const float dt = settings_.time_step, keep = std::exp(-settings_.damping * dt);
  for (uint32_t s = 0; s < strands_.size(); ++s) {
    StrandPoint* points = &points_[size_t(s) * n];
    const vec3 root(surface_.position[strands_[s].texel]);
    points[0] = {root, root};
    vec3 before = root, rest_before = root;
    for (uint32_t j = 1; j < n; ++j) {
      const vec3 rest = clumped_rest_point(s, j);
      vec3 p = rest;
      if (!grow) {
        const StrandPoint& now = points[j];
        p = now.position + (now.position - now.previous) * keep + settings_.gravity * (dt * dt);
        p += settings_.stiffness * (rest - p);
      }
      // Follow the leader: the point at its segment's length from the one before.
      const vec3 d = p - before;
      const float length = glm::length(d);
      const vec3 direction = length > 0.0f ? d / length : glm::normalize(rest - rest_before);
      p = before + direction * strands_[s].segment_length;
      points[j] = {p, grow ? p : points[j].position};
      before = p;
      rest_before = rest;
    }
  }
}

void FurSimulation::step() {
  update(false);
  ++steps_;
}

}  // namespace versor
