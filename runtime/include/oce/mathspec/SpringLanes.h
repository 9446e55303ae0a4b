//===- oce/mathspec/SpringLanes.h - A lattice's springs as arrays -*- C++
//-*-===//
//
// The force loop of a mass-spring lattice, laid out for vector
// instructions. A lattice's springs join node n to node n + o for a few
// offsets o (13 on a lattice of hexahedra), and for each offset at most one
// spring starts at each node: so the springs of one offset are a lane of
// arrays over consecutive nodes (constant, rest length, damping; zero where
// no spring is), and the forces of a lane are elementwise operations on
// contiguous positions (x[n + o] - x[n]), with no gather and no scatter.
// A lane costs a few more elements than it has springs (the gaps at the
// lattice's faces) and runs several times faster than a loop over a list
// of springs indexing their ends.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_MATHSPEC_SPRINGLANES_H
#define OCE_MATHSPEC_SPRINGLANES_H

#include <Eigen/Core>

#include <vector>

namespace oce {

struct F_Spring;

class SpringLanes {
public:
  /// The lanes of Springs; each pair of nodes at most once (joined
  /// springs).
  void build(const std::vector<F_Spring> &Springs);

  /// Adds the springs' forces to F for the positions X and momenta P, each
  /// n x 3 (a coordinate's values contiguous, a row per node); InvMass =
  /// 1 / a node's mass (the damping acts on the relative velocity; P is
  /// read only by damped lanes). Coincident ends pull nowhere.
  void addForces(const Eigen::MatrixX3d &X, const Eigen::MatrixX3d &P,
                 double InvMass, Eigen::MatrixX3d &F) const;

  /// The elements of all lanes (springs plus gaps).
  int elementCount() const;
  int laneCount() const { return static_cast<int>(Lanes.size()); }

private:
  struct Lane {
    int Offset = 0, First = 0; ///< springs n -> n + Offset, n >= First
    Eigen::ArrayXd K, Rest, Damping;
    bool Damped = false;
  };
  std::vector<Lane> Lanes;
  /// Scratch of addForces, as long as the longest lane.
  mutable Eigen::ArrayXd DX, DY, DZ;
};

} // namespace oce

#endif // OCE_MATHSPEC_SPRINGLANES_H
