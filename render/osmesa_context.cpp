#include "render/osmesa_context.h"

#include <GL/gl.h>

#include <string>

#include "render/render_error.h"

namespace teletwin::render {
namespace {

std::string GlString(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "(unknown)";
}

std::string SizeText(int w, int h) { return std::to_string(w) + "x" + std::to_string(h); }

}  // namespace

OSMesaContext CreateDefaultOsmesaContext() {
  return OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
}

OsmesaContext::OsmesaContext(int width, int height, const OsmesaCreateFn& create)
    : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw RenderError("OSMesa context: invalid size " + SizeText(width, height) +
                      " (width and height must be positive)");
  }
  ctx_ = create ? create() : CreateDefaultOsmesaContext();
  if (!ctx_) {
    throw RenderError("OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, NULL) failed for " +
                      SizeText(width, height) + " (is libosmesa6 installed and working?)");
  }
  // the window buffer limit comes from Mesa; check before allocating the buffer
  buffer_.assign(4, 0);
  if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, 1, 1)) {
    OSMesaDestroyContext(ctx_);
    throw RenderError("OSMesaMakeCurrent failed for a 1x1 probe buffer");
  }
  GLint max_w = 0, max_h = 0;
  OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &max_w);
  OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &max_h);
  if ((max_w > 0 && width > max_w) || (max_h > 0 && height > max_h)) {
    OSMesaDestroyContext(ctx_);
    throw RenderError("OSMesa context: requested size " + SizeText(width, height) +
                      " exceeds the OSMesa maximum " + SizeText(max_w, max_h));
  }
  buffer_.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(ctx_);
    throw RenderError("OSMesaMakeCurrent failed for a " + SizeText(width, height) + " buffer");
  }
  // MuJoCo renders into a framebuffer object of the same size: check the GL limit too
  GLint max_rb = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_rb);
  if (max_rb > 0 && (width > max_rb || height > max_rb)) {
    OSMesaDestroyContext(ctx_);
    throw RenderError("OSMesa context: requested size " + SizeText(width, height) +
                      " exceeds GL_MAX_RENDERBUFFER_SIZE " + std::to_string(max_rb));
  }
  info_ = {GlString(GL_RENDERER), GlString(GL_VERSION), GlString(GL_VENDOR)};
}

OsmesaContext::~OsmesaContext() {
  if (ctx_) OSMesaDestroyContext(ctx_);
}

void OsmesaContext::MakeCurrent() {
  if (OSMesaGetCurrentContext() == ctx_) return;
  if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw RenderError("OSMesaMakeCurrent failed for a " + SizeText(width_, height_) + " buffer");
  }
}

}  // namespace teletwin::render
