// The CPU rows of Table 2.1: spatial, tangent-frame and dual-quaternion operations against the GLM
// matrix operations that do the same job, by Google Benchmark in one run, one thread.
#pragma once

#include <string>
#include <vector>

namespace versor::bench {

struct CpuRow {
  std::string operation;                        // what both sides compute
  std::string matrix;                           // the matrix form measured
  std::string quaternion;                       // the spatial form measured
  double matrix_ns = 0.0, quaternion_ns = 0.0;  // per operation
};

// Chains of dependent operations (latency: each takes the previous result) and batches of 1024
// independent ones (throughput), over 1024 random spatials. short_run: a few milliseconds per
// benchmark (for CI), noisier.
std::vector<CpuRow> measure_cpu_math(bool short_run);

// `versor-bench math`: the rows as a markdown table with the machine's core count.
int run_cpu_math(bool short_run);

}  // namespace versor::bench
