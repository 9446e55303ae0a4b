//===- FlexibleBody.cpp - Mass-spring lattices of parametric solids -------===//

#include "oce/mathspec/FlexibleBody.h"

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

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
  Lanes.build(Joined);
  Xs.resize(N, 3);
  Ps.resize(N, 3);
  Fs.resize(N, 3);
  for (int I = 0; I < N; ++I)
    Xs.row(I) = X[I].eigen().transpose();
  Ps.setZero();
}

std::string ID_FlexibleBody::stateName(int I) const {
  if (I < 0 || I >= stateSize())
    return ID_Body::stateName(I);
  const int N = I / 6, K = I % 6;
  const int Ni = N % Nu, Nj = (N / Nu) % Nv, Nk = N / (Nu * Nv);
  return "node " + std::to_string(N) + " (" + std::to_string(Ni) + ", " +
         std::to_string(Nj) + ", " + std::to_string(Nk) + ") " +
         (K < 3 ? "position " : "momentum ") + "xyz"[K % 3];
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
    for (int K = 0; K < 3; ++K) {
      Xs(N, K) = Y[6 * N + K];
      Ps(N, K) = Y[6 * N + 3 + K];
    }
  }
}

void ID_FlexibleBody::computeExternalForces(double T) {
  Vector3 Field;
  for (const Field_Force *G : Fields)
    Field += NodeMass * G->acceleration();
  Fs.setZero();
  Lanes.addForces(Xs, Ps, 1.0 / NodeMass, Fs);
  for (int N = 0; N < nodeCount(); ++N)
    F[N] = Field + Vector3(Fs(N, 0), Fs(N, 1), Fs(N, 2));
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

namespace {
/// Up to this many points the preconditioner factorises S completely.
constexpr int CompleteUpTo = 125;
} // namespace

struct ID_FlexibleBody::Newton {
  /// Each joined spring's dF_A/dx_B (3 x 3, symmetric), and its damping's
  /// dF_A/dp_B.
  std::vector<Eigen::Matrix3d> K, C;
  bool Evaluated = false;
  double Gamma = 0;
  /// Where node n's three unknowns are in S: 3 Pos[n] (a fill-reducing
  /// order of the nodes, so that S is assembled already permuted).
  std::vector<int> Pos;
  /// S's upper triangle, and where each node's diagonal block (6 entries,
  /// row by row) and each spring's off-diagonal block (9) live in it.
  Eigen::SparseMatrix<double> S;
  std::vector<double *> Diagonal, OffDiagonal;
  /// Small lattices: S's Cholesky factor; larger ones: its incomplete
  /// Cholesky factor (no fill, after Eigen's diagonal scaling), a quarter
  /// of the cost to factor and to apply on 8^3 points for a few more GMRES
  /// iterations.
  bool Complete = false;
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Upper,
                       Eigen::NaturalOrdering<int>>
      LLT;
  Eigen::IncompleteCholesky<double, Eigen::Upper, Eigen::NaturalOrdering<int>>
      IC;
  mutable Eigen::VectorXd Kr, Rhs, Zp; ///< scratch of Solve
};

ID_FlexibleBody::NewtonCache::NewtonCache() = default;
ID_FlexibleBody::NewtonCache::NewtonCache(const NewtonCache &) {}
ID_FlexibleBody::NewtonCache &
ID_FlexibleBody::NewtonCache::operator=(const NewtonCache &) {
  Ptr.reset();
  return *this;
}
ID_FlexibleBody::NewtonCache::~NewtonCache() = default;

bool ID_FlexibleBody::preconditionerSetup(double Gamma, bool Reevaluate) {
  const int N = nodeCount();
  if (!Solver.Ptr) {
    auto Nw = std::make_unique<Newton>();
    // The nodes' order: AMD on the lattice's graph.
    std::vector<Eigen::Triplet<double>> T;
    for (int I = 0; I < N; ++I)
      T.emplace_back(I, I, 1.0);
    for (const F_Spring &Sp : Joined) {
      T.emplace_back(Sp.A, Sp.B, 1.0);
      T.emplace_back(Sp.B, Sp.A, 1.0);
    }
    Eigen::SparseMatrix<double> G(N, N);
    G.setFromTriplets(T.begin(), T.end());
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> Inverse;
    Eigen::AMDOrdering<int>()(G, Inverse);
    Nw->Pos.resize(N);
    for (int K = 0; K < N; ++K)
      Nw->Pos[Inverse.size() == N ? Inverse.indices()[K] : K] = K;
    // S's pattern: node blocks and spring blocks, the upper triangle.
    T.clear();
    auto Upper = [&T](int RowNode, int ColNode, bool Diagonal) {
      for (int R = 0; R < 3; ++R)
        for (int Q = Diagonal ? R : 0; Q < 3; ++Q)
          T.emplace_back(3 * RowNode + R, 3 * ColNode + Q, 1.0);
    };
    for (int I = 0; I < N; ++I)
      Upper(Nw->Pos[I], Nw->Pos[I], true);
    for (const F_Spring &Sp : Joined)
      Upper(std::min(Nw->Pos[Sp.A], Nw->Pos[Sp.B]),
            std::max(Nw->Pos[Sp.A], Nw->Pos[Sp.B]), false);
    Nw->S.resize(3 * N, 3 * N);
    Nw->S.setFromTriplets(T.begin(), T.end());
    Nw->S.makeCompressed();
    for (int I = 0; I < N; ++I)
      for (int R = 0; R < 3; ++R)
        for (int Q = R; Q < 3; ++Q)
          Nw->Diagonal.push_back(
              &Nw->S.coeffRef(3 * Nw->Pos[I] + R, 3 * Nw->Pos[I] + Q));
    for (const F_Spring &Sp : Joined) {
      const int Lo = std::min(Nw->Pos[Sp.A], Nw->Pos[Sp.B]),
                Hi = std::max(Nw->Pos[Sp.A], Nw->Pos[Sp.B]);
      for (int R = 0; R < 3; ++R)
        for (int Q = 0; Q < 3; ++Q)
          Nw->OffDiagonal.push_back(&Nw->S.coeffRef(3 * Lo + R, 3 * Hi + Q));
    }
    Nw->Complete = N <= CompleteUpTo;
    if (Nw->Complete)
      Nw->LLT.analyzePattern(Nw->S);
    else
      Nw->IC.analyzePattern(Nw->S);
    Nw->K.resize(Joined.size());
    Nw->C.resize(Joined.size());
    Nw->Kr.resize(3 * N);
    Nw->Rhs.resize(3 * N);
    Nw->Zp.resize(3 * N);
    Solver.Ptr = std::move(Nw);
  }
  Newton &Nw = *Solver.Ptr;
  const bool Evaluate = Reevaluate || !Nw.Evaluated;
  if (Evaluate) {
    const double InvM = 1.0 / NodeMass;
    for (std::size_t I = 0; I < Joined.size(); ++I) {
      const F_Spring &Sp = Joined[I];
      const Eigen::Vector3d D = X[Sp.B].eigen() - X[Sp.A].eigen();
      const double L = D.norm();
      if (!(L > 0)) {
        Nw.K[I] = Sp.K * Eigen::Matrix3d::Identity();
        Nw.C[I].setZero();
        continue;
      }
      const Eigen::Vector3d U = D / L;
      const Eigen::Matrix3d UU = U * U.transpose();
      // A compressed spring's (T / l)(I - u u^T) is negative: left out, it
      // keeps S positive definite (a preconditioner need not be exact).
      const double Tension = std::max(0.0, Sp.K * (L - Sp.RestLength));
      Nw.K[I] = Sp.K * UU + (Tension / L) * (Eigen::Matrix3d::Identity() - UU);
      Nw.C[I] = (Sp.Damping * InvM) * UU;
    }
    Nw.Evaluated = true;
  }
  Nw.Gamma = Gamma;
  // S = I + Gamma L_C + Gamma^2 / m L_K.
  std::fill(Nw.S.valuePtr(), Nw.S.valuePtr() + Nw.S.nonZeros(), 0.0);
  const double G2M = Gamma * Gamma / NodeMass;
  for (int I = 0; I < nodeCount(); ++I) {
    *Nw.Diagonal[6 * I] = 1.0;
    *Nw.Diagonal[6 * I + 3] = 1.0;
    *Nw.Diagonal[6 * I + 5] = 1.0;
  }
  for (std::size_t I = 0; I < Joined.size(); ++I) {
    const Eigen::Matrix3d W = G2M * Nw.K[I] + Gamma * Nw.C[I];
    for (int End : {Joined[I].A, Joined[I].B})
      for (int R = 0, K = 0; R < 3; ++R)
        for (int Q = R; Q < 3; ++Q, ++K)
          *Nw.Diagonal[6 * End + K] += W(R, Q);
    for (int R = 0, K = 0; R < 3; ++R)
      for (int Q = 0; Q < 3; ++Q, ++K)
        *Nw.OffDiagonal[9 * I + K] -= W(R, Q);
  }
  Eigen::ComputationInfo Info;
  if (Nw.Complete) {
    Nw.LLT.factorize(Nw.S);
    Info = Nw.LLT.info();
  } else {
    Nw.IC.factorize(Nw.S);
    Info = Nw.IC.info();
  }
  if (Info != Eigen::Success)
    throw Error(describe() + ": the preconditioner's matrix is not positive "
                             "definite");
  return Evaluate;
}

void ID_FlexibleBody::preconditionerSolve(const double *R, double *Z) const {
  if (!Solver.Ptr)
    throw Error(describe() + ": preconditionerSolve before its Setup");
  const Newton &Nw = *Solver.Ptr;
  const int N = nodeCount();
  // K r_x, K = dF/dx: each spring pulls its ends by K_s (r_xB - r_xA).
  Nw.Kr.setZero();
  for (std::size_t I = 0; I < Joined.size(); ++I) {
    const int A = Joined[I].A, B = Joined[I].B;
    const Eigen::Vector3d F =
        Nw.K[I] * (Eigen::Map<const Eigen::Vector3d>(R + 6 * B) -
                   Eigen::Map<const Eigen::Vector3d>(R + 6 * A));
    Nw.Kr.segment<3>(3 * A) += F;
    Nw.Kr.segment<3>(3 * B) -= F;
  }
  for (int I = 0; I < N; ++I)
    Nw.Rhs.segment<3>(3 * Nw.Pos[I]) =
        Eigen::Map<const Eigen::Vector3d>(R + 6 * I + 3) +
        Nw.Gamma * Nw.Kr.segment<3>(3 * I);
  if (Nw.Complete)
    Nw.Zp = Nw.LLT.solve(Nw.Rhs);
  else
    Nw.Zp = Nw.IC.solve(Nw.Rhs);
  const double GM = Nw.Gamma / NodeMass;
  for (int I = 0; I < N; ++I) {
    const Eigen::Vector3d Zp = Nw.Zp.segment<3>(3 * Nw.Pos[I]);
    Eigen::Map<Eigen::Vector3d>(Z + 6 * I) =
        Eigen::Map<const Eigen::Vector3d>(R + 6 * I) + GM * Zp;
    Eigen::Map<Eigen::Vector3d>(Z + 6 * I + 3) = Zp;
  }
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
