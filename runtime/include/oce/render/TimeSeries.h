//===- oce/render/TimeSeries.h - Recorded values, as CSV or JSON lines -*- C++
//-*-===//
//
// Seeing results (thesis §7.2.6): a simulation's chosen values recorded at
// its frames and written for plotting tools, with each column's unit in
// its header:
//
//   oce::TimeSeries series;
//   series.add("height", [&] { return ball.y; });        // a Length: [m]
//   series.add("speed", "m/s", [&] { return v; });        // a double
//   system.simulate(0, 10, 0.01, [&](double t) { series.record(t); });
//   series.writeCsv("run.csv");          // t [s],height [m],speed [m/s]
//   series.writeJsonLines("run.jsonl");
//
// A column of a dimensioned quantity (the stdlib's, or any class with a
// `value` and a declared dimension) takes its unit from the dimension, in
// SI base units (kg m s^-2); others give theirs. Values are written so that
// they read back exactly (17 significant digits); a value that is not
// finite is `nan`, `inf` or `-inf` in CSV and null in JSON.
//
// CSV is RFC 4180 (a name with a comma, quote or line break is quoted).
// JSON lines: the first line describes the columns, {"columns": [{"name":
// "t", "unit": "s"}, ...]}; then one object per record, {"t": 0, ...}.
//
//===----------------------------------------------------------------------===//
#ifndef OCE_RENDER_TIMESERIES_H
#define OCE_RENDER_TIMESERIES_H

#include "oce/core/Dimension.h"
#include "oce/core/Error.h"

#include <functional>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

namespace oce {

/// The SI unit of a dimension in base units: "kg m s^-2", "1" when
/// dimensionless.
std::string unitOf(int Mass, int Length, int Time, int Current, int Temperature,
                   int Amount, int Luminosity);
template <typename Q> std::string unitOf() {
  using D = dimension_of<Q>;
  return unitOf(D::mass, D::length, D::time, D::current, D::temperature,
                D::amount, D::luminosity);
}

class TimeSeries {
public:
  struct Column {
    std::string Name, Unit;
    std::function<double()> Read;
  };

  /// A column read from \p Read: a dimensioned quantity (its unit from its
  /// dimension) or a number (no unit: "").
  template <typename F> TimeSeries &add(std::string Name, F Read) {
    using R = std::decay_t<decltype(Read())>;
    if constexpr (has_dimension_v<R>)
      return add(std::move(Name), unitOf<R>(),
                 [Read]() -> double { return Read().value; });
    else
      return add(std::move(Name), "", std::move(Read));
  }
  /// A column with the unit given.
  TimeSeries &add(std::string Name, std::string Unit,
                  std::function<double()> Read);

  /// Reads every column at time \p T (times must not decrease).
  void record(double T);

  const std::vector<Column> &columns() const { return Columns; }
  size_t size() const { return Times.size(); }
  double time(size_t Row) const { return Times[Row]; }
  double value(size_t Row, size_t Col) const {
    return Values[Row * Columns.size() + Col];
  }

  void writeCsv(std::ostream &Out) const;
  void writeJsonLines(std::ostream &Out) const;
  /// To a file; an Error names the file if it cannot be written.
  void writeCsv(const std::string &FileName) const;
  void writeJsonLines(const std::string &FileName) const;

private:
  std::vector<Column> Columns;
  std::vector<double> Times, Values;
};

} // namespace oce

#endif // OCE_RENDER_TIMESERIES_H
