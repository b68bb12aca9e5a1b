#include "core/text_file.h"

#include <fstream>
#include <sstream>

namespace vmsim {

bool readTextFile(const std::string& path, std::string* text) {
  text->clear();
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::stringstream ss;
  ss << in.rdbuf();
  *text = ss.str();
  return true;
}

}  // namespace vmsim
