// A robot twin rendered at a known pose appears where the pinhole projection of its links says,
// and nowhere else: the pixels that change when the robot's geoms are hidden are the robot.

#include <gtest/gtest.h>

#include "render/renderer.h"
#include "render_test_util.h"
#include "twin/mujoco_model.h"
#include "twin/robot_view.h"

namespace teletwin::render {
namespace {

// a pixel of the projected point may fall on a thin link's edge: accept the mask within this
constexpr int kEdgePixels = 2;

TEST(RobotProjection, Kr6AppearsWhereItsProjectionSays) {
  ModelPtr m = LoadModel("models/scenes/kr6_scene.xml");
  DataPtr d = MakeData(m.get());
  RobotView view(m.get());
  // A2 = -90, A3 = 90: upper arm up, forearm forward; flange at (525, 0, 890) mm (docs/MODELS.md)
  const VecX q = (VecX(6) << DegToRad(20), DegToRad(-90), DegToRad(90), 0, DegToRad(30), 0).finished();
  view.WriteJoints(d.get(), q);
  mj_fwdPosition(m.get(), d.get());

  // a camera 3 m in front (-y), 0.6 m up, looking along +y
  const Vec3 p_cam(0.3, -3.0, 0.6);
  const Mat3 R = test::FrontCamRotation();
  const double fovy = 40 * kDegToRad;
  const int W = 320, H = 240;
  RenderOptions o;
  o.width = W;
  o.height = H;
  o.shadows = false;
  o.reflections = false;
  Renderer with(m.get(), o);
  Image a, b;
  with.Render(*d, CameraSpec::Pose(p_cam, R, fovy), {}, &a);

  // the same scene with every robot geom transparent
  ModelPtr hidden(mj_copyModel(nullptr, m.get()));
  for (int g = 0; g < hidden->ngeom; ++g)
    if (view.OwnsBody(hidden->geom_bodyid[g])) hidden->geom_rgba[4 * g + 3] = 0;
  for (int g = 0; g < hidden->ngeom; ++g)
    if (view.OwnsBody(hidden->geom_bodyid[g])) hidden->geom_matid[g] = -1;
  Renderer without(hidden.get(), o);
  without.Render(*d, CameraSpec::Pose(p_cam, R, fovy), {}, &b);

  std::vector<bool> robot(static_cast<size_t>(W) * H, false);
  int robot_pixels = 0;
  for (int i = 0; i < W * H; ++i) {
    int diff = 0;
    for (int c = 0; c < 3; ++c) diff += std::abs(int(a.rgb[3 * i + c]) - int(b.rgb[3 * i + c]));
    robot[i] = diff > 30;
    robot_pixels += robot[i];
  }
  ASSERT_GT(robot_pixels, 500);
  auto near_mask = [&](const Vec3& p_World) {
    const test::Pixel px = test::Project(p_World, p_cam, R, fovy, W, H);
    const int u = static_cast<int>(px.u), v = static_cast<int>(px.v);
    for (int dv = -kEdgePixels; dv <= kEdgePixels; ++dv)
      for (int du = -kEdgePixels; du <= kEdgePixels; ++du) {
        const int uu = u + du, vv = v + dv;
        if (uu >= 0 && uu < W && vv >= 0 && vv < H && robot[vv * W + uu]) return true;
      }
    return false;
  };
  // the flange, the wrist and the middle of the upper arm and forearm are drawn where projected
  const Pose X_flange = view.FlangeInBase(d.get());
  EXPECT_TRUE(near_mask(X_flange.translation()));
  for (const char* body : {"link3", "link4", "link5"}) {
    const int id = mj_name2id(m.get(), mjOBJ_BODY, body);
    EXPECT_TRUE(near_mask(Eigen::Map<const Vec3>(d->xpos + 3 * id))) << body;
  }
  // and nothing of the robot where it cannot be: the image's top corners (sky above 2 m) and a
  // point 1 m to the robot's side
  EXPECT_FALSE(robot[0]);
  EXPECT_FALSE(robot[W - 1]);
  EXPECT_FALSE(near_mask(Vec3(-1.2, 0, 0.5)));
}

}  // namespace
}  // namespace teletwin::render
