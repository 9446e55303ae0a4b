//===- ConditionTest.cpp - The helpers of lowered eventgraph guards -------===//

#include "oce/sequencing/Condition.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

struct Quantity {
  double value = 0;
};
struct IntegerQuantity {
  int value = 0;
};

TEST(GuardValue, NumbersPassAndQuantitiesGiveTheirValue) {
  EXPECT_EQ(oce::guard_value(2.5), 2.5);
  EXPECT_EQ(oce::guard_value(3), 3.0);
  EXPECT_EQ(oce::guard_value(1.5f), 1.5);
  EXPECT_EQ(oce::guard_value(Quantity{-4.0}), -4.0);
  EXPECT_EQ(oce::guard_value(IntegerQuantity{7}), 7.0);
}

TEST(GuardValue, AndIsTheMinimumOrTheMaximum) {
  EXPECT_EQ(oce::guard_and(1.0, -2.0), -2.0);
  EXPECT_EQ(oce::guard_and(-2.0, 1.0), -2.0);
  EXPECT_EQ(oce::guard_or(1.0, -2.0), 1.0);
  EXPECT_EQ(oce::guard_or(-2.0, 1.0), 1.0);
  // A NaN on either side is kept, so that the engine reports the guard.
  double NaN = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(oce::guard_and(NaN, 1.0)));
  EXPECT_TRUE(std::isnan(oce::guard_and(1.0, NaN)));
  EXPECT_TRUE(std::isnan(oce::guard_or(NaN, -1.0)));
  EXPECT_TRUE(std::isnan(oce::guard_or(-1.0, NaN)));
}

TEST(GuardValue, AFlagKeepsTheSignOfTheOtherSide) {
  EXPECT_EQ(oce::guard_flag(true), 1.0);
  EXPECT_EQ(oce::guard_flag(false), -1.0);
  // flag && h: h's sign (and zero) when the flag holds, never true when not.
  for (double H : {-3.0, -1e-300, 0.0, 1e-300, 0.5, 7.0}) {
    EXPECT_EQ(oce::guard_and(oce::guard_flag(true), H) >= 0, H >= 0) << H;
    EXPECT_LT(oce::guard_and(oce::guard_flag(false), H), 0) << H;
    EXPECT_GT(oce::guard_or(oce::guard_flag(true), H), 0) << H;
    EXPECT_EQ(oce::guard_or(oce::guard_flag(false), H) >= 0, H >= 0) << H;
  }
}

} // namespace
