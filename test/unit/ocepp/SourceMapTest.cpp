//===- SourceMapTest.cpp - Rewriter edits and the source map --------------===//

#include "ocepp/Prepass/Rewriter.h"

#include <gtest/gtest.h>

using namespace ocepp;

namespace {

TEST(Rewriter, NoEditsIsTheIdentity) {
  Rewriter R("abc\ndef");
  LoweredText L = R.apply();
  EXPECT_EQ(L.Text, "abc\ndef");
  for (unsigned I = 0; I <= 7; ++I)
    EXPECT_EQ(L.Map.toOriginal(I), I);
}

TEST(Rewriter, ReplacementsMapBackToTheirOrigin) {
  //               0123456789012345
  Rewriter R("int a; DIM b;");
  ASSERT_TRUE(R.replace(7, 3, "using dim_t = int;"));
  LoweredText L = R.apply();
  EXPECT_EQ(L.Text, "int a; using dim_t = int; b;");
  EXPECT_EQ(L.Map.toOriginal(4), 4u);  // 'a', copied
  EXPECT_EQ(L.Map.toOriginal(7), 7u);  // start of the replacement
  EXPECT_EQ(L.Map.toOriginal(15), 7u); // inside it: the construct's start
  EXPECT_FALSE(L.Map.isVerbatim(15));
  // 'b' moved from 11 to 26.
  EXPECT_EQ(L.Text[26], 'b');
  EXPECT_EQ(L.Map.toOriginal(26), 11u);
  EXPECT_TRUE(L.Map.isVerbatim(26));
  EXPECT_EQ(L.Map.toOriginal(static_cast<unsigned>(L.Text.size())), 13u);
}

TEST(Rewriter, DeletionsAndInsertions) {
  Rewriter R("\xEF\xBB\xBFx y");
  ASSERT_TRUE(R.remove(0, 3));
  ASSERT_TRUE(R.insert(6, "/*1*/"));
  ASSERT_TRUE(R.insert(6, "/*2*/")); // same offset: kept in order
  LoweredText L = R.apply();
  EXPECT_EQ(L.Text, "x y/*1*//*2*/");
  EXPECT_EQ(L.Map.toOriginal(0), 3u); // 'x'
  EXPECT_EQ(L.Map.toOriginal(2), 5u); // 'y'
}

TEST(Rewriter, RejectsOverlappingOrOutOfRangeEdits) {
  Rewriter R("0123456789");
  EXPECT_TRUE(R.replace(2, 3, "x"));
  EXPECT_FALSE(R.replace(4, 2, "y")); // overlaps [2,5)
  EXPECT_FALSE(R.replace(1, 2, "y")); // overlaps from the left
  EXPECT_FALSE(R.replace(2, 1, "y")); // same start
  EXPECT_TRUE(R.insert(2, "<"));      // an insertion before it is fine
  EXPECT_TRUE(R.replace(5, 1, "z"));  // adjacent is fine
  EXPECT_FALSE(R.replace(9, 5, "w")); // past the end
  EXPECT_FALSE(R.insert(11, "w"));
  EXPECT_EQ(R.apply().Text, "01<xz6789");
}

TEST(Rewriter, EditsMayBeRecordedInAnyOrder) {
  Rewriter R("a b c");
  ASSERT_TRUE(R.replace(4, 1, "C"));
  ASSERT_TRUE(R.replace(0, 1, "A"));
  ASSERT_TRUE(R.replace(2, 1, "B"));
  EXPECT_EQ(R.apply().Text, "A B C");
}

} // namespace
