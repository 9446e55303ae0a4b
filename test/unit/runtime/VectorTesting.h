//===- VectorTesting.h - Helpers for tests on Vector3 -----------*- C++ -*-===//
#ifndef OCE_TEST_VECTORTESTING_H
#define OCE_TEST_VECTORTESTING_H

#include "oce/structuring/Vector3.h"

namespace oce::testing {

/// |A - B|: how far apart two vectors are.
inline double distance(const Vector3 &A, const Vector3 &B) {
  return (A.eigen() - B.eigen()).norm();
}

} // namespace oce::testing

#endif // OCE_TEST_VECTORTESTING_H
