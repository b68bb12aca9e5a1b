#include "core/config/yaml_emit.h"

#include <cstring>

namespace vmsim {
namespace {

// A scalar yaml-cpp writes as it is, in block and in flow context: letters, digits and
// "_.+-/", not a lone "-" and not one of yaml-cpp's null spellings (which it quotes).
bool isPlainScalar(const std::string& s) {
  if (s.empty() || s.size() > 200 || s == "-" || s == "null" || s == "Null" || s == "NULL") return false;
  for (const char ch : s) {
    const bool ok = (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
                    std::strchr("_.+-/", ch) != nullptr;
    if (!ok) return false;
  }
  return true;
}

// True when every node under `node` is written without yaml-cpp's help: plain scalars and
// nulls without tags, sequences and maps of them (plain keys).
bool isPlainTree(const YAML::Node& node) {
  const std::string& tag = node.Tag();
  if (!tag.empty() && tag != "?" && tag != "!") return false;
  switch (node.Type()) {
    case YAML::NodeType::Null: return true;
    case YAML::NodeType::Scalar: return isPlainScalar(node.Scalar());
    case YAML::NodeType::Sequence:
      for (const YAML::Node& item : node)
        if (!isPlainTree(item)) return false;
      return true;
    case YAML::NodeType::Map:
      for (const auto& kv : node)
        if (!kv.first.IsScalar() || !isPlainTree(kv.first) || !isPlainTree(kv.second)) return false;
      return true;
    default: return false;
  }
}

// A plain tree in flow style: ~, text, [a, b], {k: v, ...}.
void appendFlow(std::string* out, const YAML::Node& node) {
  if (node.IsScalar()) {
    *out += node.Scalar();
    return;
  }
  if (!node.IsSequence() && !node.IsMap()) {
    *out += '~';
    return;
  }
  *out += node.IsSequence() ? '[' : '{';
  bool first = true;
  for (const auto& item : node) {
    if (!first) *out += ", ";
    first = false;
    if (node.IsSequence()) {
      appendFlow(out, item);
    } else {
      *out += item.first.Scalar();
      *out += ": ";
      appendFlow(out, item.second);
    }
  }
  *out += node.IsSequence() ? ']' : '}';
}

void appendPlainEntry(std::string* out, const std::string& key, const YAML::Node& value, int indent) {
  out->append(static_cast<std::size_t>(indent), ' ');
  *out += key;
  *out += ':';
  const bool block_map = value.IsMap() && value.size() > 0 && value.Style() != YAML::EmitterStyle::Flow;
  if (block_map) {
    *out += '\n';
    for (const auto& kv : value) appendPlainEntry(out, kv.first.Scalar(), kv.second, indent + 2);
    return;
  }
  *out += ' ';
  appendFlow(out, value);
  *out += '\n';
}

// yaml-cpp's own text for the entry, each line indented.
void appendEmittedEntry(std::string* out, const std::string& key, const YAML::Node& value, int indent) {
  YAML::Emitter em;
  em.SetSeqFormat(YAML::Flow);
  em << YAML::BeginMap << YAML::Key << key << YAML::Value << value << YAML::EndMap;
  const std::string text = em.c_str();
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    out->append(static_cast<std::size_t>(indent), ' ');
    out->append(text, start, end - start);
    *out += '\n';
    start = end + 1;
  }
}

}  // namespace

void appendYamlEntry(std::string* out, const std::string& key, const YAML::Node& value, int indent) {
  if (isPlainScalar(key) && isPlainTree(value)) {
    appendPlainEntry(out, key, value, indent);
  } else {
    appendEmittedEntry(out, key, value, indent);
  }
}

}  // namespace vmsim
