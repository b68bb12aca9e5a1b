// Helpers for sweep tests: a fresh temporary directory, sweep files written inline against
// the repo's configs (base paths absolute), whole files read back as bytes.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "tests/repo_path.h"

namespace vmsim::testing {

// A new empty directory under $TMPDIR (or /tmp), removed by the destructor.
class TempDir {
 public:
  TempDir() {
    const char* base = std::getenv("TMPDIR");
    std::string pattern = std::string(base && *base ? base : "/tmp") + "/vmsim_sweep_test_XXXXXX";
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

inline void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw std::runtime_error("cannot write " + path);
}

inline std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// "base: <repo>/configs/<base>\n" + body, written to dir/name; returns the path.
inline std::string writeSweep(const TempDir& dir, const std::string& name, const std::string& body,
                              const std::string& base = "planar2_tracking.yaml") {
  const std::string path = dir / name;
  writeText(path, "base: " + repoPath("configs/" + base) + "\n" + body);
  return path;
}

}  // namespace vmsim::testing
