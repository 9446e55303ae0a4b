//===- oce/approaches/StationRoute.h - Annealing, then smoothing -*- C++
//-*-===//
//
// Layer 2, two techniques in sequence (thesis §3.2, figure 3.2): a smooth
// short route through n stations. Simulated annealing chooses the order
// (a combinatorial problem: the shortest polygon through the stations,
// 2-opt moves), and continuous optimisation, started from that route,
// makes it smooth:
//
//   std::vector<int> order = annealRoute(stations);         // oce::anneal
//   SmoothRoute route(stations, order);                     // oce::minimize
//   system.PointToPath(p, route);                           // a path
//
// The smooth route is a C1 piecewise cubic (Hermite) through the stations
// in that order, one piece per unit of time; its tangents at the stations
// minimise
//
//   J = length + w * integral of |r''(t)|^2 dt
//
// the route's length plus w times the acceleration energy of running it at
// one piece per unit of time (w [T^4/L]: with w alone the minimiser is the
// C2 natural cubic spline through the stations). Both terms are convex in
// the tangents (r' and r'' are affine in them), so each order has one
// minimum, found by L-BFGS from the Catmull-Rom tangents with exact
// derivatives by AD and the integrals by Gauss-Legendre quadrature on each
// piece; the order, the combinatorial part, is annealing's. The order is
// what the two techniques exchange; the route is a GenericPath, what every
// other technique takes.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_APPROACHES_STATIONROUTE_H
#define OCE_APPROACHES_STATIONROUTE_H

#include "oce/generic/Annealing.h"
#include "oce/generic/Optimize.h"
#include "oce/structuring/Path.h"

#include <vector>

namespace oce {

/// The length of the polygon through \p Stations in \p Order (back to the
/// first when \p Closed).
double routeLength(const std::vector<Vector3> &Stations,
                   const std::vector<int> &Order, bool Closed);

struct RouteAnnealing {
  bool Closed = false; ///< a tour back to the start; else an open route
  /// An open route starts at the first station; a closed one is a cycle.
  AnnealingOptions Options;
};

/// The order of the shortest polygon through the stations found by
/// simulated annealing (2-opt moves, the adaptive schedule).
std::vector<int> annealRoute(const std::vector<Vector3> &Stations,
                             const RouteAnnealing &How = {});

struct SmoothRouteOptions {
  bool Closed = false;
  double Bending = 1.0;     ///< w of J = length + w * int |r''|^2 dt
  int QuadraturePoints = 8; ///< Gauss-Legendre points per piece (2..16)
  OptimizationOptions Solver;
};

class SmoothRoute : public GenericPath {
public:
  SmoothRoute(std::vector<Vector3> Stations, std::vector<int> Order,
              const SmoothRouteOptions &Options = {});

  Vector3 position(double T) const override;
  Vector3 derivative(double T, int K) const override;
  std::unique_ptr<GenericPath> clone() const override {
    return std::make_unique<SmoothRoute>(*this);
  }
  std::string typeName() const override { return "SmoothRoute"; }

  /// J at the optimised tangents, and at the Catmull-Rom start.
  double objective() const { return J; }
  double startObjective() const { return J0; }
  /// The route's length and its acceleration energy (int |r''|^2 dt).
  double routeLength() const { return Length; }
  double bending() const { return Bend; }
  const std::vector<int> &order() const { return Order; }
  const OptimizationResult &result() const { return Result; }

private:
  std::vector<Vector3> Knots;    ///< the stations in order (closed: again
                                 ///< the first at the end)
  std::vector<Vector3> Tangents; ///< at the knots
  std::vector<int> Order;
  double J = 0, J0 = 0, Length = 0, Bend = 0;
  OptimizationResult Result;
};

} // namespace oce

#endif // OCE_APPROACHES_STATIONROUTE_H
