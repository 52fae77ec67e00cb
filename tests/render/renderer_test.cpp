// Pixel checks of off-screen rendering: objects appear where the pinhole projection from the
// camera intrinsics puts them, for every camera kind; overlays, ghosts and text; context errors.

#include <gtest/gtest.h>

#include <cstring>
#include <functional>

#include "render/render_error.h"
#include "render/renderer.h"
#include "render_test_util.h"
#include "twin/mujoco_model.h"

namespace teletwin::render {
namespace {

using test::FindBlob;
using test::Project;

constexpr int kWidth = 320;
constexpr int kHeight = 240;
// a blob centroid vs the projected centre: the silhouette of a 5 cm sphere at 2 m is a near
// circle whose centroid is within a fraction of a pixel of the projected centre; one pixel
// allows for antialiased edge pixels entering or leaving the colour class
constexpr double kCentroidTol_px = 1.0;

class RendererTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = LoadModelFromString(test::kSceneXml);
    data_ = MakeData(model_.get());
    mj_forward(model_.get(), data_.get());
    RenderOptions o;
    o.width = kWidth;
    o.height = kHeight;
    renderer_ = std::make_unique<Renderer>(model_.get(), o);
  }
  void ExpectBlobAt(const Image& im, bool (*is)(int, int, int), const Vec3& p_World,
                    const Vec3& p_cam, const Mat3& R_cam, double fovy, const char* what) {
    const auto blob = FindBlob(im, is);
    const auto px = Project(p_World, p_cam, R_cam, fovy, im.width, im.height);
    ASSERT_GT(blob.count, 20) << what << " not visible";
    EXPECT_NEAR(blob.u, px.u, kCentroidTol_px) << what;
    EXPECT_NEAR(blob.v, px.v, kCentroidTol_px) << what;
  }
  ModelPtr model_;
  DataPtr data_;
  std::unique_ptr<Renderer> renderer_;
};

TEST_F(RendererTest, ContextReportsGlStringsAndRequestedSize) {
  EXPECT_FALSE(renderer_->gl_info().renderer.empty());
  EXPECT_NE(renderer_->gl_info().renderer, "(unknown)");
  EXPECT_FALSE(renderer_->gl_info().version.empty());
  EXPECT_FALSE(renderer_->gl_info().vendor.empty());
  // the model asks for a 32x24 off-screen buffer; the requested 320x240 must win
  const Image im = renderer_->Render(*data_, CameraSpec::Fixed("front"));
  EXPECT_EQ(im.width, kWidth);
  EXPECT_EQ(im.height, kHeight);
  EXPECT_EQ(im.rgb.size(), size_t{kWidth} * kHeight * 3);
}

TEST_F(RendererTest, FixedCameraPutsSpheresAtTheirProjection) {
  const Image im = renderer_->Render(*data_, CameraSpec::Fixed("front"));
  const Mat3 R = test::FrontCamRotation();
  ExpectBlobAt(im, test::IsRed, test::kRedCentre_World_m, test::kFrontCam_World_m, R, test::kFrontFovy_rad, "red");
  ExpectBlobAt(im, test::IsBlue, test::kBlueCentre_World_m, test::kFrontCam_World_m, R, test::kFrontFovy_rad, "blue");
  // rows are top-down: the red sphere (z = 0.7, above the camera) is in the upper half
  const auto red = FindBlob(im, test::IsRed);
  EXPECT_LT(red.v, kHeight / 2.0);
  // background: the four corners are the clear colour (dark, grey), not an object colour
  for (auto [x, y] : {std::pair{2, 2}, {kWidth - 3, 2}, {2, kHeight - 3}, {kWidth - 3, kHeight - 3}}) {
    const uint8_t* p = im.At(x, y);
    EXPECT_LT(std::abs(p[0] - p[1]) + std::abs(p[1] - p[2]), 6) << "corner " << x << "," << y;
    EXPECT_EQ(std::memcmp(p, im.At(2, 2), 3), 0) << "corner " << x << "," << y;
  }
}

