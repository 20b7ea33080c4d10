// How the programs print measured numbers: rounded to what the measurement can tell ("7.4 s", "165 ms",
// "0.472"), never the stream's six significant digits ("7.39781 s").
#pragma once
#include <cmath>
#include <cstdio>
#include <string>

namespace dtf {

// `value` with `decimals` digits after the point.
inline std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

// A duration in milliseconds as "0.42 ms", "8.3 ms", "165 ms", "7.4 s", "12 s" or "3.1 min".
inline std::string duration(double ms) {
  if (!std::isfinite(ms)) return "? ms";
  const double a = std::fabs(ms);
  if (a < 1) return fixed(ms, 2) + " ms";
  if (a < 10) return fixed(ms, 1) + " ms";
  if (a < 1000) return fixed(ms, 0) + " ms";
  if (a < 10000) return fixed(ms / 1000, 1) + " s";
  if (a < 120000) return fixed(ms / 1000, 0) + " s";
  return fixed(ms / 60000, 1) + " min";
}

// A rate or size with three significant digits (all of the integer part above 100), no exponent:
// "15.4", "0.0312", "1234".
inline std::string rounded(double value) {
  if (!std::isfinite(value) || value == 0) return fixed(value, 0);
  const int digits = static_cast<int>(std::floor(std::log10(std::fabs(value))));
  return fixed(value, digits >= 2 ? 0 : 2 - digits);
}

}  // namespace dtf
