// A model file and every file its <include>s bring in, parsed (tinyxml2) before MuJoCo sees
// them. Includes resolve against the main file's directory, as MuJoCo resolves them. MuJoCo
// includes each file at most once, so vmsim refuses, at once, a file included a second time
// (naming both <include> lines) and a file that includes itself; the walk therefore reads
// each file once, whatever the fan-out of the includes (nine files each including the next
// ten times are nine files, not 10^8 visits).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "sim/model/xml_document.h"

namespace vmsim {

// The most files one model may have (the main file and its includes).
constexpr std::size_t kMaxModelFiles = 1000;

class IncludeTree {
 public:
  // Reads `path` and its includes, depth first. Throws ConfigError "<file>:<line>: <include>:
  // ..." for an include without file=, a missing or unreadable file, a file included twice,
  // an include of itself, more than kMaxModelFiles files, or an included file whose root is
  // not <mujoco>.
  explicit IncludeTree(const std::string& path);

  std::vector<std::unique_ptr<XmlFile>> files;  // [0] = the main file, then in include order

 private:
  struct Seen {
    std::string key;    // canonical path
    std::string where;  // "<file>:<line>" of the <include> that brought it
  };
  std::string dir_;
  std::vector<Seen> seen_;

  void walk(XmlFile& f, tinyxml2::XMLElement& e, std::vector<std::string>& stack);
  void include(XmlFile& from, const tinyxml2::XMLElement& e, std::vector<std::string>& stack);
};

}  // namespace vmsim
