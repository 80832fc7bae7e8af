// Crash-safe file output.
#pragma once

#include <string>

namespace gdch {

/// Writes `contents` to `path` atomically: a temporary file in the same folder is written,
/// flushed to disk and renamed over `path`, then the folder is flushed so that the rename
/// survives a power loss. On failure the previous file is left intact and
/// std::runtime_error says why.
void WriteFileAtomic(const std::string& path, const std::string& contents);

/// Reads a whole file; throws std::runtime_error with the system's reason on failure.
std::string ReadFile(const std::string& path);

}  // namespace gdch
