//===- BodyRender.cpp - How bodies draw themselves ------------------------===//
//
// Thesis §7.2.6: every object renders itself. A body draws its shape as it is
// in the state last read (the engine reads the state of the frame's time
// before it renders), and its point forces as arrows from their points.
//
//===----------------------------------------------------------------------===//
#include "oce/mathspec/Body.h"
#include "oce/mathspec/FlexibleBody.h"
#include "oce/mathspec/RigidBody.h"
#include "oce/render/Canvas.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>

namespace oce {

namespace {
Eigen::Isometry3d poseOf(const GenericRigidBody &B) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = B.orientation().matrix();
  X.translation() = B.cm().eigen();
  return X;
}

// Part numbers: 0 is the shape, forces follow.
constexpr int ForcePart = 1000;
} // namespace

void ID_Body::render(double T) {
  Canvas *C = Canvas::current();
  if (!C)
    return;
  drawShape(*C);
  for (std::size_t I = 0; I < PointForces.size(); ++I) {
    const Point_force &F = *PointForces[I];
    Eigen::Vector3d From = F.point().world().eigen();
    Eigen::Vector3d To = From + C->forceScale() * F.at(T).eigen();
    C->arrow({this, ForcePart + static_cast<int>(I)}, describe() + " force",
             From, To, 0.01, surfaces::yellow());
  }
}

void ID_RigidBody::drawShape(Canvas &C) const {
  // The uniform box with the body's mass and principal moments:
  // I1 = m (b^2 + c^2) / 12 and so on, solved for the edges.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> Eig(inertia());
  Eigen::Vector3d I = Eig.eigenvalues();
  double S = I.sum();
  Eigen::Vector3d Edge;
  for (int K = 0; K < 3; ++K)
    Edge[K] = std::sqrt(std::max(6.0 * (S - 2.0 * I[K]) / mass(), 1e-6));
  Eigen::Isometry3d Principal = Eigen::Isometry3d::Identity();
  Principal.linear() = Eig.eigenvectors();
  if (Principal.linear().determinant() < 0)
    Principal.linear().col(2) *= -1.0;
  C.box({this, 0}, describe(), poseOf(*this) * Principal, Edge, Look);
}

void ID_Sphere::drawShape(Canvas &C) const {
  C.sphere({this, 0}, describe(), cm().eigen(), Radius, Look);
}

void ID_Box::drawShape(Canvas &C) const {
  C.box({this, 0}, describe(), poseOf(*this), Size.eigen(), Look);
}

void ID_Cylinder::drawShape(Canvas &C) const {
  C.cylinder({this, 0}, describe(), toWorld(end1()).eigen(),
             toWorld(end2()).eigen(), Radius, Look);
}

void ID_FlexibleBody::drawShape(Canvas &C) const {
  // The six outer faces of the lattice, two triangles per cell, wound so
  // their normals point out of the (un-inverted) solid.
  std::vector<Eigen::Vector3d> V(X.size());
  for (std::size_t N = 0; N < X.size(); ++N)
    V[N] = X[N].eigen();
  std::vector<Eigen::Vector3i> Tri;
  auto Quad = [&Tri](int A, int B, int Cc, int D, bool Flip) {
    if (Flip) {
      std::swap(B, D);
    }
    Tri.emplace_back(A, B, Cc);
    Tri.emplace_back(A, Cc, D);
  };
  const int N[3] = {Nu, Nv, Nw};
  // Face of constant axis Ax at index Fixed: walk the other two axes.
  for (int Ax = 0; Ax < 3; ++Ax) {
    int A1 = (Ax + 1) % 3, A2 = (Ax + 2) % 3;
    for (int Side = 0; Side < 2; ++Side) {
      int Fixed = Side ? N[Ax] - 1 : 0;
      for (int I = 0; I + 1 < N[A1]; ++I)
        for (int J = 0; J + 1 < N[A2]; ++J) {
          auto Id = [&](int P, int Q) {
            int Ijk[3];
            Ijk[Ax] = Fixed;
            Ijk[A1] = P;
            Ijk[A2] = Q;
            return node(Ijk[0], Ijk[1], Ijk[2]);
          };
          Quad(Id(I, J), Id(I + 1, J), Id(I + 1, J + 1), Id(I, J + 1),
               Side == 0);
        }
    }
  }
  C.mesh({this, 0}, describe(), std::move(V), std::move(Tri), Look);
}

} // namespace oce
