//===- NVectorView.h - A serial N_Vector seen as an Eigen vector ----------===//
//
// The SUNDIALS front-ends (GenericOde, GenericDae, the KINSOL solver) hand
// their users Eigen vectors; this is the one way they look at a serial
// N_Vector's data without copying it.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_RUNTIME_SRC_GENERIC_NVECTORVIEW_H
#define OCE_RUNTIME_SRC_GENERIC_NVECTORVIEW_H

#include <nvector/nvector_serial.h>

#include <Eigen/Core>

namespace oce::detail {

inline Eigen::Map<Eigen::VectorXd> view(N_Vector V) {
  return Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(V),
                                     N_VGetLength_Serial(V));
}

} // namespace oce::detail

#endif // OCE_RUNTIME_SRC_GENERIC_NVECTORVIEW_H
