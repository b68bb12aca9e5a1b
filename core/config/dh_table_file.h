// A DH table file (mjcf/*_dh.yaml): a YAML mapping whose `joints:` key lists the rows
// {type: revolute|prismatic, d, a, alpha, theta[, name]} (m, rad), as parseDhRows reads them,
// and an optional `convention:` (standard | modified). Used by model.dh (core/config/config.cc) and
// `vmsim mjcf`; every error names the table's file:line:column, the key, and what named the table.
#pragma once

#include <string>
#include <vector>

#include "core/kinematics/dh.h"

namespace vmsim {

struct DhTableFile {
  std::vector<DhRow> rows;
  DhConvention convention = DhConvention::Standard;
};

// Throws ConfigError. `named_by`: what pointed at the file, e.g. "arm.yaml:3:7: key 'model.dh'"
// ("" when it was given on the command line).
DhTableFile loadDhTableFile(const std::string& path, const std::string& named_by = "");

}  // namespace vmsim
