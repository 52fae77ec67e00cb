#pragma once
// OverlayList and CameraSpec to and from JSON, for the per-frame overlay log (overlays.jsonl)
// that lets `teletwin render` redraw a recorded trial frame for frame. Doubles round-trip exactly.

#include <nlohmann/json.hpp>

#include "core/camera_spec.h"
#include "render/overlay.h"

namespace teletwin {

nlohmann::json OverlaysToJson(const render::OverlayList& overlays);
// throws std::runtime_error naming the missing or malformed field
render::OverlayList OverlaysFromJson(const nlohmann::json& j);

nlohmann::json CameraToJson(const render::CameraSpec& camera);
render::CameraSpec CameraFromJson(const nlohmann::json& j);

}  // namespace teletwin
