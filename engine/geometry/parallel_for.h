// Splits an index range over the machine's cores for per-vertex work that is pure and
// independent per index (the compact encoder's search). Small ranges stay on the calling thread.
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace versor {

// Calls body(begin, end) on disjoint subranges covering [0, count), each at least `grain` long,
// on up to hardware_concurrency threads, and returns when all are done.
template <class Body>
void parallel_for(size_t count, size_t grain, const Body& body) {
  const size_t cores = std::max(1u, std::thread::hardware_concurrency());
  const size_t parts = std::min(cores, std::max<size_t>(1, count / std::max<size_t>(grain, 1)));
  if (parts <= 1) {
    body(size_t(0), count);
    return;
  }
  std::vector<std::jthread> workers;
  const size_t per = (count + parts - 1) / parts;
  for (size_t begin = per; begin < count; begin += per)
    workers.emplace_back([&body, begin, end = std::min(count, begin + per)] { body(begin, end); });
  body(size_t(0), std::min(count, per));
}

}  // namespace versor
