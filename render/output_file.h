// Write-to-temporary-then-rename, so a final output name only ever holds a complete file.
#pragma once

#include <string>

namespace vmsim::render {

// Temporary name in the same directory as `final_path` (".<name>.part-<pid>-<n>" + `suffix`),
// so rename() onto the final name is atomic. Throws if the directory does not exist. The
// name is registered for removal on an abort (core/abort_cleanup.h) until publishFile() or
// discardFile().
std::string temporaryPathFor(const std::string& final_path, const std::string& suffix = "");

// Removes the temporary file (an output that failed).
void discardFile(const std::string& tmp_path);

// rename(tmp, final); throws std::runtime_error naming both paths on failure.
void publishFile(const std::string& tmp_path, const std::string& final_path);

}  // namespace vmsim::render
