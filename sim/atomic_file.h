// Files that appear whole or not at all: written to "<path>.tmp.<pid>" in the same
// directory, then renamed onto <path> by commit(). Destroyed uncommitted -> removed.
#pragma once

#include <fstream>
#include <string>

namespace vmsim {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws std::runtime_error naming the path
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  void commit();  // flush, close, rename; throws on failure
  const std::string& path() const { return path_; }

 private:
  std::string path_, tmp_path_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes `text` to `path` atomically.
void writeFileAtomically(const std::string& path, const std::string& text);

// Creates the directory (and parents); throws std::runtime_error naming it.
void ensureDirectory(const std::string& dir);

}  // namespace vmsim
