#include "cpu_math.h"

#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <thread>

#include <glm/gtc/matrix_inverse.hpp>

#include "versor/math/dual_quaternion.h"
#include "versor/math/spatial.h"
#include "versor/math/tangent_frame.h"

namespace versor::bench {

namespace {

constexpr size_t kCount = 1024;  // inputs cycled through; also the batch size

struct Inputs {
  std::vector<Spatial> spatials;
  std::vector<glm::mat4> matrices;
  std::vector<vec3> points;
  std::vector<TangentFrame> tangent_frames;
  std::vector<glm::mat3> tbn;  // rows T, B, N: object space into tangent space
  std::vector<DualQuat> bone_dqs;
  std::vector<glm::mat4> bone_matrices;
  std::vector<std::array<uint32_t, 4>> joints;
  std::vector<vec4> weights;
  std::vector<vec4> tangents;  // the frames as glTF TANGENT (xyz, w)
  std::vector<vec3> normals;
  Inputs() {
    std::mt19937 random(5);
    std::normal_distribution<float> n(0.0f, 1.0f);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    for (size_t i = 0; i < kCount; ++i) {
      const quat q = glm::normalize(quat(n(random), n(random), n(random), n(random)));
      // Scales alternate s, 1 / s so that chains of combinations neither overflow nor vanish,
      // for the matrices as for the spatials.
      const float s = 1.0f + 0.05f * std::abs(n(random));
      const Spatial spatial{q, vec3(n(random), n(random), n(random)),
                            i % 2 ? 1.0f / spatials.back().scale : s};
      spatials.push_back(spatial);
      matrices.push_back(to_mat4(spatial));
      points.emplace_back(n(random), n(random), n(random));
      tangent_frames.push_back(TangentFrame{q, i % 2 ? 1.0f : -1.0f});
      const TangentBasis b = basis_from_tangent_frame(tangent_frames.back());
      tbn.push_back(glm::transpose(glm::mat3(b.tangent, b.bitangent, b.normal)));
      normals.push_back(b.normal);
      tangents.emplace_back(b.tangent, tangent_frames.back().handedness);
      const Spatial bone{q, spatial.position, 1.0f};
      DualQuat dq = dual_quat_from_spatial(bone);
      if (dq.real.w < 0.0f) dq = DualQuat{-dq.real, -dq.dual};
      bone_dqs.push_back(dq);
      bone_matrices.push_back(to_mat4(bone));
    }
    for (size_t i = 0; i < kCount; ++i) {
      std::array<uint32_t, 4> j;
      vec4 w;
      for (int k = 0; k < 4; ++k) {
        j[size_t(k)] = uint32_t(random() % 64);
        w[k] = 0.1f + u(random);
      }
      joints.push_back(j);
      weights.push_back(w / (w.x + w.y + w.z + w.w));
    }
  }
};

const Inputs& inputs() {
  static const Inputs in;
  return in;
}

// ---- chains: each operation takes the previous result ----

// x = step(inputs, x, i) for i cycling through the inputs; the result is kept observable each
// time.
template <typename T, typename Step>
void run_chain(benchmark::State& state, T x, Step step) {
  const Inputs& in = inputs();
  size_t i = 0;
  for (auto _ : state) {
    x = step(in, x, i++ % kCount);
    benchmark::DoNotOptimize(x);
  }
}

void chain_combine_spatials(benchmark::State& state) {
  run_chain(state, inputs().spatials[0], [](const Inputs& in, const Spatial& x, size_t i) {
    return combine(in.spatials[i], x);
  });
}
void chain_combine_matrices(benchmark::State& state) {
  run_chain(state, inputs().matrices[0],
            [](const Inputs& in, const glm::mat4& x, size_t i) { return in.matrices[i] * x; });
}
void chain_inverse_spatials(benchmark::State& state) {
  run_chain(state, inputs().spatials[0],
            [](const Inputs&, const Spatial& x, size_t) { return inverse(x); });
}
void chain_inverse_matrices(benchmark::State& state) {
  run_chain(state, inputs().matrices[0],
            [](const Inputs&, const glm::mat4& x, size_t) { return glm::affineInverse(x); });
}
void chain_apply_spatial(benchmark::State& state) {
  run_chain(state, inputs().points[0], [](const Inputs& in, const vec3& p, size_t i) {
    return in.spatials[i].apply_point(p) * 0.5f;
  });
}
void chain_apply_matrix(benchmark::State& state) {
  run_chain(state, inputs().points[0], [](const Inputs& in, const vec3& p, size_t i) {
    return vec3(in.matrices[i] * vec4(p, 1.0f)) * 0.5f;
  });
}
void chain_vector_spatial(benchmark::State& state) {
  run_chain(state, inputs().points[0], [](const Inputs& in, const vec3& v, size_t i) {
    return in.spatials[i].apply_vector(v);
  });
}
void chain_vector_matrix(benchmark::State& state) {
  run_chain(state, inputs().points[0], [](const Inputs& in, const vec3& v, size_t i) {
    return vec3(in.matrices[i] * vec4(v, 0.0f));
  });
}
void chain_tangent_quaternion(benchmark::State& state) {
  run_chain(state, inputs().points[0], [](const Inputs& in, const vec3& v, size_t i) {
    return in.tangent_frames[i].to_tangent(v);
  });
}
void chain_tangent_tbn(benchmark::State& state) {
  run_chain(state, inputs().points[0],
            [](const Inputs& in, const vec3& v, size_t i) { return in.tbn[i] * v; });
}

// ---- batches of kCount independent operations ----

void batch_points_spatial(benchmark::State& state) {
  const Inputs& in = inputs();
  std::vector<vec3> out(kCount);
  size_t i = 0;
  for (auto _ : state) {
    apply_points(in.spatials[i++ % kCount], in.points, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}
void batch_points_matrix(benchmark::State& state) {
  const Inputs& in = inputs();
  std::vector<vec3> out(kCount);
  size_t i = 0;
  for (auto _ : state) {
    const glm::mat4& m = in.matrices[i++ % kCount];
    for (size_t k = 0; k < kCount; ++k) out[k] = vec3(m * vec4(in.points[k], 1.0f));
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}
void batch_combine_spatials(benchmark::State& state) {
  const Inputs& in = inputs();
  std::vector<Spatial> parents(in.spatials.rbegin(), in.spatials.rend()), out(kCount);
  for (auto _ : state) {
    combine_each(parents, in.spatials, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}
void batch_combine_matrices(benchmark::State& state) {
  const Inputs& in = inputs();
  std::vector<glm::mat4> parents(in.matrices.rbegin(), in.matrices.rend()), out(kCount);
  for (auto _ : state) {
    for (size_t k = 0; k < kCount; ++k) out[k] = parents[k] * in.matrices[k];
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}
// One skinned vertex with four influences: position and tangent frame, as skin_dual_quaternion
// computes them, against linear blend skinning of position, normal and tangent (normal and
// tangent by the blended matrix's 3x3 part, as vertex shaders do).
void batch_skin_dual_quaternion(benchmark::State& state) {
  const Inputs& in = inputs();
  std::vector<vec3> positions(kCount);
  std::vector<TangentFrame> frames(kCount);
  for (auto _ : state) {
    for (size_t v = 0; v < kCount; ++v) {
      const std::array<uint32_t, 4>& j = in.joints[v];
      const std::array<DualQuat, 4> dqs{in.bone_dqs[j[0]], in.bone_dqs[j[1]], in.bone_dqs[j[2]],
                                        in.bone_dqs[j[3]]};
      const vec4& w = in.weights[v];
      const std::array<float, 4> weights{w.x, w.y, w.z, w.w};
      const DualQuat blended = blend(dqs, weights);
      positions[v] = apply(blended, in.points[v]);
      frames[v] =
          TangentFrame{multiply(in.tangent_frames[v].rotation, glm::conjugate(blended.real)),
                       in.tangent_frames[v].handedness};
    }
    benchmark::DoNotOptimize(positions.data());
    benchmark::DoNotOptimize(frames.data());
    benchmark::ClobberMemory();
  }
}
// exact_normals: the normal by the inverse transpose of the blended 3x3, which a blend of
// rotations needs to keep normals perpendicular (skin_linear, the matrix reference, does this);
// otherwise by the 3x3 itself.
template <bool exact_normals>
void batch_skin_linear(benchmark::State& state) {
  const Inputs& in = inputs();
  std::vector<vec3> positions(kCount), normals(kCount);
  std::vector<vec4> tangents(kCount);
  for (auto _ : state) {
    for (size_t v = 0; v < kCount; ++v) {
      const std::array<uint32_t, 4>& j = in.joints[v];
      const vec4& w = in.weights[v];
      const glm::mat4 m = w.x * in.bone_matrices[j[0]] + w.y * in.bone_matrices[j[1]] +
                          w.z * in.bone_matrices[j[2]] + w.w * in.bone_matrices[j[3]];
      const glm::mat3 linear(m);
      positions[v] = vec3(m * vec4(in.points[v], 1.0f));
      normals[v] = (exact_normals ? glm::inverseTranspose(linear) : linear) * in.normals[v];
      tangents[v] = vec4(linear * vec3(in.tangents[v]), in.tangents[v].w);
    }
    benchmark::DoNotOptimize(positions.data());
    benchmark::DoNotOptimize(normals.data());
    benchmark::DoNotOptimize(tangents.data());
    benchmark::ClobberMemory();
  }
}

struct Pair {
  const char* operation;
  const char* matrix;
  const char* quaternion;
  void (*matrix_run)(benchmark::State&);
  void (*quaternion_run)(benchmark::State&);
  bool batch;  // kCount operations per iteration
};

const Pair kPairs[] = {
    {"combine two transforms (chain)", "mat4 * mat4", "combine", chain_combine_matrices,
     chain_combine_spatials, false},
    {"inverse (chain)", "glm::affineInverse", "inverse", chain_inverse_matrices,
     chain_inverse_spatials, false},
    {"apply to a point (chain)", "mat4 * vec4", "apply_point", chain_apply_matrix,
     chain_apply_spatial, false},
    {"apply to a vector (chain)", "mat4 * vec4(v, 0)", "apply_vector", chain_vector_matrix,
     chain_vector_spatial, false},
    {"vector into tangent space (chain)", "mat3 * vec3", "to_tangent (rotate, x * H)",
     chain_tangent_tbn, chain_tangent_quaternion, false},
    {"1024 points by one transform (bounds)", "mat4 * vec4 each", "apply_points",
     batch_points_matrix, batch_points_spatial, true},
    {"1024 transforms by 1024 parents (posing)", "mat4 * mat4 each", "combine_each",
     batch_combine_matrices, batch_combine_spatials, true},
    {"skin 1024 vertices, 4 bones (CPU skinning)", "linear blend: position, normal, tangent",
     "dual quaternion: position, frame", batch_skin_linear<false>, batch_skin_dual_quaternion,
     true},
    {"skin 1024 vertices, 4 bones, normals kept perpendicular",
     "linear blend, normal by inverse transpose", "dual quaternion: position, frame",
     batch_skin_linear<true>, batch_skin_dual_quaternion, true},
};

// Collects each benchmark's time per iteration instead of printing.
class Collector : public benchmark::BenchmarkReporter {
 public:
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) ns[r.benchmark_name()] = r.GetAdjustedRealTime();
  }
  std::map<std::string, double> ns;
};

}  // namespace

std::vector<CpuRow> measure_cpu_math(bool short_run) {
  // Matrix and quaternion forms of a row run back to back, so that they see the same machine.
  for (const Pair& p : kPairs) {
    benchmark::RegisterBenchmark((std::string(p.operation) + "|m").c_str(), p.matrix_run);
    benchmark::RegisterBenchmark((std::string(p.operation) + "|q").c_str(), p.quaternion_run);
  }
  std::string min_time = short_run ? "--benchmark_min_time=0.01" : "--benchmark_min_time=0.3";
  std::string repetitions = short_run ? "--benchmark_repetitions=1" : "--benchmark_repetitions=3";
  std::string aggregate = "--benchmark_report_aggregates_only=true";
  char arg0[] = "versor-bench";
  char* argv[] = {arg0, min_time.data(), repetitions.data(), aggregate.data()};
  int argc = 4;
  benchmark::Initialize(&argc, argv);
  Collector collector;
  benchmark::RunSpecifiedBenchmarks(&collector);
  const auto time_of = [&](const std::string& name) {
    // With repetitions the median aggregate carries the name suffix "_median".
    const auto median = collector.ns.find(name + "_median");
    return median != collector.ns.end() ? median->second : collector.ns.at(name);
  };
  std::vector<CpuRow> rows;
  for (const Pair& p : kPairs) {
    const double per = p.batch ? double(kCount) : 1.0;
    rows.push_back(CpuRow{p.operation, p.matrix, p.quaternion,
                          time_of(std::string(p.operation) + "|m") / per,
                          time_of(std::string(p.operation) + "|q") / per});
  }
  return rows;
}

int run_cpu_math(bool short_run) {
  const std::vector<CpuRow> rows = measure_cpu_math(short_run);
  std::printf("## CPU transforms, measured%s\n\n", short_run ? " (short run: noisy)" : "");
  std::printf(
      "Google Benchmark, one thread of %u hardware threads; median of 3 runs; ns per "
      "operation.\n\n",
      std::thread::hardware_concurrency());
  std::printf("| operation | matrix | ns | quaternion | ns | quaternion / matrix |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const CpuRow& r : rows) {
    std::printf("| %s | %s | %.2f | %s | %.2f | %.2f |\n", r.operation.c_str(), r.matrix.c_str(),
                r.matrix_ns, r.quaternion.c_str(), r.quaternion_ns, r.quaternion_ns / r.matrix_ns);
  }
  return 0;
}

}  // namespace versor::bench
