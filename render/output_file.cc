#include "render/output_file.h"

#include "core/abort_cleanup.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace vmsim::render {

std::string temporaryPathFor(const std::string& final_path, const std::string& suffix) {
  static std::atomic<unsigned> counter{0};
  const std::size_t slash = final_path.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : final_path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? final_path : final_path.substr(slash + 1);
  if (name.empty()) throw std::runtime_error("output path '" + final_path + "' names no file");
  struct stat st {};
  if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    throw std::runtime_error("cannot write '" + final_path + "': directory '" + dir +
                             "' does not exist");
  }
  const std::string prefix = slash == std::string::npos ? "" : dir;
  const std::string tmp = prefix + "." + name + ".part-" + std::to_string(getpid()) + "-" +
                          std::to_string(counter++) + suffix;
  registerTemporaryFile(tmp);  // an abort (second Ctrl-C) removes it
  return tmp;
}

void discardFile(const std::string& tmp_path) {
  std::remove(tmp_path.c_str());
  unregisterTemporaryFile(tmp_path);
}

void publishFile(const std::string& tmp_path, const std::string& final_path) {
  if (std::rename(tmp_path.c_str(), final_path.c_str()) != 0) {
    const int err = errno;
    discardFile(tmp_path);
    throw std::runtime_error("cannot rename '" + tmp_path + "' to '" + final_path +
                             "': " + std::strerror(err));
  }
  unregisterTemporaryFile(tmp_path);
}

}  // namespace vmsim::render