TEST_F(RendererTest, ExplicitPoseEqualsTheSameFixedCamera) {
  const Image fixed = renderer_->Render(*data_, CameraSpec::Fixed("front"));
  // the pose MuJoCo computed for the fixed camera, fed back as an explicit pose
  const int cam = mj_name2id(model_.get(), mjOBJ_CAMERA, "front");
  Vec3 p;
  Mat3 R;
  for (int i = 0; i < 3; ++i) {
    p[i] = data_->cam_xpos[3 * cam + i];
    for (int j = 0; j < 3; ++j) R(i, j) = data_->cam_xmat[9 * cam + 3 * i + j];
  }
  const Image pose = renderer_->Render(*data_, CameraSpec::Pose(p, R, model_->cam_fovy[cam] * kDegToRad));
  ASSERT_EQ(pose.rgb.size(), fixed.rgb.size());
  // float rounding of the frustum may flip a few edge pixels; the images are otherwise equal
  constexpr double kMaxDifferentFraction = 0.002;
  int different = 0;
  for (size_t i = 0; i < fixed.rgb.size(); i += 3) different += std::memcmp(&fixed.rgb[i], &pose.rgb[i], 3) != 0;
  EXPECT_LE(different, kMaxDifferentFraction * kWidth * kHeight);
}

TEST_F(RendererTest, ExplicitPoseFromAboveAndTilted) {
  // looking straight down from 3 m above the red sphere: camera axes = world axes
  const Vec3 p_top(0.3, 0.0, 3.0);
  const Image top = renderer_->Render(*data_, CameraSpec::Pose(p_top, Mat3::Identity(), 60 * kDegToRad));
  ExpectBlobAt(top, test::IsRed, test::kRedCentre_World_m, p_top, Mat3::Identity(), 60 * kDegToRad, "red from above");
  ExpectBlobAt(top, test::IsBlue, test::kBlueCentre_World_m, p_top, Mat3::Identity(), 60 * kDegToRad, "blue from above");
  // a head-tracker like pose: front camera yawed by 10 deg and pitched by 5 deg
  const Mat3 R = Eigen::AngleAxisd(10 * kDegToRad, Vec3::UnitZ()).toRotationMatrix() *
                 Eigen::AngleAxisd(5 * kDegToRad, Vec3::UnitX()).toRotationMatrix() * test::FrontCamRotation();
  const Vec3 p_head(0.05, -1.8, 0.55);
  const Image head = renderer_->Render(*data_, CameraSpec::Pose(p_head, R, 50 * kDegToRad));
  ExpectBlobAt(head, test::IsRed, test::kRedCentre_World_m, p_head, R, 50 * kDegToRad, "red, head pose");
  ExpectBlobAt(head, test::IsBlue, test::kBlueCentre_World_m, p_head, R, 50 * kDegToRad, "blue, head pose");
}

TEST_F(RendererTest, FreeAndTrackingCamerasCentreTheirTarget) {
  const Image free = renderer_->Render(*data_, CameraSpec::Free(test::kRedCentre_World_m, 1.5, 0.3, -0.4));
  const auto red = FindBlob(free, test::IsRed);
  ASSERT_GT(red.count, 20);
  EXPECT_NEAR(red.u, kWidth / 2.0, kCentroidTol_px);
  EXPECT_NEAR(red.v, kHeight / 2.0, kCentroidTol_px);
  // move the slider; the tracking camera keeps the blue sphere in the centre
  data_->qpos[0] = 0.25;
  mj_forward(model_.get(), data_.get());
  const Image track = renderer_->Render(*data_, CameraSpec::Tracking("slider", 1.5, 0.5, -0.3));
  const auto blue = FindBlob(track, test::IsBlue);
  ASSERT_GT(blue.count, 20);
  EXPECT_NEAR(blue.u, kWidth / 2.0, kCentroidTol_px);
  EXPECT_NEAR(blue.v, kHeight / 2.0, kCentroidTol_px);
}

TEST_F(RendererTest, OverlaySphereAppearsAtItsProjection) {
  OverlayList overlays;
  const Vec3 p_green(-0.2, 0.0, 0.9);
  overlays.spheres.push_back({p_green, 0.05, {0, 1, 0, 1}});
  Image im;
  EXPECT_EQ(renderer_->Render(*data_, CameraSpec::Fixed("front"), overlays, &im), 0);
  ExpectBlobAt(im, test::IsGreen, p_green, test::kFrontCam_World_m, test::FrontCamRotation(),
               test::kFrontFovy_rad, "green overlay sphere");
  // the model is still there
  EXPECT_GT(FindBlob(im, test::IsRed).count, 20);
  // and without the overlay there is no green
  const Image plain = renderer_->Render(*data_, CameraSpec::Fixed("front"));
  EXPECT_EQ(FindBlob(plain, test::IsGreen).count, 0);
}

