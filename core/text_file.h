// Reading a whole file into a string (the read side of core/atomic_file.h's writes).
#pragma once

#include <string>

namespace vmsim {

// The file's bytes, unchanged, into *text. False (and *text empty) if it cannot be opened;
// callers name the file and what it was for in their own error.
bool readTextFile(const std::string& path, std::string* text);

}  // namespace vmsim
