// gdch-studio: the window layer (GLFW, the ImGui GLFW and OpenGL 3 backends), command-line
// options, script replay, screenshots, autosave and settings. Everything else is Studio.
//   gdch-studio [FILE] [--screenshot OUT.png] [--frames N] [--script FILE]
#define GLFW_INCLUDE_NONE
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/studio/studio_script.h"
#include "app/studio/studio_ui.h"
#include "core/base/printable_text.h"
#include "core/base/atomic_file.h"
#include "core/base/input_error.h"
#include "core/io/scenario_json.h"
#include "core/scenario/scenario_templates.h"
#include "render/assets.h"
#include "render/offscreen_renderer.h"
#include "render/palette.h"

namespace fs = std::filesystem;
using namespace gdch;
using namespace gdch::studio;

namespace {

struct Options {
  std::string file, screenshot, script;
  int frames = -1;  // run this many frames, then quit (with --screenshot: shot of the last)
  // --screenshot alone: the shot waits for the first solve to finish (at most kSolveWait_s)
  bool shot_after_solve = false;
  static constexpr double kSolveWait_s = 120.0;
  double autosave_s = -1.0;  // -1: 30 s interactively, off in automated runs
};

int Usage(const char* message) {
  if (message) std::fprintf(stderr, "gdch-studio: %s\n", message);
  std::fprintf(
      message ? stderr : stdout,
      "usage: gdch-studio [FILE] [--screenshot OUT.png] [--frames N] [--script FILE] [--autosave "
      "S]\n"
      "  FILE              a scenario to open (default: the lt template)\n"
      "  --screenshot OUT  write a PNG of the window after the last frame and quit (alone: once\n"
      "                    the document is solved, at most 120 s, or at the 5th frame without\n"
      "                    a solve)\n"
      "  --frames N        run N frames, then quit\n"
      "  --script FILE     replay UI actions (docs/studio.md) one per frame, then quit\n"
      "  --autosave S      write the recovery file every S seconds while there are unsaved\n"
      "                    changes (default 30; off in automated runs unless given)\n");
  return message ? 2 : 0;
}

// where settings, recent files and the recovery file live
fs::path ConfigDir() {
  const char* xdg = std::getenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  fs::path dir =
      xdg && *xdg ? fs::path(xdg) / "gdch" : fs::path(home ? home : "/tmp") / ".config" / "gdch";
  std::error_code ec;
  fs::create_directories(dir, ec);
  return dir;
}

// a settings file, written atomically; a failure loses only the setting, said on stderr
void SaveText(const fs::path& file, const std::string& text) {
  try {
    WriteFileAtomic(file.string(), text);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gdch-studio: cannot save %s: %s\n", file.string().c_str(), e.what());
  }
}

// a settings file's text ("" when it does not exist)
std::string ReadText(const fs::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void SaveRecent(const fs::path& file, const std::vector<std::string>& recent) {
  std::string text;
  for (const std::string& r : recent) text += r + "\n";
  SaveText(file, text);
}

std::vector<std::string> LoadRecent(const fs::path& file) {
  std::vector<std::string> out;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(line);
  return out;
}

// a PNG of the default framebuffer
void Screenshot(const std::string& path, int width, int height) {
  render::Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(static_cast<size_t>(width) * height * 4);
  std::vector<unsigned char> rows(image.rgba.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  // GL rows run bottom-up
  for (int y = 0; y < height; ++y)
    std::copy_n(rows.begin() + static_cast<long>(y) * width * 4, width * 4,
                image.rgba.begin() + static_cast<long>(height - 1 - y) * width * 4);
  WriteFileAtomic(path, render::EncodePng(image));
}

// [SECTION] command line and inputs

// the options from the command line; -1 to go on, else the exit code (usage printed)
int ParseArguments(int argc, char** argv, Options* o) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= argc) throw std::runtime_error(std::string(name) + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "--help" || a == "-h") return Usage(nullptr);
      if (a == "--screenshot")
        o->screenshot = value("--screenshot");
      else if (a == "--script")
        o->script = value("--script");
      else if (a == "--autosave") {
        const std::string v = value("--autosave");
        char* end = nullptr;
        o->autosave_s = std::strtod(v.c_str(), &end);
        if (*end || !(o->autosave_s > 0.0)) return Usage("--autosave: expected seconds > 0");
      } else if (a == "--frames") {
        const std::string v = value("--frames");
        char* end = nullptr;
        o->frames = static_cast<int>(std::strtol(v.c_str(), &end, 10));
        if (*end || o->frames < 1) return Usage("--frames: expected a whole number >= 1");
      } else if (a.rfind("--", 0) == 0)
        return Usage(("unknown option " + a).c_str());
      else if (o->file.empty())
        o->file = a;
      else
        return Usage(("unexpected argument " + a).c_str());
    } catch (const std::exception& e) {
      return Usage(e.what());
    }
  }
  // a screenshot alone (no --frames, no script) is taken once the first frames are drawn and
  // the solve they started has finished, so that it shows the solved picture
  if (!o->screenshot.empty() && o->frames < 0 && o->script.empty()) {
    o->frames = 5;
    o->shot_after_solve = true;
  }
  return -1;
}

