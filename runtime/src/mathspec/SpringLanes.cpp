//===- SpringLanes.cpp - A lattice's springs as arrays --------------------===//

#include "oce/mathspec/SpringLanes.h"

#include "oce/mathspec/FlexibleBody.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace oce {

void SpringLanes::build(const std::vector<F_Spring> &Springs) {
  // Each offset's first and last start, then the lane's arrays.
  std::map<int, std::pair<int, int>> Range;
  for (const F_Spring &S : Springs) {
    const int A = std::min(S.A, S.B), O = std::abs(S.B - S.A);
    auto It = Range.emplace(O, std::make_pair(A, A)).first;
    It->second.first = std::min(It->second.first, A);
    It->second.second = std::max(It->second.second, A);
  }
  Lanes.clear();
  std::map<int, std::size_t> LaneOf;
  Eigen::Index Longest = 0;
  for (auto [O, FirstLast] : Range) {
    Lane L;
    L.Offset = O;
    L.First = FirstLast.first;
    const Eigen::Index N = FirstLast.second - FirstLast.first + 1;
    L.K = L.Rest = L.Damping = Eigen::ArrayXd::Zero(N);
    LaneOf[O] = Lanes.size();
    Lanes.push_back(std::move(L));
    Longest = std::max(Longest, N);
  }
  for (const F_Spring &S : Springs) {
    const int A = std::min(S.A, S.B);
    Lane &L = Lanes[LaneOf[std::abs(S.B - S.A)]];
    L.K[A - L.First] += S.K;
    L.Rest[A - L.First] = S.RestLength;
    L.Damping[A - L.First] += S.Damping;
    L.Damped = L.Damped || S.Damping > 0;
  }
  DX.resize(Longest);
  DY.resize(Longest);
  DZ.resize(Longest);
}

int SpringLanes::elementCount() const {
  int N = 0;
  for (const Lane &L : Lanes)
    N += static_cast<int>(L.K.size());
  return N;
}

namespace {

// On x86-64 the kernels are also compiled for AVX2 (four lanes of doubles
// instead of SSE2's two), chosen at load time where the processor has it.
// Left out of GCC builds with -fsanitize=address (never tried with the
// clones). Clang defines no __SANITIZE_ADDRESS__, so the sanitized build
// (clang-16) has them, and its whole test suite passes with them.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_ADDRESS__)
#define OCE_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define OCE_VECTOR_CLONES
#endif

/// One lane's forces, as loops the compiler vectorises (this file is
/// compiled with -O3 -fno-math-errno -fno-trapping-math: see
/// runtime/CMakeLists.txt): D = the ends' difference times the tension over
/// the length, then F_A += D and F_B -= D a coordinate at a time.
OCE_VECTOR_CLONES void
laneForces(Eigen::Index N, Eigen::Index Offset, const double *__restrict X,
           const double *__restrict Y, const double *__restrict Z,
           const double *__restrict K, const double *__restrict Rest,
           double *__restrict DX, double *__restrict DY,
           double *__restrict DZ) {
  const double *XB = X + Offset, *YB = Y + Offset, *ZB = Z + Offset;
  for (Eigen::Index I = 0; I < N; ++I) {
    const double Dx = XB[I] - X[I], Dy = YB[I] - Y[I], Dz = ZB[I] - Z[I];
    const double L2 = Dx * Dx + Dy * Dy + Dz * Dz;
    // The tension over the length, k (l - r) / l, multiplies the
    // difference of positions; zero where the ends coincide (l = 0: no
    // direction) and in the lane's gaps (k = 0).
    const double Pull = K[I] * (1.0 - Rest[I] / std::sqrt(L2));
    const double T = L2 > 0 ? Pull : 0.0;
    DX[I] = T * Dx;
    DY[I] = T * Dy;
    DZ[I] = T * Dz;
  }
}

/// The damping's part, c (u . (v_B - v_A)) along u, added to D: c / l^2
/// (d . dp) / m times d.
OCE_VECTOR_CLONES void
laneDamping(Eigen::Index N, Eigen::Index Offset, const double *__restrict X,
            const double *__restrict Y, const double *__restrict Z,
            const double *__restrict PX, const double *__restrict PY,
            const double *__restrict PZ, const double *__restrict C,
            double InvMass, double *__restrict DX, double *__restrict DY,
            double *__restrict DZ) {
  for (Eigen::Index I = 0; I < N; ++I) {
    const double Dx = X[I + Offset] - X[I], Dy = Y[I + Offset] - Y[I],
                 Dz = Z[I + Offset] - Z[I];
    const double L2 = Dx * Dx + Dy * Dy + Dz * Dz;
    const double Along =
        InvMass * C[I] / L2 *
        (Dx * (PX[I + Offset] - PX[I]) + Dy * (PY[I + Offset] - PY[I]) +
         Dz * (PZ[I + Offset] - PZ[I]));
    const double T = L2 > 0 ? Along : 0.0;
    DX[I] += T * Dx;
    DY[I] += T * Dy;
    DZ[I] += T * Dz;
  }
}

/// F[i] += D[i] and F[i + Offset] -= D[i].
OCE_VECTOR_CLONES void spread(Eigen::Index N, Eigen::Index Offset,
                              const double *__restrict D,
                              double *__restrict F) {
  for (Eigen::Index I = 0; I < N; ++I)
    F[I] += D[I];
  double *FB = F + Offset;
  for (Eigen::Index I = 0; I < N; ++I)
    FB[I] -= D[I];
}

} // namespace

void SpringLanes::addForces(const Eigen::MatrixX3d &X,
                            const Eigen::MatrixX3d &P, double InvMass,
                            Eigen::MatrixX3d &F) const {
  for (const Lane &L : Lanes) {
    const Eigen::Index N = L.K.size(), A = L.First, O = L.Offset;
    laneForces(N, O, &X(A, 0), &X(A, 1), &X(A, 2), L.K.data(), L.Rest.data(),
               DX.data(), DY.data(), DZ.data());
    if (L.Damped)
      laneDamping(N, O, &X(A, 0), &X(A, 1), &X(A, 2), &P(A, 0), &P(A, 1),
                  &P(A, 2), L.Damping.data(), InvMass, DX.data(), DY.data(),
                  DZ.data());
    spread(N, O, DX.data(), &F(A, 0));
    spread(N, O, DY.data(), &F(A, 1));
    spread(N, O, DZ.data(), &F(A, 2));
  }
}

} // namespace oce
