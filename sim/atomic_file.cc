#include "sim/atomic_file.h"

#include "core/abort_cleanup.h"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace vmsim {

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), tmp_path_(path_ + ".tmp." + std::to_string(::getpid())) {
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
