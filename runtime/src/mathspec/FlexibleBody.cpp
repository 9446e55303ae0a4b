//===- FlexibleBody.cpp - Mass-spring lattices of parametric solids -------===//

#include "oce/mathspec/FlexibleBody.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

namespace oce {

ID_FlexibleBody::ID_FlexibleBody(double M, PositionFunction Position, int U,
                                 int V, int W, double K, double C)
    : ID_Body("flexible body"), Mass(M), KSpring(K), Damping(C), Nu(U), Nv(V),
      Nw(W) {
  if (!(M > 0) || !std::isfinite(M))
    throw Error("flexible body: the mass must be positive");
  if (U < 2 || V < 2 || W < 2)
    throw Error("flexible body: needs at least 2 points in each direction, "
                "not " +
                std::to_string(U) + " x " + std::to_string(V) + " x " +
                std::to_string(W));
  if (!(K >= 0) || !(C >= 0))
    throw Error("flexible body: the spring constant and damping must not be "
                "negative");
  const int N = U * V * W;
  NodeMass = M / N;
  X.resize(N);
  P.assign(N, Vector3());
  F.assign(N, Vector3());
  for (int KK = 0; KK < W; ++KK)
    for (int J = 0; J < V; ++J)
      for (int I = 0; I < U; ++I)
        X[node(I, J, KK)] = Position(double(I) / (U - 1), double(J) / (V - 1),
                                     double(KK) / (W - 1));
  // Every pair of the eight points of each hexahedron.
  for (int KK = 0; KK + 1 < W; ++KK)
    for (int J = 0; J + 1 < V; ++J)
      for (int I = 0; I + 1 < U; ++I) {
        int Corner[8];
        for (int C8 = 0; C8 < 8; ++C8)
          Corner[C8] =
              node(I + (C8 & 1), J + ((C8 >> 1) & 1), KK + ((C8 >> 2) & 1));
        for (int A = 0; A < 8; ++A)
          for (int B = A + 1; B < 8; ++B)
            Springs.push_back({Corner[A], Corner[B], K,
                               magnitude(X[Corner[B]] - X[Corner[A]]), C});
      }
  // Springs on the same pair act as one: join them, in the order of their
  // first points (neighbouring memory for neighbouring springs).
  std::map<std::pair<int, int>, std::size_t> Index;
  for (const F_Spring &S : Springs) {
    auto Key = std::minmax(S.A, S.B);
    auto [It, New] = Index.emplace(Key, Joined.size());
    if (New)
      Joined.push_back({Key.first, Key.second, 0.0,
                        magnitude(X[Key.second] - X[Key.first]), 0.0});
    Joined[It->second].K += S.K;
    Joined[It->second].Damping += S.Damping;
  }
  std::sort(Joined.begin(), Joined.end(),
            [](const F_Spring &L, const F_Spring &R) {
              return std::tie(L.A, L.B) < std::tie(R.A, R.B);
            });
}

void ID_FlexibleBody::writeState(double *Y) const {
  for (std::size_t N = 0; N < X.size(); ++N)
    for (int K = 0; K < 3; ++K) {
      Y[6 * N + K] = X[N][K];
      Y[6 * N + 3 + K] = P[N][K];
    }
}

void ID_FlexibleBody::readState(const double *Y) {
  for (std::size_t N = 0; N < X.size(); ++N) {
    X[N] = Vector3(Y[6 * N], Y[6 * N + 1], Y[6 * N + 2]);
    P[N] = Vector3(Y[6 * N + 3], Y[6 * N + 4], Y[6 * N + 5]);
  }
}

void ID_FlexibleBody::computeExternalForces(double T) {
  Vector3 Field;
  for (const Field_Force *G : Fields)
    Field += NodeMass * G->acceleration();
  std::fill(F.begin(), F.end(), Field);
  const double InvM = 1.0 / NodeMass;
  for (const F_Spring &S : Joined) {
    const Eigen::Vector3d &XA = X[S.A].eigen(), &XB = X[S.B].eigen();
    const double DX = XB.x() - XA.x(), DY = XB.y() - XA.y(),
                 DZ = XB.z() - XA.z();
    const double Len2 = DX * DX + DY * DY + DZ * DZ;
    if (Len2 == 0)
      continue; // coincident points: no direction to pull in
    const double InvLen = 1.0 / std::sqrt(Len2);
    double Tension = S.K * (Len2 * InvLen - S.RestLength);
    if (S.Damping > 0) {
      const Eigen::Vector3d &PA = P[S.A].eigen(), &PB = P[S.B].eigen();
      Tension += S.Damping * InvM * InvLen *
                 (DX * (PB.x() - PA.x()) + DY * (PB.y() - PA.y()) +
                  DZ * (PB.z() - PA.z()));
    }
    // Tension along the unit vector D / |D|.
    const double T = Tension * InvLen;
    Eigen::Vector3d &FA = F[S.A].eigen(), &FB = F[S.B].eigen();
    FA.x() += T * DX;
    FA.y() += T * DY;
    FA.z() += T * DZ;
    FB.x() -= T * DX;
    FB.y() -= T * DY;
    FB.z() -= T * DZ;
  }
  for (const Point_force *PF : PointForces)
    applyForce(PF->point(), PF->at(T));
}

void ID_FlexibleBody::derivative(double *DY) const {
  const double InvM = 1.0 / NodeMass;
  for (std::size_t N = 0; N < X.size(); ++N)
    for (int K = 0; K < 3; ++K) {
      DY[6 * N + K] = P[N][K] * InvM;
      DY[6 * N + 3 + K] = F[N][K];
    }
}

void ID_FlexibleBody::bind(ID_Point &Pt) const {
  Vector3 L = latticeCoordinates(Pt.local());
  const int Dims[3] = {Nu, Nv, Nw};
  int Cell[3];
  double S[3];
  for (int A = 0; A < 3; ++A) {
    double U = L[A];
    if (!(U >= -1e-12 && U <= 1 + 1e-12))
      throw Error(describe() + ": the point (" + std::to_string(L.x()) + ", " +
                  std::to_string(L.y()) + ", " + std::to_string(L.z()) +
                  ") in lattice coordinates is outside [0, 1]^3");
    double G = std::clamp(U, 0.0, 1.0) * (Dims[A] - 1);
    Cell[A] = std::min(static_cast<int>(std::floor(G)), Dims[A] - 2);
    S[A] = G - Cell[A];
  }
  Pt.Weights.clear();
  for (int C8 = 0; C8 < 8; ++C8) {
    int DI = C8 & 1, DJ = (C8 >> 1) & 1, DK = (C8 >> 2) & 1;
    double Wt = (DI ? S[0] : 1 - S[0]) * (DJ ? S[1] : 1 - S[1]) *
                (DK ? S[2] : 1 - S[2]);
    if (Wt > 1e-14)
      Pt.Weights.push_back(
          {node(Cell[0] + DI, Cell[1] + DJ, Cell[2] + DK), Wt});
  }
}

Vector3 ID_FlexibleBody::pointPosition(const ID_Point &Pt) const {
  Vector3 R;
  for (auto [N, Wt] : Pt.Weights)
    R += Wt * X[N];
  return R;
}

Vector3 ID_FlexibleBody::pointVelocity(const ID_Point &Pt) const {
  Vector3 R;
  for (auto [N, Wt] : Pt.Weights)
    R += Wt * P[N];
  return R / NodeMass;
}

Vector3 ID_FlexibleBody::pointAcceleration(const ID_Point &Pt) const {
  Vector3 R;
  for (auto [N, Wt] : Pt.Weights)
    R += Wt * F[N];
  return R / NodeMass;
}

Eigen::Matrix3d ID_FlexibleBody::mobility(const ID_Point &A,
                                          const ID_Point &B) const {
  double S = 0;
  for (auto [NA, WA] : A.Weights)
    for (auto [NB, WB] : B.Weights)
      if (NA == NB)
        S += WA * WB;
  return (S / NodeMass) * Eigen::Matrix3d::Identity();
}

void ID_FlexibleBody::applyForce(const ID_Point &Pt, const Vector3 &Force) {
  for (auto [N, Wt] : Pt.Weights)
    F[N] += Wt * Force;
}

double ID_FlexibleBody::kineticEnergy() const {
  double E = 0;
  for (const Vector3 &Pn : P)
    E += dot(Pn, Pn);
  return 0.5 * E / NodeMass;
}

double ID_FlexibleBody::potentialEnergy() const {
  double U = 0;
  for (const Field_Force *G : Fields)
    for (const Vector3 &Xn : X)
      U -= NodeMass * dot(G->acceleration(), Xn);
  for (const F_Spring &S : Joined) {
    double Stretch = magnitude(X[S.B] - X[S.A]) - S.RestLength;
    U += 0.5 * S.K * Stretch * Stretch;
  }
  return U;
}

void ID_FlexibleBody::save(StateArchive &Out) const {
  std::vector<double> Y(stateSize());
  writeState(Y.data());
  Out.write(Y);
}

void ID_FlexibleBody::restore(StateArchive &In) {
  std::vector<double> Y(stateSize());
  In.readReals(Y.data(), Y.size());
  readState(Y.data());
}

ID_FBody::ID_FBody(double M, const Vector3 &A, const Vector3 &B, int Nx, int Ny,
                   int Nz, double K, double C)
    : ID_FlexibleBody(
          M,
          [A, B](double U, double V, double W) {
            return Vector3(A.x() + U * (B.x() - A.x()),
                           A.y() + V * (B.y() - A.y()),
                           A.z() + W * (B.z() - A.z()));
          },
          Nx, Ny, Nz, K, C),
      C1(A), C2(B) {
  for (int I = 0; I < 3; ++I)
    if (!(std::fabs(B[I] - A[I]) > 0))
      throw Error("ID_FBody: the corners must differ in every coordinate");
}

Vector3 ID_FBody::latticeCoordinates(const Vector3 &Rest) const {
  Vector3 L;
  for (int I = 0; I < 3; ++I)
    L[I] = (Rest[I] - C1[I]) / (C2[I] - C1[I]);
  return L;
}

} // namespace oce
