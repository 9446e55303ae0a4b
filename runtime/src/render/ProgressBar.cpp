//===- ProgressBar.cpp - A long run's progress ----------------------------===//

#include "oce/render/ProgressBar.h"
#include "oce/core/Error.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>

#include <unistd.h>

namespace oce {

namespace {

double steadySeconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

/// Whether \p Out writes to a terminal (only the standard streams can be
/// told).
bool isTerminal(const std::ostream &Out) {
  if (&Out == &std::cerr || &Out == &std::clog)
    return isatty(STDERR_FILENO);
  if (&Out == &std::cout)
    return isatty(STDOUT_FILENO);
  return false;
}

std::string clockTime(double Seconds) {
  if (!std::isfinite(Seconds) || Seconds < 0)
    return "--:--";
  long S = std::lround(Seconds);
  char Buffer[32];
  if (S >= 3600)
    std::snprintf(Buffer, sizeof Buffer, "%ld:%02ld:%02ld", S / 3600,
                  S / 60 % 60, S % 60);
  else
    std::snprintf(Buffer, sizeof Buffer, "%ld:%02ld", S / 60, S % 60);
  return Buffer;
}

} // namespace

std::ostream &ProgressBar::defaultStream() { return std::cerr; }

ProgressBar::ProgressBar(std::string L, double S, double E, std::ostream &O,
                         Mode M, Clock C)
    : Label(std::move(L)), Start(S), End(E), Out(O),
      Now(C ? std::move(C) : Clock(steadySeconds)) {
  if (!(E > S) || !std::isfinite(S) || !std::isfinite(E))
    throw Error("ProgressBar '" + Label +
                "': the end time must follow the "
                "start time");
  Active = M == Mode::Always || (M == Mode::Automatic && isTerminal(Out));
  Began = Now();
  Last = S;
}

ProgressBar::~ProgressBar() {
  if (!Finished && Active)
    Out << '\n' << std::flush;
}

std::string ProgressBar::line(double T) const {
  const double Fraction = std::clamp((T - Start) / (End - Start), 0.0, 1.0);
  constexpr int Width = 20;
  const int Filled = static_cast<int>(Fraction * Width);
  const double Wall = Now() - Began;
  const double Rate = Wall > 0 ? (T - Start) / Wall : 0.0;
  const double Left = Rate > 0 ? (End - T) / Rate : -1.0;
  char Buffer[128];
  std::snprintf(Buffer, sizeof Buffer, "] %3d%%  t = %.4g s  %.3g s/s  ETA %s",
                static_cast<int>(std::floor(Fraction * 100)), T, Rate,
                clockTime(Left).c_str());
  return Label + " [" + std::string(Filled, '#') +
         std::string(Width - Filled, '.') + Buffer;
}

void ProgressBar::update(double T) {
  Last = T;
  if (!Active || Finished)
    return;
  double Wall = Now();
  if (Wall - LastDrawn < 0.1)
    return;
  LastDrawn = Wall;
  Out << '\r' << line(T) << "\x1b[K" << std::flush;
}

void ProgressBar::finish() {
  if (Finished)
    return;
  Finished = true;
  if (Active)
    Out << '\r' << line(Last) << "\x1b[K\n" << std::flush;
}

} // namespace oce
