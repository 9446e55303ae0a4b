//===- oce/numerical/Libraries.h - The libraries layer 6 wraps --*- C++ -*-===//
//
// Layer 6 (thesis §4.1.6) is made of real numerical libraries: Eigen for
// linear algebra, SUNDIALS for ODEs/DAEs/nonlinear systems, Ceres for least
// squares and automatic differentiation. This header says which versions the
// runtime was built against, so a program can report (and a test can check)
// exactly what it runs on.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_NUMERICAL_LIBRARIES_H
#define OCE_NUMERICAL_LIBRARIES_H

#include <string>
#include <vector>

namespace oce {

struct LibraryVersion {
  std::string Name;    ///< "Eigen", "SUNDIALS", "Ceres"
  std::string Version; ///< "3.4.0"
  std::string Role;    ///< what OCE uses it for
};

/// The numerical libraries the runtime was compiled and linked against.
std::vector<LibraryVersion> numericalLibraries();

} // namespace oce

#endif // OCE_NUMERICAL_LIBRARIES_H
