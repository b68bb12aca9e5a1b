#include "sim/model/include_tree.h"

#include <algorithm>
#include <filesystem>

#include "core/config/config_schema.h"
#include "core/io/text_file.h"

namespace vmsim {
namespace fs = std::filesystem;
namespace {

using tinyxml2::XMLElement;

std::string canonicalPath(const std::string& p) {
  std::error_code ec;
  const fs::path c = fs::weakly_canonical(fs::path(p), ec);
  return ec ? p : c.string();
}

}  // namespace

IncludeTree::IncludeTree(const std::string& path) : dir_(fs::path(path).parent_path().string()) {
  files.push_back(std::make_unique<XmlFile>(readXmlFile(path)));
  std::vector<std::string> stack{canonicalPath(path)};
  walk(*files.front(), *files.front()->doc->RootElement(), stack);
}

void IncludeTree::walk(XmlFile& f, XMLElement& e, std::vector<std::string>& stack) {
  for (XMLElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string(c->Name()) == "include")
      include(f, *c, stack);
    else
      walk(f, *c, stack);
  }
}

void IncludeTree::include(XmlFile& from, const XMLElement& e, std::vector<std::string>& stack) {
  const char* file = e.Attribute("file");
  if (!file || !*file) throw ConfigError(describeElement(from.path, e) + ": <include> needs a file=\"...\" attribute");
  const fs::path p = fs::path(file).is_absolute() ? fs::path(file) : fs::path(dir_) / file;
  const std::string path = p.lexically_normal().string();
  const std::string why = inputFileProblem(path);
  if (!why.empty()) throw ConfigError(describeElement(from.path, e) + ": included file '" + path + "' " + why);
  const std::string key = canonicalPath(path);
  const std::string here = describeElement(from.path, e);
  if (std::find(stack.begin(), stack.end(), key) != stack.end()) {
    throw ConfigError(here + ": '" + clipForMessage(file) +
                      "' includes itself (directly or through other includes); remove the <include>");
  }
  const auto before = std::find_if(seen_.begin(), seen_.end(), [&](const Seen& s) { return s.key == key; });
  if (before != seen_.end()) {
    throw ConfigError(here + ": '" + clipForMessage(file) + "' is already included at " + before->where +
                      "; MuJoCo includes a file at most once: remove one of the two <include>s");
  }
  if (files.size() >= kMaxModelFiles) {
    throw ConfigError(here + ": the model has more than " + std::to_string(kMaxModelFiles) +
                      " files; vmsim reads at most " + std::to_string(kMaxModelFiles) +
                      " (the main file and its includes: MuJoCo's in-memory file system holds 2000 files)");
  }
  seen_.push_back({key, from.path + ":" + std::to_string(e.GetLineNum())});
  files.push_back(std::make_unique<XmlFile>(readXmlFile(path)));
  XmlFile& inc = *files.back();
  if (std::string(inc.doc->RootElement()->Name()) != "mujoco") {
    throw ConfigError(describeElement(inc.path, *inc.doc->RootElement()) +
                      ": an included MJCF file needs the root element <mujoco>");
  }
  stack.push_back(key);
  walk(inc, *inc.doc->RootElement(), stack);
  stack.pop_back();
}

}  // namespace vmsim
