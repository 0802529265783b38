// place: the object on the support the request names, inside an
// optional region of its top, searched with the constraint hierarchy.
#include <tandem/planner/tasks/planner.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem/twin/world.hpp>

#include <gtest/gtest.h>

#include <numeric>

namespace tp = tandem::planner;
namespace tt = tandem::twin;

namespace {

class PlaceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    scenario_ = tt::loadScenario(std::string(TANDEM_SOURCE_DIR) + "/scenarios/place_on_box.yaml", {});
  }

  void build() {
    world_ = std::make_unique<tt::World>(scenario_.scene);
    world_->settle();
    planner_ = std::make_unique<tp::Planner>(scenario_.scene);
  }

  static tp::TaskRequest request(const std::string& object, const std::string& support) {
    tp::TaskRequest r;
    r.task = "place";
    r.object = object;
    r.support = support;
    r.seed = 7;
    return r;
  }

  const tt::SupportTop& top(const std::string& body) const {
    static thread_local std::vector<tt::SupportTop> tops;
    tops = world_->supportTops();
    for (const auto& t : tops) {
      if (t.body == body) return t;
    }
    throw std::runtime_error("no top " + body);
  }

  // World xy of the mesh vertices within 5 mm of the object's lowest point at X (its contact footprint).
  std::vector<Eigen::Vector2d> bottomAt(const std::string& object, const tt::Pose& X) const {
    const tt::ObjectSpec& spec = *scenario_.scene.findObject(object);
    double zmin = 1e9;
    for (const auto& v : spec.mesh->vertices) zmin = std::min(zmin, (X * v).z());
    std::vector<Eigen::Vector2d> out;
    for (const auto& v : spec.mesh->vertices) {
      const Eigen::Vector3d w = X * v;
      if (w.z() < zmin + 0.005) out.push_back(w.head<2>());
    }
    return out;
  }

  // Every stage after the first receives exactly what the one before let
  // through, and a filter's rejections account for what it dropped (valid
  // when the search exhausted its candidates, i.e. on failure).
  static void expectExhaustedChain(const std::vector<tp::StageReport>& stages, const std::set<std::string>& filters) {
    for (std::size_t s = 1; s < stages.size(); ++s) { EXPECT_EQ(stages[s].in, stages[s - 1].out) << stages[s].name; }
    for (const auto& s : stages) {
      if (!filters.contains(s.name)) continue;
      const std::size_t rejected = std::accumulate(s.rejections.begin(), s.rejections.end(), std::size_t{0},
                                                   [](std::size_t n, const auto& kv) { return n + kv.second; });
      EXPECT_EQ(rejected, s.in - s.out) << s.name;
    }
  }

  tt::Scenario scenario_;
  std::unique_ptr<tt::World> world_;
  std::unique_ptr<tp::Planner> planner_;
};

const std::vector<std::string> kStages{"orientations_PO", "upright",  "places_PL",     "placement_poses", "grasps_GL",
                                       "ik_pick",         "ik_place", "path_approach", "path_return"};
const std::set<std::string> kFilters{"upright",  "placement_poses", "ik_pick",
                                     "ik_place", "path_approach",   "path_return"};

}  // namespace

TEST_F(PlaceTest, PutsTheMugOnTheNamedBoxUpright) {
  build();
  const tp::PlanResult r = planner_->plan(request("mug", "box"), *world_);
  ASSERT_TRUE(r.ok()) << r.reason;
  const tp::Plan& p = *r.plan;
  EXPECT_EQ(p.task, "place");
  EXPECT_EQ(p.support, "support/box");
  EXPECT_TRUE(p.relaxed.empty());
  const tt::SupportTop& box = top("support/box");
  EXPECT_NEAR(box.z, 0.94, 1e-3);  // 0.74 table + 0.20 box
  tt::World probe(scenario_.scene);
  probe.setObjectPose("mug", p.X_W_place);
  EXPECT_NEAR(probe.objectBottomZ("mug"), box.z + 0.002, 1e-3);  // released drop_height above the top
  for (const auto& v : bottomAt("mug", p.X_W_place)) {
    EXPECT_GT(v.x(), 0.55 - 1e-6);
    EXPECT_LT(v.x(), 0.85 + 1e-6);
    EXPECT_GT(v.y(), 0.17 - 1e-6);
    EXPECT_LT(v.y(), 0.47 + 1e-6);
  }
  const tt::ObjectSpec& mug = *scenario_.scene.findObject("mug");
  EXPECT_GT((p.X_W_place.linear() * mug.top).z(), std::cos(10.0 * M_PI / 180.0));
  EXPECT_NEAR(p.upright_error, std::acos(std::min(1.0, (p.X_W_place.linear() * mug.top).z())), 1e-6);
  std::vector<std::string> names;
  for (const auto& s : r.stages) names.push_back(s.name);
  EXPECT_EQ(names, kStages);
  EXPECT_FALSE(p.actions.empty());
}

