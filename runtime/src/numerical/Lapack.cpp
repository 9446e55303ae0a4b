//===- Lapack.cpp - Typed wrappers over LAPACK ----------------------------===//
//
// The Fortran routines take every argument by address and, for each
// CHARACTER argument, a hidden length after the last one (gfortran's
// convention, which LAPACK's reference build and its usual replacements
// follow); declaring the lengths keeps the calls well-defined.
//
//===----------------------------------------------------------------------===//

#include "oce/numerical/Lapack.h"

#include "oce/core/Error.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

extern "C" {
void dgbtrf_(const int *M, const int *N, const int *KL, const int *KU,
             double *AB, const int *LDAB, int *IPIV, int *INFO);
void dgbtrs_(const char *TRANS, const int *N, const int *KL, const int *KU,
             const int *NRHS, const double *AB, const int *LDAB,
             const int *IPIV, double *B, const int *LDB, int *INFO,
             std::size_t TransLen);
void dlacn2_(const int *N, double *V, double *X, int *ISGN, double *EST,
             int *KASE, int *ISAVE);
void dtrcon_(const char *NORM, const char *UPLO, const char *DIAG, const int *N,
             const double *A, const int *LDA, double *RCOND, double *WORK,
             int *IWORK, int *INFO, std::size_t NormLen, std::size_t UploLen,
             std::size_t DiagLen);
}

