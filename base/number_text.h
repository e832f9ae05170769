#pragma once

#include <string>

namespace footfall {

/// The shortest decimal text that reads back as exactly `value` ("0.1", "60",
/// "1e-07"), the same on every run: for files that must round-trip.
std::string ShortestText(double value);

/// `value` with exactly `decimals` digits after the point ("0.30", "106"), for
/// text people read (tables, summaries). @pre decimals >= 0
std::string FixedText(double value, int decimals);

}  // namespace footfall
