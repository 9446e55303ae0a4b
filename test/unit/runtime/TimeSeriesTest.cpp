//===- TimeSeriesTest.cpp - Recorded values as CSV and JSON lines ---------===//

#include "oce/render/TimeSeries.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace {

using oce::TimeSeries;

/// Quantities as the stdlib declares them: a value and a dimension.
struct Length {
  using oce_dimension = oce::Dimension<0, 1, 0, 0, 0, 0, 0>;
  double value;
};
struct Force {
  using oce_dimension = oce::Dimension<1, 1, -2, 0, 0, 0, 0>;
  double value;
};

TEST(TimeSeries, UnitsComeFromDimensions) {
  EXPECT_EQ(oce::unitOf<Length>(), "m");
  EXPECT_EQ(oce::unitOf<Force>(), "kg m s^-2");
  EXPECT_EQ(oce::unitOf(0, 0, 0, 0, 0, 0, 0), "1");
  EXPECT_EQ(oce::unitOf(-1, 2, 0, 1, 0, 0, 0), "kg^-1 m^2 A");
  EXPECT_EQ(oce::unitOf(0, 0, 0, 0, 1, -1, 1), "K mol^-1 cd");
}

TEST(TimeSeries, CsvHasUnitsInTheHeaderAndReadsBackExactly) {
  double X = 0;
  TimeSeries S;
  S.add("height", [&] { return Length{X}; })
      .add("pull", [&] { return Force{2 * X}; })
      .add("speed", "m/s", [&] { return X / 3; })
      .add("count", [&] { return 7.0; });
  for (int K = 0; K < 5; ++K) {
    X = 0.1 * K + 1.0 / 3.0;
    S.record(0.01 * K);
  }
  std::ostringstream Out;
  S.writeCsv(Out);
  std::istringstream In(Out.str());
  std::string Line;
  std::getline(In, Line);
  EXPECT_EQ(Line, "t [s],height [m],pull [kg m s^-2],speed [m/s],count\r");
  for (int K = 0; K < 5; ++K) {
    ASSERT_TRUE(std::getline(In, Line));
    std::istringstream Row(Line);
    std::string Field;
    std::vector<double> V;
    while (std::getline(Row, Field, ','))
      V.push_back(std::strtod(Field.c_str(), nullptr));
    ASSERT_EQ(V.size(), 5u);
    double Xk = 0.1 * K + 1.0 / 3.0;
    EXPECT_EQ(V[0], 0.01 * K); // exactly: 17 digits
    EXPECT_EQ(V[1], Xk);
    EXPECT_EQ(V[2], 2 * Xk);
    EXPECT_EQ(V[3], Xk / 3);
    EXPECT_EQ(V[4], 7.0);
  }
  EXPECT_FALSE(std::getline(In, Line));
}

TEST(TimeSeries, NamesAreQuotedAndEscaped) {
  TimeSeries S;
  S.add("a, \"b\"", [] { return 1.0; }).add("c\nd", "\\", [] { return 2.0; });
  S.record(0);
  std::ostringstream Csv, Json;
  S.writeCsv(Csv);
  S.writeJsonLines(Json);
  EXPECT_EQ(Csv.str(), "t [s],\"a, \"\"b\"\"\",\"c\nd [\\]\"\r\n0,1,2\r\n");
  EXPECT_EQ(Json.str(),
            "{\"columns\": [{\"name\": \"t\", \"unit\": \"s\"}, {\"name\": "
            "\"a, \\\"b\\\"\", \"unit\": \"\"}, {\"name\": \"c\\u000ad\", "
            "\"unit\": \"\\\\\"}]}\n"
            "{\"t\": 0, \"a, \\\"b\\\"\": 1, \"c\\u000ad\": 2}\n");
}

TEST(TimeSeries, ValuesThatAreNotFinite) {
  double V = std::numeric_limits<double>::quiet_NaN();
  TimeSeries S;
  S.add("v", [&] { return V; });
  S.record(0);
  V = std::numeric_limits<double>::infinity();
  S.record(1);
  V = -V;
  S.record(2);
  std::ostringstream Csv, Json;
  S.writeCsv(Csv);
  S.writeJsonLines(Json);
  EXPECT_EQ(Csv.str(), "t [s],v\r\n0,nan\r\n1,inf\r\n2,-inf\r\n");
  EXPECT_NE(Json.str().find("{\"t\": 0, \"v\": null}\n{\"t\": 1, \"v\": null}"),
            std::string::npos)
      << Json.str();
}

TEST(TimeSeries, MisuseIsAnError) {
  TimeSeries S;
  S.add("x", [] { return 0.0; });
  EXPECT_THROW(S.add("x", [] { return 0.0; }), oce::Error);
  EXPECT_THROW(S.add("t", [] { return 0.0; }), oce::Error);
  EXPECT_THROW(S.add("", [] { return 0.0; }), oce::Error);
  S.record(1.0);
  EXPECT_THROW(S.record(0.5), oce::Error);
  EXPECT_THROW(S.record(std::nan("")), oce::Error);
  EXPECT_THROW(S.add("y", [] { return 0.0; }), oce::Error);
  EXPECT_THROW(S.writeCsv(std::string("no/such/dir/x.csv")), oce::Error);
}

TEST(TimeSeries, WritesFiles) {
  TimeSeries S;
  S.add("x", [] { return 0.5; });
  S.record(0);
  std::string Path = ::testing::TempDir() + "series.jsonl";
  S.writeJsonLines(Path);
  std::ifstream In(Path);
  std::string First, Second;
  std::getline(In, First);
  std::getline(In, Second);
  EXPECT_EQ(Second, "{\"t\": 0, \"x\": 0.5}");
}

} // namespace
