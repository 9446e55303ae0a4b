//===- ChainDouble.cpp - The kernel on plain double -----------------------===//

#include "Chain.h"

void runChainDouble(std::vector<double> &X, std::vector<double> &V,
                    const ChainParameters &P, int Steps) {
  const double M = P.Mass, K = P.Stiffness, C = P.Damping;
  const double L0 = P.RestLength, G = P.Gravity, H = P.Step;
  const std::size_t N = X.size();
  std::vector<double> F(N);
  for (int S = 0; S < Steps; ++S) {
    for (std::size_t I = 1; I < N; ++I)
      F[I] = -M * G - C * V[I];
    for (std::size_t I = 1; I < N; ++I) {
      double Stretch = (X[I - 1] - X[I]) - L0;
      double Pull = K * Stretch;
      F[I] += Pull;
      if (I > 1)
        F[I - 1] -= Pull;
    }
    for (std::size_t I = 1; I < N; ++I) {
      V[I] += F[I] / M * H;
      X[I] += V[I] * H;
    }
  }
}
