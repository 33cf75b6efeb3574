// The process's resident memory, for the programs' and tests' reports of memory over many frames.
#pragma once

#include <malloc.h>
#include <unistd.h>

#include <cstddef>
#include <fstream>

namespace versor::cli {

// Resident set size in bytes, from /proc/self/statm, after handing freed heap back to the system
// (what is still resident then is what is still in use).
inline size_t resident_bytes() {
  ::malloc_trim(0);
  std::ifstream statm("/proc/self/statm");
  size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * size_t(::sysconf(_SC_PAGESIZE));
}

inline double mebibytes(size_t bytes) { return double(bytes) / double(1 << 20); }

}  // namespace versor::cli
