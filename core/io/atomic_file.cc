#include "core/io/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <sys/stat.h>
#include <unistd.h>

#include "core/io/abort_cleanup.h"

namespace vmsim {
namespace {

// "<path>.tmp.<pid>.<n><suffix>": unique within the process (n) and across processes (pid).
std::string temporaryName(const std::string& final_path, const std::string& suffix) {
  static std::atomic<unsigned> counter{0};
  return final_path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++) + suffix;
}

}  // namespace

std::string temporaryPathFor(const std::string& final_path, const std::string& suffix) {
  const std::size_t slash = final_path.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : final_path.substr(0, slash + 1);
  const std::string name = slash == std::string::npos ? final_path : final_path.substr(slash + 1);
  if (name.empty()) throw std::runtime_error("output path '" + final_path + "' names no file");
  struct stat st {};
  if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    throw std::runtime_error("cannot write '" + final_path + "': directory '" + dir + "' does not exist");
  }
  const std::string tmp = temporaryName(final_path, suffix);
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
    throw std::runtime_error("cannot rename '" + tmp_path + "' to '" + final_path + "': " + std::strerror(err));
  }
  unregisterTemporaryFile(tmp_path);
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)), tmp_path_(temporaryName(path_, "")) {
  registerTemporaryFile(tmp_path_);  // a second Ctrl-C (abort) removes it
  out_.open(tmp_path_, std::ios::binary | std::ios::trunc);
  if (!out_) {
    unregisterTemporaryFile(tmp_path_);
    throw std::runtime_error(path_ + ": cannot open for writing: " + std::strerror(errno));
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(tmp_path_.c_str());
  }
  unregisterTemporaryFile(tmp_path_);
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = static_cast<bool>(out_);
  out_.close();
  if (!ok) {
    std::remove(tmp_path_.c_str());
    committed_ = true;
    throw std::runtime_error(path_ + ": write failed (disk full?)");
  }
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp_path_.c_str());
    committed_ = true;
    throw std::runtime_error(path_ + ": cannot rename the finished file into place: " + why);
  }
  committed_ = true;
}

void writeFileAtomically(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

void ensureDirectory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw std::runtime_error(dir + ": cannot create the output directory" + (ec ? ": " + ec.message() : ""));
  }
}

}  // namespace vmsim
