// Files that appear whole or not at all: every output of vmsim (log.csv, summary.json, sweep
// tables, plots, PNG frames, the video) is written under a temporary name in the same
// directory, "<path>.tmp.<pid>.<n><suffix>", and renamed onto <path> when complete.
// (<n> counts temporaries within the process; `suffix` keeps the extension a tool such as
// ffmpeg or gnuplot reads the format from.)
#pragma once

#include <fstream>
#include <string>

namespace vmsim {

// The temporary name for `final_path` (above). Throws std::runtime_error when the path names
// no file or its directory does not exist. The name is registered for removal on an abort
// (core/io/abort_cleanup.h) until publishFile() or discardFile().
std::string temporaryPathFor(const std::string& final_path, const std::string& suffix = "");

// Removes the temporary file (an output that failed) and unregisters it.
void discardFile(const std::string& tmp_path);

// rename(tmp, final); on failure removes tmp and throws std::runtime_error naming both paths.
void publishFile(const std::string& tmp_path, const std::string& final_path);

// A stream onto temporaryPathFor(path): commit() renames it into place; destroyed
// uncommitted (an error or exception on the way), the temporary is removed.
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
