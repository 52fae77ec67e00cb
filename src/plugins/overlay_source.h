#pragma once
// What a plugin shows in a rendered frame: overlays drawn from its own state (so what is shown is
// what was computed) and, for plugins that track the operator's head or headset, the operator's
// viewpoint. The video capture asks every plugin that implements these.

#include <optional>

#include "core/camera_spec.h"
#include "core/overlay.h"

namespace teletwin {

class OverlaySource {
 public:
  virtual ~OverlaySource() = default;
  // appends this plugin's overlays for the current state (world frame, metres)
  virtual void AddOverlays(render::OverlayList& overlays) const = 0;
};

class ViewpointSource {
 public:
  virtual ~ViewpointSource() = default;
  // the operator's viewpoint now (seed 000 eq. 3.2 head tracker, seed 003 headset), if known
  virtual std::optional<render::CameraSpec> OperatorViewpoint() const = 0;
};

}  // namespace teletwin
