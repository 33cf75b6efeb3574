// The one exception type Versor throws for bad data and failed operations.
//
// Caller bugs (broken preconditions) are asserts; everything that can go wrong because of input
// (files, user options, degenerate geometry) or the device (a failed Vulkan call, a missing
// feature) is reported by throwing versor::Error with a message that names what was being done
// and what was wrong.
#pragma once

#include <stdexcept>
#include <string>

namespace versor {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace versor
