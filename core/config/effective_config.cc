#include "core/config/effective_config.h"

#include <filesystem>
#include <sstream>
#include <vector>

#include "core/config/yaml_emit.h"

namespace vmsim {
namespace {

namespace fs = std::filesystem;

// The schema's default of entry `index`, parsed once per thread (sweep workers share no
// yaml-cpp node).
const YAML::Node& schemaDefault(std::size_t index) {
  static thread_local const std::vector<YAML::Node> parsed = [] {
    std::vector<YAML::Node> d;
    for (const SchemaEntry& e : configSchema())
      d.push_back(e.default_yaml[0] == '\0' ? YAML::Node() : YAML::Load(e.default_yaml));
    return d;
  }();
  return parsed[index];
}

std::string absolutePath(const std::string& base_dir, const std::string& path) {
  fs::path p(path);
  if (p.is_relative()) p = fs::path(base_dir) / p;
  return fs::absolute(p).lexically_normal().string();
}

// The schema's keys as nested sections, in schema order (a section where its first key is):
// each item a key of its section, either a schema entry or a subsection.
struct Section {
  struct Item {
    std::string name;
    int entry = -1;    // index into configSchema(), or -1 for a subsection
    int section = -1;  // index into the layout's sections
  };
  std::vector<Item> items;
};

int childSection(std::vector<Section>* layout, int parent, const std::string& name) {
  for (const Section::Item& it : (*layout)[static_cast<size_t>(parent)].items)
    if (it.entry < 0 && it.name == name) return it.section;
  layout->emplace_back();
  const int child = static_cast<int>(layout->size()) - 1;
  (*layout)[static_cast<size_t>(parent)].items.push_back({name, -1, child});
  return child;
}

// Section 0 is the document.
const std::vector<Section>& schemaLayout() {
  static const std::vector<Section> layout = [] {
    std::vector<Section> l(1);
    const std::vector<SchemaEntry>& schema = configSchema();
    for (std::size_t i = 0; i < schema.size(); ++i) {
      const std::string key = schema[i].key;
      int section = 0;
      std::size_t start = 0;
      for (std::size_t dot = key.find('.'); dot != std::string::npos; dot = key.find('.', start)) {
        section = childSection(&l, section, key.substr(start, dot - start));
        start = dot + 1;
      }
      l[static_cast<size_t>(section)].items.push_back({key.substr(start), static_cast<int>(i), -1});
    }
    return l;
  }();
  return layout;
}

// The child of a config map under a scalar key `name`, or an undefined node. The keys are
// compared as text: yaml-cpp's map[name] converts every key it passes to a string first.
YAML::Node childOf(const YAML::Node& map, const std::string& name) {
  if (!map.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  for (const auto& kv : map) {
    if (kv.first.IsScalar() && kv.first.Scalar() == name) return kv.second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

// The value the run used for schema entry `index` (`given` the file's node or undefined):
// the file's, else the default; paths absolute. Undefined where the key has no value. (No
// Node is assigned to another here: yaml-cpp's assignment merges the two nodes' memory, which
// would tie every run's tree to the thread's parsed defaults.)
YAML::Node usedValue(const Config& c, std::size_t index, const YAML::Node& given) {
  const SchemaEntry& e = configSchema()[index];
  if (!given.IsDefined()) {
    if (e.default_yaml[0] == '\0') return given;  // optional without a default (e.g. model.dh)
    // model.site's default "ee" does not apply with model.body: both would be refused.
    if (std::string(e.key) == "model.site" && childOf(childOf(c.tree, "model"), "body").IsDefined()) {
      return given;
    }
  }
  const YAML::Node value = given.IsDefined() ? given : schemaDefault(index);
  if ((e.type == ValueType::Path || e.type == ValueType::DhTable) && value.IsScalar()) {
    return YAML::Node(absolutePath(c.base_dir, value.as<std::string>()));
  }
  if (e.type == ValueType::PathList && value.IsSequence()) {
    YAML::Node paths(YAML::NodeType::Sequence);
    for (const auto& p : value) paths.push_back(absolutePath(c.base_dir, p.as<std::string>()));
    return paths;
  }
  return value;
}

// Appends the entries of layout section `s` (its config map `given`) at `indent`; a section
// with no value at all is left out.
void appendSection(std::string* out, const Config& c, int s, const YAML::Node& given, int indent) {
  for (const Section::Item& it : schemaLayout()[static_cast<size_t>(s)].items) {
    const YAML::Node child = childOf(given, it.name);
    if (it.entry >= 0) {
      const YAML::Node value = usedValue(c, static_cast<size_t>(it.entry), child);
      if (value.IsDefined()) appendYamlEntry(out, it.name, value, indent);
      continue;
    }
    std::string body;
    appendSection(&body, c, it.section, child, indent + 2);
    if (body.empty()) continue;
    out->append(static_cast<size_t>(indent), ' ');
    *out += it.name + ":\n" + body;
  }
}

}  // namespace

std::string effectiveConfigYaml(const Config& c, const std::string& header) {
  std::string text;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) text += "# " + line + "\n";
  appendSection(&text, c, 0, c.tree, 0);
  return text;
}

}  // namespace vmsim
