#include "app/regression.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "base/number_text.h"

namespace footfall {

namespace {

// Expected values are written to 4 decimals: enough to catch a change, few
// enough that the review diff of an --update reads at a glance.
std::string Rounded(double v) { return ShortestText(std::round(v * 1e4) / 1e4); }

}  // namespace

void RegressionTolerance::Serialize(Archive& a) {
  a.Visit("mota", &mota, NonNegative());
  a.Visit("id_switches", &id_switches, NonNegative());
  a.Visit("idf1", &idf1, NonNegative());
}

void RegressionCase::Serialize(Archive& a) {
  a.Visit("scenario", &scenario);
  a.VisitChoice("tracker", &tracker, {"sdat", "cui_laser", "cui_fusion", "cui_vision"});
  a.Visit("mota", &mota, AtLeast(-1e9));
  a.Visit("id_switches", &id_switches, NonNegative());
  a.Visit("idf1", &idf1, Between(0, 1));
  a.Require(!scenario.empty(), "a case needs a scenario (a folder beside this file)");
}

void RegressionFile::Serialize(Archive& a) {
  a.Visit("tolerance", &tolerance);
  a.Visit("cases", &cases);
}

RegressionOutcome Compare(const RegressionCase& expected, const RegressionCase& measured,
                          const RegressionTolerance& tolerance) {
  RegressionOutcome o{expected, measured, {}, {}};
  // +1: higher is better; -1: lower is better.
  const struct {
    const char* name;
    double expected, measured, tolerance;
    int sense;
  } metrics[] = {{"mota", expected.mota, measured.mota, tolerance.mota, 1},
                 {"id_switches", expected.id_switches, measured.id_switches,
                  tolerance.id_switches, -1},
                 {"idf1", expected.idf1, measured.idf1, tolerance.idf1, 1}};
  for (const auto& m : metrics) {
    // The expectations are stored rounded to 4 decimals; compare at that grain.
    const double gain = m.sense * (std::round(m.measured * 1e4) / 1e4 - m.expected);
    if (gain < -m.tolerance - 1e-9) o.worse.push_back(m.name);
    if (gain > m.tolerance + 1e-9) o.better.push_back(m.name);
  }
  return o;
}

std::string FormatRegressionTable(const std::vector<RegressionOutcome>& outcomes,
                                  const RegressionTolerance& tolerance) {
  std::ostringstream out;
  out << std::left << std::setw(28) << "case" << std::setw(13) << "metric" << std::setw(11)
      << "expected" << std::setw(11) << "got" << std::setw(11) << "change" << std::setw(11)
      << "tolerance"
      << "verdict\n";
  for (const RegressionOutcome& o : outcomes) {
    const struct {
      const char* name;
      double expected, measured, tolerance;
      int decimals;
    } rows[] = {{"mota", o.expected.mota, o.measured.mota, tolerance.mota, 4},
                {"id_switches", o.expected.id_switches, o.measured.id_switches,
                 tolerance.id_switches, 0},
                {"idf1", o.expected.idf1, o.measured.idf1, tolerance.idf1, 4}};
    for (const auto& r : rows) {
      const auto has = [&](const std::vector<std::string>& list) {
        return std::find(list.begin(), list.end(), r.name) != list.end();
      };
      const std::string verdict = has(o.worse) ? "WORSE" : has(o.better) ? "better" : "ok";
      const double change = r.measured - r.expected;
      out << std::left << std::setw(28) << o.expected.Name() << std::setw(13) << r.name
          << std::setw(11) << FixedText(r.expected, r.decimals) << std::setw(11)
          << FixedText(r.measured, r.decimals) << std::setw(11)
          << ((change >= 0 ? "+" : "") + FixedText(change, r.decimals)) << std::setw(11)
          << FixedText(r.tolerance, r.decimals) << verdict << "\n";
    }
  }
  return out.str();
}

std::string RegressionFileText(const RegressionFile& file, const std::string& header) {
  std::ostringstream out;
  out << header;
  const RegressionTolerance& t = file.tolerance;
  out << "tolerance: {mota: " << ShortestText(t.mota) << ", id_switches: "
      << ShortestText(t.id_switches) << ", idf1: " << ShortestText(t.idf1) << "}\n"
      << "cases:\n";
  for (const RegressionCase& c : file.cases) {
    out << "  - {scenario: " << c.scenario << ", tracker: " << c.tracker
        << ", mota: " << Rounded(c.mota) << ", id_switches: " << Rounded(c.id_switches)
        << ", idf1: " << Rounded(c.idf1) << "}\n";
  }
  return out.str();
}

std::string LeadingComments(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string header;
  for (std::string line; std::getline(in, line) && line.starts_with("#");) header += line + "\n";
  return header;
}

}  // namespace footfall
