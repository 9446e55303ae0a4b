//===- PpmImage.h - Reading the PPM pictures POV-Ray writes (tests) -------===//
#ifndef OCE_TEST_PPMIMAGE_H
#define OCE_TEST_PPMIMAGE_H

#include <Eigen/Core>

#include <array>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

namespace oce::testing {

/// A binary PPM (P6, maxval 255): what `povray +FP` writes.
struct PpmImage {
  int Width = 0, Height = 0;
  std::vector<unsigned char> Rgb;

  static PpmImage read(const std::string &Path) {
    PpmImage I;
    std::ifstream In(Path, std::ios::binary);
    // The header's fields, skipping the '#' comments POV-Ray writes.
    auto Field = [&In]() {
      std::string F;
      while (In >> F && F[0] == '#')
        std::getline(In, F);
      return F;
    };
    std::string Magic = Field();
    I.Width = std::atoi(Field().c_str());
    I.Height = std::atoi(Field().c_str());
    int Max = std::atoi(Field().c_str());
    In.get();
    if (Magic != "P6" || Max != 255 || I.Width <= 0 || I.Height <= 0)
      return PpmImage();
    I.Rgb.resize(3 * I.Width * I.Height);
    In.read(reinterpret_cast<char *>(I.Rgb.data()), I.Rgb.size());
    if (!In)
      return PpmImage();
    return I;
  }

  bool empty() const { return Rgb.empty(); }
  Eigen::Vector3d at(int X, int Y) const {
    const unsigned char *P = &Rgb[3 * (Y * Width + X)];
    return Eigen::Vector3d(P[0], P[1], P[2]) / 255.0;
  }
  /// Pixels within \p Tol of colour \p C (0..1 per channel).
  int count(const Eigen::Vector3d &C, double Tol) const {
    int N = 0;
    for (int Y = 0; Y < Height; ++Y)
      for (int X = 0; X < Width; ++X)
        N += (at(X, Y) - C).cwiseAbs().maxCoeff() < Tol;
    return N;
  }
  /// Whether the pixel looks "red" (as the test scenes' red surface does
  /// under light and shade).
  bool reddish(int X, int Y) const {
    Eigen::Vector3d P = at(X, Y);
    return P[0] > 0.25 && P[0] > 2.0 * P[1] && P[0] > 2.0 * P[2];
  }
};

} // namespace oce::testing

#endif // OCE_TEST_PPMIMAGE_H
