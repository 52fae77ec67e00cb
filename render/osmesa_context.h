#pragma once
// RAII OSMesa (software OpenGL) context for off-screen rendering without an X server.
// The context is always created explicitly as OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, NULL)
// and the GL strings are recorded, so a result file shows which renderer produced the pixels.

#include <GL/osmesa.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "render/gl_context.h"

namespace teletwin::render {

// creates the raw OSMesa context; replaceable to inject failures in tests
using OsmesaCreateFn = std::function<OSMesaContext()>;

// the default creator: OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, NULL)
OSMesaContext CreateDefaultOsmesaContext();

// an OSMesa context with its own RGBA window buffer of width x height pixels
class OsmesaContext : public GlContext {
 public:
  // creates the context and makes it current in the calling thread; throws RenderError naming the
  // step and the size when creation or MakeCurrent fails, or when the size exceeds the GL limits
  OsmesaContext(int width, int height, const OsmesaCreateFn& create = {});
  ~OsmesaContext() override;
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // makes this context current in the calling thread (required before any mjr_* call)
  void MakeCurrent() override;

  // renderer / version / vendor strings recorded at creation
  const GlInfo& info() const override { return info_; }
  int width() const { return width_; }    // pixels
  int height() const { return height_; }  // pixels

 private:
  int width_;
  int height_;
  OSMesaContext ctx_ = nullptr;
  std::vector<uint8_t> buffer_;  // window buffer (height x width x 4)
  GlInfo info_;
};

}  // namespace teletwin::render
