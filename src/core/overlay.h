#pragma once
// Overlay primitives that plugins fill from their own state (virtual fixtures, targets, forces,
// the operator's hand, a ghost of a commanded configuration). A light header (Eigen only): plugins
// include it without linking the render layer, which injects them into the MuJoCo scene
// (render/overlay.h). All positions are in the world frame, in metres.

#include <array>
#include <string>
#include <vector>

#include "core/types.h"

namespace teletwin::render {

// colour with alpha, each channel in [0, 1]; alpha < 1 draws transparent
using Rgba = std::array<float, 4>;

// a sphere of radius_m centred at p_World_m
struct OverlaySphere {
  Vec3 p_World_m = Vec3::Zero();
  double radius_m = 0.01;
  Rgba rgba{1, 0, 0, 1};
};

// a connector between two points: capsule, cylinder or line
struct OverlaySegment {
  enum class Shape { kCapsule, kCylinder, kLine };
  Vec3 from_World_m = Vec3::Zero();
  Vec3 to_World_m = Vec3::UnitX();
  double width_m = 0.005;  // radius of capsule / cylinder, m (line: width in pixels)
  Shape shape = Shape::kCapsule;
  Rgba rgba{1, 1, 0, 1};
};

// an arrow from tail to head (e.g. a force, scaled by the plugin)
struct OverlayArrow {
  Vec3 tail_World_m = Vec3::Zero();
  Vec3 head_World_m = Vec3::UnitZ();
  double width_m = 0.005;  // shaft radius, m
  Rgba rgba{0, 1, 0, 1};
};

// a box with half sizes, centred at p_World_m with orientation R_World_box
struct OverlayBox {
  Vec3 p_World_m = Vec3::Zero();
  Mat3 R_World_box = Mat3::Identity();
  Vec3 half_size_m{0.05, 0.05, 0.05};
  Rgba rgba{0, 0, 1, 0.5f};
};

// a rectangle (plane patch) in the box frame's x-y plane, e.g. a virtual wall
struct OverlayQuad {
  Vec3 p_World_m = Vec3::Zero();
  Mat3 R_World_quad = Mat3::Identity();  // the quad normal is the z column
  double half_x_m = 0.1;
  double half_y_m = 0.1;
  Rgba rgba{0, 1, 1, 0.4f};
};

// a text block in a corner of the image (mjr_overlay); `text2` is a second, right column
struct OverlayText {
  enum class Corner { kTopLeft, kTopRight, kBottomLeft, kBottomRight };
  Corner corner = Corner::kTopLeft;
  std::string text;
  std::string text2;
};

// a second configuration of the rendered model drawn over the scene, all its dynamic geoms in
// one colour (alpha < 1 for a ghost); qpos has the model's nq entries
struct OverlayGhost {
  std::vector<double> qpos;  // joint positions (nq)
  Rgba rgba{0.3f, 0.6f, 1.0f, 0.35f};
};

// everything drawn on top of the simulated scene for one frame
struct OverlayList {
  std::vector<OverlaySphere> spheres;
  std::vector<OverlaySegment> segments;
  std::vector<OverlayArrow> arrows;
  std::vector<OverlayBox> boxes;
  std::vector<OverlayQuad> quads;
  std::vector<OverlayText> texts;
  std::vector<OverlayGhost> ghosts;

  // empties every list (keeps the capacity, so a per-frame refill allocates nothing)
  void Clear() {
    spheres.clear();
    segments.clear();
    arrows.clear();
    boxes.clear();
    quads.clear();
    texts.clear();
    ghosts.clear();
  }
  // number of mjvGeom the primitives need (ghosts not included)
  int GeomCount() const {
    return static_cast<int>(spheres.size() + segments.size() + arrows.size() + boxes.size() +
                            quads.size());
  }
};

}  // namespace teletwin::render
