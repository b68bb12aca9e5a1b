#include "core/config/dh_table_file.h"

#include <yaml-cpp/yaml.h>

#include "core/config/config.h"
#include "core/config/config_where.h"
#include "core/config/yaml_text.h"
#include "core/io/text_file.h"

namespace vmsim {

DhTableFile loadDhTableFile(const std::string& path, const std::string& named_by) {
  const std::string of = named_by.empty() ? "" : " (the DH table of " + named_by + ")";
  const std::string text = readInputFile(path, "DH table");  // regular files of at most 64 MiB
  const YAML::Node file = parseYamlText(text, path, of);     // syntax errors, keys given twice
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
