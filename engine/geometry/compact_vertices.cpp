#include "versor/geometry/compact_vertices.h"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "parallel_for.h"

namespace versor {

namespace {

constexpr float kMaxCode = 65535.0f;

// Origin and step that put [lo, hi] onto the codes 0..65535. A flat range gets step 0. The step
// is nudged (by float rounding only) to one that the decoded range gives back: code 65535 decodes
// to hi2 = lo + 65535 * step, and (hi2 - lo) / 65535 is the step again, so that encoding a
// decoded mesh (a compact .vsr read back) gives the same codes.
vec2 quantization(float lo, float hi) {
  if (!(hi > lo)) return {lo, 0.0f};
  float step = (hi - lo) / kMaxCode;
  for (int i = 0; i < 8; ++i) {
    const float again = (lo + kMaxCode * step - lo) / kMaxCode;
    if (again == step) break;
    step = again;
  }
  return {lo, step};
}

float value_of(uint16_t code, float origin, float step) {
  return origin + float(code) * step;
}

// The code whose decoded value (in float, as the GPU computes it) is nearest to `value`.
uint16_t code_of(float value, float origin, float step) {
  if (step == 0.0f) return 0;
  const double exact = (double(value) - double(origin)) / double(step);
  const auto code = uint16_t(std::clamp(std::floor(exact), 0.0, double(kMaxCode)));
  const auto next = uint16_t(std::min<int>(code + 1, int(kMaxCode)));
  return std::abs(value_of(next, origin, step) - value) <
                 std::abs(value_of(code, origin, step) - value)
             ? next
             : code;
}

vec4 uv_range(const std::vector<vec2>& uvs) {
  vec2 lo(0.0f), hi(0.0f);
  if (!uvs.empty()) {
    lo = hi = uvs[0];
    for (const vec2& uv : uvs) {
      lo = glm::min(lo, uv);
      hi = glm::max(hi, uv);
    }
  }
  const vec2 u = quantization(lo.x, hi.x), v = quantization(lo.y, hi.y);
  return {u.x, v.x, u.y, v.y};
}

uint32_t pack_uv(const vec2& uv, const vec4& range) {
  return uint32_t(code_of(uv.x, range.x, range.z)) | uint32_t(code_of(uv.y, range.y, range.w))
                                                         << 16;
}

vec2 unpack_uv(uint32_t packed, const vec4& range) {
  return {value_of(uint16_t(packed & 0xffffu), range.x, range.z),
          value_of(uint16_t(packed >> 16), range.y, range.w)};
}

// Four weights as unorm8 codes summing to exactly 255: each rounded down, then the remainders
// handed out largest first (so the decoded weights sum to 1 with no renormalization on the GPU).
std::array<uint8_t, 4> weight_codes(const vec4& weights) {
  const float sum = weights.x + weights.y + weights.z + weights.w;
  std::array<float, 4> scaled;
  std::array<uint8_t, 4> codes;
  int total = 0;
  for (int i = 0; i < 4; ++i) {
    scaled[i] = sum > 0.0f ? std::max(weights[i], 0.0f) / sum * 255.0f : (i == 0 ? 255.0f : 0.0f);
    codes[i] = uint8_t(std::min(std::floor(scaled[i]), 255.0f));
    total += codes[i];
  }
  std::array<int, 4> order{0, 1, 2, 3};
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return scaled[a] - float(codes[a]) > scaled[b] - float(codes[b]);
  });
  for (int k = 0; total < 255; k = (k + 1) % 4, ++total) ++codes[order[k]];
  return codes;
}

CompactInfluences compact_influences(const InfluenceSet& set) {
  const std::vector<u16vec4>& joints = set.joints;
  const std::vector<vec4>& weights = set.weights;
  CompactInfluences out;
  if (joints.empty()) return out;
  for (const u16vec4& j : joints)
    out.wide_joints = out.wide_joints || std::max({j.x, j.y, j.z, j.w}) > 255;
  for (size_t v = 0; v < joints.size(); ++v) {
    for (int i = 0; i < 4; ++i) {
      if (out.wide_joints)
        out.joints_wide.push_back(joints[v][i]);
      else
        out.joints.push_back(uint8_t(joints[v][i]));
    }
    for (uint8_t code : weight_codes(weights[v])) out.weights.push_back(code);
  }
  return out;
}

