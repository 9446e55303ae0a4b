//===- oce/sequencing/Behavior.h - Behavior rules B_i -----------*- C++ -*-===//
//
// Thesis §6.3 and §6.6.1: a behavior rule simulates the system of objects
// forward from the state it finds. The engine drives every kind through one
// protocol: enter at a time (local time 0), take a natural step, put the
// objects in the state of any time inside the last step (to look for events
// there and to sample frames), and continue from such a time after an event
// elsewhere. The kinds:
//
//   OdeBehavior        y' = f(t, y) through GenericOde; the state inside a
//                      step comes from the integrator's dense output (the
//                      thesis's "interpolation" mechanism: no re-integration)
//   KinematicBehavior  the objects as a function of local time (a script)
//   SteppedBehavior    any user stepper; the state inside a step is found by
//                      restoring the objects saved at the step's start and
//                      re-simulating (the thesis's general mechanism)
//   InstantBehavior    zero time: an action (a momentum transfer), then on
//   EventGraph         a whole graph as one behavior (EventGraph.h)
//
//===----------------------------------------------------------------------===//
#ifndef OCE_SEQUENCING_BEHAVIOR_H
#define OCE_SEQUENCING_BEHAVIOR_H

#include "oce/core/Error.h"
#include "oce/core/Object.h"
#include "oce/generic/Ode.h"
#include "oce/sequencing/Condition.h"

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace oce {

/// A simulation that cannot go on: a Zeno accumulation with nowhere to go,
/// an unbounded zero-time cycle, an instant unit with no way out, a graph
/// that does not check, a behavior set up wrongly, a condition that is NaN.
class EventError : public Error {
public:
  using Error::Error;
};

class Behavior {
public:
  enum class Kind { Continuous, Kinematic, Stepped, Instant, Graph };

  explicit Behavior(std::string Name) : Name(std::move(Name)) {}
  virtual ~Behavior() = default;
  Behavior(const Behavior &) = delete;
  Behavior &operator=(const Behavior &) = delete;

  const std::string &name() const { return Name; }
  virtual Kind kind() const = 0;
  bool instant() const { return kind() == Kind::Instant; }

  // The engine's protocol. Times are global; a behavior converts to its
  // local time with localTime().

  /// Starts at global time T from the state the objects are in.
  virtual void enter(double T) { Start = T; }
  /// One natural step, ending no later than TMax; returns where it ended,
  /// with the objects in the state of that time.
  virtual double step(double TMax) = 0;
  /// Puts the objects in the state of time T inside the last step.
  virtual void setState(double T) = 0;
  /// Continues from time T inside the last step (another subsystem's event
  /// cut the step short): the objects are in the state of T.
  virtual void truncate(double T) = 0;
  /// The objects were changed from outside at the current time (an event's
  /// action); continue from what they hold now.
  virtual void resume(double T) { truncate(T); }
  /// A behavior that ends by itself (a nested graph reaching its stop).
  virtual bool completed() const { return false; }

  double startTime() const { return Start; }
  double localTime(double T) const { return T - Start; }
  Clock clock(double T) const { return {T, T - Start}; }

private:
  std::string Name;
  double Start = 0.0;
};

/// What an ODE behavior integrates: the system's objects seen as a state
/// vector y, with y' = f(local t, y).
struct OdeModel {
  int Size = 0;
  /// Objects -> y (y is sized Size).
  std::function<void(Eigen::VectorXd &Y)> Get;
  /// y -> objects.
  std::function<void(const Eigen::VectorXd &Y)> Set;
  /// y' = f(local t, y).
  std::function<void(double T, const Eigen::VectorXd &Y, Eigen::VectorXd &DyDt)>
      F;
  /// The relative tolerance, and the absolute one of every component...
  double Tolerance = 1e-10;
  /// ...unless these are given: one absolute tolerance per component (as
  /// CVODE's vector tolerances; empty: Tolerance for all).
  Eigen::VectorXd AbsoluteTolerances;
  OdeMethod Method = OdeMethod::Adams;
};

class OdeBehavior : public Behavior {
public:
  OdeBehavior(std::string Name, OdeModel Model);
  Kind kind() const override { return Kind::Continuous; }
  void enter(double T) override;
  double step(double TMax) override;
  void setState(double T) override;
  void truncate(double T) override;
  void resume(double T) override;

  const OdeModel &model() const { return Model; }
  /// The integrator's statistics summed over every entry.
  OdeStatistics statistics() const;

private:
  OdeModel Model;
  std::unique_ptr<GenericOde> Ode;
  Eigen::VectorXd Y;
  double StepBegin = 0.0, StepEnd = 0.0;
  OdeStatistics Earlier;
};

/// The objects as a function of time: Apply(clock) puts them where the
/// script says. Events inside a step are located by calling Apply at the
/// candidate times; a step is SampleStep long (default 1/100 s).
class KinematicBehavior : public Behavior {
public:
  using Script = std::function<void(const Clock &)>;
  KinematicBehavior(std::string Name, Script Apply, double SampleStep = 1e-2);
  Kind kind() const override { return Kind::Kinematic; }
  void enter(double T) override;
  double step(double TMax) override;
  void setState(double T) override;
  void truncate(double T) override { setState(T); }
  /// The script owns the state: an outside change lasts until its next
  /// evaluation.
  void resume(double T) override { Now = T; }

private:
  Script Apply;
  double SampleStep;
  double Now = 0.0;
};

/// Any stepper: Advance(clock at the step's start, dt) moves the objects
/// from the state of that time by dt. The participating objects are saved at
/// each step's start; a state inside the step is found by restoring them and
/// re-simulating the shorter step (thesis §6.6.1, the general mechanism).
class SteppedBehavior : public Behavior {
public:
  using Stepper = std::function<void(const Clock &From, double Dt)>;
  SteppedBehavior(std::string Name, Stepper Advance, double StepSize,
                  std::vector<OCE_Object *> Participants);
  Kind kind() const override { return Kind::Stepped; }
  void enter(double T) override;
  double step(double TMax) override;
  void setState(double T) override;
  void truncate(double T) override;
  void resume(double T) override;
  /// Re-simulations done to locate events and sample frames.
  long resimulations() const { return Resimulations; }

private:
  void saveAll();
  void restoreAll();

  Stepper Advance;
  double StepSize;
  std::vector<OCE_Object *> Participants;
  std::vector<StateArchive> Saved;
  double StepBegin = 0.0, StepEnd = 0.0, At = 0.0;
  long Resimulations = 0;
};

/// Zero time (thesis fig. 6.3): runs Action once when entered; the engine
/// then leaves it at the same instant.
class InstantBehavior : public Behavior {
public:
  using Action = std::function<void(const Clock &)>;
  InstantBehavior(std::string Name, Action Run);
  Kind kind() const override { return Kind::Instant; }
  void enter(double T) override;
  double step(double) override;
  void setState(double) override {}
  void truncate(double) override {}

private:
  Action Run;
};

} // namespace oce

#endif // OCE_SEQUENCING_BEHAVIOR_H
