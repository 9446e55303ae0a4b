//===- ProgressBarTest.cpp - A long run's progress ------------------------===//

#include "oce/render/ProgressBar.h"
#include "oce/core/Error.h"

#include <gtest/gtest.h>

#include <sstream>

namespace {

using oce::ProgressBar;

TEST(ProgressBar, DrawsRateAndTimeLeft) {
  double Wall = 0;
  std::ostringstream Out;
  ProgressBar Bar("run", 0.0, 10.0, Out, ProgressBar::Mode::Always,
                  [&] { return Wall; });
  Wall = 2.0; // 5 simulated seconds in 2 s of wall time: 2.5 s/s, 2 s left
  EXPECT_EQ(Bar.line(5.0),
            "run [##########..........]  50%  t = 5 s  2.5 s/s  ETA 0:02");
  const std::string First = "\r" + Bar.line(5.0) + "\x1b[K";
  Bar.update(5.0);
  EXPECT_EQ(Out.str(), First);
  Wall = 2.05; // within a tenth of a second: not drawn again
  Bar.update(5.1);
  EXPECT_EQ(Out.str(), First);
  Wall = 4.0;
  Bar.finish(); // the last time reached, and the line ended
  EXPECT_NE(Out.str().find(" 51%  t = 5.1 s"), std::string::npos) << Out.str();
  EXPECT_EQ(Out.str().back(), '\n');
  Bar.finish(); // once
  EXPECT_EQ(Out.str().find('\n'), Out.str().size() - 1);
}

TEST(ProgressBar, LongRunsShowHours) {
  double Wall = 0;
  std::ostringstream Out;
  ProgressBar Bar("long", 0.0, 1000.0, Out, ProgressBar::Mode::Always,
                  [&] { return Wall; });
  Wall = 1.0; // 1 s/s with 999 s left
  EXPECT_NE(Bar.line(1.0).find("ETA 16:39"), std::string::npos);
  Wall = 100.0;
  EXPECT_NE(Bar.line(1.0).find("ETA 27:45:00"), std::string::npos)
      << Bar.line(1.0);
  Wall = 100.0;
  EXPECT_NE(Bar.line(0.0).find("ETA --:--"), std::string::npos);
}

TEST(ProgressBar, QuietWhenNotATerminal) {
  std::ostringstream Out;
  {
    ProgressBar Bar("run", 0.0, 1.0, Out); // automatic: a string stream
    EXPECT_FALSE(Bar.active());
    Bar.update(0.5);
    Bar.finish();
  }
  {
    ProgressBar Never("run", 0.0, 1.0, Out, ProgressBar::Mode::Never);
    Never.update(1.0);
  }
  EXPECT_EQ(Out.str(), "");
  EXPECT_THROW(ProgressBar("bad", 1.0, 1.0, Out), oce::Error);
}

TEST(ProgressBar, EndsItsLineWhenDestroyedUnfinished) {
  std::ostringstream Out;
  {
    ProgressBar Bar("run", 0.0, 1.0, Out, ProgressBar::Mode::Always,
                    [] { return 1.0; });
    Bar.update(0.5);
  }
  EXPECT_EQ(Out.str().back(), '\n');
}

} // namespace
