//===- oce/core/Object.h - OCE_Object, the base of every object -*- C++ -*-===//
//
// Thesis §7.2.6 and appendix C: "The most generic object at the topmost level
// in OCE is OCE_Object, which has virtual functions for rendering, saving and
// reading the state of an object." Bodies, constraints, paths, frames, event
// graphs and solvers all derive from it, so any of them can be drawn at a time
// t and rolled back to a saved state.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_CORE_OBJECT_H
#define OCE_CORE_OBJECT_H

#include "oce/core/StateArchive.h"

#include <string>

namespace oce {

class OCE_Object {
public:
  OCE_Object() = default;
  explicit OCE_Object(std::string Name) : ObjectName(std::move(Name)) {}
  virtual ~OCE_Object() = default;

  OCE_Object(const OCE_Object &) = default;
  OCE_Object &operator=(const OCE_Object &) = default;
  OCE_Object(OCE_Object &&) = default;
  OCE_Object &operator=(OCE_Object &&) = default;

  /// Draws the object as it is at simulated time \p t. An object with no
  /// picture of its own (a solver, say) draws nothing.
  virtual void render(double t);

  /// Appends the object's whole state to \p Out. Every object with state must
  /// say what its state is: this is what event location rolls back.
  virtual void save(StateArchive &Out) const = 0;
  /// Reads back, in the same order, what save() wrote.
  virtual void restore(StateArchive &In) = 0;

  /// The state as a new archive, and back: a convenience over save/restore.
  StateArchive snapshot() const;
  void rollback(const StateArchive &Snapshot);

  /// What kind of object this is, for messages ("ID_Sphere", "EventGraph").
  virtual std::string typeName() const { return "OCE_Object"; }
  /// The name the user gave the object, or "" if none.
  const std::string &name() const { return ObjectName; }
  void setName(std::string Name) { ObjectName = std::move(Name); }
  /// "TypeName 'name'" or "TypeName": how messages refer to this object.
  std::string describe() const;

private:
  std::string ObjectName;
};

} // namespace oce

#endif // OCE_CORE_OBJECT_H
