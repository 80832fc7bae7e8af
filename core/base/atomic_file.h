// Crash-safe file output.
#pragma once

#include <fstream>
#include <ostream>
#include <string>

namespace gdch {

/// Writes `contents` to `path` atomically: a temporary file in the same folder is written,
/// flushed to disk and renamed over `path`, then the folder is flushed so that the rename
/// survives a power loss. On failure the previous file is left intact and
/// std::runtime_error says why.
void WriteFileAtomic(const std::string& path, const std::string& contents);

/// A file written as a stream and put in place atomically, for outputs too large to hold:
/// the text goes to a temporary file beside `path`; Commit() flushes it to disk, renames it
/// over `path` and flushes the folder. Destroyed without Commit(), the temporary is removed
/// and `path` is left as it was. std::runtime_error says why when a step fails.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  std::ostream& stream() { return out_; }
  void Commit();

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

/// Reads a whole file; throws std::runtime_error with the system's reason on failure.
std::string ReadFile(const std::string& path);

}  // namespace gdch
