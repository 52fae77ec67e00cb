#include "view/glfw_window.h"

#include <GLFW/glfw3.h>

#include <cstdlib>
#include <memory>
#include <mutex>

namespace teletwin::view {
namespace {

// GLFW reports errors through one callback per process: the last message is kept for the
// exception that follows the failed call
std::mutex error_mutex;
std::string last_glfw_error;

void OnGlfwError(int code, const char* text) {
  std::lock_guard<std::mutex> lock(error_mutex);
  last_glfw_error = text ? text : ("GLFW error " + std::to_string(code));
}

std::string LastError() {
  std::lock_guard<std::mutex> lock(error_mutex);
  return last_glfw_error.empty() ? "no reason given" : last_glfw_error;
}

// glfwInit/glfwTerminate around the windows that are open (one live view per process in practice)
int open_windows = 0;

constexpr const char* kXvfbHint =
    "run it on a desktop or over `ssh -X`, or under a virtual X server: xvfb-run -a teletwin run SCENARIO --view";

std::string GlString(unsigned name) {
  // through GLFW's loader: the window's GL library, not the OSMesa one the process also links
  using GetString = const unsigned char* (*)(unsigned);
  auto get = reinterpret_cast<GetString>(glfwGetProcAddress("glGetString"));
  const unsigned char* s = get ? get(name) : nullptr;
  return s ? reinterpret_cast<const char*>(s) : "(unknown)";
}

// the window's context lent to a Renderer
class BorrowedWindow : public render::GlContext {
 public:
  explicit BorrowedWindow(GlfwWindow& w) : w_(w) {}
  void MakeCurrent() override { w_.MakeCurrent(); }
  const render::GlInfo& info() const override { return w_.info(); }
  bool HasWindow() const override { return true; }

 private:
  GlfwWindow& w_;
};

}  // namespace

render::GlContextFactory LendContext(GlfwWindow& window) {
  return [&window](int, int) { return std::make_unique<BorrowedWindow>(window); };
}

std::string NoDisplayReason() {
  const char* display = std::getenv("DISPLAY");
  if (display && *display) return "";
  return std::string("the live view needs an X display, and DISPLAY is not set; ") + kXvfbHint;
}

GlfwWindow::GlfwWindow(const WindowOptions& o) {
  if (o.width < 16 || o.height < 16 || o.width > 16384 || o.height > 16384)
    throw ViewError("live view: window size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                    " is outside 16x16 .. 16384x16384");
  if (const std::string why = NoDisplayReason(); !why.empty()) throw ViewError(why);
  glfwSetErrorCallback(OnGlfwError);
  if (open_windows == 0 && !glfwInit())
    throw ViewError("the live view cannot open the X display DISPLAY='" + std::string(std::getenv("DISPLAY")) +
                    "' (GLFW: " + LastError() + "); " + kXvfbHint);
  ++open_windows;
  glfwWindowHint(GLFW_SAMPLES, o.samples);
  glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, GLFW_TRUE);
  window_ = glfwCreateWindow(o.width, o.height, o.title.c_str(), nullptr, nullptr);
  if (!window_) {
    if (--open_windows == 0) glfwTerminate();
    throw ViewError("the live view cannot create a " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                    " OpenGL window on DISPLAY='" + std::getenv("DISPLAY") + "' (GLFW: " + LastError() + ")");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(o.vsync ? 1 : 0);
  info_ = {GlString(GL_RENDERER), GlString(GL_VERSION), GlString(GL_VENDOR)};
}

GlfwWindow::~GlfwWindow() {
  if (window_) glfwDestroyWindow(window_);
  if (--open_windows == 0) glfwTerminate();
}

void GlfwWindow::MakeCurrent() {
  if (glfwGetCurrentContext() != window_) glfwMakeContextCurrent(window_);
}

mjrRect GlfwWindow::Viewport() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {0, 0, w, h};
}

void GlfwWindow::SwapBuffers() { glfwSwapBuffers(window_); }

void GlfwWindow::PollEvents(double timeout_s) {
  if (timeout_s > 0) glfwWaitEventsTimeout(timeout_s);
  else glfwPollEvents();
}

bool GlfwWindow::CloseRequested() const { return glfwWindowShouldClose(window_); }

}  // namespace teletwin::view
