//===- NVectorKernels.h - Compiled kernels for SUNDIALS' serial vector ----===//
//
// The integrators spend much of a step in vector operations (linear sums,
// weighted norms, the fused combinations of the multistep methods), which
// SUNDIALS reaches through a table of function pointers in every N_Vector.
// The serial vector's own kernels come from the system's libsundials, and
// Debian's build of it (6.4.1+dfsg1-3) is compiled without optimisation:
// about 7 ns per element for a weighted RMS norm, so that with a few
// thousand unknowns these kernels cost more than the model's derivative.
//
// useCompiledKernels puts kernels compiled with the runtime's own flags
// into a serial vector's table (the same operations, same semantics, on the
// same data); clones inherit the table, so doing it to the vector an
// integrator is created from covers every vector it makes. The operations
// the integrators never call on a serial vector (constraint masks, buffers,
// printing) keep SUNDIALS' versions.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_RUNTIME_SRC_GENERIC_NVECTORKERNELS_H
#define OCE_RUNTIME_SRC_GENERIC_NVECTORKERNELS_H

#include <nvector/nvector_serial.h>

namespace oce::detail {

/// Replaces the kernels of serial vector V (and so of its future clones).
void useCompiledKernels(N_Vector V);

} // namespace oce::detail

#endif // OCE_RUNTIME_SRC_GENERIC_NVECTORKERNELS_H
