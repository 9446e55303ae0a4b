//===- Behavior.cpp - The kinds of behavior rules -------------------------===//
//
// Each kind answers the engine's four questions (enter, step, the state at a
// time inside the last step, continue from such a time) in its own way: ODE
// behaviors from the integrator's dense output, scripts by evaluating the
// script, steppers by restoring and re-simulating.
//
//===----------------------------------------------------------------------===//

#include "oce/sequencing/Behavior.h"

#include <algorithm>
#include <cmath>

namespace oce {

//===--- OdeBehavior ------------------------------------------------------===//

OdeBehavior::OdeBehavior(std::string Name, OdeModel M)
    : Behavior(std::move(Name)), Model(std::move(M)) {
  if (Model.Size <= 0 || !Model.Get || !Model.Set || !Model.F)
    throw EventError("ODE behavior '" + name() +
                     "': needs a size and Get, Set and F functions");
  if (Model.AbsoluteTolerances.size() != 0 &&
      (Model.AbsoluteTolerances.size() != Model.Size ||
       !(Model.AbsoluteTolerances.array() > 0).all()))
    throw EventError("ODE behavior '" + name() +
                     "': " + std::to_string(Model.Size) +
                     " positive absolute tolerances, or none");
}

void OdeBehavior::enter(double T) {
  Behavior::enter(T);
  Y.resize(Model.Size);
  Model.Get(Y);
  if (!Ode) {
    Ode = std::make_unique<GenericOde>(Model.Method, Model.Size, 0.0, Model.F,
                                       Model.Tolerance);
    if (Model.AbsoluteTolerances.size() != 0)
      Ode->setTolerances(Model.Tolerance, Model.AbsoluteTolerances);
    Ode->restart(0.0, Y);
  } else {
    Ode->restart(0.0, Y);
  }
  StepBegin = StepEnd = T;
}

double OdeBehavior::step(double TMax) {
  double Local = Ode->step(localTime(TMax), Y);
  StepBegin = StepEnd;
  // The step's end as a global time; the last step of a simulation ends
  // exactly at TMax.
  StepEnd = Local >= localTime(TMax) ? TMax : startTime() + Local;
  Model.Set(Y);
  return StepEnd;
}

void OdeBehavior::setState(double T) {
  if (T >= StepEnd) {
    Model.Set(Y);
    return;
  }
  Model.Set(Ode->value(std::max(localTime(T), Ode->lastStepStart())));
}

void OdeBehavior::truncate(double T) {
  if (T < StepEnd)
    Y = Ode->value(std::max(localTime(T), Ode->lastStepStart()));
  Ode->restart(localTime(T), Y);
  Model.Set(Y);
  StepBegin = StepEnd = T;
}

void OdeBehavior::resume(double T) {
  Model.Get(Y); // the objects as the event's actions left them
  Ode->restart(localTime(T), Y);
  StepBegin = StepEnd = T;
}

OdeStatistics OdeBehavior::statistics() const {
  return Ode ? Ode->statistics() : OdeStatistics();
}

//===--- KinematicBehavior ------------------------------------------------===//

KinematicBehavior::KinematicBehavior(std::string Name, Script S, double H)
    : Behavior(std::move(Name)), Apply(std::move(S)), SampleStep(H) {
  if (!Apply)
    throw EventError("kinematic behavior '" + name() + "': no script");
  if (!(SampleStep > 0) || !std::isfinite(SampleStep))
    throw EventError("kinematic behavior '" + name() +
                     "': the sample step must be positive");
}

void KinematicBehavior::enter(double T) {
  Behavior::enter(T);
  Now = T;
  Apply(clock(T));
}

double KinematicBehavior::step(double TMax) {
  // Steps on a grid of local time, so that frames never move them.
  double K = std::floor(localTime(Now) / SampleStep + 1e-9) + 1.0;
  Now = std::min(startTime() + K * SampleStep, TMax);
  Apply(clock(Now));
  return Now;
}

void KinematicBehavior::setState(double T) { Apply(clock(T)); }

//===--- SteppedBehavior --------------------------------------------------===//

SteppedBehavior::SteppedBehavior(std::string Name, Stepper S, double H,
                                 std::vector<OCE_Object *> Objects)
    : Behavior(std::move(Name)), Advance(std::move(S)), StepSize(H),
      Participants(std::move(Objects)) {
  if (!Advance)
    throw EventError("stepped behavior '" + name() + "': no stepper");
  if (!(StepSize > 0) || !std::isfinite(StepSize))
    throw EventError("stepped behavior '" + name() +
                     "': the step size must be positive");
  for (OCE_Object *O : Participants)
    if (!O)
      throw EventError("stepped behavior '" + name() + "': a null object");
}

void SteppedBehavior::saveAll() {
  Saved.clear();
  for (OCE_Object *O : Participants)
    Saved.push_back(O->snapshot());
}

void SteppedBehavior::restoreAll() {
  for (std::size_t I = 0; I < Participants.size(); ++I)
    Participants[I]->rollback(Saved[I]);
}

void SteppedBehavior::enter(double T) {
  Behavior::enter(T);
  StepBegin = StepEnd = At = T;
}

double SteppedBehavior::step(double TMax) {
  saveAll();
  StepBegin = StepEnd;
  double Dt = std::min(StepSize, TMax - StepBegin);
  Advance(clock(StepBegin), Dt);
  StepEnd = At = Dt >= TMax - StepBegin ? TMax : StepBegin + Dt;
  return StepEnd;
}

void SteppedBehavior::setState(double T) {
  if (T == At)
    return;
  // The general mechanism: back to the step's start, then simulate again.
  restoreAll();
  if (T > StepBegin)
    Advance(clock(StepBegin), T - StepBegin);
  At = T;
  ++Resimulations;
}

void SteppedBehavior::truncate(double T) {
  setState(T);
  StepBegin = StepEnd = At = T;
}

void SteppedBehavior::resume(double T) { StepBegin = StepEnd = At = T; }

//===--- InstantBehavior --------------------------------------------------===//

InstantBehavior::InstantBehavior(std::string Name, Action A)
    : Behavior(std::move(Name)), Run(std::move(A)) {
  if (!Run)
    throw EventError("instant behavior '" + name() + "': no action");
}

void InstantBehavior::enter(double T) {
  Behavior::enter(T);
  Run(clock(T));
}

double InstantBehavior::step(double) {
  throw EventError("instant behavior '" + name() +
                   "' takes no time and cannot step");
}

} // namespace oce
