//===- oce/render/ProgressBar.h - A long run's progress ---------*- C++ -*-===//
//
// Long runs show how far they are (issue 8): a bar with the simulated time,
// the rate and the time left, redrawn at most ten times a second on a
// terminal and silent when the output is not one (a log, CI, a pipe):
//
//   oce::ProgressBar bar("rube_goldberg", 0.0, 60.0);
//   system.simulate(0.0, 60.0, dt, [&](double t) { bar.update(t); });
//   bar.finish();
//
//   rube_goldberg [##########..........]  50%  t = 30.0 s  2.41 s/s  ETA 0:12
//
// The rate is simulated seconds per second of wall time; the time left is
// what remains at that rate.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_RENDER_PROGRESSBAR_H
#define OCE_RENDER_PROGRESSBAR_H

#include <functional>
#include <ostream>
#include <string>

namespace oce {

class ProgressBar {
public:
  enum class Mode {
    Automatic, ///< drawn when the stream is a terminal (std::cerr, std::cout)
    Always,
    Never,
  };
  /// Seconds of wall time, from any fixed origin (a test's own clock).
  using Clock = std::function<double()>;

  ProgressBar(std::string Label, double Start, double End,
              std::ostream &Out = defaultStream(), Mode M = Mode::Automatic,
              Clock Now = {});
  ~ProgressBar();

  /// The simulation has reached \p T: redraws if a tenth of a second has
  /// passed since the last drawing.
  void update(double T);
  /// Draws the end and ends the line (once; also done by the destructor).
  void finish();
  /// Whether anything is drawn.
  bool active() const { return Active; }
  /// The line as it would be drawn at simulated time \p T.
  std::string line(double T) const;

  static std::ostream &defaultStream();

private:
  std::string Label;
  double Start, End;
  std::ostream &Out;
  Clock Now;
  bool Active;
  bool Finished = false;
  double Began, LastDrawn = -1e300, Last;
};

} // namespace oce

#endif // OCE_RENDER_PROGRESSBAR_H
