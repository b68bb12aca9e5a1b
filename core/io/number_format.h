// Decimal text for numbers: the shortest form that reads back to the same double
// (std::to_chars), so outputs are compact, exact and byte-identical across runs.
#pragma once

#include <string>

namespace vmsim {

// Appends v ("nan", "inf", "-inf" for non-finite values).
void appendNumber(std::string* out, double v);
std::string formatNumber(double v);

}  // namespace vmsim