TEST_F(RendererTest, EveryPrimitiveKindDrawsAtItsPlace) {
  const Mat3 R = test::FrontCamRotation();
  struct Case {
    const char* name;
    Vec3 centre;
    std::function<void(OverlayList&)> add;
  };
  const std::vector<Case> cases = {
      {"capsule", {0, 0, 0.5}, [](OverlayList& o) { o.segments.push_back({{-0.1, 0, 0.5}, {0.1, 0, 0.5}, 0.02, OverlaySegment::Shape::kCapsule, {0, 1, 0, 1}}); }},
      {"cylinder", {0, 0, 0.5}, [](OverlayList& o) { o.segments.push_back({{0, 0, 0.4}, {0, 0, 0.6}, 0.02, OverlaySegment::Shape::kCylinder, {0, 1, 0, 1}}); }},
      {"box", {0, 0, 0.5}, [](OverlayList& o) { o.boxes.push_back({{0, 0, 0.5}, Mat3::Identity(), {0.05, 0.05, 0.05}, {0, 1, 0, 1}}); }},
      {"quad", {0, 0, 0.5}, [](OverlayList& o) {
         // facing the camera: the quad normal (z column) is world -y
         o.quads.push_back({{0, 0, 0.5}, test::FrontCamRotation(), 0.06, 0.06, {0, 1, 0, 1}});
       }},
  };
  for (const Case& c : cases) {
    OverlayList o;
    c.add(o);
    Image im;
    renderer_->Render(*data_, CameraSpec::Fixed("front"), o, &im);
    // symmetric primitives centred on the point: their blob centroid is its projection; the
    // box's visible top/side faces shift the centroid, hence the looser bound
    constexpr double kSymmetricTol_px = 2.0;
    const auto blob = FindBlob(im, test::IsGreen);
    const auto px = Project(c.centre, test::kFrontCam_World_m, R, test::kFrontFovy_rad, kWidth, kHeight);
    ASSERT_GT(blob.count, 20) << c.name;
    EXPECT_NEAR(blob.u, px.u, kSymmetricTol_px) << c.name;
    EXPECT_NEAR(blob.v, px.v, kSymmetricTol_px) << c.name;
  }
  // an arrow from (0,0,0.5) to (0.2,0,0.5): the blob lies right of its tail
  OverlayList o;
  o.arrows.push_back({{0, 0, 0.5}, {0.2, 0, 0.5}, 0.01, {0, 1, 0, 1}});
  Image im;
  renderer_->Render(*data_, CameraSpec::Fixed("front"), o, &im);
  const auto blob = FindBlob(im, test::IsGreen);
  const auto tail = Project({0, 0, 0.5}, test::kFrontCam_World_m, R, test::kFrontFovy_rad, kWidth, kHeight);
  const auto head = Project({0.2, 0, 0.5}, test::kFrontCam_World_m, R, test::kFrontFovy_rad, kWidth, kHeight);
  ASSERT_GT(blob.count, 20);
  EXPECT_GT(blob.u, tail.u);
  EXPECT_LT(blob.u, head.u);
}

TEST_F(RendererTest, GhostDrawsTheSecondConfiguration) {
  // the slider is at 0 in the data; the ghost shows it at +0.4 m
  OverlayList overlays;
  overlays.ghosts.push_back({{0.4}, {1, 1, 0, 0.7f}});
  Image im;
  EXPECT_EQ(renderer_->Render(*data_, CameraSpec::Fixed("front"), overlays, &im), 0);
  const Vec3 ghost_centre = test::kBlueCentre_World_m + Vec3(0.4, 0, 0);
  ExpectBlobAt(im, test::IsYellowish, ghost_centre, test::kFrontCam_World_m, test::FrontCamRotation(),
               test::kFrontFovy_rad, "ghost");
  // the real slider is still drawn blue at qpos = 0; the static red sphere is not ghosted
  ExpectBlobAt(im, test::IsBlue, test::kBlueCentre_World_m, test::kFrontCam_World_m, test::FrontCamRotation(),
               test::kFrontFovy_rad, "real slider");
  EXPECT_GT(FindBlob(im, test::IsRed).count, 20);
  overlays.ghosts[0].qpos = {0.1, 0.2};
  EXPECT_THROW(renderer_->Render(*data_, CameraSpec::Fixed("front"), overlays, &im), RenderError);
}

