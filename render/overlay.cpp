#include "render/overlay.h"

namespace teletwin::render {
namespace {

// next free geom of the scene, or nullptr when maxgeom is reached
mjvGeom* NextGeom(mjvScene* scn) {
  if (scn->ngeom >= scn->maxgeom) return nullptr;
  return scn->geoms + scn->ngeom;
}

// mjv_initGeom with MuJoCo's row-major 3x3 matrix from an Eigen rotation
void InitGeom(mjvGeom* g, int type, const Vec3& size, const Vec3& pos, const Mat3& R, const Rgba& rgba) {
  mjtNum size_[3] = {size.x(), size.y(), size.z()};
  mjtNum pos_[3] = {pos.x(), pos.y(), pos.z()};
  mjtNum mat[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) mat[3 * r + c] = R(r, c);
  float rgba_[4] = {rgba[0], rgba[1], rgba[2], rgba[3]};
  mjv_initGeom(g, type, size_, pos_, mat, rgba_);
  g->category = mjCAT_DECOR;
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->segid = -1;
}

void Connector(mjvGeom* g, int type, double width, const Vec3& a, const Vec3& b, const Rgba& rgba) {
  InitGeom(g, type, Vec3::Zero(), Vec3::Zero(), Mat3::Identity(), rgba);
  mjv_makeConnector(g, type, width, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
}

int SegmentType(OverlaySegment::Shape s) {
  switch (s) {
    case OverlaySegment::Shape::kCapsule: return mjGEOM_CAPSULE;
    case OverlaySegment::Shape::kCylinder: return mjGEOM_CYLINDER;
    case OverlaySegment::Shape::kLine: return mjGEOM_LINE;
  }
  return mjGEOM_CAPSULE;
}

}  // namespace

int AddOverlayGeoms(const OverlayList& o, mjvScene* scn) {
  int dropped = 0;
  auto add = [&](auto&& fill) {
    mjvGeom* g = NextGeom(scn);
    if (!g) {
      ++dropped;
      return;
    }
    fill(g);
    ++scn->ngeom;
  };
  for (const auto& s : o.spheres)
    add([&](mjvGeom* g) {
      InitGeom(g, mjGEOM_SPHERE, Vec3::Constant(s.radius_m), s.p_World_m, Mat3::Identity(), s.rgba);
    });
  for (const auto& s : o.segments)
    add([&](mjvGeom* g) { Connector(g, SegmentType(s.shape), s.width_m, s.from_World_m, s.to_World_m, s.rgba); });
  for (const auto& a : o.arrows)
    add([&](mjvGeom* g) { Connector(g, mjGEOM_ARROW, a.width_m, a.tail_World_m, a.head_World_m, a.rgba); });
  for (const auto& b : o.boxes)
    add([&](mjvGeom* g) { InitGeom(g, mjGEOM_BOX, b.half_size_m, b.p_World_m, b.R_World_box, b.rgba); });
  // a quad is a box 1 mm thick, so it is visible from both sides (a MuJoCo plane is one-sided)
  constexpr double kQuadHalfThickness_m = 0.0005;
  for (const auto& q : o.quads)
    add([&](mjvGeom* g) {
      InitGeom(g, mjGEOM_BOX, Vec3(q.half_x_m, q.half_y_m, kQuadHalfThickness_m), q.p_World_m,
               q.R_World_quad, q.rgba);
    });
  return dropped;
}

int CornerToGridPos(OverlayText::Corner corner) {
  switch (corner) {
    case OverlayText::Corner::kTopLeft: return mjGRID_TOPLEFT;
    case OverlayText::Corner::kTopRight: return mjGRID_TOPRIGHT;
    case OverlayText::Corner::kBottomLeft: return mjGRID_BOTTOMLEFT;
    case OverlayText::Corner::kBottomRight: return mjGRID_BOTTOMRIGHT;
  }
  return mjGRID_TOPLEFT;
}

}  // namespace teletwin::render
