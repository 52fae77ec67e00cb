#pragma once
// Injection of the overlay primitives (core/overlay.h) that plugins fill from their own state (virtual fixtures, targets, forces,
// the operator's hand, a ghost of a commanded configuration) and that the renderer injects into
// the MuJoCo scene after mjv_updateScene. All positions are in the world frame, in metres.

#include <array>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

#include "core/overlay.h"
#include "core/types.h"

namespace teletwin::render {

// appends the geometric primitives (not texts, not ghosts) to scn as decor geoms; returns the
// number that did not fit into scn->maxgeom (0 when all were added)
int AddOverlayGeoms(const OverlayList& overlays, mjvScene* scn);

// mjr_overlay grid position for a corner
int CornerToGridPos(OverlayText::Corner corner);

}  // namespace teletwin::render
