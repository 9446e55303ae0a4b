//===- OdeBench.cpp - GenericOde against CVODE called directly ------------===//
//
// The stiff Robertson problem with BDF, to 4e10 through the outputs of
// SUNDIALS' cvRoberts_dns example, solved through GenericOde and through
// CVODE's own API with the same settings (tolerances, dense linear solver,
// difference-quotient Jacobian, step limit). The step counts must be
// identical; the time ratio is the cost of the interface.
//
//===----------------------------------------------------------------------===//

#include "oce/generic/Ode.h"

#include <benchmark/benchmark.h>
#include <cvode/cvode.h>
#include <cvode/cvode_ls.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

namespace {

constexpr double RTol = 1e-4;
const double ATol[3] = {1e-8, 1e-14, 1e-6};

int robertsonC(realtype, N_Vector YV, N_Vector DV, void *) {
  const double *Y = N_VGetArrayPointer(YV);
  double *D = N_VGetArrayPointer(DV);
  D[0] = -0.04 * Y[0] + 1e4 * Y[1] * Y[2];
  D[2] = 3e7 * Y[1] * Y[1];
  D[1] = -D[0] - D[2];
  return 0;
}

void robertson(double, const Eigen::VectorXd &Y, Eigen::VectorXd &D) {
  D(0) = -0.04 * Y(0) + 1e4 * Y(1) * Y(2);
  D(2) = 3e7 * Y(1) * Y(1);
  D(1) = -D(0) - D(2);
}

long runCvode() {
  SUNContext Ctx;
  SUNContext_Create(nullptr, &Ctx);
  N_Vector Y = N_VNew_Serial(3, Ctx), A = N_VNew_Serial(3, Ctx);
  double *Yp = N_VGetArrayPointer(Y), *Ap = N_VGetArrayPointer(A);
  Yp[0] = 1, Yp[1] = 0, Yp[2] = 0;
  for (int I = 0; I < 3; ++I)
    Ap[I] = ATol[I];
  void *Mem = CVodeCreate(CV_BDF, Ctx);
  CVodeInit(Mem, robertsonC, 0.0, Y);
  CVodeSVtolerances(Mem, RTol, A);
  CVodeSetMaxNumSteps(Mem, 100000);
  SUNMatrix M = SUNDenseMatrix(3, 3, Ctx);
  SUNLinearSolver LS = SUNLinSol_Dense(Y, M, Ctx);
  CVodeSetLinearSolver(Mem, LS, M);
  double T = 0;
  for (double Out = 0.4; Out <= 4.1e10; Out *= 10)
    CVode(Mem, Out, Y, &T, CV_NORMAL);
  long Steps = 0;
  CVodeGetNumSteps(Mem, &Steps);
  benchmark::DoNotOptimize(Yp[0]);
  CVodeFree(&Mem);
  SUNLinSolFree(LS);
  SUNMatDestroy(M);
  N_VDestroy(Y);
  N_VDestroy(A);
  SUNContext_Free(&Ctx);
  return Steps;
}

long runGenericOde() {
  oce::GenericOde Ode(oce::OdeMethod::BDF, 3, 0.0, robertson, RTol);
  Ode.setTolerances(RTol, Eigen::Vector3d(ATol[0], ATol[1], ATol[2]));
  Eigen::VectorXd Y(3);
  Y << 1, 0, 0;
  for (double Out = 0.4; Out <= 4.1e10; Out *= 10)
    Ode.solveTo(Out, Y);
  benchmark::DoNotOptimize(Y.data());
  return Ode.statistics().Steps;
}

void BM_RobertsonCvodeDirect(benchmark::State &State) {
  long Steps = 0;
  for (auto _ : State)
    Steps = runCvode();
  State.counters["steps"] = static_cast<double>(Steps);
}

void BM_RobertsonGenericOde(benchmark::State &State) {
  long Steps = 0;
  for (auto _ : State)
    Steps = runGenericOde();
  State.counters["steps"] = static_cast<double>(Steps);
}

BENCHMARK(BM_RobertsonCvodeDirect)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RobertsonGenericOde)->Unit(benchmark::kMicrosecond);

} // namespace

int main(int argc, char **argv) {
  long Direct = runCvode(), Generic = runGenericOde();
  std::printf("steps: CVODE directly %ld, GenericOde %ld\n", Direct, Generic);
  if (Direct != Generic)
    return 1;
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
