//===- ObjectTest.cpp - OCE_Object: render, save/restore, names -----------===//

#include "oce/core/Object.h"
#include "oce/core/Error.h"

#include <gtest/gtest.h>

namespace {

/// A falling point: the smallest object with state and a picture.
class FallingPoint : public oce::OCE_Object {
public:
  using OCE_Object::OCE_Object;
  double Height = 10.0, Velocity = 0.0;
  int Bounces = 0;
  std::vector<double> RenderedAt;

  void render(double t) override { RenderedAt.push_back(t); }
  void save(oce::StateArchive &Out) const override {
    Out.write(Height);
    Out.write(Velocity);
    Out.write(Bounces);
  }
  void restore(oce::StateArchive &In) override {
    Height = In.readReal();
    Velocity = In.readReal();
    Bounces = static_cast<int>(In.readInteger());
  }
  std::string typeName() const override { return "FallingPoint"; }
};

/// Saves less than it restores: a mismatch the archive must catch.
class Mismatched : public FallingPoint {
public:
  void save(oce::StateArchive &Out) const override { Out.write(Height); }
};

TEST(OCEObject, SnapshotAndRollbackRestoreTheExactState) {
  FallingPoint P;
  P.Height = 3.25;
  P.Velocity = -1.5;
  P.Bounces = 2;
  oce::StateArchive Saved = P.snapshot();
  P.Height = 0;
  P.Velocity = 7;
  P.Bounces = 9;
  P.rollback(Saved);
  EXPECT_EQ(P.Height, 3.25);
  EXPECT_EQ(P.Velocity, -1.5);
  EXPECT_EQ(P.Bounces, 2);
  // The snapshot can be restored again.
  P.Height = 1;
  P.rollback(Saved);
  EXPECT_EQ(P.Height, 3.25);
}

TEST(OCEObject, RollbackOfAMismatchedSaveThrows) {
  Mismatched M;
  oce::StateArchive Saved = M.snapshot();
  EXPECT_THROW(M.rollback(Saved), oce::StateError);
}

TEST(OCEObject, RollbackThatReadsTooLittleThrows) {
  FallingPoint P;
  oce::StateArchive Saved = P.snapshot();
  Saved.write(1.0); // one value more than restore reads
  try {
    P.rollback(Saved);
    FAIL() << "expected a StateError";
  } catch (const oce::StateError &E) {
    EXPECT_NE(std::string(E.what()).find("FallingPoint"), std::string::npos);
  }
}

TEST(OCEObject, RenderIsVirtualAndDefaultsToNothing) {
  FallingPoint P;
  oce::OCE_Object &Base = P;
  Base.render(0.5);
  Base.render(1.0);
  EXPECT_EQ(P.RenderedAt, (std::vector<double>{0.5, 1.0}));

  struct Invisible : oce::OCE_Object {
    void save(oce::StateArchive &) const override {}
    void restore(oce::StateArchive &) override {}
  } I;
  I.render(2.0); // draws nothing, does not throw
  EXPECT_EQ(I.snapshot().size(), 0u);
}

TEST(OCEObject, DescribeNamesTypeAndName) {
  FallingPoint P("ball");
  EXPECT_EQ(P.name(), "ball");
  EXPECT_EQ(P.describe(), "FallingPoint 'ball'");
  FallingPoint Q;
  EXPECT_EQ(Q.describe(), "FallingPoint");
  Q.setName("q");
  EXPECT_EQ(Q.describe(), "FallingPoint 'q'");
}

} // namespace