void decode_influences(const CompactInfluences& in, InfluenceSet& out) {
  for (size_t v = 0; v < out.joints.size(); ++v) {
    for (int i = 0; i < 4; ++i) {
      out.joints[v][i] = in.wide_joints ? in.joints_wide[v * 4 + i] : in.joints[v * 4 + i];
      out.weights[v][i] = float(in.weights[v * 4 + i]) / 255.0f;
    }
  }
}

}  // namespace

bool CompactVertices::wide_joints() const {
  for (const CompactInfluences& set : influences)
    if (set.wide_joints) return true;
  return false;
}

size_t CompactVertices::bytes_per_vertex() const {
  size_t bytes = VERSOR_COMPACT_VERTEX_BYTES + VERSOR_COMPACT_UV_BYTES * extra_uvs.size();
  for (const CompactInfluences& set : influences)
    if (!set.weights.empty()) bytes += (set.wide_joints ? 8 : 4) + 4;
  return bytes;
}

const char* to_string(VertexFormat format) {
  return format == VertexFormat::compact ? "compact" : "float";
}

size_t float_vertex_bytes(const Mesh& mesh) {
  size_t bytes = 16 + 16;
  for (size_t set = 0; set < kUvSetCount; ++set)
    bytes += set == 0 || !mesh.uv_sets[set].empty() ? 8 : 0;
  return bytes + 32 * mesh.influence_set_count();
}

CompactVertices compact_vertices(const Mesh& mesh) {
  assert(!mesh.positions.empty());
  CompactVertices out;
  const Bounds box = bounds(mesh);
  for (int axis = 0; axis < 3; ++axis) {
    const vec2 q = quantization(box.min[axis], box.max[axis]);
    out.ranges.position_origin[axis] = q.x;
    out.ranges.position_step[axis] = q.y;
  }
  const auto& sets = mesh.uv_sets;
  for (size_t s = 0; s < kUvSetCount; ++s) out.ranges.uv_ranges[s] = uv_range(sets[s]);
  const vec4& origin = out.ranges.position_origin;
  const vec4& step = out.ranges.position_step;
  out.vertices.resize(mesh.vertex_count());
  // The frame search is most of the encoder's time, and each vertex is its own.
  parallel_for(mesh.vertex_count(), 16384, [&](size_t begin, size_t end) {
    for (size_t v = begin; v < end; ++v) {
      CompactVertex& c = out.vertices[v];
      for (int axis = 0; axis < 3; ++axis)
        c.position[axis] = code_of(mesh.positions[v][axis], origin[axis], step[axis]);
      const CompactFrame frame = encode_compact_frame(mesh.tangent_frames[v].rotation);
      c.frame = frame.bits;
      c.flags =
          uint16_t((mesh.tangent_frames[v].handedness < 0.0f ? VERSOR_COMPACT_FLAG_MIRRORED : 0u) |
                   (frame.negated ? VERSOR_COMPACT_FLAG_NEGATED : 0u));
      const uint32_t uv = pack_uv(sets[0][v], out.ranges.uv_ranges[0]);
      c.uv[0] = uint16_t(uv & 0xffffu);
      c.uv[1] = uint16_t(uv >> 16);
    }
  });
  for (size_t s = 1; s < kUvSetCount; ++s) {
    if (sets[s].empty()) continue;
    std::vector<uint32_t>& stream = out.extra_uvs.emplace_back();
    stream.reserve(mesh.vertex_count());
    for (const vec2& uv : sets[s]) stream.push_back(pack_uv(uv, out.ranges.uv_ranges[s]));
  }
  for (size_t set = 0; set < kInfluenceSetCount; ++set)
    out.influences[set] = compact_influences(mesh.influences[set]);
  return out;
}

vec3 decode_compact_position(const CompactVertex& vertex, const shader::GpuCompactRanges& ranges) {
  vec3 p;
  for (int axis = 0; axis < 3; ++axis)
    p[axis] =
        value_of(vertex.position[axis], ranges.position_origin[axis], ranges.position_step[axis]);
  return p;
}

vec2 decode_compact_uv(uint32_t packed, const vec4& range) {
  return unpack_uv(packed, range);
}

