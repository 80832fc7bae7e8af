// Off-screen rendering with no window system: an EGL context (Mesa's surfaceless platform
// on machines without a GPU, the vendor driver's device platform where there is one), a
// framebuffer object, Dear ImGui's OpenGL 3 backend, glReadPixels.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/assets.h"
#include "render/scene.h"
#include "render/view_transform.h"

namespace gdch::render {

/// An RGBA8 image, rows top to bottom.
struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba;
  Color At(int x, int y) const {
    const size_t k = (static_cast<size_t>(y) * width + x) * 4;
    return Color{rgba[k], rgba[k + 1], rgba[k + 2], rgba[k + 3]};
  }
};

class OffscreenRenderer {
 public:
  /// Which OpenGL context draws.
  enum class Context {
    kOwnEgl,   // its own EGL display and 3.3 core context (headless: the CLI, tests)
    kCurrent,  // the context current on this thread (a window's, e.g. the studio's)
  };
  /// With kOwnEgl, opens an EGL display and a 3.3 core context; throws std::runtime_error
  /// with a clear message when no EGL display can be opened. With kCurrent, a 3.3 core
  /// context must be current and stay current while the renderer is used.
  /// Text is set in the TrueType font at `font_path` (default: the interface font of assets/,
  /// AssetFontPath), the same as the studio's; Dear ImGui's built-in bitmap font when the
  /// file cannot be read.
  explicit OffscreenRenderer(Context context = Context::kOwnEgl, const std::string& font_path = AssetFontPath());
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// Draws the scene through the view on `background` into a framebuffer object and reads
  /// the pixels back; the default framebuffer is bound again afterwards.
  Image Render(const Scene& scene, const ViewTransform& view, Color background);
  /// "Mesa ... llvmpipe", for logs.
  std::string Describe() const;

 private:
  struct State;
  static void OpenEglContext(State& s);
  std::unique_ptr<State> state_;
};

/// PNG bytes of an image (stb_image_write; deterministic).
std::string EncodePng(const Image& image);

}  // namespace gdch::render
