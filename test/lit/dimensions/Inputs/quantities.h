// Quantities in a plain C++ header: ocepp lowers 'dimension:' in the .oce
// only, so a header spells the alias it would write.
#ifndef DIMENSIONS_QUANTITIES_H
#define DIMENSIONS_QUANTITIES_H

#include "scalar.h"

#include <oce/core/Dimension.h>

struct Speed : Scalar {
  using oce_dimension = ::oce::Dimension<0, 1, -1, 0, 0, 0, 0>;
  using Scalar::Scalar;
  Speed(Scalar s) : Scalar(s) {}
};

#endif
