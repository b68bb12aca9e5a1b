#include "core/io/number_format.h"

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
  out->append(buf, static_cast<size_t>(r.ptr - buf));  // (first, last) would go through _M_replace
}

std::string formatNumber(double v) {
  std::string s;
  appendNumber(&s, v);
  return s;
}

}  // namespace vmsim
