//===- oce/core/FrameTimes.h - The frame times of a simulation --*- C++ -*-===//
//
// Thesis §6.6: results are sampled at predetermined times. Every
// simulate(t0, t1, dt) samples at t0, t0 + dt, t0 + 2 dt, ... and last at t1
// itself (the last frame is t1 even when dt does not divide t1 - t0), with
// each time computed from its index, never accumulated.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_CORE_FRAMETIMES_H
#define OCE_CORE_FRAMETIMES_H

#include <cmath>

namespace oce {

class FrameTimes {
public:
  /// For t0 <= t1 and dt > 0 (the callers check and say so in their terms).
  FrameTimes(double T0, double T1, double Dt)
      : T0(T0), T1(T1), Dt(Dt),
        Last(static_cast<long>(std::ceil((T1 - T0) / Dt - 1e-9))) {}

  /// The index of the last frame: frames are 0, 1, ..., last().
  long last() const { return Last; }
  /// The time of frame K.
  double operator[](long K) const {
    return K >= Last ? T1 : T0 + static_cast<double>(K) * Dt;
  }

private:
  double T0, T1, Dt;
  long Last;
};

} // namespace oce

#endif // OCE_CORE_FRAMETIMES_H
