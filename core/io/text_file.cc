#include "core/io/text_file.h"

#include <cerrno>
#include <cstring>
#include <fstream>

#include <sys/stat.h>

#include "core/config/config_error.h"

namespace vmsim {
namespace {

std::string kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "is a directory";
  if (S_ISCHR(mode)) return "is not a regular file (a character device)";
  if (S_ISBLK(mode)) return "is not a regular file (a block device)";
  if (S_ISFIFO(mode)) return "is not a regular file (a FIFO / pipe)";
  if (S_ISSOCK(mode)) return "is not a regular file (a socket)";
  return "is not a regular file";
}

std::string limitText(std::uintmax_t max_bytes) {
  return max_bytes % (1u << 20) == 0 ? std::to_string(max_bytes >> 20) + " MiB" : std::to_string(max_bytes) + " bytes";
}

}  // namespace

const char* const kInputFileRule = "vmsim reads only regular files of at most 64 MiB";

std::string inputFileProblem(const std::string& path, std::uintmax_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    return errno == ENOENT ? "does not exist" : std::string("cannot be opened: ") + std::strerror(errno);
  }
  if (!S_ISREG(st.st_mode)) return kindOf(st.st_mode);
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) {
    return "is " + std::to_string(st.st_size) + " bytes, more than the " + limitText(max_bytes) + " that vmsim reads";
  }
  return "";
}

bool readTextFile(const std::string& path, std::string* text, std::uintmax_t max_bytes) {
  text->clear();
  if (!inputFileProblem(path, max_bytes).empty()) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  // Bounded even if the file grows while it is read.
  std::string buf(1 << 16, '\0');
  while (in.read(buf.data(), static_cast<std::streamsize>(buf.size())) || in.gcount() > 0) {
    text->append(buf.data(), static_cast<std::size_t>(in.gcount()));
    if (text->size() > max_bytes) {
      text->clear();
      return false;
    }
  }
  return true;
}

void checkInputFile(const std::string& path, const std::string& what) {
  const std::string why = inputFileProblem(path);
  if (!why.empty()) {
    throw ConfigError(path + ": cannot read the " + what + ": it " + why + "; " + kInputFileRule);
  }
}

std::string readInputFile(const std::string& path, const std::string& what) {
  checkInputFile(path, what);
  std::string text;
  if (!readTextFile(path, &text)) {
    throw ConfigError(path + ": cannot read the " + what + ": " + std::strerror(errno));
  }
  return text;
}

}  // namespace vmsim
