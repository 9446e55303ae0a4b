//===- oce/oce.h - The whole OCE runtime ------------------------*- C++ -*-===//
//
// One include for programs that want everything. Headers are grouped by the
// thesis's refinement layers (chapter 4); see runtime/README.md.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_OCE_H
#define OCE_OCE_H

#include "oce/Version.h"
#include "oce/approaches/ConstraintStatements.h"
#include "oce/approaches/InverseDynamics.h"
#include "oce/core/Dimension.h"
#include "oce/core/Error.h"
#include "oce/core/FrameTimes.h"
#include "oce/core/Object.h"
#include "oce/core/StateArchive.h"
#include "oce/generic/Annealing.h"
#include "oce/generic/Dae.h"
#include "oce/generic/LinearSystem.h"
#include "oce/generic/Ode.h"
#include "oce/generic/Optimize.h"
#include "oce/generic/Roots.h"
#include "oce/mathspec/Body.h"
#include "oce/mathspec/Constraint.h"
#include "oce/mathspec/DeviationValue.h"
#include "oce/mathspec/FlexibleBody.h"
#include "oce/mathspec/RigidBody.h"
#include "oce/mathspec/UserConstraint.h"
#include "oce/numerical/Lapack.h"
#include "oce/numerical/Libraries.h"
#include "oce/partitioning/IndependentSubsystems.h"
#include "oce/partitioning/SequencedSubsystems.h"
#include "oce/partitioning/ThreadPool.h"
#include "oce/sequencing/Behavior.h"
#include "oce/sequencing/Condition.h"
#include "oce/sequencing/EventGraph.h"
#include "oce/sequencing/Subsystems.h"
#include "oce/structuring/AutoDiff.h"
#include "oce/structuring/BandMatrix.h"
#include "oce/structuring/Frame.h"
#include "oce/structuring/GeneralizedFrame.h"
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
