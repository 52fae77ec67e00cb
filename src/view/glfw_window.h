#pragma once
// A GLFW window with its OpenGL (GLX) context, as a render::GlContext: the live view's Renderer
// draws into it with the same code that draws the off-screen videos (render/renderer.h).
// All calls come from the thread that made the window (GLFW's rule: the main thread).

#include <mujoco/mujoco.h>

#include <stdexcept>
#include <string>

#include "render/gl_context.h"

struct GLFWwindow;

namespace teletwin::view {

// an error of the live view (no display, no GL context); the message names DISPLAY or the reason
struct ViewError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct WindowOptions {
  int width = 1280;        // window size, screen pixels
  int height = 720;
  std::string title = "teletwin";
  int samples = 0;         // MSAA samples of the window's framebuffer (0: none)
  bool vsync = false;      // swap interval 1 (false: 0; the view paces itself)
};

class GlfwWindow : public render::GlContext {
 public:
  // opens the window and makes its context current; throws ViewError naming DISPLAY when there
  // is no X display (with the hint to run under xvfb-run), or GLFW's own reason
  explicit GlfwWindow(const WindowOptions& options);
  ~GlfwWindow() override;
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  void MakeCurrent() override;
  const render::GlInfo& info() const override { return info_; }
  bool HasWindow() const override { return true; }

  // the framebuffer's size in pixels as a viewport (changes when the window is resized)
  mjrRect Viewport() const;
  void SwapBuffers();
  // processes pending window events (callbacks), waiting at most timeout_s for one
  void PollEvents(double timeout_s);
  // true once the user closed the window (the window manager's close button)
  bool CloseRequested() const;
  GLFWwindow* Handle() { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
  render::GlInfo info_;
};

// a Renderer's context factory that lends it this window's context (the window outlives the
// Renderer): RenderOptions::make_context = LendContext(window)
render::GlContextFactory LendContext(GlfwWindow& window);

// why the live view cannot open a window here ("" when DISPLAY is set); for early checks
std::string NoDisplayReason();

}  // namespace teletwin::view
