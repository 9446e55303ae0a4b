//===- NVectorKernels.cpp - Compiled kernels for SUNDIALS' serial vector --===//
//
// Each kernel is the serial vector's operation of the same name (see
// SUNDIALS' nvector_serial.c for the semantics) and gives the same numbers:
// elementwise kernels on Eigen maps of the data (with SUNDIALS' special
// cases where they round differently), sums in SUNDIALS' order but for the
// dot product.
//
//===----------------------------------------------------------------------===//

#include "NVectorKernels.h"

#include <Eigen/Core>

#include <cmath>

namespace oce::detail {

namespace {

using Map = Eigen::Map<Eigen::ArrayXd>;

Map arr(N_Vector V) { return Map(NV_DATA_S(V), NV_LENGTH_S(V)); }
sunindextype length(N_Vector V) { return NV_LENGTH_S(V); }

void linearSum(realtype A, N_Vector X, realtype B, N_Vector Y, N_Vector Z) {
  // SUNDIALS' special cases that round differently from a x + b y.
  if (A == B && A != 1.0)
    arr(Z) = A * (arr(X) + arr(Y));
  else if (A == -B && A != 1.0 && A != -1.0)
    arr(Z) = A * (arr(X) - arr(Y));
  else
    arr(Z) = A * arr(X) + B * arr(Y);
}
void constant(realtype C, N_Vector Z) { arr(Z).setConstant(C); }
void prod(N_Vector X, N_Vector Y, N_Vector Z) { arr(Z) = arr(X) * arr(Y); }
void div(N_Vector X, N_Vector Y, N_Vector Z) { arr(Z) = arr(X) / arr(Y); }
void scale(realtype C, N_Vector X, N_Vector Z) { arr(Z) = C * arr(X); }
void absolute(N_Vector X, N_Vector Z) { arr(Z) = arr(X).abs(); }
void inv(N_Vector X, N_Vector Z) { arr(Z) = arr(X).inverse(); }
void addConst(N_Vector X, realtype B, N_Vector Z) { arr(Z) = arr(X) + B; }

// Reductions in SUNDIALS' order (one running sum from the first element):
// the same numbers, so the same steps. The dot product is the exception:
// only the Krylov solvers use it (GMRES's orthogonalisation, where it is
// the largest cost of a linear iteration after f), and it is Eigen's
// vectorised sum, exact to rounding in another order.
realtype dotProd(N_Vector X, N_Vector Y) { return (arr(X) * arr(Y)).sum(); }
realtype maxNorm(N_Vector X) {
  return length(X) > 0 ? arr(X).abs().maxCoeff() : 0.0;
}
realtype wSqrSum(N_Vector X, N_Vector W) {
  const realtype *XD = NV_DATA_S(X), *WD = NV_DATA_S(W);
  realtype Sum = 0.0;
  for (sunindextype I = 0, N = length(X); I < N; ++I) {
    realtype P = XD[I] * WD[I];
    Sum += P * P;
  }
  return Sum;
}
realtype wSqrSumMask(N_Vector X, N_Vector W, N_Vector Id) {
  const realtype *XD = NV_DATA_S(X), *WD = NV_DATA_S(W), *ID = NV_DATA_S(Id);
  realtype Sum = 0.0;
  for (sunindextype I = 0, N = length(X); I < N; ++I)
    if (ID[I] > 0.0) {
      realtype P = XD[I] * WD[I];
      Sum += P * P;
    }
  return Sum;
}
realtype root(realtype X) { return X <= 0.0 ? 0.0 : std::sqrt(X); }
realtype wrmsNorm(N_Vector X, N_Vector W) {
  return root(wSqrSum(X, W) / static_cast<realtype>(length(X)));
}
realtype wrmsNormMask(N_Vector X, N_Vector W, N_Vector Id) {
  return root(wSqrSumMask(X, W, Id) / static_cast<realtype>(length(X)));
}
realtype minimum(N_Vector X) {
  return length(X) > 0 ? arr(X).minCoeff() : BIG_REAL;
}
realtype wl2Norm(N_Vector X, N_Vector W) { return root(wSqrSum(X, W)); }
realtype l1Norm(N_Vector X) {
  const realtype *XD = NV_DATA_S(X);
  realtype Sum = 0.0;
  for (sunindextype I = 0, N = length(X); I < N; ++I)
    Sum += std::fabs(XD[I]);
  return Sum;
}
void compare(realtype C, N_Vector X, N_Vector Z) {
  arr(Z) = (arr(X).abs() >= C).cast<realtype>();
}
booleantype invTest(N_Vector X, N_Vector Z) {
  // 1/x where x is not zero; false if some x is.
  const realtype *XD = NV_DATA_S(X);
  realtype *ZD = NV_DATA_S(Z);
  booleantype NoZero = SUNTRUE;
  for (sunindextype I = 0, N = length(X); I < N; ++I) {
    if (XD[I] == 0.0)
      NoZero = SUNFALSE;
    else
      ZD[I] = 1.0 / XD[I];
  }
  return NoZero;
}

// The fused operations, with the values of the generic layer's fallbacks
// (which SUNDIALS' serial vector uses: its own fused kernels are off by
// default) in one pass over memory. z may be one of the inputs: each is
// elementwise, reading element i of every input before writing element i.
int linearCombination(int NV, realtype *C, N_Vector *X, N_Vector Z) {
  // The fallback: z = c_0 x_0, then z = c_k x_k + z for k = 1, 2, ...
  realtype *ZD = NV_DATA_S(Z);
  const realtype *XK[16];
  if (NV > 16) {
    scale(C[0], X[0], Z);
    for (int K = 1; K < NV; ++K)
      linearSum(C[K], X[K], 1.0, Z, Z);
    return 0;
  }
  for (int K = 0; K < NV; ++K)
    XK[K] = NV_DATA_S(X[K]);
  for (sunindextype I = 0, N = length(Z); I < N; ++I) {
    realtype S = C[0] * XK[0][I];
    for (int K = 1; K < NV; ++K)
      S = C[K] * XK[K][I] + S;
    ZD[I] = S;
  }
  return 0;
}
int scaleAddMulti(int NV, realtype *A, N_Vector X, N_Vector *Y, N_Vector *Z) {
  for (int K = 0; K < NV; ++K)
    arr(Z[K]) = A[K] * arr(X) + arr(Y[K]);
  return 0;
}
int dotProdMulti(int NV, N_Vector X, N_Vector *Y, realtype *D) {
  for (int K = 0; K < NV; ++K)
    D[K] = dotProd(X, Y[K]);
  return 0;
}
int linearSumArray(int NV, realtype A, N_Vector *X, realtype B, N_Vector *Y,
                   N_Vector *Z) {
  for (int K = 0; K < NV; ++K)
    linearSum(A, X[K], B, Y[K], Z[K]);
  return 0;
}
int scaleArray(int NV, realtype *C, N_Vector *X, N_Vector *Z) {
  for (int K = 0; K < NV; ++K)
    scale(C[K], X[K], Z[K]);
  return 0;
}
int constArray(int NV, realtype C, N_Vector *Z) {
  for (int K = 0; K < NV; ++K)
    constant(C, Z[K]);
  return 0;
}
int wrmsNormArray(int NV, N_Vector *X, N_Vector *W, realtype *Norms) {
  for (int K = 0; K < NV; ++K)
    Norms[K] = wrmsNorm(X[K], W[K]);
  return 0;
}
int wrmsNormMaskArray(int NV, N_Vector *X, N_Vector *W, N_Vector Id,
                      realtype *Norms) {
  for (int K = 0; K < NV; ++K)
    Norms[K] = wrmsNormMask(X[K], W[K], Id);
  return 0;
}

} // namespace

void useCompiledKernels(N_Vector V) {
  N_Vector_Ops O = V->ops;
  O->nvlinearsum = linearSum;
  O->nvconst = constant;
  O->nvprod = prod;
  O->nvdiv = div;
  O->nvscale = scale;
  O->nvabs = absolute;
  O->nvinv = inv;
  O->nvaddconst = addConst;
  O->nvdotprod = dotProd;
  O->nvmaxnorm = maxNorm;
  O->nvwrmsnorm = wrmsNorm;
  O->nvwrmsnormmask = wrmsNormMask;
  O->nvmin = minimum;
  O->nvwl2norm = wl2Norm;
  O->nvl1norm = l1Norm;
  O->nvcompare = compare;
  O->nvinvtest = invTest;
  O->nvlinearcombination = linearCombination;
  O->nvscaleaddmulti = scaleAddMulti;
  O->nvdotprodmulti = dotProdMulti;
  O->nvlinearsumvectorarray = linearSumArray;
  O->nvscalevectorarray = scaleArray;
  O->nvconstvectorarray = constArray;
  O->nvwrmsnormvectorarray = wrmsNormArray;
  O->nvwrmsnormmaskvectorarray = wrmsNormMaskArray;
  O->nvdotprodlocal = dotProd;
  O->nvmaxnormlocal = maxNorm;
  O->nvminlocal = minimum;
  O->nvl1normlocal = l1Norm;
  O->nvinvtestlocal = invTest;
  O->nvwsqrsumlocal = wSqrSum;
  O->nvwsqrsummasklocal = wSqrSumMask;
}

} // namespace oce::detail
