#include "app/sweep_file.h"

#include <cmath>

#include "base/number_text.h"

namespace footfall {

void SweepRange::Serialize(Archive& a) {
  a.Visit("from", &from);
  a.Visit("to", &to);
  a.Visit("count", &count, Between(0, 100000));
  a.Visit("step", &step, NonNegative());
  a.Require((count > 0) != (step > 0), "a range takes either count (>= 1) or step (> 0)");
  a.Require(step == 0 || to >= from, "a range with a step needs to >= from",
            {{"to", to}, {"from", from}});
  a.Require(step == 0 || (to - from) / step <= 100000, "the range has more than 100000 values");
}

std::vector<std::string> SweepRange::Values() const {
  std::vector<std::string> values;
  if (count > 0) {
    for (int i = 0; i < count; ++i) {
      // Evenly spaced from `from` to exactly `to`; a count of 1 is `from` alone.
      const double v = count == 1 ? from : from + (to - from) * i / (count - 1);
      values.push_back(ShortestText(v));
    }
    return values;
  }
  // Multiples of the step, so that 0.1 steps give 0.3, not 0.30000000000000004,
  // and `to` is reached despite rounding.
  const double n = std::floor((to - from) / step + 1e-9);
  for (int i = 0; i <= static_cast<int>(n); ++i) values.push_back(ShortestText(from + i * step));
  return values;
}

void SweepParameter::Serialize(Archive& a) {
  a.Visit("key", &key);
  const bool written_as_range = range.count > 0 || range.step > 0;
  if (a.reading() || !written_as_range) a.Visit("values", &values);
  if (a.reading() || written_as_range) a.Visit("range", &range);
  a.Require(!key.empty(), "a parameter needs a key (a scenario key path, e.g. tracker.sdat.r_in_m)");
  if (!a.reading()) return;
  const bool has_range = a.Has("range");
  a.Require(values.empty() == has_range,
            "a parameter takes either values (a non-empty list) or range (from, to and count or step)");
  if (has_range) {
    const std::string where = a.Where("range");
    for (const std::string& v : range.Values()) values.push_back({v, where});
  }
}

void SweepFile::Serialize(Archive& a) {
  if (a.reading()) scenario_where = a.Where("scenario");
  a.VisitPath("scenario", &scenario);
  a.Visit("set", &set);
  a.Visit("parameters", &parameters);
  a.VisitChoice("combine", &combine, {"grid", "zip"});
  a.Visit("seeds", &seeds);
  a.Visit("metrics", &metrics);
  a.Visit("keep_streams", &keep_streams);
  a.Require(!scenario.empty(), "a sweep needs a base scenario (scenario: FILE)");
}

}  // namespace footfall
