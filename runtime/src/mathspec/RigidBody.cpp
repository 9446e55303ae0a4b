//===- RigidBody.cpp - Newton-Euler equations of a rigid body -------------===//

#include "oce/mathspec/RigidBody.h"

#include <cmath>

namespace oce {

namespace {
Eigen::Matrix3d cross(const Vector3 &R) {
  Eigen::Matrix3d C;
  C << 0, -R.z(), R.y(), R.z(), 0, -R.x(), -R.y(), R.x(), 0;
  return C;
}
} // namespace

GenericRigidBody::GenericRigidBody(double Mass, const Eigen::Matrix3d &I)
    : M(Mass), IBody(I), Q(Eigen::Quaterniond::Identity()) {
  if (!(Mass > 0) || !std::isfinite(Mass))
    throw Error("rigid body: the mass must be positive, not " +
                std::to_string(Mass));
  Eigen::LLT<Eigen::Matrix3d> Chol(I);
  if ((I - I.transpose()).norm() > 1e-12 * I.norm() ||
      Chol.info() != Eigen::Success)
    throw Error("rigid body: the inertia tensor must be symmetric positive "
                "definite");
  IBodyInv = I.inverse();
  update();
}

void GenericRigidBody::update() {
  R = Q.toRotationMatrix();
  IInvWorld = R * IBodyInv * R.transpose();
  W = Vector3(IInvWorld * L.eigen());
}

void GenericRigidBody::set_orientation(const Rotation &O) {
  Q = O.quaternion();
  update();
}

void GenericRigidBody::set_omega(const Vector3 &Omega) {
  L = Vector3(worldInertia() * Omega.eigen());
  update();
}

void GenericRigidBody::set_angular_momentum(const Vector3 &Momentum) {
  L = Momentum;
  update();
}

ID_RigidBody::ID_RigidBody(double Mass, const Eigen::Matrix3d &I,
                           const Vector3 &Position, std::string Name)
    : ID_Body(std::move(Name)), GenericRigidBody(Mass, I) {
  X = Position;
}

void ID_RigidBody::writeState(double *Y) const {
  for (int K = 0; K < 3; ++K) {
    Y[K] = X[K];
    Y[7 + K] = P[K];
    Y[10 + K] = L[K];
  }
  Y[3] = Q.w();
  Y[4] = Q.x();
  Y[5] = Q.y();
  Y[6] = Q.z();
}

std::string ID_RigidBody::stateName(int I) const {
  static const char *const Names[13] = {
      "position x",        "position y",         "position z",
      "orientation w",     "orientation x",      "orientation y",
      "orientation z",     "momentum x",         "momentum y",
      "momentum z",        "angular momentum x", "angular momentum y",
      "angular momentum z"};
  return I >= 0 && I < 13 ? Names[I] : ID_Body::stateName(I);
}

void ID_RigidBody::readState(const double *Y) {
  X = Vector3(Y[0], Y[1], Y[2]);
  // The integrated quaternion drifts off unit length: use its direction.
  Q = Eigen::Quaterniond(Y[3], Y[4], Y[5], Y[6]);
  double N = Q.norm();
  if (!(N > 0) || !std::isfinite(N))
    throw Error(describe() + ": the orientation quaternion is " +
                (std::isfinite(N) ? "zero" : "not finite"));
  Q.coeffs() /= N;
  P = Vector3(Y[7], Y[8], Y[9]);
  L = Vector3(Y[10], Y[11], Y[12]);
  update();
}

void ID_RigidBody::computeExternalForces(double Time) {
  F = Vector3();
  T = Vector3();
  for (const Field_Force *G : Fields)
    F += M * G->acceleration();
  for (const Point_force *PF : PointForces)
    applyForce(PF->point(), PF->at(Time));
  for (const Body_torque *Tq : Torques)
    T += Tq->at(Time);
}

void ID_RigidBody::derivative(double *DY) const {
  Vector3 V = P / M;
  // q' = 1/2 (0, w) q, with q as stored (unit after readState).
  Eigen::Quaterniond WQ(0, W.x(), W.y(), W.z());
  Eigen::Quaterniond DQ = WQ * Q;
  for (int K = 0; K < 3; ++K) {
    DY[K] = V[K];
    DY[7 + K] = F[K];
    DY[10 + K] = T[K];
  }
  DY[3] = 0.5 * DQ.w();
  DY[4] = 0.5 * DQ.x();
  DY[5] = 0.5 * DQ.y();
  DY[6] = 0.5 * DQ.z();
}

Vector3 ID_RigidBody::pointAcceleration(const ID_Point &Pt) const {
  Vector3 Rw(R * Pt.local().eigen());
  Vector3 A = F / M;
  // I w' = T - w x L (Euler's equations in world axes).
  Vector3 Alpha(IInvWorld * (T - (W ^ L)).eigen());
  return A + (Alpha ^ Rw) + (W ^ (W ^ Rw));
}

Eigen::Matrix3d ID_RigidBody::mobility(const ID_Point &A,
                                       const ID_Point &B) const {
  Vector3 RA(R * A.local().eigen()), RB(R * B.local().eigen());
  return Eigen::Matrix3d::Identity() / M - cross(RA) * IInvWorld * cross(RB);
}

void ID_RigidBody::applyForce(const ID_Point &Pt, const Vector3 &Force) {
  F += Force;
  T += Vector3(R * Pt.local().eigen()) ^ Force;
}

double ID_RigidBody::kineticEnergy() const {
  return 0.5 * dot(P, P) / M + 0.5 * dot(W, L);
}

double ID_RigidBody::potentialEnergy() const {
  double U = 0;
  for (const Field_Force *G : Fields)
    U -= M * dot(G->acceleration(), X);
  return U;
}

void ID_RigidBody::save(StateArchive &Out) const {
  std::vector<double> Y(13);
  writeState(Y.data());
  Out.write(Y);
}

void ID_RigidBody::restore(StateArchive &In) {
  std::vector<double> Y(13);
  In.readReals(Y.data(), Y.size());
  readState(Y.data());
}

namespace {
Eigen::Matrix3d diagonal(double A, double B, double C) {
  return Eigen::Vector3d(A, B, C).asDiagonal();
}
} // namespace

ID_Sphere::ID_Sphere(double Mass, double R, const Vector3 &Centre)
    : ID_RigidBody(
          Mass,
          diagonal(0.4 * Mass * R * R, 0.4 * Mass * R * R, 0.4 * Mass * R * R),
          Centre, "sphere"),
      Radius(R) {
  if (!(R > 0))
    throw Error("ID_Sphere: the radius must be positive");
}

namespace {
double distance(const Vector3 &A, const Vector3 &B) { return magnitude(B - A); }
double cylinderTransverse(double M, double R, double H) {
  return M * (3 * R * R + H * H) / 12;
}
} // namespace

ID_Cylinder::ID_Cylinder(double Mass, double R, const Vector3 &P1,
                         const Vector3 &P2)
    : ID_RigidBody(Mass,
                   diagonal(cylinderTransverse(Mass, R, distance(P1, P2)),
                            cylinderTransverse(Mass, R, distance(P1, P2)),
                            0.5 * Mass * R * R),
                   0.5 * (P1 + P2), "cylinder"),
      Radius(R), Length(distance(P1, P2)) {
  if (!(R > 0) || !(Length > 0))
    throw Error("ID_Cylinder: needs a positive radius and two distinct ends");
  // Body z along P1 -> P2.
  set_orientation(Rotation::fromQuaternion(Eigen::Quaterniond::FromTwoVectors(
      Eigen::Vector3d::UnitZ(), (P2 - P1).eigen())));
}

ID_Box::ID_Box(double Mass, const Vector3 &S, const Vector3 &Centre,
               const Rotation &Orientation)
    : ID_RigidBody(Mass,
                   diagonal(Mass * (S.y() * S.y() + S.z() * S.z()) / 12,
                            Mass * (S.x() * S.x() + S.z() * S.z()) / 12,
                            Mass * (S.x() * S.x() + S.y() * S.y()) / 12),
                   Centre, "box"),
      Size(S) {
  if (!(S.x() > 0 && S.y() > 0 && S.z() > 0))
    throw Error("ID_Box: the edge lengths must be positive");
  set_orientation(Orientation);
}

} // namespace oce
