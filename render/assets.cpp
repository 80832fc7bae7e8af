#include "render/assets.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace gdch::render {

namespace {

// the running program's folder ("" when the system does not say)
std::string ProgramFolder() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

}  // namespace

bool FileReadable(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f) std::fclose(f);
  return f != nullptr;
}

std::string AssetsDir() {
  if (const char* dir = std::getenv("GDCH_ASSETS_DIR"); dir && *dir) return dir;
  const std::string font = "/fonts/DejaVuSans.ttf";
  // an installed program's share/gdch/assets beside its bin/, wherever the prefix was moved;
  // else the source tree a build was configured from; else the configured install prefix
  const std::string program = ProgramFolder();
  if (!program.empty() && FileReadable(program + "/../share/gdch/assets" + font))
    return std::filesystem::weakly_canonical(program + "/../share/gdch/assets").string();
  if (FileReadable(GDCH_ASSETS_DIR + font)) return GDCH_ASSETS_DIR;
  return GDCH_INSTALLED_ASSETS_DIR;
}

std::string AssetFontPath() { return AssetsDir() + "/fonts/DejaVuSans.ttf"; }

std::string AssetMonoFontPath() { return AssetsDir() + "/fonts/DejaVuSansMono.ttf"; }

std::string AssetPalettePath() { return AssetsDir() + "/palette.txt"; }

std::string AssetDefaultLayoutPath() { return AssetsDir() + "/layout-default.txt"; }

}  // namespace gdch::render
