#pragma once
// The OpenGL context a Renderer draws with, behind a small interface: the off-screen OSMesa
// context (render/osmesa_context.h) and a window's context (the live view, src/view/) are the two
// implementations, so one Renderer draws the same scene, camera and overlays into either.

#include <functional>
#include <memory>
#include <string>

namespace teletwin::render {

// the OpenGL implementation behind a context (glGetString values)
struct GlInfo {
  std::string renderer;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version;   // GL_VERSION
  std::string vendor;    // GL_VENDOR
};

// an OpenGL context that MuJoCo's mjr_* functions can draw with
class GlContext {
 public:
  virtual ~GlContext() = default;
  // makes this context current in the calling thread (required before any mjr_* call)
  virtual void MakeCurrent() = 0;
  // renderer / version / vendor strings recorded at creation
  virtual const GlInfo& info() const = 0;
  // true: the context has a window (a default framebuffer on screen) that the Renderer draws
  // into (mjFB_WINDOW); false: MuJoCo's off-screen framebuffer (mjFB_OFFSCREEN)
  virtual bool HasWindow() const { return false; }
};

// makes the context of a renderer of width x height pixels; throws RenderError naming the reason
using GlContextFactory = std::function<std::unique_ptr<GlContext>(int width, int height)>;

}  // namespace teletwin::render
