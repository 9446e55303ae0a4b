//===- TimeSeries.cpp - Recorded values, as CSV or JSON lines -------------===//

#include "oce/render/TimeSeries.h"

#include "JsonString.h"

#include <cmath>
#include <cstdio>
#include <fstream>

namespace oce {

std::string unitOf(int Mass, int Length, int Time, int Current, int Temperature,
                   int Amount, int Luminosity) {
  const std::pair<const char *, int> Parts[] = {
      {"kg", Mass},       {"m", Length},   {"s", Time},       {"A", Current},
      {"K", Temperature}, {"mol", Amount}, {"cd", Luminosity}};
  std::string U;
  for (const auto &[Symbol, Power] : Parts) {
    if (Power == 0)
      continue;
    if (!U.empty())
      U += ' ';
    U += Symbol;
    if (Power != 1)
      U += "^" + std::to_string(Power);
  }
  return U.empty() ? "1" : U;
}

TimeSeries &TimeSeries::add(std::string Name, std::string Unit,
                            std::function<double()> Read) {
  if (!Times.empty())
    throw Error("TimeSeries: column '" + Name +
                "' added after the first record; add every column first");
  if (Name.empty() || Name == "t")
    throw Error("TimeSeries: a column needs a name other than '' and 't' "
                "(the time's)");
  for (const Column &C : Columns)
    if (C.Name == Name)
      throw Error("TimeSeries: a second column named '" + Name + "'");
  if (!Read)
    throw Error("TimeSeries: column '" + Name + "' has no function to read");
  Columns.push_back({std::move(Name), std::move(Unit), std::move(Read)});
  return *this;
}

void TimeSeries::record(double T) {
  if (!std::isfinite(T))
    throw Error("TimeSeries: a record at a time that is not finite");
  if (!Times.empty() && T < Times.back())
    throw Error("TimeSeries: a record at t = " + std::to_string(T) +
                " after one at t = " + std::to_string(Times.back()));
  Times.push_back(T);
  for (const Column &C : Columns)
    Values.push_back(C.Read());
}

namespace {

/// A number that reads back exactly; nan, inf, -inf as C writes them.
std::string number(double V) {
  if (std::isnan(V))
    return "nan";
  if (std::isinf(V))
    return V > 0 ? "inf" : "-inf";
  char Buffer[32];
  std::snprintf(Buffer, sizeof Buffer, "%.17g", V);
  return Buffer;
}

std::string csvField(const std::string &S) {
  if (S.find_first_of(",\"\r\n") == std::string::npos)
    return S;
  std::string Q = "\"";
  for (char C : S)
    Q += C == '"' ? std::string("\"\"") : std::string(1, C);
  return Q + "\"";
}

std::string jsonNumber(double V) {
  return std::isfinite(V) ? number(V) : "null";
}

std::string header(const std::string &Name, const std::string &Unit) {
  return Unit.empty() ? Name : Name + " [" + Unit + "]";
}

template <typename Write>
void toFile(const std::string &FileName, const char *What, Write W) {
  std::ofstream Out(FileName);
  if (!Out)
    throw Error(std::string("TimeSeries::") + What + ": cannot write '" +
                FileName + "'");
  W(Out);
  Out.flush();
  if (!Out)
    throw Error(std::string("TimeSeries::") + What + ": writing '" + FileName +
                "' failed");
}

} // namespace

void TimeSeries::writeCsv(std::ostream &Out) const {
  Out << csvField(header("t", "s"));
  for (const Column &C : Columns)
    Out << ',' << csvField(header(C.Name, C.Unit));
  Out << "\r\n";
  for (size_t R = 0; R < Times.size(); ++R) {
    Out << number(Times[R]);
    for (size_t K = 0; K < Columns.size(); ++K)
      Out << ',' << number(value(R, K));
    Out << "\r\n";
  }
}

void TimeSeries::writeJsonLines(std::ostream &Out) const {
  Out << "{\"columns\": [{\"name\": \"t\", \"unit\": \"s\"}";
  for (const Column &C : Columns)
    Out << ", {\"name\": " << jsonString(C.Name)
        << ", \"unit\": " << jsonString(C.Unit) << "}";
  Out << "]}\n";
  for (size_t R = 0; R < Times.size(); ++R) {
    Out << "{\"t\": " << jsonNumber(Times[R]);
    for (size_t K = 0; K < Columns.size(); ++K)
      Out << ", " << jsonString(Columns[K].Name) << ": "
          << jsonNumber(value(R, K));
    Out << "}\n";
  }
}

void TimeSeries::writeCsv(const std::string &FileName) const {
  toFile(FileName, "writeCsv", [this](std::ostream &O) { writeCsv(O); });
}

void TimeSeries::writeJsonLines(const std::string &FileName) const {
  toFile(FileName, "writeJsonLines",
         [this](std::ostream &O) { writeJsonLines(O); });
}

} // namespace oce
