// libFuzzer target for the .vsr reader. The header's size and checksum are recomputed for the
// mutated payload, so that the fuzzer reaches the parser instead of stopping at the checksum.
#include <cstdint>
#include <cstring>
#include <vector>

#include "versor/error.h"
#include "versor/scene/vsr_format.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 32) return 0;
  std::vector<uint8_t> bytes(data, data + size);
  const uint64_t payload = size - 32;
  uint64_t hash = 14695981039346656037ull;
  for (size_t i = 32; i < size; ++i) hash = (hash ^ bytes[i]) * 1099511628211ull;
  std::memcpy(bytes.data() + 16, &payload, 8);
  std::memcpy(bytes.data() + 24, &hash, 8);
  try {
    versor::decode_vsr(bytes, "fuzz.vsr");
  } catch (const versor::Error&) {
  }
  return 0;
}
