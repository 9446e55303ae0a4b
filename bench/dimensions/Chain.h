//===- Chain.h - The zero-overhead benchmark's kernel, twice ----*- C++ -*-===//
//
// A damped mass-spring chain (one end fixed) advanced by semi-implicit Euler
// steps: the same arithmetic written once on plain double
// (ChainDouble.cpp) and once on OCE's dimension-checked quantities
// (ChainQuantities.oce, through ocepp), each on its own data, so that the
// harness times nothing but the kernels and compares their results bit for
// bit.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_BENCH_CHAIN_H
#define OCE_BENCH_CHAIN_H

#include <cstddef>
#include <vector>

struct ChainParameters {
  double Mass = 0.1;        // kg per node
  double Stiffness = 400.0; // N/m per spring
  double Damping = 0.05;    // N s/m per node
  double RestLength = 0.1;  // m
  double Gravity = 9.81;    // m/s^2
  double Step = 1e-4;       // s
};

/// Advances positions X and velocities V (m, m/s; node 0 is fixed) by
/// Steps steps. ChainQuantities.h has the same on quantities.
void runChainDouble(std::vector<double> &X, std::vector<double> &V,
                    const ChainParameters &P, int Steps);

#endif // OCE_BENCH_CHAIN_H