// the document and the script, before any window (bad input exits 2 with no window); -1 to
// go on, else the exit code
int LoadInputs(const Options& o, Scenario* scenario, std::vector<ScriptAction>* script) {
  try {
    *scenario = o.file.empty() ? BuildScenarioFromTemplate("lt", {}) : LoadScenarioFile(o.file);
    if (!o.script.empty()) *script = ParseScript(ReadFile(o.script), o.script);
  } catch (const InputError& e) {
    std::fprintf(stderr, "gdch-studio: %s%s\n",
                 o.file.empty() || !o.script.empty() ? "" : (o.file + ": ").c_str(),
                 PrintableText(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gdch-studio: %s\n", PrintableText(e.what()).c_str());
    return 2;
  }
  return -1;
}

// [SECTION] the window

// an OpenGL 3.3 core window with ImGui on it, its settings in the file `ini` (kept alive by
// the caller; null: none); null, with the reason on stderr, when there is no display or context
GLFWwindow* OpenWindow(bool automated, const char* ini) {
  if (!glfwInit()) {
    std::fprintf(stderr, "gdch-studio: cannot initialise GLFW (no display? run under xvfb-run)\n");
    return nullptr;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  // the window opens at the size of the screen's work area (what panels and task bars leave)
  int x = 0, y = 0, width = 1400, height = 900;
  if (GLFWmonitor* monitor = glfwGetPrimaryMonitor()) glfwGetMonitorWorkarea(monitor, &x, &y, &width, &height);
  width = std::max(width, 800);
  height = std::max(height, 600);
  GLFWwindow* window = glfwCreateWindow(width, height, "gdch studio", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "gdch-studio: cannot create an OpenGL 3.3 window\n");
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(automated ? 0 : 1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = ini;
  if (!render::FileReadable(render::AssetFontPath()))
    std::fprintf(stderr, "gdch-studio: %s not found; using the built-in font\n", render::AssetFontPath().c_str());
  ImGui::StyleColorsLight();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330");
  return window;
}

void CloseWindow(GLFWwindow* window) {
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
}

// [SECTION] the frame loop

// One run of the studio's window: the frame loop with script replay, figure export,
// screenshots, the title and autosave.
class StudioRun {
 public:
  StudioRun(Options& o, Studio& studio, std::vector<ScriptAction> script, GLFWwindow* window,
            fs::path recovery, double autosave_s)
      : o_(o),
        studio_(studio),
        script_(std::move(script)),
        window_(window),
        recovery_(std::move(recovery)),
        autosave_s_(autosave_s),
        automated_(!o.script.empty() || o.frames > 0 || !o.screenshot.empty()),
        last_autosave_(std::chrono::steady_clock::now()) {}

  // the frames until the window closes, the script ends or a quit is asked; the exit code
  int Run() {
    while (!glfwWindowShouldClose(window_)) {
      ApplyUiScale();
      // scripted frames run flat out; a user's at most 60 a second, without spinning a core
      if (interactive_)
        glfwWaitEventsTimeout(1.0 / 60.0);
      else
        glfwPollEvents();
      ImGui_ImplOpenGL3_NewFrame();
      ImGui_ImplGlfw_NewFrame();
      ImGui::NewFrame();
      // one script action per frame, so every action is drawn
      if (next_action_ < script_.size()) Replay(script_[next_action_++]);
      studio_.Frame();
      ImGui::Render();
      ExportIfAsked();
      ShowTitle();
      int w = 0, h = 0;
      glfwGetFramebufferSize(window_, &w, &h);
      glViewport(0, 0, w, h);
      glClearColor(0.93f, 0.93f, 0.92f, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
      ++frame_;
      const bool last = !interactive_ && ((o_.frames > 0 && frame_ >= o_.frames && SolveSettled()) ||
                                          (!o_.script.empty() && next_action_ >= script_.size() && o_.frames <= frame_));
      ScreenshotIfAsked(last, w, h);
      glfwSwapBuffers(window_);
      Autosave();
      if (glfwWindowShouldClose(window_) && (!automated_ || interactive_) && studio_.state.dirty()) {
        glfwSetWindowShouldClose(window_, GLFW_FALSE);  // ask first
        studio_.RequestDocumentAction({DocumentAction::Kind::kQuit, ""});
      }
      if (studio_.requests.quit || last) break;
    }
    return exit_code_;
  }

 private:
  // a script failure: reported with its line, the run ends with exit code 1
  void Fail(const ScriptAction& a, const std::string& message) {
    std::fprintf(stderr, "gdch-studio: %s: line %d: %s\n", o_.script.c_str(), a.line,
                 message.c_str());
    exit_code_ = 1;
    studio_.requests.quit = true;
  }

  void Replay(const ScriptAction& a) {
    if (a.verb == "screenshot") {
      studio_.requests.screenshot_path = a.args[0];
    } else if (a.verb == "quit") {
      studio_.requests.quit = true;
    } else if (a.verb == "open") {
      studio_.open_panel = a.args[0];
    } else if (a.verb == "estimate") {
      // what the Population panel's Open does, the panel brought to the front
      if (!studio_.OpenEstimate(a.args[0])) return Fail(a, studio_.estimate_error);
      studio_.open_panel = "Population";
    } else if (a.verb == "export") {
      studio_.requests.export_path = a.args[0];
    } else if (a.verb == "recover") {
      // what the Recover dialog's Restore does
      if (studio_.recovery_offer.empty()) return Fail(a, "recover: no recovery file was offered");
      studio_.state.Reset(LoadScenarioFile(studio_.recovery_offer));
      studio_.recovery_offer.clear();
      studio_.fit_pending = true;
    } else if (a.verb == "time") {
      // what the timeline does: the played branch at that time, vehicles within the step
      if (!studio_.ShowTime(std::atof(a.args[0].c_str()))) return Fail(a, "time: solve first");
    } else if (a.verb == "interactive") {
      // the rest is the user's: the run goes on after the script, and closing with unsaved
      // edits asks, as in a session without a script
      interactive_ = true;
    } else if (a.verb == "frames") {
      o_.frames = frame_ + std::atoi(a.args[0].c_str());
    } else {
      const std::string e = RunScriptAction(studio_.state, a);
      if (!e.empty()) Fail(a, a.verb + ": " + e);
    }
  }

  // a figure export renders into a framebuffer object of the window's context
  void ExportIfAsked() {
    if (studio_.requests.export_path.empty()) return;
    try {
      studio_.ExportFigure(studio_.requests.export_path, 1600, 1200);
      studio_.Notify("exported " + studio_.requests.export_path);
    } catch (const std::exception& e) {
      if (!o_.script.empty()) {
        std::fprintf(stderr, "gdch-studio: export %s: %s\n", studio_.requests.export_path.c_str(),
                     e.what());
        exit_code_ = 1;
        studio_.requests.quit = true;
      }
      studio_.error = e.what();
    }
    studio_.requests.export_path.clear();
  }

  // the window title names the document and marks unsaved changes
  // the interface at the chosen text size (first: the monitor's content scale): the font
  // rasterised at that size, widgets scaled alike, the canvas's text and lines too
  void ApplyUiScale() {
    Layout& layout = studio_.layout;
    if (layout.ui_scale <= 0.0f) {
      float x = 1.0f, y = 1.0f;
      glfwGetWindowContentScale(window_, &x, &y);
      layout.ui_scale = std::clamp(std::max(x, y), Layout::kMinUiScale, Layout::kMaxUiScale);
    }
    if (layout.ui_scale == applied_scale_) return;
    applied_scale_ = layout.ui_scale;
    ImGuiIO& io = ImGui::GetIO();
    io.Fonts->Clear();
    const std::string font = render::AssetFontPath(), mono = render::AssetMonoFontPath();
    if (render::FileReadable(font)) {
      io.Fonts->AddFontFromFileTTF(font.c_str(), 15.0f * applied_scale_);
      // the second font: the monospaced face for tables (PushMonospace), when it is there
      if (render::FileReadable(mono)) io.Fonts->AddFontFromFileTTF(mono.c_str(), 14.0f * applied_scale_);
    } else {
      ImFontConfig config;
      config.SizePixels = 13.0f * applied_scale_;
      io.Fonts->AddFontDefault(&config);
    }
    ImGui_ImplOpenGL3_DestroyFontsTexture();
    ImGui_ImplOpenGL3_CreateFontsTexture();
    ImGuiStyle style;
    ImGui::StyleColorsLight(&style);
    // framed fields and check boxes: white on the light panels would hide them
    style.FrameBorderSize = 1.0f;
    style.ScaleAllSizes(applied_scale_);
    ImGui::GetStyle() = style;
    studio_.view.pixel_scale = applied_scale_;
  }

  void ShowTitle() {
    const std::string title =
        "gdch studio - " +
        (studio_.state.file_path().empty() ? std::string("(unsaved)") : studio_.state.file_path()) +
        (studio_.state.dirty() ? " *" : "");
    if (title == shown_title_) return;
    glfwSetWindowTitle(window_, title.c_str());
    shown_title_ = title;
  }

  // with a screenshot alone: true once no solve has run for two frames (the solved picture
  // drawn) or the wait is over; always true otherwise
  bool SolveSettled() {
    if (!o_.shot_after_solve) return true;
    idle_frames_ = studio_.state.solve_job().running() ? 0 : idle_frames_ + 1;
    const double waited_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    if (waited_s > Options::kSolveWait_s) {
      std::fprintf(stderr, "gdch-studio: the solve is still running after %.0f s; the screenshot shows it unfinished\n",
                   waited_s);
      return true;
    }
    return idle_frames_ >= 2;
  }

  void ScreenshotIfAsked(bool last, int w, int h) {
    if (studio_.requests.screenshot_path.empty() && !(last && !o_.screenshot.empty())) return;
    const std::string path =
        studio_.requests.screenshot_path.empty() ? o_.screenshot : studio_.requests.screenshot_path;
    try {
      Screenshot(path, w, h);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "gdch-studio: screenshot %s: %s\n", path.c_str(), e.what());
      exit_code_ = 1;
    }
    studio_.requests.screenshot_path.clear();
  }

  // the recovery file, every autosave_s seconds while there are unsaved changes
  void Autosave() {
    if (!(autosave_s_ > 0.0 && studio_.state.dirty() &&
          studio_.state.history().revision() != autosaved_revision_ &&
          std::chrono::steady_clock::now() - last_autosave_ >
              std::chrono::duration<double>(autosave_s_)))
      return;
    try {
      SaveScenarioFile(studio_.state.scenario(), recovery_.string());
      autosaved_revision_ = studio_.state.history().revision();
    } catch (const std::exception&) {
    }
    last_autosave_ = std::chrono::steady_clock::now();
  }

  Options& o_;
  Studio& studio_;
  const std::vector<ScriptAction> script_;
  GLFWwindow* const window_;
  const fs::path recovery_;
  const double autosave_s_;
  const bool automated_;
  bool interactive_ = false;  // a script's `interactive` handed the window to the user
  float applied_scale_ = -1.0f;
  int exit_code_ = 0;
  size_t next_action_ = 0;
  int frame_ = 0;
  int idle_frames_ = 0;
  const std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_autosave_;
  long autosaved_revision_ = -1;
  std::string shown_title_;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (const int code = ParseArguments(argc, argv, &o); code >= 0) return code;
  Scenario scenario;
  std::vector<ScriptAction> script;
  if (const int code = LoadInputs(o, &scenario, &script); code >= 0) return code;
  const bool automated = !o.script.empty() || o.frames > 0 || !o.screenshot.empty();
  // a script that hands the window to the user (`interactive`) makes a user's session: its
  // settings are read and kept
  const bool user_settings =
      !automated || std::any_of(script.begin(), script.end(), [](const ScriptAction& a) { return a.verb == "interactive"; });
  const double autosave_s = o.autosave_s > 0.0 ? o.autosave_s : automated ? 0.0 : 30.0;

  const fs::path config = ConfigDir();
  const std::string ini = (config / "studio.ini").string();
  // (scripted runs leave settings alone)
  GLFWwindow* window = OpenWindow(automated, user_settings ? ini.c_str() : nullptr);
  if (!window) return 1;

  Studio studio(scenario);
  std::string palette_warning;
  studio.palette = render::AssetPalette(&palette_warning);
  if (!palette_warning.empty()) std::fprintf(stderr, "gdch-studio: %s\n", palette_warning.c_str());
  // the default arrangement as shipped (a broken file: the built-in one, said on stderr)
  const std::string default_layout = render::AssetDefaultLayoutPath();
  if (render::FileReadable(default_layout)) {
    if (!Layout::TryParse(ReadText(default_layout), Layout(), &studio.default_layout))
      std::fprintf(stderr, "gdch-studio: %s is not a layout; using the built-in one\n", default_layout.c_str());
  }
  studio.layout = studio.default_layout;
  // the shipped scenarios: beside the working folder, else in the source tree built from,
  // else the installed ones
  studio.scenario_dirs = {"scenarios", GDCH_SCENARIOS_DIR, GDCH_INSTALLED_SCENARIOS_DIR};
  if (!o.file.empty()) {
    studio.state.Open(o.file);
    studio.AddRecent(o.file);
  }
  const fs::path recovery = config / "recovery.json";
  if (user_settings) {
    // the saved layout, its selected tabs in front; a broken or older file: the default
    studio.layout = Layout::Parse(ReadText(config / "layout.txt"), studio.default_layout);
    for (const std::string& tab : studio.layout.selected)
      if (!tab.empty() && studio.layout.visible(tab)) studio.layout.Show(tab);
    studio.recent = LoadRecent(config / "recent.txt");
    if (!o.file.empty()) studio.AddRecent(o.file);
  }
  // a recovery file left by a session that did not end cleanly is offered back
  std::error_code recovery_ec;
  if (autosave_s > 0.0 && fs::exists(recovery, recovery_ec))
    studio.recovery_offer = recovery.string();
  const int exit_code = StudioRun(o, studio, std::move(script), window, recovery, autosave_s).Run();

  // a clean end: settings kept, the recovery file removed
  if (user_settings) {
    SaveRecent(config / "recent.txt", studio.recent);
    SaveText(config / "layout.txt", studio.layout.Serialize());
  }
  if (autosave_s > 0.0) {
    std::error_code ec;
    fs::remove(recovery, ec);
  }
  studio.state.solve_job().Cancel();
  studio.state.solve_job().Wait();
  CloseWindow(window);
  return exit_code;
}
