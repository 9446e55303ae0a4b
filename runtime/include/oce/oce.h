//===- oce/oce.h - The whole OCE runtime ------------------------*- C++ -*-===//
//
// One include for programs that want everything. Headers are grouped by the
// thesis's refinement layers (chapter 4); see runtime/README.md.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_OCE_H
#define OCE_OCE_H

#include "oce/Version.h"
#include "oce/core/Dimension.h"
#include "oce/core/Error.h"
#include "oce/core/Object.h"
#include "oce/core/StateArchive.h"
#include "oce/generic/LinearSystem.h"
#include "oce/generic/Ode.h"
#include "oce/numerical/Lapack.h"
#include "oce/numerical/Libraries.h"
#include "oce/structuring/BandMatrix.h"
#include "oce/structuring/Frame.h"
#include "oce/structuring/GenericMatrix.h"
#include "oce/structuring/Matrix.h"
#include "oce/structuring/Path.h"
#include "oce/structuring/Rotation.h"
#include "oce/structuring/SparseMatrix.h"
#include "oce/structuring/SvgPath.h"
#include "oce/structuring/TriangularMatrix.h"
#include "oce/structuring/Vector.h"
#include "oce/structuring/Vector3.h"

#endif // OCE_OCE_H
