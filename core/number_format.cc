#include "core/number_format.h"

#include <charconv>
#include <cmath>

namespace vmsim {

void appendNumber(std::string* out, double v) {
  if (!std::isfinite(v)) {
    *out += std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    return;
  }
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out->append(buf, r.ptr);
}

std::string formatNumber(double v) {
  std::string s;
  appendNumber(&s, v);
  return s;
}

}  // namespace vmsim