Mesh decode_compact_vertices(const Mesh& mesh, const CompactVertices& compact) {
  assert(compact.vertex_count() == mesh.vertex_count());
  Mesh out = mesh;
  for (size_t v = 0; v < out.vertex_count(); ++v) {
    const CompactVertex& c = compact.vertices[v];
    out.positions[v] = decode_compact_position(c, compact.ranges);
    out.tangent_frames[v].rotation =
        decode_compact_frame({c.frame, (c.flags & VERSOR_COMPACT_FLAG_NEGATED) != 0});
    out.tangent_frames[v].handedness = (c.flags & VERSOR_COMPACT_FLAG_MIRRORED) != 0 ? -1.0f : 1.0f;
    out.uv_sets[0][v] =
        unpack_uv(uint32_t(c.uv[0]) | uint32_t(c.uv[1]) << 16, compact.ranges.uv_ranges[0]);
  }
  for (size_t s = 1, stream = 0; s < kUvSetCount; ++s) {
    if (out.uv_sets[s].empty()) continue;
    for (size_t v = 0; v < out.vertex_count(); ++v)
      out.uv_sets[s][v] = unpack_uv(compact.extra_uvs[stream][v], compact.ranges.uv_ranges[s]);
    ++stream;
  }
  for (size_t set = 0; set < kInfluenceSetCount; ++set)
    decode_influences(compact.influences[set], out.influences[set]);
  return out;
}

CompactEncodingError measure_compact_error(const Mesh& mesh, const CompactVertices& compact) {
  const Mesh decoded = decode_compact_vertices(mesh, compact);
  CompactEncodingError e;
  const auto steps = [](double error, float step) { return step > 0.0f ? error / step : 0.0; };
  const auto beyond_half_step = [](double error, float value, float origin, float step) {
    const float magnitude = std::abs(value) + std::abs(origin);
    const double ulp = double(std::nextafter(magnitude, INFINITY) - magnitude);
    return error > 0.5 * double(step) + 2.0 * ulp;
  };
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const FrameAngleError angle =
        frame_angle_error(mesh.tangent_frames[v].rotation, decoded.tangent_frames[v].rotation);
    e.max_normal_degrees = std::max(e.max_normal_degrees, angle.normal_degrees);
    e.max_tangent_degrees = std::max(e.max_tangent_degrees, angle.tangent_degrees);
    e.handedness_changes +=
        mesh.tangent_frames[v].handedness != decoded.tangent_frames[v].handedness;
    e.quaternion_sign_changes +=
        glm::dot(mesh.tangent_frames[v].rotation, decoded.tangent_frames[v].rotation) < 0.0f;
    for (int axis = 0; axis < 3; ++axis) {
      const double d =
          std::abs(double(decoded.positions[v][axis]) - double(mesh.positions[v][axis]));
      e.max_position = std::max(e.max_position, d);
      e.max_position_steps =
          std::max(e.max_position_steps, steps(d, compact.ranges.position_step[axis]));
      e.positions_beyond_half_step +=
          beyond_half_step(d, mesh.positions[v][axis], compact.ranges.position_origin[axis],
                           compact.ranges.position_step[axis]);
    }
  }
  for (size_t s = 0; s < kUvSetCount; ++s) {
    const vec4& range = compact.ranges.uv_ranges[s];
    const std::vector<vec2>& before = mesh.uv_sets[s];
    for (size_t v = 0; v < before.size(); ++v) {
      for (int c = 0; c < 2; ++c) {
        const double d = std::abs(double(decoded.uv_sets[s][v][c]) - double(before[v][c]));
        e.max_uv = std::max(e.max_uv, d);
        e.max_uv_steps = std::max(e.max_uv_steps, steps(d, range[2 + c]));
        e.uvs_beyond_half_step += beyond_half_step(d, before[v][c], range[c], range[2 + c]);
      }
    }
  }
  for (size_t set = 0; set < kInfluenceSetCount; ++set) {
    const std::vector<vec4>& before = mesh.influences[set].weights;
    const std::vector<vec4>& after = decoded.influences[set].weights;
    for (size_t v = 0; v < before.size(); ++v) {
      const vec4 w = before[v];
      const float sum = w.x + w.y + w.z + w.w;
      for (int i = 0; i < 4; ++i)
        e.max_weight = std::max(e.max_weight,
                                double(std::abs(after[v][i] - (sum > 0.0f ? w[i] / sum : 0.0f))));
    }
  }
  return e;
}

}  // namespace versor
