//===- StateArchiveTest.cpp - Typed saved state ---------------------------===//

#include "oce/core/StateArchive.h"
#include "oce/core/Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using oce::StateArchive;

TEST(StateArchive, ReadsBackEveryKindInOrder) {
  StateArchive A;
  A.write(1.5);
  A.write(std::int64_t{-42});
  A.write(true);
  A.write("fall");
  A.write(std::vector<double>{1, 2, 3});
  EXPECT_EQ(A.size(), 5u);
  EXPECT_EQ(A.readReal(), 1.5);
  EXPECT_EQ(A.readInteger(), -42);
  EXPECT_TRUE(A.readBool());
  EXPECT_EQ(A.readText(), "fall");
  EXPECT_EQ(A.readReals(), (std::vector<double>{1, 2, 3}));
  EXPECT_TRUE(A.atEnd());
}

TEST(StateArchive, KeepsSpecialValuesBitForBit) {
  StateArchive A;
  A.write(-0.0);
  A.write(std::numeric_limits<double>::infinity());
  A.write(std::numeric_limits<double>::denorm_min());
  EXPECT_TRUE(std::signbit(A.readReal()));
  EXPECT_TRUE(std::isinf(A.readReal()));
  EXPECT_EQ(A.readReal(), std::numeric_limits<double>::denorm_min());
}

TEST(StateArchive, ReadingTheWrongKindThrowsAndSaysWhat) {
  StateArchive A;
  A.write(std::int64_t{3});
  try {
    A.readReal();
    FAIL() << "expected a StateError";
  } catch (const oce::StateError &E) {
    std::string What = E.what();
    EXPECT_NE(What.find("reading a real"), std::string::npos) << What;
    EXPECT_NE(What.find("an integer was saved"), std::string::npos) << What;
  }
}

TEST(StateArchive, ReadingPastTheEndThrows) {
  StateArchive A;
  A.write(1.0);
  A.readReal();
  EXPECT_THROW(A.readReal(), oce::StateError);
}

TEST(StateArchive, ArrayLengthMustMatch) {
  StateArchive A;
  A.write(std::vector<double>{1, 2});
  double Three[3];
  EXPECT_THROW(A.readReals(Three, 3), oce::StateError);
  double Two[2];
  A.readReals(Two, 2); // the failed read consumed nothing
  EXPECT_EQ(Two[1], 2.0);
}

TEST(StateArchive, RewindAndCompare) {
  StateArchive A, B;
  A.write(2.0);
  B.write(2.0);
  EXPECT_EQ(A, B);
  EXPECT_EQ(A.readReal(), 2.0);
  A.rewind();
  EXPECT_EQ(A.readReal(), 2.0);
  B.write(false);
  EXPECT_NE(A, B);
  B.clear();
  EXPECT_EQ(B.size(), 0u);
}

} // namespace
