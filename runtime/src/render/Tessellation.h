//===- Tessellation.h - Shapes as triangles, for the glTF back end --------===//
//
// Unit primitives (scaled, turned and moved by their node) and tubes along
// polylines. POV-Ray has its own primitives and does not need these.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_RENDER_TESSELLATION_H
#define OCE_RENDER_TESSELLATION_H

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace oce {
namespace tessellation {

struct TriangleMesh {
  std::vector<float> Positions; ///< x y z per vertex
  std::vector<float> Normals;   ///< one per vertex, or empty
  std::vector<std::uint32_t> Indices;

  std::size_t vertexCount() const { return Positions.size() / 3; }
  void vertex(const Eigen::Vector3d &P, const Eigen::Vector3d &N);
};

/// Radius 1 about the origin.
TriangleMesh unitSphere(int Segments);
/// Edges 1, centred on the origin.
TriangleMesh unitBox();
/// Radius 1, along z from -1/2 to 1/2, with caps.
TriangleMesh unitCylinder(int Segments);
/// Along z from 0 to 1: a shaft of radius 1 to 0.75, a cone of radius 2.5.
TriangleMesh unitArrow(int Segments);
/// A tube of radius \p Radius through \p Points (no normals: the points
/// may move, and the viewer shades flat). Its topology depends only on the
/// number of points.
TriangleMesh tube(const std::vector<Eigen::Vector3d> &Points, double Radius,
                  int Segments);

} // namespace tessellation
} // namespace oce

#endif // OCE_RENDER_TESSELLATION_H
