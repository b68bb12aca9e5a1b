#include "core/config/effective_config.h"

#include <filesystem>
#include <sstream>
#include <vector>

namespace vmsim {
namespace {

namespace fs = std::filesystem;

// The node at a dotted key of `node` from `start` on, read through const nodes (a non-const
// yaml-cpp Node assigned to another rebinds the tree's node itself).
YAML::Node find(const YAML::Node& node, const std::string& key, std::size_t start) {
  const std::size_t dot = key.find('.', start);
  const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
  if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node child = node[part];
  if (!child) return YAML::Node(YAML::NodeType::Undefined);
  return dot == std::string::npos ? child : find(child, key, dot + 1);
}

// A copy of the node at a dotted key of `root` (changing it leaves the tree alone), or an
// undefined node.
YAML::Node lookup(const YAML::Node& root, const std::string& key) {
  const YAML::Node found = find(root, key, 0);
  return found.IsDefined() ? YAML::Clone(found) : found;
}

// The schema's default of entry `index`, parsed once per thread (sweep workers share no
// yaml-cpp node); a copy of it.
YAML::Node schemaDefault(std::size_t index) {
  static thread_local const std::vector<YAML::Node> parsed = [] {
    std::vector<YAML::Node> d;
    for (const SchemaEntry& e : configSchema())
      d.push_back(e.default_yaml[0] == '\0' ? YAML::Node() : YAML::Load(e.default_yaml));
    return d;
  }();
  return YAML::Clone(parsed[index]);
}

std::string absolutePath(const std::string& base_dir, const std::string& path) {
  fs::path p(path);
  if (p.is_relative()) p = fs::path(base_dir) / p;
  return fs::absolute(p).lexically_normal().string();
}

// Defaults that do not apply when another key is given: the end effector is a site (model.site,
// default "ee") or a body (model.body), never both.
bool defaultOverridden(const YAML::Node& tree, const std::string& key) {
  return key == "model.site" && lookup(tree, "model.body").IsDefined();
}

// out[a][b]...[z] = value for the key "a.b....z" (a top-level key such as tasks, a section
// key, or a key of a subsection such as vehicle.buoyancy.volume), creating the maps.
void setNested(YAML::Node* out, const std::string& key, const YAML::Node& value) {
  std::vector<YAML::Node> chain{*out};
  std::size_t start = 0;
  for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
    const std::string part = key.substr(start, dot - start);
    if (!chain.back()[part]) chain.back()[part] = YAML::Node(YAML::NodeType::Map);
    chain.push_back(chain.back()[part]);
    start = dot + 1;
  }
  chain.back()[key.substr(start)] = value;
}

}  // namespace

std::string effectiveConfigYaml(const Config& c, const std::string& header) {
  YAML::Node out(YAML::NodeType::Map);
  const std::vector<SchemaEntry>& schema = configSchema();
  for (std::size_t i = 0; i < schema.size(); ++i) {
    const SchemaEntry& e = schema[i];
    const std::string key = e.key;
    YAML::Node value = lookup(c.tree, key);
    if (!value.IsDefined()) {
      if (e.default_yaml[0] == '\0') continue;  // optional without a default (e.g. model.dh)
      if (defaultOverridden(c.tree, key)) continue;
      value = schemaDefault(i);
    }
    if ((e.type == ValueType::Path || e.type == ValueType::DhTable) && value.IsScalar()) {
      value = YAML::Node(absolutePath(c.base_dir, value.as<std::string>()));
    }
    if (e.type == ValueType::PathList && value.IsSequence()) {
      YAML::Node paths(YAML::NodeType::Sequence);
      for (const auto& p : value) paths.push_back(absolutePath(c.base_dir, p.as<std::string>()));
      value = paths;
    }
    setNested(&out, key, value);
  }
  YAML::Emitter em;
  em.SetSeqFormat(YAML::Flow);
  em << out;
  std::ostringstream text;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) text << "# " << line << "\n";
  text << em.c_str() << "\n";
  return text.str();
}

}  // namespace vmsim
