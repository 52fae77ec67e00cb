#pragma once
// Renderer of one MuJoCo model: owns the GL context (OSMesa off-screen by default, or a window's
// context through RenderOptions::make_context), mjvScene, mjvOption and mjrContext, and turns an
// mjData + camera + overlays into an RGB image with top-down rows, or draws them into a window.

#include <memory>
#include <span>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/camera_spec.h"
#include "render/image.h"
#include "render/osmesa_context.h"
#include "render/overlay.h"
#include "twin/mujoco_model.h"

namespace teletwin::render {

// what and how to render; sizes in pixels
struct RenderOptions {
  int width = 640;           // image width, pixels
  int height = 480;          // image height, pixels
  bool shadows = true;       // mjRND_SHADOW (costly in software GL)
  bool reflections = true;   // mjRND_REFLECTION
  bool skybox = true;        // mjRND_SKYBOX
  int multisamples = -1;     // MSAA samples of the off-screen buffer; -1: the model's offsamples
  int shadow_size = -1;      // shadow map size, pixels; -1: the model's vis.quality.shadowsize
  int max_geom = 4000;       // mjvScene capacity: model geoms + ghosts + overlay primitives
  OsmesaCreateFn create_context;  // empty: CreateDefaultOsmesaContext()
  // another GL context (a window's, the live view); empty: an OsmesaContext of width x height
  // made with create_context. A context with a window is drawn into (mjFB_WINDOW).
  GlContextFactory make_context;
};

// renders frames of one model (the model must outlive the renderer); not thread-safe, and every
// call must come from the thread that constructed it (the OSMesa context is current there)
class Renderer {
 public:
  // creates the context and the GPU-side model; throws RenderError / MujocoError with the reason
  Renderer(const mjModel* m, const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // renders d seen from camera with overlays into *out (resized to width x height, rows
  // top-down); returns the number of overlay geoms that did not fit into max_geom (0: all drawn).
  // d is only read (mjv_updateScene uses its stack as scratch and restores it).
  int Render(const mjData& d, const CameraSpec& camera, const OverlayList& overlays, Image* out);
  // draws d seen from camera with overlays into the viewport of the current buffer (the
  // off-screen buffer, or the window's back buffer for a context with a window), texts included;
  // returns the overlay geoms dropped. Render() is Draw() over the whole image + ReadPixels().
  int Draw(const mjData& d, const CameraSpec& camera, const OverlayList& overlays, const mjrRect& viewport);
  // reads the viewport of the current buffer back into *out (rows top-down, RGB8)
  void ReadPixels(const mjrRect& viewport, Image* out);
  // convenience: renders without overlays into a new image
  Image Render(const mjData& d, const CameraSpec& camera);

  // one image per camera of the same state (e.g. scene camera + operator's head view)
  std::vector<Image> RenderMany(const mjData& d, std::span<const CameraSpec> cameras,
                                const OverlayList& overlays);

  // the GL implementation in use (recorded in result files)
  GlContext& context() { return *context_; }
  const GlInfo& gl_info() const { return context_->info(); }
  int width() const { return options_.width; }    // pixels
  int height() const { return options_.height; }  // pixels
  // the scene after the last Render (geoms, lights, camera[0..1]); for tests and tools
  const mjvScene& scene() const { return scn_; }
  // options of the scene (visualisation flags); change before Render to show joints, contacts...
  mjvOption& vis_option() { return opt_; }

 private:
  void BuildScene(const mjData& d, const CameraSpec& camera);
  void ApplyPoseCamera(const CameraSpec& camera);
  int AddGhosts(const OverlayList& overlays);

  const mjModel* m_;
  RenderOptions options_;
  std::unique_ptr<GlContext> context_;
  mjvScene scn_;
  mjvOption opt_;
  mjvPerturb pert_;
  mjrContext con_;
  DataPtr ghost_data_;               // scratch data for ghost configurations
  std::vector<unsigned char> flip_;  // bottom-up readback (height x width x 3)
  std::string text_, text2_;         // one corner's stacked texts, reused from frame to frame
};

}  // namespace teletwin::render
