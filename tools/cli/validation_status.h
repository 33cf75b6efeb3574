// The programs' report of the validation layer: with validation on, "validation: N message(s)"
// on stdout and exit status 3 when N > 0 (the status the golden tests and scripts check).
#pragma once

#include <cstdio>
#include <memory>

#include "versor/gpu/context.h"

namespace versor::cli {

// 0 when validation is off or silent, 3 when it reported anything.
inline int validation_exit_status(const gpu::ValidationLog& log, bool enabled) {
  if (!enabled) return 0;
  const size_t messages = log.count();
  std::printf("validation: %zu message(s)\n", messages);
  return messages > 0 ? 3 : 0;
}
inline int validation_exit_status(const gpu::Context& context) {
  return validation_exit_status(context.validation_log(), context.validation_enabled());
}

// The same for a device's whole life, destruction included (objects left alive, for one): watch()
// the Context once it is made, ask exit_status() after it is gone.
class ValidationReport {
 public:
  void watch(const gpu::Context& context) {
    log_ = context.shared_validation_log();
    enabled_ = context.validation_enabled();
  }
  int exit_status() const { return log_ ? validation_exit_status(*log_, enabled_) : 0; }

 private:
  std::shared_ptr<gpu::ValidationLog> log_;
  bool enabled_ = false;
};

}  // namespace versor::cli