TEST_F(PlaceTest, KeepsTheSmallBoxFootprintInsideTheRegion) {
  build();
  tp::TaskRequest req = request("small_box", "table");
  req.place.region_min_x = 0.40;
  req.place.region_max_x = 0.65;
  req.place.region_min_y = -0.45;
  req.place.region_max_y = -0.20;
  const tp::PlanResult r = planner_->plan(req, *world_);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.plan->support, "support/table");
  const std::vector<Eigen::Vector2d> bottom = bottomAt("small_box", r.plan->X_W_place);
  ASSERT_GE(bottom.size(), 3u);
  for (const auto& v : bottom) {
    EXPECT_GE(v.x(), 0.40 - 1e-6);
    EXPECT_LE(v.x(), 0.65 + 1e-6);
    EXPECT_GE(v.y(), -0.45 - 1e-6);
    EXPECT_LE(v.y(), -0.20 + 1e-6);
  }
  // A filter's rejections and survivors add up to what it received.
  for (const auto& s : r.stages) {
    if (!kFilters.contains(s.name)) continue;
    std::size_t rejected = 0;
    for (const auto& [why, n] : s.rejections) rejected += n;
    EXPECT_EQ(rejected + s.out, s.in) << s.name;
  }
  // What each stage received, it got from the one before (depth first: never more).
  for (std::size_t s = 1; s < r.stages.size(); ++s) EXPECT_LE(r.stages[s].in, r.stages[s - 1].out) << r.stages[s].name;
  EXPECT_EQ(r.stages.back().out, 1u);
}

TEST_F(PlaceTest, ARegionSmallerThanTheFootprintFailsAtThePlacementPoses) {
  build();
  tp::TaskRequest req = request("small_box", "table");
  // 3 cm square around the grid point (0.43, -0.30) (the table's top from
  // (-0.15, -0.60), 4 cm grid offset by 2 cm): the box (10 × 6 × 4 cm) fits no way.
  req.place.region_min_x = 0.415;
  req.place.region_max_x = 0.445;
  req.place.region_min_y = -0.315;
  req.place.region_max_y = -0.285;
  const tp::PlanResult r = planner_->plan(req, *world_);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.reason.find("every place on table puts the footprint outside the region"), std::string::npos) << r.reason;
  ASSERT_EQ(r.stages.size(), kStages.size());
  EXPECT_GT(r.stages[3].in, 0u);
  EXPECT_EQ(r.stages[3].name, "placement_poses");
  EXPECT_EQ(r.stages[3].out, 0u);
  EXPECT_EQ(r.stages[4].in, 0u);  // no grasp was tried
  expectExhaustedChain(r.stages, kFilters);
}

TEST_F(PlaceTest, ARegionWithoutGridPointsFailsAtThePlaces) {
  build();
  tp::TaskRequest req = request("small_box", "table");
  req.place.region_min_x = 0.401;
  req.place.region_max_x = 0.402;
  req.place.region_min_y = -0.301;
  req.place.region_max_y = -0.300;
  const tp::PlanResult r = planner_->plan(req, *world_);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.reason.find("has no place on table's top inside the region"), std::string::npos) << r.reason;
  EXPECT_EQ(r.stages[2].name, "places_PL");
  EXPECT_EQ(r.stages[2].out, 0u);
  EXPECT_GT(r.stages[2].in, 0u);
}

TEST_F(PlaceTest, TooCloseToAnotherObjectNamesIt) {
  build();
  tp::TaskRequest req = request("small_box", "table");
  // Around the bottle at (0.42, 0.30): every place in it is within clearance.
  req.place.region_min_x = 0.32;
  req.place.region_max_x = 0.52;
  req.place.region_min_y = 0.20;
  req.place.region_max_y = 0.40;
  req.place.min_clearance = 0.10;
  const tp::PlanResult r = planner_->plan(req, *world_);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.reason.find("is too close to bottle"), std::string::npos) << r.reason;
  expectExhaustedChain(r.stages, kFilters);
}

TEST_F(PlaceTest, RelaxesUprightOnlyWhenAllowedAndNothingUprightFits) {
  // A top vector no stable face of the box points up (54.7° off each face normal).
  for (auto& o : scenario_.scene.objects) {
    if (o.name != "small_box") continue;
    o.top = Eigen::Vector3d(1, 1, 1).normalized();
    o.front = Eigen::Vector3d(1, -1, 0).normalized();
  }
  build();
  tp::TaskRequest req = request("small_box", "table");
  const tp::PlanResult strict = planner_->plan(req, *world_);
  ASSERT_FALSE(strict.ok());
  EXPECT_NE(strict.reason.find("every orientation of the small_box tilts its top more than 10° from upright"),
            std::string::npos)
      << strict.reason;
  EXPECT_EQ(strict.stages[1].out, 0u);

  req.place.relax_upright = true;
  const tp::PlanResult relaxed = planner_->plan(req, *world_);
  ASSERT_TRUE(relaxed.ok()) << relaxed.reason;
  EXPECT_EQ(relaxed.plan->relaxed, std::vector<std::string>{"upright"});
  EXPECT_GE(relaxed.plan->upright_error, std::acos(1.0 / std::sqrt(3.0)) - 1e-3);
  EXPECT_EQ(relaxed.plan->support, "support/table");
}

TEST_F(PlaceTest, AnObjectAsSupportIsAnExplainedFailure) {
  build();
  const tp::PlanResult r = planner_->plan(request("mug", "bottle"), *world_);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.reason, "place: 'bottle' has no support top to place on (only supports are planned)");
}
