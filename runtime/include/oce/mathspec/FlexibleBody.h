//===- oce/mathspec/FlexibleBody.h - Mass-spring lattices -------*- C++ -*-===//
//
// Thesis §8.1 and appendix C.1: a flexible body is a parametric solid
// position_func(u, v, w), (u, v, w) in [0, 1]^3, sampled at nu x nv x nw
// point masses (F_Point); each hexahedron of the lattice joins every pair of
// its eight points by a Hookean spring (F_Spring: 28 per hexahedron) of
// constant k and rest length the pair's distance in the rest shape, with
// optional damping along the spring. ID_FBody is the thesis's box given by
// two corner points.
//
// A point on a flexible body (ID_Point) is given in lattice coordinates
// (u, v, w) for an ID_FlexibleBody, and as a position in the rest shape for
// an ID_FBody; it moves with the lattice by trilinear interpolation, and a
// force on it is shared among the eight points around it by the same
// weights.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_MATHSPEC_FLEXIBLEBODY_H
#define OCE_MATHSPEC_FLEXIBLEBODY_H

#include "oce/mathspec/Body.h"
#include "oce/mathspec/SpringLanes.h"

#include <functional>
#include <memory>
#include <vector>

namespace oce {

/// A spring of the lattice between points A and B, with its damping
/// coefficient along it.
struct F_Spring {
  int A = 0, B = 0;
  double K = 0, RestLength = 0, Damping = 0;
};

class ID_FlexibleBody : public ID_Body {
public:
  using PositionFunction = std::function<Vector3(double U, double V, double W)>;

  ID_FlexibleBody(double Mass, PositionFunction Position, int Nu, int Nv,
                  int Nw, double K, double Damping = 0.0);

  double mass() const override { return Mass; }
  int nodeCount() const { return static_cast<int>(X.size()); }
  int node(int I, int J, int K) const { return (K * Nv + J) * Nu + I; }
  const Vector3 &nodePosition(int N) const { return X[N]; }
  Vector3 nodeVelocity(int N) const { return P[N] / NodeMass; }
  /// The thesis's springs: 28 for each hexahedron, so a pair of points
  /// that two or four hexahedra share (a face diagonal, an edge) has two or
  /// four.
  const std::vector<F_Spring> &springs() const { return Springs; }
  /// The springs the forces are computed on: those of one pair joined into
  /// one (their constants and damping add; their rest lengths are the
  /// same), which is the same force at about half the cost.
  const std::vector<F_Spring> &joinedSprings() const { return Joined; }
  /// The spring constant of every spring, and the damping coefficient.
  double springConstant() const { return KSpring; }
  double damping() const { return Damping; }

  int stateSize() const override { return 6 * nodeCount(); }
  /// "node 12 (i, j, k) position x", "... momentum z".
  std::string stateName(int I) const override;
  void writeState(double *Y) const override;
  void readState(const double *Y) override;
  void computeExternalForces(double T) override;
  void derivative(double *DY) const override;

  void bind(ID_Point &Pt) const override;
  Vector3 pointPosition(const ID_Point &Pt) const override;
  Vector3 pointVelocity(const ID_Point &Pt) const override;
  Vector3 pointAcceleration(const ID_Point &Pt) const override;
  Eigen::Matrix3d mobility(const ID_Point &A, const ID_Point &B) const override;
  void applyForce(const ID_Point &Pt, const Vector3 &F) override;

  /// The Newton matrix of the lattice: with x' = p / m and p' = F(x, p),
  /// (I - Gamma J) z = r reduces to the 3n x 3n symmetric positive definite
  ///   (I + Gamma L_C + Gamma^2 / m L_K) z_p = r_p + Gamma (dF/dx) r_x,
  ///   z_x = r_x + Gamma / m z_p,
  /// L_K and L_C the springs' stiffness (k u u^T, plus the tension's
  /// (T / l)(I - u u^T) when stretched) and damping (c / m u u^T) assembled
  /// over the lattice, in a fill-reducing order of the points found once.
  /// Factorised by a sparse Cholesky up to 125 points (then Solve is exact
  /// for this J), by an incomplete one (no fill) beyond.
  bool preconditionerSetup(double Gamma, bool Reevaluate) override;
  void preconditionerSolve(const double *R, double *Z) const override;

  double kineticEnergy() const override;
  /// Field and spring energy.
  double potentialEnergy() const override;

  std::string typeName() const override { return "ID_FlexibleBody"; }
  void save(StateArchive &Out) const override;
  void restore(StateArchive &In) override;

  /// The lattice's size in u, v and w.
  int nu() const { return Nu; }
  int nv() const { return Nv; }
  int nw() const { return Nw; }

protected:
  /// The lattice's outer surface as triangles over its nodes.
  void drawShape(Canvas &C) const override;
  /// (u, v, w) of a point given as the user wrote it.
  virtual Vector3 latticeCoordinates(const Vector3 &Local) const {
    return Local;
  }

private:
  double Mass, NodeMass, KSpring, Damping;
  int Nu, Nv, Nw;
  std::vector<Vector3> X, P, F;
  std::vector<F_Spring> Springs, Joined;
  /// The joined springs as arrays, and the nodes' positions, momenta and
  /// spring forces a coordinate at a time, for the force loop.
  SpringLanes Lanes;
  Eigen::MatrixX3d Xs, Ps, Fs;
  /// The preconditioner's matrices (src/), made at its first Setup; a copy
  /// of the body starts without them.
  struct Newton;
  struct NewtonCache {
    std::unique_ptr<Newton> Ptr;
    NewtonCache();
    NewtonCache(const NewtonCache &);
    NewtonCache &operator=(const NewtonCache &);
    ~NewtonCache();
  };
  NewtonCache Solver;
};

/// The thesis's flexible box between two corners (rest shape), with
/// Nx x Ny x Nz points; points on it are given as rest-shape positions.
class ID_FBody : public ID_FlexibleBody {
public:
  ID_FBody(double Mass, const Vector3 &Corner1, const Vector3 &Corner2,
           int Nx = 3, int Ny = 3, int Nz = 3, double K = 100.0,
           double Damping = 0.0);
  std::string typeName() const override { return "ID_FBody"; }

protected:
  Vector3 latticeCoordinates(const Vector3 &Rest) const override;

private:
  Vector3 C1, C2;
};

} // namespace oce

#endif // OCE_MATHSPEC_FLEXIBLEBODY_H
