#pragma once
// A double as text that reads back to the same double ("%.17g"): messages that name a value,
// URScript and other wire text. Header-only so pure parsers and fuzz targets use it without a
// library.

#include <cstdio>
#include <string>

namespace teletwin {

inline std::string FormatNumber(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}

}  // namespace teletwin
