// The kernels with the machine's SIMD (SSE2 on x86-64).
#define VERSOR_KERNEL_SUITE SimdKernels
#include "simd_kernel_checks.h"

#if defined(__SSE2__) && !defined(VERSOR_FLOAT4_SSE2)
#error "x86-64 builds are meant to use the SSE2 form"
#endif
