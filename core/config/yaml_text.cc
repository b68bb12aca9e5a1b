#include "core/config/yaml_text.h"

#include <set>
#include <utility>
#include <vector>

#include "core/config/config_error.h"
#include "core/config/config_schema.h"

namespace vmsim {
namespace {

// The mark as "LINE:COLUMN" (1-based).
std::string lineColumn(const YAML::Mark& m) { return std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1); }

// A key as the dotted path names it: its text, or its flow form when it is not a scalar.
std::string keyText(const YAML::Node& key) { return key.IsScalar() ? key.Scalar() : valueText(key); }

class DuplicateFinder {
 public:
  std::optional<DuplicateKey> find(const YAML::Node& node, const std::string& path) {
    if (!node.IsMap() && !node.IsSequence()) return std::nullopt;
    const YAML::Mark m = node.Mark();
    // A node with a mark is visited once (an alias is its anchor's node, at the anchor's mark).
    if (!m.is_null() && !visited_.insert({m.line, m.column}).second) return std::nullopt;
    if (node.IsSequence()) {
      std::size_t i = 0;
      for (const auto& item : node) {
        if (auto d = find(item, path + "[" + std::to_string(i++) + "]")) return d;
      }
      return std::nullopt;
    }
    std::vector<std::pair<std::string, YAML::Mark>> seen;  // the keys of this mapping so far
    for (const auto& kv : node) {
      const std::string k = keyText(kv.first);
      const std::string key = path.empty() ? k : path + "." + k;
      for (const auto& [name, mark] : seen) {
        if (name == k) return DuplicateKey{key, mark, kv.first.Mark()};
      }
      seen.emplace_back(k, kv.first.Mark());
      if (auto d = find(kv.second, key)) return d;
    }
    return std::nullopt;
  }

 private:
  std::set<std::pair<int, int>> visited_;  // (line, column) of the containers walked
};

// The line (0-based) of `text`, or "" past its end.
std::string lineOf(const std::string& text, int line) {
  std::size_t start = 0;
  for (int l = 0; l < line; ++l) {
    start = text.find('\n', start);
    if (start == std::string::npos) return "";
    ++start;
  }
  const std::size_t end = text.find('\n', start);
  return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

bool indentsWithTab(const std::string& line) {
  const std::size_t first = line.find_first_not_of(" \t");
  return line.substr(0, first).find('\t') != std::string::npos;
}

// " : line L indents with a tab; ..." when line `line` (0-based) or the one before does.
std::string tabNote(const std::string& text, int line) {
  for (int l : {line, line - 1}) {
    if (l >= 0 && indentsWithTab(lineOf(text, l))) {
      return ": line " + std::to_string(l + 1) + " indents with a tab; YAML indents with spaces only";
    }
  }
  return "";
}

}  // namespace

std::optional<DuplicateKey> findDuplicateKey(const YAML::Node& node, const std::string& prefix) {
  return DuplicateFinder().find(node, prefix);
}

std::string duplicateKeyText(const DuplicateKey& d) {
  std::string at;
  if (d.first.is_null() || d.second.is_null()) {
    at = "";
  } else if (d.first.line == d.second.line) {
    at = ", at columns " + std::to_string(d.first.column + 1) + " and " + std::to_string(d.second.column + 1) +
         " of line " + std::to_string(d.first.line + 1);
  } else {
    at = ", at lines " + std::to_string(d.first.line + 1) + " and " + std::to_string(d.second.line + 1);
  }
  return "key '" + clipForMessage(d.key) + "': given twice" + at +
         "; a key may appear once in a mapping, and the second copy would be ignored: remove one";
}

YAML::Node parseYamlText(const std::string& text, const std::string& file, const std::string& note) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& ex) {
    throw ConfigError(file + ":" + lineColumn(ex.mark) + ": YAML syntax error: " + ex.msg +
                      tabNote(text, ex.mark.line) + note);
  }
  if (const std::optional<DuplicateKey> d = findDuplicateKey(root)) {
    throw ConfigError(file + ":" + lineColumn(d->second) + ": " + duplicateKeyText(*d) + note);
  }
  return root;
}

}  // namespace vmsim
