//===- Object.cpp - OCE_Object, the base of every object ------------------===//

#include "oce/core/Object.h"
#include "oce/core/Error.h"

namespace oce {

void OCE_Object::render(double) {}

StateArchive OCE_Object::snapshot() const {
  StateArchive A;
  save(A);
  return A;
}

void OCE_Object::rollback(const StateArchive &Snapshot) {
  StateArchive A = Snapshot;
  A.rewind();
  restore(A);
  // A restore that leaves values unread does not match its save.
  if (!A.atEnd())
    throw StateError(describe() +
                     ": restore read fewer values than save wrote (" +
                     std::to_string(A.size()) + " saved)");
}

std::string OCE_Object::describe() const {
  if (ObjectName.empty())
    return typeName();
  return typeName() + " '" + ObjectName + "'";
}

} // namespace oce
