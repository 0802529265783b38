// Rendered visibility scores (Pandey et al. 2012, §III-I): the analytic
// projected area of a cube, occlusion, and agreement with the ray-cast
// reference.
#include <tandem/planner/human/visibility_score.hpp>
#include <tandem/twin/human_body.hpp>
#include <tandem/twin/world.hpp>

#include <tandem_test/scene_fixtures.hpp>
#include <tandem_test/visibility_reference.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>

namespace tandem::planner {
namespace {

using tandem_test::rayCastVisibility;

using twin::makePose;
using twin::Pose;

twin::MeshPtr boxMesh(const Eigen::Vector3d& size) {
  return std::make_shared<const twin::TriangleMesh>(twin::tessellate(twin::Shape::box(size)));
}

twin::DrawItem item(twin::MeshPtr mesh, const Pose& X_W, std::uint32_t id) {
  twin::DrawItem d;
  d.mesh = std::move(mesh);
  d.X_W_item = X_W;
  d.id = id;
  return d;
}

// At the world origin, looking along +x, z up.
twin::Camera originCamera(int width = 160, int height = 120) {
  twin::Camera c;
  c.width = width;
  c.height = height;
  c.vertical_fov = VisibilityParams{}.vertical_fov;
  return c;
}

constexpr std::uint32_t kTargetId = 42;

struct CubeCase {
  int width;
  int height;
  double edge;      // m
  double distance;  // m, eye to the cube's centre along the line of sight
};

// The analytic VS of a cube of edge a, face-on, its centre on the optical
// axis at distance D: only its near face (at depth D − a/2) shows, since the
// side faces project inside it. A pinhole with square pixels has focal length
// f = (H/2) / tan(fov_v/2) px, so the face is a square of side f·a/(D − a/2)
// px, and VS = (f·a/(D − a/2))² / (W·H).
double analyticScore(const CubeCase& c, double vertical_fov) {
  const double f = 0.5 * c.height / std::tan(0.5 * vertical_fov);
  const double side = f * c.edge / (c.distance - 0.5 * c.edge);
  return side * side / (static_cast<double>(c.width) * c.height);
}

TEST(VisibilityScore, CubeStraightAheadOfTheEyeMatchesItsAnalyticProjectedArea) {
  twin::HumanSpec person;
  person.name = "p";
  person.posture = twin::Posture::standing;
  person.pose = makePose({0.3, -0.2, 0.0}, Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ())));
  // The sizes keep the square's edges away from pixel centres (it is centred
  // on a pixel corner), so the 5% is the model's, not the raster's, error.
  for (const CubeCase& c :
       {CubeCase{640, 480, 0.10, 1.0}, CubeCase{160, 120, 0.20, 0.8}, CubeCase{320, 240, 0.15, 1.5}}) {
    VisibilityParams params;
    params.width = c.width;
    params.height = c.height;
    const twin::Camera eye = eyeCamera(person, params);
    ASSERT_TRUE(eye.X_W_camera.isApprox(twin::humanFrames(person).X_W_eye));
    VisibilityScorer scorer;
    const VisibilityTarget cube{boxMesh(Eigen::Vector3d::Constant(c.edge)), kTargetId};
    Pose X_W_cube = eye.X_W_camera;  // face-on: the cube's axes are the eye's
    X_W_cube.translation() = eye.X_W_camera * Eigen::Vector3d(c.distance, 0.0, 0.0);
    const VisibilityScore s = scorer.score(cube, X_W_cube, eye);
    const double expected = analyticScore(c, params.vertical_fov);
    EXPECT_NEAR(s.score, expected, 0.05 * expected) << c.width << "x" << c.height << " D=" << c.distance;
    EXPECT_EQ(s.fov_pixels, static_cast<std::int64_t>(c.width) * c.height);
    EXPECT_DOUBLE_EQ(s.visible_fraction, 1.0);
    EXPECT_EQ(s.object_pixels, s.alone_pixels);
  }
}

TEST(VisibilityScore, VisibleFractionIsZeroBehindABoxAndOneInPlainView) {
  const twin::Camera eye = originCamera();
  const VisibilityTarget cube{boxMesh(Eigen::Vector3d::Constant(0.1)), kTargetId};
  const Pose X_W_cube = makePose({1.5, 0.0, 0.0});
  VisibilityScorer plain({item(boxMesh({0.3, 0.3, 0.3}), makePose({1.5, 0.8, 0.0}), 1)});  // beside, not in front
  const VisibilityScore seen = plain.score(cube, X_W_cube, eye);
  EXPECT_GT(seen.alone_pixels, 30);
  EXPECT_DOUBLE_EQ(seen.visible_fraction, 1.0);

  VisibilityScorer hidden({item(boxMesh({0.05, 0.4, 0.4}), makePose({1.0, 0.0, 0.0}), 1)});
  const VisibilityScore s = hidden.score(cube, X_W_cube, eye);
  EXPECT_EQ(s.alone_pixels, seen.alone_pixels);  // drawn alone, it covers as much
  EXPECT_EQ(s.object_pixels, 0);
  EXPECT_DOUBLE_EQ(s.visible_fraction, 0.0);
  EXPECT_DOUBLE_EQ(s.score, 0.0);
}

