//===- LibrariesTest.cpp - The numerical libraries layer 6 wraps ----------===//

#include "oce/numerical/Libraries.h"

#include <gtest/gtest.h>

namespace {

std::string versionOf(const std::string &Name) {
  for (const auto &L : oce::numericalLibraries())
    if (L.Name == Name)
      return L.Version;
  return "";
}

// The versions the project is specified against (Debian bookworm's).
TEST(NumericalLibraries, AreTheSpecifiedVersions) {
  EXPECT_EQ(versionOf("Eigen").rfind("3.4.", 0), 0u) << versionOf("Eigen");
  EXPECT_EQ(versionOf("SUNDIALS").rfind("6.4.", 0), 0u)
      << versionOf("SUNDIALS");
  EXPECT_EQ(versionOf("Ceres").rfind("2.1.", 0), 0u) << versionOf("Ceres");
}

} // namespace
