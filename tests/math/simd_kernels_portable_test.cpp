// The kernels in their portable four-float form, the one targets without SSE2 compile.
#define VERSOR_FLOAT4_PORTABLE
#define VERSOR_KERNEL_SUITE PortableKernels
#include "simd_kernel_checks.h"

#ifdef VERSOR_FLOAT4_SSE2
#error "the portable kernels test compiled the SSE2 form"
#endif
