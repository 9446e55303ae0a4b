//===- Libraries.cpp - The libraries layer 6 wraps ------------------------===//

#include "oce/numerical/Libraries.h"

#include <Eigen/Core>
#include <ceres/version.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_version.h>

namespace oce {

std::vector<LibraryVersion> numericalLibraries() {
  // SUNDIALS reports the version of the library actually linked.
  char Sundials[32] = {0};
  if (SUNDIALSGetVersion(Sundials, sizeof(Sundials)) != 0)
    Sundials[0] = '\0';
  return {
      {"Eigen",
       std::to_string(EIGEN_WORLD_VERSION) + "." +
           std::to_string(EIGEN_MAJOR_VERSION) + "." +
           std::to_string(EIGEN_MINOR_VERSION),
       "dense and sparse linear algebra"},
      {"SUNDIALS", Sundials, "ODE, DAE and nonlinear solvers (CVODE, ARKODE)"},
      {"Ceres", CERES_VERSION_STRING,
       "nonlinear least squares, automatic differentiation"},
  };
}

} // namespace oce
