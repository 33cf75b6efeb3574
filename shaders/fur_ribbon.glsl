// Strands drawn as ribbons: instance = strand, six vertices per segment = a quad between two of
// its points, turned about the strand to face `toward_viewer` (the camera, or a shadow view's
// light) and narrowing from the root's width to the tip's. The includer declares the points
// buffer as `points` (GpuStrandPoint[]) and `draw` (GpuFurDraw).
#ifndef VERSOR_FUR_RIBBON_GLSL
#define VERSOR_FUR_RIBBON_GLSL

#include "shared/fur.h"

struct RibbonVertex {
  vec3 world;
  vec3 tangent;  // along the strand, towards the tip (unit)
  float u;       // 0 at the root, 1 at the tip
};

// (along, side) of the six corners of a segment's two triangles.
const vec2 kRibbonCorners[6] = vec2[](vec2(0, -1), vec2(0, 1), vec2(1, 1), vec2(0, -1), vec2(1, 1), vec2(1, -1));

vec3 strand_point(uint strand, uint j) { return points[strand * (draw.counts.y + 1u) + j].position.xyz; }

// The ribbon vertex `vertex` of strand `strand`; `toward_viewer(world)` is a function the
// includer defines before including this file.
RibbonVertex ribbon_vertex(uint strand, uint vertex) {
  uint segments = draw.counts.y;
  vec2 corner = kRibbonCorners[vertex % 6u];
  uint j = vertex / 6u + uint(corner.x);
  vec3 p = strand_point(strand, j);
  vec3 t = strand_point(strand, min(j + 1u, segments)) - strand_point(strand, j == 0u ? 0u : j - 1u);
  t = normalize(t);
  float u = float(j) / float(segments);
  vec3 across = cross(t, toward_viewer(p));
  float across_length = length(across);
  // Seen end on, any direction across the strand will do.
  across = across_length > 1e-12 ? across / across_length : normalize(cross(t, abs(t.x) < 0.9 ? vec3(1, 0, 0) : vec3(0, 1, 0)));
  float width = draw.root_color.a * mix(1.0, draw.shading.y, u);
  RibbonVertex v;
  v.world = p + across * (0.5 * width * corner.y);
  v.tangent = t;
  v.u = u;
  return v;
}

#endif
