// Reading a whole input file into a string (the read side of core/io/atomic_file.h's writes).
// Only regular files of at most a size limit are read: a device (/dev/zero), a FIFO or a
// directory would otherwise hang vmsim or fail deep inside a parser.
#pragma once

#include <cstdint>
#include <string>

namespace vmsim {

// The most bytes vmsim reads from one input file (config, sweep file, DH table, MJCF model).
constexpr std::uintmax_t kMaxInputFileBytes = 64ull << 20;  // 64 MiB
extern const char* const kInputFileRule;                    // "vmsim reads only regular files of at most 64 MiB"

// Why `path` is not a readable input file, or "" when it is a regular file (after symlinks)
// of at most max_bytes: "does not exist", "is a directory", "is not a regular file (a
// character device)", "is 2147483648 bytes, more than the 64 MiB that vmsim reads", ...
std::string inputFileProblem(const std::string& path, std::uintmax_t max_bytes = kMaxInputFileBytes);

// The file's bytes, unchanged, into *text. False (and *text empty) if it cannot be opened or
// inputFileProblem() objects; callers name the file and what it was for in their own error.
bool readTextFile(const std::string& path, std::string* text, std::uintmax_t max_bytes = kMaxInputFileBytes);

// readTextFile, or throws ConfigError "<path>: cannot read the <what>: <why>; vmsim reads only
// regular files of at most 64 MiB".
std::string readInputFile(const std::string& path, const std::string& what);

// Throws that ConfigError when inputFileProblem(path) is not "" (a file read by another
// library, e.g. the MJCF model MuJoCo parses).
void checkInputFile(const std::string& path, const std::string& what);

}  // namespace vmsim