TEST(VisibilityScore, AnOccluderEdgeOnTheLineOfSightHidesHalf) {
  const twin::Camera eye = originCamera(320, 240);
  const VisibilityTarget cube{boxMesh(Eigen::Vector3d::Constant(0.1)), kTargetId};
  const Pose X_W_cube = makePose({1.5, 0.0, 0.0});
  // The slab spans y in [0, 0.4] (camera left): its edge y = 0 lies on the
  // optical axis, so the left half of the cube's face is hidden.
  VisibilityScorer scorer({item(boxMesh({0.05, 0.4, 0.4}), makePose({1.0, 0.2, 0.0}), 1)});
  const VisibilityScore s = scorer.score(cube, X_W_cube, eye);
  EXPECT_NEAR(s.visible_fraction, 0.5, 0.03);
  // A quarter: the occluder also covers the top half.
  scorer.setScene({item(boxMesh({0.05, 0.4, 0.4}), makePose({1.0, 0.2, 0.2}), 1)});
  EXPECT_NEAR(scorer.score(cube, X_W_cube, eye).visible_fraction, 0.75, 0.03);
}

// A table, a standing slab and a post between the eye and the table's top,
// and a box target at seeded poses over the table.
twin::DrawList occluderScene() {
  return {item(boxMesh({0.8, 1.2, 0.05}), makePose({1.6, 0.0, -0.35}), 1),
          item(boxMesh({0.04, 0.2, 0.12}), makePose({1.2, 0.12, -0.25}), 2),
          item(boxMesh({0.05, 0.05, 0.6}), makePose({1.1, -0.15, -0.1}), 3),
          item(std::make_shared<const twin::TriangleMesh>(twin::tessellate(twin::Shape::sphere(0.08))),
               makePose({1.35, -0.02, -0.22}), 4)};
}

TEST(VisibilityScore, RendererAgreesWithRayCastsOnSeededPoses) {
  const twin::Camera eye = [] {
    twin::Camera c = originCamera();
    c.X_W_camera.linear() = Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitY()).toRotationMatrix();  // looks down
    return c;
  }();
  const twin::DrawList scene = occluderScene();
  const VisibilityTarget target{boxMesh({0.08, 0.05, 0.14}), kTargetId};
  std::mt19937 rng(20261215);
  std::uniform_real_distribution<double> x(1.35, 1.8), y(-0.35, 0.35), angle(-M_PI, M_PI);
  std::vector<Pose> poses;
  for (int k = 0; k < 12; ++k) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(angle(rng), Eigen::Vector3d(0.3, 0.2, 1.0).normalized()));
    poses.push_back(makePose({x(rng), y(rng), -0.25}, q));
  }
  VisibilityScorer scorer(scene);
  const std::vector<VisibilityScore> rendered = scorer.score(target, poses, eye);
  int partial = 0;
  std::string fractions;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const VisibilityScore reference = rayCastVisibility(scene, target, poses[k], eye);
    fractions += " " + std::to_string(reference.visible_fraction);
    ASSERT_GT(reference.alone_pixels, 20) << k;
    EXPECT_NEAR(static_cast<double>(rendered[k].alone_pixels), static_cast<double>(reference.alone_pixels),
                0.05 * reference.alone_pixels)
        << k;
    EXPECT_NEAR(rendered[k].score, reference.score, 0.05 * reference.score + 2.0 / reference.fov_pixels) << k;
    EXPECT_NEAR(rendered[k].visible_fraction, reference.visible_fraction, 0.05) << k;
    if (reference.visible_fraction > 0.05 && reference.visible_fraction < 0.95) ++partial;
  }
  EXPECT_GE(partial, 3) << "visible fractions:" << fractions;  // the poses really exercise partial occlusion
}

