#include "baseplan/common/format.h"

#include <cstdio>

namespace baseplan {

std::string fixed(double v, int digits) {
  // 1e308 with 17 decimals needs 327 characters; snprintf says how many it needs.
  char buffer[64];
  const int n = std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  if (n < static_cast<int>(sizeof buffer)) return buffer;
  std::string s(static_cast<std::size_t>(n) + 1, '\0');
  std::snprintf(s.data(), s.size(), "%.*f", digits, v);
  s.resize(static_cast<std::size_t>(n));
  return s;
}

std::string significant(double v, int digits) {
  char buffer[64];  // at most 17 significant digits are asked for: "-1.2345678901234567e-308"
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

}  // namespace baseplan