namespace oce {

namespace {

int lapackInt(Eigen::Index V, const char *What) {
  if (V < 0 || V > std::numeric_limits<int>::max())
    throw Error(std::string("LAPACK: ") + What + " = " + std::to_string(V) +
                " does not fit LAPACK's integers");
  return static_cast<int>(V);
}

[[noreturn]] void lapackFailed(const char *Routine, int Info) {
  throw Error(std::string("LAPACK: ") + Routine + " rejected argument " +
              std::to_string(-Info) + " (an OCE bug: please report it)");
}

} // namespace

BandLU::BandLU(const Eigen::Ref<const Eigen::MatrixXd> &Band,
               Eigen::Index Lower, Eigen::Index Upper)
    : N(Band.cols()), Lower(Lower), Upper(Upper) {
  if (Lower < 0 || Upper < 0)
    throw Error("BandLU: negative bandwidths (" + std::to_string(Lower) + ", " +
                std::to_string(Upper) + ")");
  if (Band.rows() != Lower + Upper + 1)
    throw Error(
        "BandLU: band storage has " + std::to_string(Band.rows()) +
        " rows, not Lower + Upper + 1 = " + std::to_string(Lower + Upper + 1));
  const int IN = lapackInt(N, "n"), KL = lapackInt(Lower, "kl"),
            KU = lapackInt(Upper, "ku");
  const int LDAB = lapackInt(2 * Lower + Upper + 1, "ldab");
  lapackInt(static_cast<Eigen::Index>(LDAB) * N, "the band's size");
  // dgbtrf wants the band in rows KL..2KL+KU, the first KL rows free for
  // the fill-in of row interchanges.
  Factors.setZero(LDAB, N);
  Factors.bottomRows(Lower + Upper + 1) = Band;
  // |A|_1 from the entries inside the matrix (the corners of the band
  // storage hold nothing).
  Norm1 = 0.0;
  for (Eigen::Index J = 0; J < N; ++J) {
    Eigen::Index First = std::max<Eigen::Index>(0, J - Upper);
    Eigen::Index Last = std::min<Eigen::Index>(N - 1, J + Lower);
    double Sum = 0.0;
    for (Eigen::Index I = First; I <= Last; ++I)
      Sum += std::abs(Band(Upper + I - J, J));
    Norm1 = std::max(Norm1, Sum);
  }
  if (N == 0)
    return;
  Pivots.assign(static_cast<std::size_t>(N), 0);
  int Info = 0;
  dgbtrf_(&IN, &IN, &KL, &KU, Factors.data(), &LDAB, Pivots.data(), &Info);
  if (Info < 0)
    lapackFailed("dgbtrf", Info);
  if (Info > 0) {
    ZeroPivot = Info - 1;
    RCond = 0.0;
    return;
  }
  // |A^-1|_1 by Hager and Higham's estimator (dlacn2), the one dgbcon
  // runs, driven here by dgbtrs solves: O(n (2 kl + ku)) each, at most five
  // iterations of two. dgbcon does the same solves with the overflow-guarded
  // dlatbs instead, and measured on this LAPACK its time grows as n^2 from
  // some n on, even for a well-conditioned band (262 ms at n = 16,384 with
  // bandwidth 7, against 3.3 ms for dgbtrf and this estimate;
  // docs/numerics.md): it would make the banded solve slower than a sparse
  // one. Both give the same estimates. A solve that overflows means A is
  // singular to working precision.
  Eigen::VectorXd V(N), X(N);
  std::vector<int> Signs(static_cast<std::size_t>(N));
  int Kase = 0, Save[3] = {0, 0, 0};
  double InverseNorm = 0.0;
  for (;;) {
    dlacn2_(&IN, V.data(), X.data(), Signs.data(), &InverseNorm, &Kase, Save);
    if (Kase == 0)
      break;
    const int One = 1;
    dgbtrs_(Kase == 1 ? "N" : "T", &IN, &KL, &KU, &One, Factors.data(), &LDAB,
            Pivots.data(), X.data(), &IN, &Info, 1);
    if (Info < 0)
      lapackFailed("dgbtrs", Info);
    if (!X.allFinite()) {
      RCond = 0.0;
      return;
    }
  }
  RCond = InverseNorm > 0 && std::isfinite(InverseNorm) && Norm1 > 0
              ? (1.0 / InverseNorm) / Norm1
              : 0.0;
}

void BandLU::solveInPlace(Eigen::Ref<Eigen::MatrixXd> B) const {
  if (B.rows() != N)
    throw Error("BandLU::solve: the right-hand side has " +
                std::to_string(B.rows()) + " rows, the matrix " +
                std::to_string(N));
  if (exactlySingular())
    throw Error("BandLU::solve: the matrix is singular (U(" +
                std::to_string(ZeroPivot) + ", " + std::to_string(ZeroPivot) +
                ") = 0)");
  if (N == 0 || B.cols() == 0)
    return;
  const int IN = lapackInt(N, "n"), KL = lapackInt(Lower, "kl"),
            KU = lapackInt(Upper, "ku"), NRHS = lapackInt(B.cols(), "nrhs"),
            LDAB = lapackInt(Factors.rows(), "ldab"),
            LDB = lapackInt(B.outerStride(), "ldb");
  int Info = 0;
  dgbtrs_("N", &IN, &KL, &KU, &NRHS, Factors.data(), &LDAB, Pivots.data(),
          B.data(), &LDB, &Info, 1);
  if (Info < 0)
    lapackFailed("dgbtrs", Info);
}

double triangularRcond(const Eigen::Ref<const Eigen::MatrixXd> &A, bool Upper) {
  if (A.rows() != A.cols())
    throw Error("triangularRcond: the matrix is " + std::to_string(A.rows()) +
                "x" + std::to_string(A.cols()) + ", not square");
  if (A.rows() == 0)
    return 1.0;
  const int N = lapackInt(A.rows(), "n"),
            LDA = lapackInt(A.outerStride(), "lda");
  // dtrcon divides by the diagonal; a zero there is singular outright.
  for (Eigen::Index K = 0; K < A.rows(); ++K)
    if (A(K, K) == 0.0)
      return 0.0;
  std::vector<double> Work(3 * static_cast<std::size_t>(N));
  std::vector<int> IWork(static_cast<std::size_t>(N));
  double RCond = 0.0;
  int Info = 0;
  dtrcon_("1", Upper ? "U" : "L", "N", &N, A.data(), &LDA, &RCond, Work.data(),
          IWork.data(), &Info, 1, 1, 1);
  if (Info < 0)
    lapackFailed("dtrcon", Info);
  return RCond;
}

} // namespace oce
