#include "app/cli/output_folder.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace gdch::cli {

namespace fs = std::filesystem;

namespace {

// the topmost folder of `dir` that does not exist yet ("" when it exists)
std::string FirstMissing(const fs::path& dir) {
  std::error_code ec;
  fs::path missing;
  for (fs::path p = fs::absolute(dir, ec).lexically_normal(); !p.empty() && !fs::exists(p, ec);
       p = p.parent_path()) {
    missing = p;
    if (p == p.parent_path()) break;
  }
  return missing.string();
}

void CreateFolders(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw std::runtime_error("cannot create the folder " + dir.string() + ": " +
                             (ec ? ec.message() : "a file of that name is in the way"));
}

}  // namespace

void OutputFolder::Create(const std::string& sub) {
  const std::string missing = FirstMissing(path_);
  CreateFolders(path_);
  if (created_.empty()) created_ = missing;
  if (!sub.empty()) CreateFolders(fs::path(path_) / sub);
}

void OutputFolder::RemoveCreated() {
  if (created_.empty()) return;
  std::error_code ec;
  fs::remove_all(created_, ec);
  created_.clear();
}

void CreateParentFolder(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) CreateFolders(parent);
}

}  // namespace gdch::cli