TEST_F(RendererTest, TextChangesOnlyItsCorner) {
  const Image plain = renderer_->Render(*data_, CameraSpec::Fixed("front"));
  OverlayList overlays;
  overlays.texts.push_back({OverlayText::Corner::kTopLeft, "t = 1.234 s", ""});
  Image im;
  renderer_->Render(*data_, CameraSpec::Fixed("front"), overlays, &im);
  int inside = 0, outside = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const bool changed = std::memcmp(im.At(x, y), plain.At(x, y), 3) != 0;
      (x < kWidth / 2 && y < kHeight / 4 ? inside : outside) += changed;
    }
  EXPECT_GT(inside, 50);
  EXPECT_EQ(outside, 0);
}

TEST_F(RendererTest, SceneCapacityIsCheckedNotOverrun) {
  RenderOptions o;
  o.width = 64;
  o.height = 48;
  o.max_geom = model_->ngeom + 1;
  Renderer small(model_.get(), o);
  OverlayList overlays;
  for (int i = 0; i < 3; ++i) overlays.spheres.push_back({{0.1 * i, 0, 0.5}, 0.02, {0, 1, 0, 1}});
  Image im;
  EXPECT_EQ(small.Render(*data_, CameraSpec::Fixed("front"), overlays, &im), 2);
  EXPECT_EQ(small.scene().ngeom, small.scene().maxgeom);
}

TEST_F(RendererTest, SeveralCamerasAndTiling) {
  const std::vector<CameraSpec> cams = {CameraSpec::Fixed("front"), CameraSpec::ModelDefault(),
                                        CameraSpec::Pose({0.3, 0, 3}, Mat3::Identity(), 1.0)};
  const auto images = renderer_->RenderMany(*data_, cams, {});
  ASSERT_EQ(images.size(), 3u);
  const Image tiled = TileImages(images, 2);
  EXPECT_EQ(tiled.width, 2 * kWidth);
  EXPECT_EQ(tiled.height, 2 * kHeight);
  for (int i = 0; i < 3; ++i) {
    const int x0 = (i % 2) * kWidth, y0 = (i / 2) * kHeight;
    for (int y : {0, kHeight / 3, kHeight - 1})
      for (int x : {0, kWidth / 2, kWidth - 1})
        EXPECT_EQ(std::memcmp(tiled.At(x0 + x, y0 + y), images[i].At(x, y), 3), 0) << i;
  }
  // the empty fourth cell is black
  const uint8_t* empty = tiled.At(kWidth + kWidth / 2, kHeight + kHeight / 2);
  EXPECT_EQ(empty[0] + empty[1] + empty[2], 0);
}

TEST_F(RendererTest, BadCameraNamesAreClearErrors) {
  try {
    renderer_->Render(*data_, CameraSpec::Fixed("no_such_cam"));
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_cam"), std::string::npos) << e.what();
  }
  EXPECT_THROW(renderer_->Render(*data_, CameraSpec::Tracking("no_such_body", 1, 0, 0)), RenderError);
}

TEST(OsmesaContextTest, FailedCreationIsAClearError) {
  try {
    OsmesaContext ctx(64, 48, [] { return OSMesaContext{nullptr}; });
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("OSMesaCreateContextExt"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("64x48"), std::string::npos) << e.what();
  }
  // the same through the renderer's factory parameter
  auto model = LoadModelFromString(test::kSceneXml);
  RenderOptions o;
  o.create_context = [] { return OSMesaContext{nullptr}; };
  EXPECT_THROW(Renderer(model.get(), o), RenderError);
}

TEST(OsmesaContextTest, ImpossibleSizesAreClearErrors) {
  EXPECT_THROW(OsmesaContext(0, 10), RenderError);
  EXPECT_THROW(OsmesaContext(10, -1), RenderError);
  // wider than any Mesa limit (a 1-pixel-high buffer keeps the allocation small)
  try {
    OsmesaContext ctx(1 << 20, 1);
    FAIL() << "expected RenderError";
  } catch (const RenderError& e) {
    EXPECT_NE(std::string(e.what()).find("1048576x1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace teletwin::render