TEST(VisibilityScore, RendererAgreesWithRayCastsForTheDemoMugFromAlice) {
  const twin::Scenario scenario = tandem_test::demoScenario();
  const twin::World world(scenario.scene);
  const twin::HumanSpec& alice = *scenario.scene.findHuman("alice");
  const twin::Camera eye = eyeCamera(alice);
  const twin::DrawList scene = world.drawList();
  VisibilityScorer scorer(scene);
  for (const char* name : {"mug", "bottle", "small_box"}) {
    const VisibilityTarget target = visibilityTarget(scenario.scene, name);
    const Pose X = world.objectPose(name);
    const VisibilityScore rendered = scorer.score(target, X, eye);
    const VisibilityScore reference = rayCastVisibility(scene, target, X, eye);
    ASSERT_GT(reference.alone_pixels, 20) << name;
    EXPECT_NEAR(rendered.score, reference.score, 0.05 * reference.score) << name;
    EXPECT_NEAR(rendered.visible_fraction, reference.visible_fraction, 0.05) << name;
  }
}

TEST(VisibilityScore, ABatchScoresEachPoseAsASingleCallDoes) {
  const twin::Camera eye = originCamera();
  const VisibilityTarget target{boxMesh({0.08, 0.05, 0.14}), kTargetId};
  VisibilityScorer scorer(occluderScene());
  std::vector<Pose> poses;
  for (int k = 0; k < 30; ++k) poses.push_back(makePose({1.3 + 0.02 * k, -0.3 + 0.02 * k, -0.25}));
  poses.push_back(makePose({-2.0, 0.0, 0.0}));  // behind the eye: nothing
  const std::vector<VisibilityScore> batch = scorer.score(target, poses, eye);
  ASSERT_EQ(batch.size(), poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const VisibilityScore one = scorer.score(target, poses[k], eye);
    EXPECT_EQ(batch[k].object_pixels, one.object_pixels) << k;
    EXPECT_EQ(batch[k].alone_pixels, one.alone_pixels) << k;
  }
  EXPECT_EQ(batch.back().alone_pixels, 0);
  EXPECT_DOUBLE_EQ(batch.back().visible_fraction, 0.0);
}

TEST(VisibilityScore, TheTargetsOwnSceneItemIsReplacedByTheCandidate) {
  // The scene holds the object at its old pose (id 42) in front of the new
  // one; it must not hide the candidate.
  const twin::Camera eye = originCamera();
  const VisibilityTarget target{boxMesh(Eigen::Vector3d::Constant(0.1)), kTargetId};
  VisibilityScorer scorer({item(target.mesh, makePose({1.0, 0.0, 0.0}), kTargetId)});
  EXPECT_DOUBLE_EQ(scorer.score(target, makePose({1.5, 0.0, 0.0}), eye).visible_fraction, 1.0);
}

TEST(VisibilityScore, BadTargetsAndUnknownObjectsThrow) {
  const twin::Camera eye = originCamera();
  VisibilityScorer scorer;
  EXPECT_THROW((void)scorer.score(VisibilityTarget{nullptr, kTargetId}, Pose::Identity(), eye), std::invalid_argument);
  EXPECT_THROW((void)scorer.score(VisibilityTarget{boxMesh({0.1, 0.1, 0.1}), 0}, Pose::Identity(), eye),
               std::invalid_argument);
  EXPECT_THROW((void)rayCastVisibility({}, VisibilityTarget{nullptr, kTargetId}, Pose::Identity(), eye),
               std::invalid_argument);
  EXPECT_THROW((void)visibilityTarget(tandem_test::tableScene(), "teapot"), std::invalid_argument);
  EXPECT_EQ(visibilityTarget(tandem_test::tableScene(), "cube").draw_id, twin::objectDrawId(0));
}

TEST(VisibilityScore, ScreenRectBoundsTheObjectAndIsEmptyBehindTheEye) {
  const twin::Camera eye = originCamera();
  const Eigen::AlignedBox3d box(Eigen::Vector3d::Constant(-0.05), Eigen::Vector3d::Constant(0.05));
  const twin::PixelRect centre = screenRect(box, makePose({1.5, 0.0, 0.0}), eye);
  EXPECT_FALSE(centre.empty());
  EXPECT_LT(centre.width, 20);
  EXPECT_NEAR(centre.x + 0.5 * centre.width, 80.0, 1.0);
  EXPECT_NEAR(centre.y + 0.5 * centre.height, 60.0, 1.0);
  EXPECT_TRUE(screenRect(box, makePose({-1.5, 0.0, 0.0}), eye).empty());
  const twin::PixelRect straddling = screenRect(box, makePose({0.03, 0.0, 0.0}), eye);
  EXPECT_EQ(straddling.width, 160);
  EXPECT_EQ(straddling.height, 120);
}

}  // namespace
}  // namespace tandem::planner
