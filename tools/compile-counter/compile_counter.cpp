// A library to preload (LD_PRELOAD) under lavapipe that counts the shaders its JIT compiles.
//
// Lavapipe (llvmpipe's Vulkan front end) turns every shader variant it needs into an LLVM module
// named after the shader ("fs7_variant2", "vs3_variant0", "cs12_variant1", ...). Counting the
// modules created is counting the compiles, including the ones a draw triggers when the driver
// folds uniform values into a shader (docs/robustness.md, "Shader compiles per draw"). The
// count is read in-process through versor::gpu::driver_shader_compiles() (engine/gpu), which
// finds versor_driver_shader_compiles() below when this library is loaded.
//
// VERSOR_COMPILE_LOG=FILE also appends each module's name to FILE, one per line.
#include <dlfcn.h>
#include <link.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>

extern "C" {
struct LLVMOpaqueModule;
struct LLVMOpaqueContext;
using LLVMModuleRef = LLVMOpaqueModule*;
using LLVMContextRef = LLVMOpaqueContext*;
}

namespace {

std::atomic<unsigned long long> modules_created{0};
std::mutex log_mutex;

using CreateModule = LLVMModuleRef (*)(const char*, LLVMContextRef);

// The driver loads libLLVM with its own dlopen (RTLD_LOCAL), so RTLD_NEXT does not see it: the
// real function is looked up in the loaded libLLVM itself, found among the loaded objects.
int find_llvm(dl_phdr_info* info, size_t, void* found) {
  if (info->dlpi_name != nullptr && std::strstr(info->dlpi_name, "libLLVM") != nullptr) {
    *static_cast<const char**>(found) = info->dlpi_name;
    return 1;
  }
  return 0;
}

CreateModule real_create_module() {
  static const CreateModule real = [] {
    if (void* next = dlsym(RTLD_NEXT, "LLVMModuleCreateWithNameInContext"))
      return reinterpret_cast<CreateModule>(next);
    const char* llvm = nullptr;
    dl_iterate_phdr(find_llvm, &llvm);
    void* library = llvm != nullptr ? dlopen(llvm, RTLD_LAZY | RTLD_NOLOAD) : nullptr;
    return library != nullptr ? reinterpret_cast<CreateModule>(
                                    dlsym(library, "LLVMModuleCreateWithNameInContext"))
                              : nullptr;
  }();
  return real;
}

void log_module(const char* name) {
  static const char* const path = std::getenv("VERSOR_COMPILE_LOG");
  if (path == nullptr || *path == '\0') return;
  const std::lock_guard lock(log_mutex);
  if (FILE* file = std::fopen(path, "a")) {
    std::fprintf(file, "%s\n", name != nullptr ? name : "(unnamed)");
    std::fclose(file);
  }
}

}  // namespace

extern "C" {

// Interposes libLLVM's function: counts, logs, then creates the module as asked.
__attribute__((visibility("default"))) LLVMModuleRef LLVMModuleCreateWithNameInContext(
    const char* name, LLVMContextRef context) {
  const CreateModule real = real_create_module();
  if (real == nullptr) {
    std::fprintf(stderr, "versor compile counter: LLVMModuleCreateWithNameInContext not found\n");
    std::abort();
  }
  modules_created.fetch_add(1, std::memory_order_relaxed);
  log_module(name);
  return real(name, context);
}

// The modules created since the process started.
__attribute__((visibility("default"))) unsigned long long versor_driver_shader_compiles() {
  return modules_created.load(std::memory_order_relaxed);
}

}  // extern "C"
