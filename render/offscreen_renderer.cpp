#include "render/offscreen_renderer.h"

#include <cstdio>
#include <cstdlib>

#define GL_GLEXT_PROTOTYPES
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>
#include <GL/glext.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

#include <stdexcept>

#include "render/assets.h"
#include "render/imgui_canvas.h"

namespace gdch::render {

struct OffscreenRenderer::State {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  ImGuiContext* imgui = nullptr;
  GLuint fbo = 0, color = 0;
  int width = 0, height = 0;
  bool own_egl = true;
};

namespace {

EGLDisplay OpenDisplay() {
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display) {
    // Mesa without a window system (llvmpipe where there is no GPU)
    EGLDisplay d =
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
    // a vendor driver's device platform (for example NVIDIA's, which has no surfaceless platform)
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (query_devices) {
      EGLDeviceEXT devices[8];
      EGLint count = 0;
      if (query_devices(8, devices, &count)) {
        for (EGLint k = 0; k < count; ++k) {
          d = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[k], nullptr);
          if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
        }
      }
    }
  }
  EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
  if (d != EGL_NO_DISPLAY && eglInitialize(d, nullptr, nullptr)) return d;
  return EGL_NO_DISPLAY;
}

}  // namespace

namespace {

// the renderer has its own ImGui context; whoever called it (the studio) gets theirs back
struct KeepImGuiContext {
  ImGuiContext* previous = ImGui::GetCurrentContext();
  ~KeepImGuiContext() {
    if (previous) ImGui::SetCurrentContext(previous);
  }
};

}  // namespace

OffscreenRenderer::OffscreenRenderer(Context context, const std::string& font_path)
    : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.own_egl = context == Context::kOwnEgl;
  if (s.own_egl) OpenEglContext(s);
  const KeepImGuiContext keep;
  s.imgui = ImGui::CreateContext();
  ImGui::SetCurrentContext(s.imgui);
  ImGui::GetIO().IniFilename = nullptr;
  // the studio's font, rasterised large enough that figure text scales down cleanly
  if (FileReadable(font_path)) ImGui::GetIO().Fonts->AddFontFromFileTTF(font_path.c_str(), 26.0f);
  ImGui::GetIO().DisplaySize = ImVec2(64, 64);
  if (!ImGui_ImplOpenGL3_Init("#version 330 core"))
    throw std::runtime_error("Dear ImGui's OpenGL 3 backend failed to start");
}

void OffscreenRenderer::OpenEglContext(State& s) {
  s.display = OpenDisplay();
  if (s.display == EGL_NO_DISPLAY)
    throw std::runtime_error(
        "no EGL display could be opened for off-screen rendering (install Mesa: libegl-mesa0 "
        "libgl1-mesa-dri)");
  if (!eglBindAPI(EGL_OPENGL_API)) throw std::runtime_error("EGL cannot bind the OpenGL API");
  const EGLint config_attr[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  eglChooseConfig(s.display, config_attr, &config, 1, &configs);
  const EGLint context_attr[] = {EGL_CONTEXT_MAJOR_VERSION,
                                 3,
                                 EGL_CONTEXT_MINOR_VERSION,
                                 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                 EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                 EGL_NONE};
  s.context = eglCreateContext(s.display, configs > 0 ? config : EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT,
                               context_attr);
  if (s.context == EGL_NO_CONTEXT)
    throw std::runtime_error("EGL could not create an OpenGL 3.3 core context");
  if (!eglMakeCurrent(s.display, EGL_NO_SURFACE, EGL_NO_SURFACE, s.context))
    throw std::runtime_error("EGL could not make the context current without a surface");
}

OffscreenRenderer::~OffscreenRenderer() {
  State& s = *state_;
  const KeepImGuiContext keep;
  ImGui::SetCurrentContext(s.imgui);
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(s.imgui);
  if (s.fbo) glDeleteFramebuffers(1, &s.fbo);
  if (s.color) glDeleteTextures(1, &s.color);
  if (!s.own_egl) return;
  eglMakeCurrent(s.display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(s.display, s.context);
  eglTerminate(s.display);
}

std::string OffscreenRenderer::Describe() const {
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(renderer ? renderer : "?") + ", OpenGL " + (version ? version : "?");
}

Image OffscreenRenderer::Render(const Scene& scene, const ViewTransform& view, Color background) {
  State& s = *state_;
  const KeepImGuiContext keep;
  ImGui::SetCurrentContext(s.imgui);
  if (s.own_egl) eglMakeCurrent(s.display, EGL_NO_SURFACE, EGL_NO_SURFACE, s.context);
  // a colour target of the view's size
  if (s.width != view.width_px || s.height != view.height_px) {
    if (s.fbo) glDeleteFramebuffers(1, &s.fbo);
    if (s.color) glDeleteTextures(1, &s.color);
    glGenTextures(1, &s.color);
    glBindTexture(GL_TEXTURE_2D, s.color);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, view.width_px, view.height_px, 0, GL_RGBA,
                 GL_UNSIGNED_BYTE, nullptr);
    glGenFramebuffers(1, &s.fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, s.fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, s.color, 0);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw std::runtime_error("the off-screen framebuffer is incomplete");
    s.width = view.width_px;
    s.height = view.height_px;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, s.fbo);

  // the same draw-list code as the studio's canvas
  ImGuiIO& io = ImGui::GetIO();
  io.DisplaySize = ImVec2(static_cast<float>(view.width_px), static_cast<float>(view.height_px));
  io.DeltaTime = 1.0f / 60.0f;
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  ImGuiCanvas canvas(ImGui::GetBackgroundDrawList());
  DrawScene(scene, view, canvas);
  ImGui::Render();
  glViewport(0, 0, view.width_px, view.height_px);
  glClearColor(background.r / 255.0f, background.g / 255.0f, background.b / 255.0f,
               background.a / 255.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

  // read back, bottom-up rows flipped to top-down
  Image image;
  image.width = view.width_px;
  image.height = view.height_px;
  std::vector<uint8_t> raw(static_cast<size_t>(image.width) * image.height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, image.width, image.height, GL_RGBA, GL_UNSIGNED_BYTE, raw.data());
  image.rgba.resize(raw.size());
  const size_t row = static_cast<size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y)
    std::copy_n(&raw[(image.height - 1 - y) * row], row, &image.rgba[y * row]);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return image;
}

std::string EncodePng(const Image& image) {
  std::string out;
  stbi_write_png_to_func(
      [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<char*>(data), size);
      },
      &out, image.width, image.height, 4, image.rgba.data(), image.width * 4);
  return out;
}

}  // namespace gdch::render
