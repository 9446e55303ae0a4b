//===- Tessellation.cpp - Shapes as triangles -----------------------------===//
#include "Tessellation.h"

#include <Eigen/Geometry>

#include <cmath>

namespace oce {
namespace tessellation {

namespace {
const double Pi = std::acos(-1.0);

// A ring of \p Segments points of radius \p R about axis z at height Z.
void ring(TriangleMesh &M, double R, double Z, int Segments,
          double NormalZ = 0.0) {
  for (int S = 0; S < Segments; ++S) {
    double A = 2 * Pi * S / Segments;
    Eigen::Vector3d P(R * std::cos(A), R * std::sin(A), Z);
    Eigen::Vector3d N(std::cos(A), std::sin(A), NormalZ);
    M.vertex(P, N.normalized());
  }
}

// Quads between ring A and ring B (same segment count).
void band(TriangleMesh &M, std::uint32_t A, std::uint32_t B, int Segments) {
  for (int S = 0; S < Segments; ++S) {
    std::uint32_t S1 = (S + 1) % Segments;
    M.Indices.insert(M.Indices.end(), {A + S, A + S1, B + S1});
    M.Indices.insert(M.Indices.end(), {A + S, B + S1, B + S});
  }
}

// A flat disc closing a ring at height Z, facing +z (Up) or -z.
void cap(TriangleMesh &M, double R, double Z, int Segments, bool Up) {
  Eigen::Vector3d N(0, 0, Up ? 1 : -1);
  std::uint32_t Centre = static_cast<std::uint32_t>(M.vertexCount());
  M.vertex(Eigen::Vector3d(0, 0, Z), N);
  for (int S = 0; S < Segments; ++S) {
    double A = 2 * Pi * S / Segments;
    M.vertex(Eigen::Vector3d(R * std::cos(A), R * std::sin(A), Z), N);
  }
  for (int S = 0; S < Segments; ++S) {
    std::uint32_t P = Centre + 1 + S, Q = Centre + 1 + (S + 1) % Segments;
    if (Up)
      M.Indices.insert(M.Indices.end(), {Centre, P, Q});
    else
      M.Indices.insert(M.Indices.end(), {Centre, Q, P});
  }
}
} // namespace

void TriangleMesh::vertex(const Eigen::Vector3d &P, const Eigen::Vector3d &N) {
  for (int K = 0; K < 3; ++K) {
    Positions.push_back(static_cast<float>(P[K]));
    Normals.push_back(static_cast<float>(N[K]));
  }
}

TriangleMesh unitSphere(int Segments) {
  TriangleMesh M;
  int Rings = std::max(Segments / 2, 2);
  for (int R = 0; R <= Rings; ++R) {
    double Theta = Pi * R / Rings;
    for (int S = 0; S <= Segments; ++S) {
      double Phi = 2 * Pi * S / Segments;
      Eigen::Vector3d P(std::sin(Theta) * std::cos(Phi),
                        std::sin(Theta) * std::sin(Phi), std::cos(Theta));
      M.vertex(P, P);
    }
  }
  const std::uint32_t W = Segments + 1;
  for (int R = 0; R < Rings; ++R)
    for (int S = 0; S < Segments; ++S) {
      std::uint32_t A = R * W + S, B = A + W;
      M.Indices.insert(M.Indices.end(), {A, B, B + 1});
      M.Indices.insert(M.Indices.end(), {A, B + 1, A + 1});
    }
  return M;
}

TriangleMesh unitBox() {
  TriangleMesh M;
  for (int Axis = 0; Axis < 3; ++Axis)
    for (int Sign = -1; Sign <= 1; Sign += 2) {
      Eigen::Vector3d N = Eigen::Vector3d::Zero();
      N[Axis] = Sign;
      Eigen::Vector3d U = Eigen::Vector3d::Zero(), V = U;
      U[(Axis + 1) % 3] = 1;
      V[(Axis + 2) % 3] = 1;
      if (Sign < 0)
        std::swap(U, V); // keep the winding counter-clockwise from outside
      std::uint32_t Base = static_cast<std::uint32_t>(M.vertexCount());
      for (int C = 0; C < 4; ++C) {
        double A = (C == 1 || C == 2) ? 0.5 : -0.5;
        double B = (C >= 2) ? 0.5 : -0.5;
        M.vertex(0.5 * N + A * U + B * V, N);
      }
      M.Indices.insert(M.Indices.end(),
                       {Base, Base + 1, Base + 2, Base, Base + 2, Base + 3});
    }
  return M;
}

TriangleMesh unitCylinder(int Segments) {
  TriangleMesh M;
  ring(M, 1, -0.5, Segments);
  ring(M, 1, 0.5, Segments);
  band(M, 0, Segments, Segments);
  cap(M, 1, -0.5, Segments, false);
  cap(M, 1, 0.5, Segments, true);
  return M;
}

TriangleMesh unitArrow(int Segments) {
  TriangleMesh M;
  ring(M, 1, 0, Segments);
  ring(M, 1, 0.75, Segments);
  band(M, 0, Segments, Segments);
  cap(M, 1, 0, Segments, false);
  // The head: a cone from a ring of radius 2.5 at 0.75 to the tip at 1.
  std::uint32_t Base = static_cast<std::uint32_t>(M.vertexCount());
  ring(M, 2.5, 0.75, Segments, 2.5 / 0.25);
  std::uint32_t Tip = static_cast<std::uint32_t>(M.vertexCount());
  M.vertex(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, 1));
  for (int S = 0; S < Segments; ++S)
    M.Indices.insert(M.Indices.end(),
                     {Base + S, Base + (S + 1) % Segments, Tip});
  cap(M, 2.5, 0.75, Segments, false);
  return M;
}

TriangleMesh tube(const std::vector<Eigen::Vector3d> &Points, double Radius,
                  int Segments) {
  TriangleMesh M;
  if (Points.size() < 2)
    return M;
  // Frames along the line carried by parallel transport, so the rings do
  // not twist where the line bends.
  Eigen::Vector3d Tangent = (Points[1] - Points[0]).normalized();
  if (!Tangent.allFinite())
    Tangent = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d Normal = Tangent.unitOrthogonal();
  for (std::size_t I = 0; I < Points.size(); ++I) {
    Eigen::Vector3d Next = I + 1 < Points.size() ? Points[I + 1] - Points[I]
                                                 : Points[I] - Points[I - 1];
    if (Next.norm() > 0) {
      Eigen::Vector3d NewTangent = Next.normalized();
      Normal = Eigen::Quaterniond::FromTwoVectors(Tangent, NewTangent) * Normal;
      Tangent = NewTangent;
    }
    Eigen::Vector3d Binormal = Tangent.cross(Normal);
    for (int S = 0; S < Segments; ++S) {
      double A = 2 * Pi * S / Segments;
      Eigen::Vector3d Out = std::cos(A) * Normal + std::sin(A) * Binormal;
      Eigen::Vector3d P = Points[I] + Radius * Out;
      for (int K = 0; K < 3; ++K)
        M.Positions.push_back(static_cast<float>(P[K]));
    }
  }
  for (std::size_t I = 0; I + 1 < Points.size(); ++I)
    band(M, static_cast<std::uint32_t>(I * Segments),
         static_cast<std::uint32_t>((I + 1) * Segments), Segments);
  return M;
}

} // namespace tessellation
} // namespace oce
