#include "base/number_text.h"

#include <charconv>

namespace footfall {

std::string ShortestText(double value) {
  char buffer[64];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return error == std::errc() ? std::string(buffer, end) : std::to_string(value);
}

std::string FixedText(double value, int decimals) {
  char buffer[400];  // the widest double in fixed notation, with room for decimals
  const auto [end, error] =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  return error == std::errc() ? std::string(buffer, end) : std::to_string(value);
}

}  // namespace footfall
