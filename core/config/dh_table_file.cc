#include "core/config/dh_table_file.h"

#include <yaml-cpp/yaml.h>

#include "core/config/config.h"
#include "core/config/config_where.h"
#include "core/io/text_file.h"

namespace vmsim {

DhTableFile loadDhTableFile(const std::string& path, const std::string& named_by) {
  const std::string of = named_by.empty() ? "" : " (the DH table of " + named_by + ")";
  const std::string text = readInputFile(path, "DH table");  // regular files of at most 64 MiB
  YAML::Node file;
  try {
    file = YAML::Load(text);
  } catch (const YAML::Exception& ex) {
    throw ConfigError(path + ":" + std::to_string(ex.mark.line + 1) + ":" + std::to_string(ex.mark.column + 1) +
                      ": YAML syntax error: " + ex.msg + of);
  }
  if (!file.IsMap() || !file["joints"]) {
    throw ConfigError(markText(path, file) +
                      ": key 'joints': a DH table file is a mapping with a 'joints:' list of rows" + of);
  }
  DhTableFile t;
  t.convention = parseDhConvention(file, path);
  t.rows = parseDhRows(file["joints"], path);
  return t;
}

}  // namespace vmsim
