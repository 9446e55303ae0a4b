//===- oce/mathspec/Body.h - Bodies, points, nails and forces ---*- C++ -*-===//
//
// Layer 3 (thesis §4.1.3, appendix C.1): the equations of motion of the
// bodies an inverse-dynamics system moves. ID_Body is what the engine needs
// from any body, rigid or flexible:
//
//   - its state as part of one vector (integrated by the generic ODE layer)
//     and the derivative of that state under the forces applied to it;
//   - the position, velocity and acceleration of a point on it (an
//     ID_Point), the acceleration with the forces applied so far;
//   - its mobility: how the acceleration of one of its points changes with a
//     force applied at another (3 x 3), which is what makes the constraint
//     force system M F + B = 0 of the thesis (Barzel & Barr 1988);
//   - applying a force at a point.
//
// External forces (thesis: Field_Force, Point_force, Body_torque) are objects
// added to a body with add_force / add_torque.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_MATHSPEC_BODY_H
#define OCE_MATHSPEC_BODY_H

#include "oce/core/Error.h"
#include "oce/core/Object.h"
#include "oce/render/Shape.h"
#include "oce/structuring/Vector3.h"

#include <Eigen/Core>

#include <algorithm>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace oce {

class Canvas;

class ID_Body;

/// A point on a body. For a rigid body, body coordinates relative to its
/// centre of mass; for a flexible body, a position in its rest shape (the
/// point moves with the lattice, by trilinear interpolation).
class ID_Point {
public:
  ID_Point(const Vector3 &Local, ID_Body &Body);

  ID_Body &body() const { return *Body; }
  const Vector3 &local() const { return Local; }
  /// Where the point is now, and how fast it moves (world coordinates).
  Vector3 world() const;
  Vector3 velocity() const;

  /// Filled by the body: lattice nodes and weights (flexible bodies).
  std::vector<std::pair<int, double>> Weights;

private:
  Vector3 Local;
  ID_Body *Body;
};

/// A point fixed in world space (thesis: "nails").
class ID_Nail {
public:
  explicit ID_Nail(const Vector3 &Where) : Where(Where) {}
  const Vector3 &position() const { return Where; }
  void moveTo(const Vector3 &P) { Where = P; }

private:
  Vector3 Where;
};

/// A uniform field of acceleration (gravity): each mass m feels m g.
class Field_Force {
public:
  explicit Field_Force(const Vector3 &Acceleration) : G(Acceleration) {}
  const Vector3 &acceleration() const { return G; }

private:
  Vector3 G;
};

/// A force at a point of a body, constant or a function of time.
class Point_force {
public:
  Point_force(ID_Point &At, const Vector3 &F)
      : At(&At), F([F](double) { return F; }) {}
  Point_force(ID_Point &At, std::function<Vector3(double T)> F)
      : At(&At), F(std::move(F)) {}
  ID_Point &point() const { return *At; }
  Vector3 at(double T) const { return F(T); }

private:
  ID_Point *At;
  std::function<Vector3(double)> F;
};

/// A pure torque on a rigid body, constant or a function of time (named so
/// beside the stdlib's dimensioned oce::Torque quantity).
class Body_torque {
public:
  explicit Body_torque(const Vector3 &T) : F([T](double) { return T; }) {}
  explicit Body_torque(std::function<Vector3(double T)> F) : F(std::move(F)) {}
  Vector3 at(double T) const { return F(T); }

private:
  std::function<Vector3(double)> F;
};

class ID_Body : public OCE_Object {
public:
  explicit ID_Body(std::string Name = "") : OCE_Object(std::move(Name)) {}

  // The thesis's interface.
  void add_force(const Field_Force &F) { Fields.push_back(&F); }
  void add_force(const Point_force &F);
  void add_torque(const Body_torque &T) { Torques.push_back(&T); }

  virtual double mass() const = 0;

  // The engine's protocol.
  virtual int stateSize() const = 0;
  /// What state variable \p I is, for messages ("momentum y").
  virtual std::string stateName(int I) const {
    return "state[" + std::to_string(I) + "]";
  }
  virtual void writeState(double *Y) const = 0;
  virtual void readState(const double *Y) = 0;
  /// Clears the forces and applies the external ones at time T.
  virtual void computeExternalForces(double T) = 0;
  /// The state's derivative under the forces applied so far.
  virtual void derivative(double *DY) const = 0;

  /// Binds a point made on this body (e.g. its lattice weights).
  virtual void bind(ID_Point &P) const = 0;
  virtual Vector3 pointPosition(const ID_Point &P) const = 0;
  virtual Vector3 pointVelocity(const ID_Point &P) const = 0;
  /// The acceleration of P under the forces applied so far.
  virtual Vector3 pointAcceleration(const ID_Point &P) const = 0;
  /// d(acceleration of A) / d(force applied at B).
  virtual Eigen::Matrix3d mobility(const ID_Point &A,
                                   const ID_Point &B) const = 0;
  virtual void applyForce(const ID_Point &P, const Vector3 &F) = 0;

  /// Preconditioning an implicit integrator's Newton systems
  /// (I - Gamma J) z = r on the body's piece of the state, J the Jacobian
  /// of derivative() under the body's own internal forces (a lattice's
  /// springs) in the state last read. Setup prepares the solve for Gamma,
  /// re-evaluating J if Reevaluate (else J may be kept from the last call)
  /// and returns whether it did; Solve writes z ~ (I - Gamma J)^-1 r, sized
  /// stateSize(). The default, for bodies with nothing worth it, is z = r.
  virtual bool preconditionerSetup(double Gamma, bool Reevaluate) {
    (void)Gamma;
    (void)Reevaluate;
    return false;
  }
  virtual void preconditionerSolve(const double *R, double *Z) const {
    std::copy(R, R + stateSize(), Z);
  }

  virtual double kineticEnergy() const = 0;
  /// The potential energy in the body's fields, -m g . x summed.
  virtual double potentialEnergy() const = 0;

  /// Draws the body as it is now (its shape, by drawShape) and its point
  /// forces as arrows (render/Canvas.h; nothing if no canvas is current).
  /// \p T is the frame's time: the body draws its present state.
  void render(double T) override;
  /// How the body looks (the thesis's surface resource).
  const Surface &surface() const { return Look; }
  void setSurface(const Surface &S) { Look = S; }

protected:
  /// Draws the body's own shape on \p C.
  virtual void drawShape(Canvas &C) const = 0;

  std::vector<const Field_Force *> Fields;
  std::vector<const Point_force *> PointForces;
  std::vector<const Body_torque *> Torques;
  Surface Look;
};

} // namespace oce

#endif // OCE_MATHSPEC_BODY_H
