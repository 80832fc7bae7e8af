// The folders the verbs write into: created with their parents (as `mkdir -p`), and removed
// again when a run is refused for bad input, so that a refused run leaves nothing behind.
#pragma once

#include <string>

namespace gdch::cli {

/// A verb's --out folder. Create() makes it and any missing parents, remembering the topmost
/// folder it made; RemoveCreated() removes that folder and everything in it (a run refused
/// for bad input), and does nothing when the folder existed before.
class OutputFolder {
 public:
  explicit OutputFolder(std::string path) : path_(std::move(path)) {}
  /// Creates the folder and `sub` inside it (when not empty); std::runtime_error saying why
  /// when it cannot.
  void Create(const std::string& sub = "");
  /// Removes what Create() made, if anything.
  void RemoveCreated();
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string created_;  // the topmost folder Create() made ("" when it made none)
};

/// Creates the folder holding the file `path` with its parents (for --out FILE).
void CreateParentFolder(const std::string& path);

}  // namespace gdch::cli
