//===- InverseDynamics.cpp - Constraint forces and the bodies' motion -----===//
//
// One evaluation of the equations of motion: read every body's state, apply
// the external forces, ask every constraint for its deviation terms, build
// and solve the sparse system for the constraint forces, apply them, and
// return the state's derivative to the ODE layer.
//
//===----------------------------------------------------------------------===//

#include "oce/approaches/InverseDynamics.h"

#include "oce/core/FrameTimes.h"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseQR>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <set>
#include <sstream>
#include <unordered_map>

namespace oce {

struct InverseDynamics::Solver {
  /// Each constraint's first row in A. The constraints are numbered in a
  /// fill-reducing order (AMD on the graph of constraints sharing a body),
  /// found once, so that A is assembled already permuted and the LDL^T
  /// factorises it in place, without copying or permuting it at each call.
  std::vector<int> RowOf;
  int Rows = 0;
  /// Each constraint's number, for lambda().
  std::unordered_map<const ID_Constraint *, int> Number;
  std::vector<ConstraintTerms> Terms;
  std::vector<Eigen::VectorXd> Pos, Vel, Acc;
  std::vector<bool> ThreeRows; ///< rows() == 3: the fixed-size path
  /// Per constraint and point, s if J's block is s I (0: a general block).
  std::vector<std::vector<double>> Identity;
  /// For each body, the (constraint, point slot) pairs on it.
  std::vector<std::vector<std::pair<int, int>>> Touching;
  std::vector<Eigen::Triplet<double>> Triplets;
  /// A block J_c1,p1 K J_c2,p2^T of A and where its entries live in A's
  /// upper triangle (null: below the diagonal, given by the mirror block).
  struct Block {
    int Body, C1, P1, C2, P2;
    bool Fixed;   ///< both constraints of 3 rows
    double Scale; ///< s1 s2 if both J blocks are s I: the block is s1 s2 K
    std::vector<double *> Slots; ///< row by row
  };
  std::vector<Block> Blocks;
  Eigen::MatrixXd JK, Blk; ///< scratch, reused
  Eigen::VectorXd Ja;      ///< scratch, reused
  /// The upper triangle of A.
  Eigen::SparseMatrix<double> A;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Upper,
                        Eigen::NaturalOrdering<int>>
      LDLT;
  bool Analyzed = false;
  Eigen::VectorXd B, Lambda;
  std::set<std::string> Warned;
  long Evaluations = 0, LeastSquares = 0;
  Eigen::VectorXd State;   ///< the integrator's state
  Eigen::VectorXd Written; ///< the bodies' own view of it at the last frame
};

InverseDynamics::InverseDynamics() : OCE_Object("system") {}
InverseDynamics::~InverseDynamics() = default;

void InverseDynamics::add_body(ID_Body &B) {
  if (!Added.insert(&B).second)
    throw Error("InverseDynamics: " + B.describe() + " added twice");
  Bodies.push_back(&B);
  Started = false;
}

void InverseDynamics::add_constraint(ID_Constraint &C) {
  Constraints.push_back(&C);
  Started = false;
}

ID_Constraint &
InverseDynamics::add_constraint(std::unique_ptr<ID_Constraint> C) {
  if (!C)
    throw Error("InverseDynamics: a null constraint");
  Owned.push_back(std::move(C));
  add_constraint(*Owned.back());
  return *Owned.back();
}

PointToNail &InverseDynamics::PointToNail(const ID_Nail &N, ID_Point &P) {
  return static_cast<oce::PointToNail &>(
      add_constraint(std::make_unique<oce::PointToNail>(N, P)));
}

PointToPoint &InverseDynamics::PointToPoint(ID_Point &P1, ID_Point &P2) {
  return static_cast<oce::PointToPoint &>(
      add_constraint(std::make_unique<oce::PointToPoint>(P1, P2)));
}

PointToPath &InverseDynamics::PointToPath(ID_Point &P,
                                          const GenericPath &Path) {
  return static_cast<oce::PointToPath &>(
      add_constraint(std::make_unique<oce::PointToPath>(P, Path)));
}

void InverseDynamics::setTimeConstant(double Tau) {
  if (!(Tau > 0) || !std::isfinite(Tau))
    throw Error("InverseDynamics: the time constant must be positive");
  DefaultTau = Tau;
}

void InverseDynamics::setIntegrator(OdeMethod M, double Tol, int Order) {
  if (!(Tol > 0))
    throw Error("InverseDynamics: the tolerance must be positive");
  if (Order < 0)
    throw Error("InverseDynamics: the order must not be negative");
  Method = M;
  Tolerance = Tol;
  MaxOrder = Order;
  Ode.reset();
}

void InverseDynamics::setPreconditioning(bool On) {
  Preconditioning = On;
  Ode.reset();
}

void InverseDynamics::setKrylov(int Dimension, double Factor) {
  if (Dimension < 0 || !(Factor >= 0) || !std::isfinite(Factor))
    throw Error("InverseDynamics: the Krylov dimension and the linear "
                "tolerance factor must not be negative (0: SUNDIALS')");
  KrylovDimension = Dimension;
  LinearToleranceFactor = Factor;
  Ode.reset();
}

void InverseDynamics::warn(const std::string &Message) {
  Warnings.push_back(Message);
  if (WarningHook)
    WarningHook(Message);
  else
    std::cerr << "oce: warning: " << Message << "\n";
}

void InverseDynamics::prepare() {
  if (Bodies.empty())
    throw Error("InverseDynamics: no bodies");
  Offsets.clear();
  int N = 0;
  std::unordered_map<const ID_Body *, int> Index;
  for (std::size_t I = 0; I < Bodies.size(); ++I) {
    Offsets.push_back(N);
    N += Bodies[I]->stateSize();
    Index[Bodies[I]] = static_cast<int>(I);
  }
  S = std::make_unique<Solver>();
  S->Touching.assign(Bodies.size(), {});
  const int NC = static_cast<int>(Constraints.size());
  S->Terms.resize(NC);
  S->Pos.resize(NC);
  S->Vel.resize(NC);
  S->Acc.resize(NC);
  S->ThreeRows.resize(NC);
  S->Identity.resize(NC);
  S->Number.reserve(NC);
  for (int C = 0; C < NC; ++C) {
    S->Number.emplace(Constraints[C], C);
    const auto &Pts = Constraints[C]->points();
    for (std::size_t P = 0; P < Pts.size(); ++P) {
      auto It = Index.find(&Pts[P]->body());
      if (It == Index.end())
        throw Error("InverseDynamics: constraint '" + Constraints[C]->name() +
                    "' has a point on " + Pts[P]->body().describe() +
                    ", which was not added with add_body");
      S->Touching[It->second].push_back({C, static_cast<int>(P)});
    }
    S->Pos[C].resize(3 * Pts.size());
    S->Vel[C].resize(3 * Pts.size());
    S->Acc[C].resize(3 * Pts.size());
    S->ThreeRows[C] = Constraints[C]->rows() == 3;
    S->Identity[C].assign(Pts.size(), 0.0);
    if (S->ThreeRows[C])
      for (std::size_t P = 0; P < Pts.size(); ++P)
        S->Identity[C][P] =
            Constraints[C]->identityJacobian(static_cast<int>(P));
  }
  // The constraints' order in A: AMD on the graph of constraints that share
  // a body (A's pattern, one node per constraint).
  S->RowOf.assign(NC, 0);
  if (NC > 0) {
    std::vector<Eigen::Triplet<double>> Pattern;
    for (const auto &On : S->Touching)
      for (auto [C1, P1] : On)
        for (auto [C2, P2] : On)
          Pattern.emplace_back(C1, C2, 1.0);
    for (int C = 0; C < NC; ++C)
      Pattern.emplace_back(C, C, 1.0);
    Eigen::SparseMatrix<double> G(NC, NC);
    G.setFromTriplets(Pattern.begin(), Pattern.end());
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> Inverse;
    Eigen::AMDOrdering<int>()(G, Inverse);
    for (int K = 0; K < NC; ++K) {
      const int C = Inverse.size() == NC ? Inverse.indices()[K] : K;
      S->RowOf[C] = S->Rows;
      S->Rows += Constraints[C]->rows();
    }
  }
  S->B.resize(S->Rows);
  S->Lambda.setZero(S->Rows);
  S->A.resize(S->Rows, S->Rows);
  S->State.resize(N);
  for (std::size_t I = 0; I < Bodies.size(); ++I)
    Bodies[I]->writeState(S->State.data() + Offsets[I]);
  Ode.reset();
  Started = true;
}

void InverseDynamics::readState(const Eigen::VectorXd &Y) const {
  for (std::size_t I = 0; I < Bodies.size(); ++I)
    Bodies[I]->readState(Y.data() + Offsets[I]);
}

void InverseDynamics::evaluate(double T, const Eigen::VectorXd &Y,
                               Eigen::VectorXd &DY) {
  readState(Y);
  for (ID_Body *B : Bodies)
    B->computeExternalForces(T);
  Solver &Sv = *S;
  ++Sv.Evaluations;
  for (std::size_t C = 0; C < Constraints.size(); ++C) {
    const ID_Constraint &Con = *Constraints[C];
    const auto &Pts = Con.points();
    Eigen::VectorXd &Pos = Sv.Pos[C], &Vel = Sv.Vel[C], &Acc = Sv.Acc[C];
    for (std::size_t P = 0; P < Pts.size(); ++P) {
      const ID_Body &Body = Pts[P]->body();
      Pos.segment<3>(3 * P) = Body.pointPosition(*Pts[P]).eigen();
      Vel.segment<3>(3 * P) = Body.pointVelocity(*Pts[P]).eigen();
      Acc.segment<3>(3 * P) = Body.pointAcceleration(*Pts[P]).eigen();
    }
    ConstraintTerms &Tm = Sv.Terms[C];
    Con.evaluate(T, Pos, Vel, Tm);
    if (Tm.D.size() != Con.rows() || Tm.J.rows() != Con.rows() ||
        Tm.J.cols() != Pos.size() || Tm.DDot.size() != Con.rows() ||
        Tm.Curvature.size() != Con.rows())
      throw Error("constraint '" + Con.name() +
                  "': its deviation terms have the wrong sizes");
    const double Tau = Con.tau() > 0 ? Con.tau() : DefaultTau;
    const double A1 = 2.0 / Tau, A0 = 1.0 / (Tau * Tau);
    if (Sv.ThreeRows[C]) {
      // The built-ins' case, in fixed-size arithmetic: B = -(J a + ...).
      Eigen::Vector3d Ja = Eigen::Vector3d::Zero();
      for (std::size_t P = 0; P < Pts.size(); ++P)
        if (const double Sc = Sv.Identity[C][P])
          Ja += Sc * Acc.segment<3>(3 * P);
        else
          Ja.noalias() += Tm.J.block<3, 3>(0, 3 * P) * Acc.segment<3>(3 * P);
      Sv.B.segment<3>(Sv.RowOf[C]) =
          -(Ja + Tm.Curvature.head<3>() + A1 * Tm.DDot.head<3>() +
            A0 * Tm.D.head<3>());
    } else {
      Sv.Ja.noalias() = Tm.J * Acc;
      Sv.B.segment(Sv.RowOf[C], Con.rows()) =
          -(Sv.Ja + Tm.Curvature + A1 * Tm.DDot + A0 * Tm.D);
    }
  }
  if (Sv.Rows > 0) {
    // A = sum over bodies of J K J^T for point pairs on the same body. The
    // pattern never changes: it is built once (the upper triangle, in the
    // constraints' fill-reducing order), and each evaluation adds the blocks
    // straight into the matrix's values.
    if (!Sv.Analyzed) {
      for (std::size_t Bi = 0; Bi < Bodies.size(); ++Bi)
        for (auto [C1, P1] : Sv.Touching[Bi])
          for (auto [C2, P2] : Sv.Touching[Bi]) {
            Solver::Block Bk{static_cast<int>(Bi),
                             C1,
                             P1,
                             C2,
                             P2,
                             Sv.ThreeRows[C1] && Sv.ThreeRows[C2],
                             Sv.ThreeRows[C1] && Sv.ThreeRows[C2]
                                 ? Sv.Identity[C1][P1] * Sv.Identity[C2][P2]
                                 : 0.0,
                             {}};
            bool Any = false;
            for (int R = 0; R < Constraints[C1]->rows(); ++R)
              for (int Q = 0; Q < Constraints[C2]->rows(); ++Q)
                if (Sv.RowOf[C1] + R <= Sv.RowOf[C2] + Q) {
                  Sv.Triplets.emplace_back(Sv.RowOf[C1] + R, Sv.RowOf[C2] + Q,
                                           1.0);
                  Any = true;
                }
            if (Any)
              Sv.Blocks.push_back(Bk);
          }
      Sv.A.setFromTriplets(Sv.Triplets.begin(), Sv.Triplets.end());
      Sv.A.makeCompressed();
      for (Solver::Block &Bk : Sv.Blocks)
        for (int R = 0; R < Constraints[Bk.C1]->rows(); ++R)
          for (int Q = 0; Q < Constraints[Bk.C2]->rows(); ++Q) {
            const int Row = Sv.RowOf[Bk.C1] + R, Col = Sv.RowOf[Bk.C2] + Q;
            Bk.Slots.push_back(Row <= Col ? &Sv.A.coeffRef(Row, Col) : nullptr);
          }
      Sv.LDLT.analyzePattern(Sv.A);
      Sv.Analyzed = true;
    }
    std::fill(Sv.A.valuePtr(), Sv.A.valuePtr() + Sv.A.nonZeros(), 0.0);
    for (const Solver::Block &Bk : Sv.Blocks) {
      const ID_Point &A1 = *Constraints[Bk.C1]->points()[Bk.P1];
      const ID_Point &A2 = *Constraints[Bk.C2]->points()[Bk.P2];
      const Eigen::Matrix3d K = Bodies[Bk.Body]->mobility(A1, A2);
      if (Bk.Fixed) {
        Eigen::Matrix3d Blk;
        if (Bk.Scale != 0)
          Blk = Bk.Scale * K;
        else
          Blk.noalias() =
              Sv.Terms[Bk.C1].J.block<3, 3>(0, 3 * Bk.P1) * K *
              Sv.Terms[Bk.C2].J.block<3, 3>(0, 3 * Bk.P2).transpose();
        for (int R = 0, K2 = 0; R < 3; ++R)
          for (int Q = 0; Q < 3; ++Q, ++K2)
            if (double *Slot = Bk.Slots[K2])
              *Slot += Blk(R, Q);
        continue;
      }
      Sv.JK.noalias() = Sv.Terms[Bk.C1].J.middleCols<3>(3 * Bk.P1) * K;
      Sv.Blk.noalias() =
          Sv.JK * Sv.Terms[Bk.C2].J.middleCols<3>(3 * Bk.P2).transpose();
      const double *V = Sv.Blk.data();
      const Eigen::Index Rows = Sv.Blk.rows(), Cols = Sv.Blk.cols();
      std::size_t K2 = 0;
      for (Eigen::Index R = 0; R < Rows; ++R)
        for (Eigen::Index Q = 0; Q < Cols; ++Q, ++K2)
          if (double *Slot = Bk.Slots[K2])
            *Slot += V[R + Q * Rows];
    }
    Sv.LDLT.factorize(Sv.A);
    bool Full = Sv.LDLT.info() == Eigen::Success;
    std::vector<int> Deficient;
    // The ratio of the largest to the smallest pivot: a lower bound of the
    // condition number of A (infinite when the factorisation failed).
    double Condition = std::numeric_limits<double>::infinity();
    if (Full) {
      // A pivot that vanishes beside the largest: dependent rows.
      const Eigen::VectorXd &D = Sv.LDLT.vectorD();
      double Max = D.cwiseAbs().maxCoeff();
      double Min = D.cwiseAbs().minCoeff();
      if (Min > 0)
        Condition = Max / Min;
      Full = Max > 0 && (D.cwiseAbs().array() > 1e-10 * Max).all();
    }
    if (Full) {
      Sv.Lambda = Sv.LDLT.solve(Sv.B);
    } else {
      // Redundant or conflicting constraints: least squares.
      ++Sv.LeastSquares;
      Eigen::SparseQR<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>>
          QR;
      // QR wants the whole of A, not its upper triangle.
      Eigen::SparseMatrix<double> Whole = Sv.A.selfadjointView<Eigen::Upper>();
      Whole.makeCompressed();
      QR.compute(Whole);
      Sv.Lambda = QR.solve(Sv.B);
      const bool Finite = Sv.Lambda.allFinite();
      if (!Finite)
        Sv.Lambda.setZero();
      // The columns QR found dependent name the constraints.
      const auto &Cols = QR.colsPermutation().indices();
      for (Eigen::Index K = QR.rank(); K < Cols.size(); ++K)
        Deficient.push_back(Cols[K]);
      std::sort(Deficient.begin(), Deficient.end());
      std::string Names;
      for (int Row : Deficient)
        for (std::size_t C = 0; C < Constraints.size(); ++C)
          if (Sv.RowOf[C] <= Row &&
              Row < Sv.RowOf[C] + Constraints[C]->rows()) {
            std::string N =
                "'" + Constraints[C]->name() + "' (#" + std::to_string(C) + ")";
            if (Names.find(N) == std::string::npos)
              Names += (Names.empty() ? "" : ", ") + N;
            break;
          }
      if (Sv.Warned.insert(Names + (Finite ? "" : " (zero)")).second) {
        std::ostringstream Estimate;
        Estimate.precision(3);
        Estimate << Condition;
        warn("InverseDynamics: redundant or conflicting constraints " + Names +
             " at t = " + std::to_string(T) +
             " (the system for their forces is singular or ill-conditioned: "
             "condition estimate " +
             Estimate.str() + ")" +
             (Finite ? ": their forces are solved in the least-squares sense"
                     : ": its least-squares solution is not finite, so their "
                       "forces are set to zero; remove the redundant ones"));
      }
    }
    for (std::size_t C = 0; C < Constraints.size(); ++C) {
      const auto &Pts = Constraints[C]->points();
      const Eigen::MatrixXd &J = Sv.Terms[C].J;
      if (Sv.ThreeRows[C]) {
        const Eigen::Vector3d L = Sv.Lambda.segment<3>(Sv.RowOf[C]);
        for (std::size_t P = 0; P < Pts.size(); ++P)
          if (const double Sc = Sv.Identity[C][P])
            Pts[P]->body().applyForce(*Pts[P],
                                      Vector3(Eigen::Vector3d(Sc * L)));
          else
            Pts[P]->body().applyForce(
                *Pts[P], Vector3(Eigen::Vector3d(
                             J.block<3, 3>(0, 3 * P).transpose() * L)));
        continue;
      }
      auto L = Sv.Lambda.segment(Sv.RowOf[C], Constraints[C]->rows());
      for (std::size_t P = 0; P < Pts.size(); ++P) {
        Eigen::Vector3d F = J.middleCols<3>(3 * P).transpose() * L;
        Pts[P]->body().applyForce(*Pts[P], Vector3(F));
      }
    }
  }
  DY.resize(Y.size());
  for (std::size_t I = 0; I < Bodies.size(); ++I)
    Bodies[I]->derivative(DY.data() + Offsets[I]);
  if (!DY.allFinite())
    throwNonFinite(T, Y, DY);
}

void InverseDynamics::throwNonFinite(double T, const Eigen::VectorXd &Y,
                                     const Eigen::VectorXd &DY) const {
  // The first variable that is not finite, in the state or its rate: which
  // body, which variable, and whether the state was already bad.
  for (std::size_t B = 0; B < Bodies.size(); ++B)
    for (int I = 0; I < Bodies[B]->stateSize(); ++I) {
      const Eigen::Index K = Offsets[B] + I;
      const bool InState = !std::isfinite(Y[K]);
      if (!InState && std::isfinite(DY[K]))
        continue;
      const double V = InState ? Y[K] : DY[K];
      throw NonFiniteStateError(
          "InverseDynamics: at t = " + std::to_string(T) + " s, " +
          (InState ? "the state of " : "the rate of change of ") +
          Bodies[B]->describe() + "'s " + Bodies[B]->stateName(I) + " is " +
          (std::isnan(V) ? "NaN" : "infinite") +
          (InState ? ""
                   : " (a force, a torque or a constraint force on it "
                     "is not finite)") +
          "; the simulation is stopped");
    }
  // Every body's variables are finite, so what is not lies outside them (Y
  // and DY longer than the bodies' states): still an error, never a return
  // from this [[noreturn]] function.
  throw NonFiniteStateError(
      "InverseDynamics: at t = " + std::to_string(T) +
      " s, the state vector (" + std::to_string(Y.size()) +
      " variables) or its rate is not finite outside every body's "
      "variables; the simulation is stopped");
}

bool InverseDynamics::setupPreconditioner(
    const Eigen::Ref<const Eigen::VectorXd> &Y, bool JacobianOk, double Gamma) {
  for (std::size_t I = 0; I < Bodies.size(); ++I)
    Bodies[I]->readState(Y.data() + Offsets[I]);
  bool Evaluated = false;
  for (ID_Body *B : Bodies)
    Evaluated = B->preconditionerSetup(Gamma, !JacobianOk) || Evaluated;
  return Evaluated;
}

void InverseDynamics::solvePreconditioner(
    const Eigen::Ref<const Eigen::VectorXd> &R,
    Eigen::Ref<Eigen::VectorXd> Z) const {
  for (std::size_t I = 0; I < Bodies.size(); ++I)
    Bodies[I]->preconditionerSolve(R.data() + Offsets[I],
                                   Z.data() + Offsets[I]);
}

void InverseDynamics::simulate(double T0, double T1, double Dt,
                               FrameFunction Frame) {
  if (!std::isfinite(T0) || !std::isfinite(T1) || T1 < T0 || !(Dt > 0))
    throw Error("InverseDynamics::simulate needs t0 <= t1 and a positive "
                "frame step");
  if (!Started)
    prepare();
  // The bodies as they are now: if the user moved them since the last
  // frame, start from there (else keep the integrator's own state).
  Eigen::VectorXd Current(S->State.size());
  for (std::size_t I = 0; I < Bodies.size(); ++I)
    Bodies[I]->writeState(Current.data() + Offsets[I]);
  // (Written is empty before the first frame: Eigen compares equal sizes
  // only, and asserts on others when assertions are on.)
  if (Current.size() != S->Written.size() || Current != S->Written)
    S->State = Current;
  if (!Ode || T0 != Now) {
    Ode = std::make_unique<GenericOde>(
        Method, static_cast<int>(S->State.size()), T0,
        [this](double T, const Eigen::VectorXd &Y, Eigen::VectorXd &DY) {
          evaluate(T, Y, DY);
        },
        Tolerance);
    if (MaxOrder > 0)
      Ode->setMaxOrder(MaxOrder);
    Ode->setKrylovDimension(KrylovDimension);
    Ode->setLinearToleranceFactor(LinearToleranceFactor);
    if (Method == OdeMethod::BDFKrylov && Preconditioning) {
      OdePreconditioner Pre;
      Pre.Setup = [this](double, const Eigen::Ref<const Eigen::VectorXd> &Y,
                         bool JacobianOk, double Gamma) {
        return setupPreconditioner(Y, JacobianOk, Gamma);
      };
      Pre.Solve = [this](double, const Eigen::Ref<const Eigen::VectorXd> &,
                         const Eigen::Ref<const Eigen::VectorXd> &R,
                         Eigen::Ref<Eigen::VectorXd> Z,
                         double) { solvePreconditioner(R, Z); };
      Ode->setPreconditioner(std::move(Pre));
    }
    Now = T0;
  }
  const FrameTimes Frames(T0, T1, Dt);
  for (long K = 0; K <= Frames.last(); ++K) {
    double T = Frames[K];
    if (T > Now)
      Ode->solveTo(T, S->State);
    Now = T;
    // Leave the bodies in the state of this frame.
    readState(S->State);
    S->Written.resize(S->State.size());
    for (std::size_t I = 0; I < Bodies.size(); ++I)
      Bodies[I]->writeState(S->Written.data() + Offsets[I]);
    if (Frame)
      Frame(T);
    else
      render(T);
  }
}

void InverseDynamics::solve(double T0, double T1, double Dt) {
  simulate(T0, T1, Dt, [](double) {});
}

void InverseDynamics::render(double T) {
  for (ID_Body *B : Bodies)
    B->render(T);
  for (const ID_Constraint *C : Constraints)
    C->render(T);
}

Eigen::VectorXd InverseDynamics::deviation(const ID_Constraint &C) const {
  Eigen::VectorXd Pos(3 * C.points().size()), Vel(Pos.size());
  for (std::size_t P = 0; P < C.points().size(); ++P) {
    Pos.segment<3>(3 * P) = C.points()[P]->world().eigen();
    Vel.segment<3>(3 * P) = C.points()[P]->velocity().eigen();
  }
  ConstraintTerms Tm;
  C.evaluate(Now, Pos, Vel, Tm);
  return Tm.D;
}

Eigen::VectorXd InverseDynamics::lambda(const ID_Constraint &C) const {
  if (S) {
    auto It = S->Number.find(&C);
    if (It != S->Number.end())
      return S->Lambda.segment(S->RowOf[It->second], C.rows());
  }
  throw Error("InverseDynamics::lambda: constraint '" + C.name() +
              "' is not in the system (or nothing was solved yet)");
}

double InverseDynamics::energy() const {
  double E = 0;
  for (const ID_Body *B : Bodies)
    E += B->kineticEnergy() + B->potentialEnergy();
  return E;
}

InverseDynamicsStatistics InverseDynamics::statistics() const {
  InverseDynamicsStatistics St;
  if (S) {
    St.Evaluations = S->Evaluations;
    St.LeastSquares = S->LeastSquares;
  }
  if (Ode)
    St.Integrator = Ode->statistics();
  return St;
}

void InverseDynamics::save(StateArchive &Out) const {
  Out.write(Now);
  for (const ID_Body *B : Bodies)
    B->save(Out);
}

void InverseDynamics::restore(StateArchive &In) {
  Now = In.readReal();
  for (ID_Body *B : Bodies)
    B->restore(In);
  Ode.reset(); // the next simulate starts afresh from the restored state
}

} // namespace oce
