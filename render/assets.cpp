#include "render/assets.h"

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace gdch::render {

namespace {

// the folder of the binary this code is in: the program's (bin/), or the Python module's
// (lib/python3/dist-packages/gdch/) when gdch is loaded into python ("" when unknown)
std::string BinaryFolder() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&AssetsDir), &info) && info.dli_fname && *info.dli_fname) {
    std::error_code ec;
    const std::filesystem::path binary = std::filesystem::canonical(info.dli_fname, ec);
    if (!ec) return binary.parent_path().string();
  }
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
  // an installed binary's share/gdch/assets in its prefix, wherever the prefix was moved
  // (a program in <prefix>/bin, the Python module in <prefix>/lib/python3/dist-packages/gdch);
  // else the source tree a build was configured from; else the configured install prefix
  const std::string binary = BinaryFolder();
  if (!binary.empty())
    for (const char* up : {"/..", "/../../../.."}) {
      const std::string dir = binary + up + "/share/gdch/assets";
      if (FileReadable(dir + font)) return std::filesystem::weakly_canonical(dir).string();
    }
  if (FileReadable(GDCH_ASSETS_DIR + font)) return GDCH_ASSETS_DIR;
  return GDCH_INSTALLED_ASSETS_DIR;
}

std::string AssetFontPath() { return AssetsDir() + "/fonts/DejaVuSans.ttf"; }

std::string AssetMonoFontPath() { return AssetsDir() + "/fonts/DejaVuSansMono.ttf"; }

std::string AssetPalettePath() { return AssetsDir() + "/palette.txt"; }

std::string AssetDefaultLayoutPath() { return AssetsDir() + "/layout-default.txt"; }

}  // namespace gdch::render
