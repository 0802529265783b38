// Analytic Panda IK (He & Liu 2021 structure) on the shipped Panda URDF:
// FK against Franka's published DH table, FK(IK(x)) = x, every solution
// within limits, agreement with the numeric solver, sweeps and detection.
#include <tandem/planner/kinematics/ik_sweep.hpp>
#include <tandem/planner/kinematics/numeric_ik.hpp>
#include <tandem/planner/kinematics/panda_ik.hpp>
#include <tandem/planner/kinematics/robot_model.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem_test/chain_sampling.hpp>
#include <tandem_test/panda_description.hpp>

#include <gtest/gtest.h>

#include <random>

namespace {

using namespace tandem::planner;
using tandem::twin::Pose;
using tandem_test::randomConfiguration;

const std::string kPandaUrdf = std::string(TANDEM_SOURCE_DIR) + "/scenarios/assets/robots/panda/panda.urdf";

const tandem::twin::RobotDescription& panda() {
  static const auto robot = tandem::twin::loadUrdf(kPandaUrdf, tandem::twin::AssetResolver{});
  return robot;
}

double positionError(const Pose& a, const Pose& b) { return (a.translation() - b.translation()).norm(); }
double orientationError(const Pose& a, const Pose& b) {
  return Eigen::AngleAxisd(Eigen::Matrix3d(a.linear().transpose() * b.linear())).angle();
}

/// Franka's table (modified DH, Craig): T = RotX(α)·TransX(a)·RotZ(θ)·TransZ(d),
/// evaluated here from the published numbers, independently of the URDF.
Pose craig(double a, double alpha, double d, double theta) {
  Pose T = Pose::Identity();
  T.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  T.translate(Eigen::Vector3d(a, 0, 0));
  T.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  T.translate(Eigen::Vector3d(0, 0, d));
  return T;
}

Pose frankaDhFlange(const Eigen::VectorXd& q) {
  Pose T = Pose::Identity();
  const auto dh = tandem_test::pandaDh();
  for (int i = 0; i < 7; ++i) T = T * craig(dh[i].a, dh[i].alpha, dh[i].d, q(i));
  return T * craig(0.0, 0.0, tandem_test::kPandaFlangeD, 0.0);
}

TEST(PandaForwardKinematics, MatchesFrankaDhTableAtSampledConfigurations) {
  const RobotModel model(panda(), "panda_link0", "panda_link8");
  RobotData data = model.makeData();
  std::mt19937_64 rng(7);
  for (int k = 0; k < 20; ++k) {
    const Eigen::VectorXd q = randomConfiguration(model.chain(), rng);
    model.forwardKinematics(q, data);
    const Pose expected = frankaDhFlange(q);
    EXPECT_LT(positionError(data.X_base_tool, expected), 1e-9);
    EXPECT_LT((data.X_base_tool.linear() - expected.linear()).norm(), 1e-9);
    EXPECT_LT(positionError(model.chain().toolPose(q), expected), 1e-9);
    // Intermediate links are the DH frames too.
    Pose T = Pose::Identity();
    const auto dh = tandem_test::pandaDh();
    for (int i = 0; i < 7; ++i) {
      T = T * craig(dh[i].a, dh[i].alpha, dh[i].d, q(i));
      const Pose X = model.linkPose(data, "panda_link" + std::to_string(i + 1));
      EXPECT_LT(positionError(X, T), 1e-9) << "link " << i + 1;
    }
  }
  // The published zero pose: flange at (0.088, 0, 0.926), pointing down.
  model.forwardKinematics(Eigen::VectorXd::Zero(7), data);
  EXPECT_LT((data.X_base_tool.translation() - Eigen::Vector3d(0.088, 0, 0.926)).norm(), 1e-12);
  EXPECT_NEAR(data.X_base_tool.linear()(2, 2), -1.0, 1e-12);
}

TEST(PandaClassDetection, AcceptsThePandaAndRejectsOtherChains) {
  const RobotModel model(panda(), "panda_link0", "panda_link8");
  const PandaClassCheck check = detectPandaClass(model, 1e-9);
  ASSERT_TRUE(check.ok()) << check.why_not;
  EXPECT_TRUE(check.why_not.empty());
  const PandaGeometry& g = *check.geometry;
  EXPECT_NEAR(g.d3, 0.316, 1e-12);
  EXPECT_NEAR(g.a3, 0.0825, 1e-12);
  EXPECT_NEAR(g.a4, -0.0825, 1e-12);
  EXPECT_NEAR(g.d5, 0.384, 1e-12);
  EXPECT_NEAR(g.a6, 0.088, 1e-12);
  EXPECT_NEAR(g.X_base_joint1.translation().z(), 0.333, 1e-12);
  EXPECT_NEAR(g.X_7_tool.translation().z(), 0.107, 1e-12);
  // With the hand TCP as tool the chain is still Panda-class.
  EXPECT_TRUE(detectPandaClass(RobotModel(panda(), "panda_link0", "panda_hand_tcp")).ok());
  // Six joints are not.
  const RobotModel six(panda(), "panda_link0", "panda_link6");
  const PandaClassCheck short_chain = detectPandaClass(six);
  EXPECT_FALSE(short_chain.geometry.has_value());
  EXPECT_EQ(short_chain.why_not, "the chain has 6 joints (6 moving), a Panda-class chain has 7");
  EXPECT_THROW(PandaIk{six}, std::invalid_argument);
  // A bent joint-4 offset breaks the structure.
  auto bent = panda();
  for (auto& j : bent.joints) {
    if (j.name == "panda_joint6") j.origin.translation().x() = 0.01;
  }
  const PandaClassCheck bent_check = detectPandaClass(RobotModel(bent, "panda_link0", "panda_link8"));
  EXPECT_FALSE(bent_check.ok());
  EXPECT_NE(bent_check.why_not.find("panda_joint6"), std::string::npos) << bent_check.why_not;
}

TEST(PandaAnalyticIk, EverySolutionReachesTheTargetWithinLimits) {
  const RobotModel model(panda(), "panda_link0", "panda_hand_tcp");
  const PandaIk ik(model);
  std::mt19937_64 rng(11);
  int found_truth = 0, total = 0, max_count = 0;
  for (int k = 0; k < 300; ++k) {
    const Eigen::VectorXd q_true = randomConfiguration(model.chain(), rng);
    const Pose target = model.chain().toolPose(q_true);
    PandaSolutions s;
    const int n = ik.solve(target, q_true(6), s);
    ASSERT_GE(n, 1) << "no solution at the generating q7, sample " << k;
    max_count = std::max(max_count, n);
    bool has_truth = false;
    for (int i = 0; i < n; ++i) {
      const Eigen::VectorXd q = s.q[i];
      EXPECT_TRUE(model.chain().withinLimits(q));
      EXPECT_NEAR(q(6), q_true(6), 1e-12);
      const Pose X = model.chain().toolPose(q);
      EXPECT_LT(positionError(X, target), 1e-9);
      EXPECT_LT(orientationError(X, target), 1e-9);
      has_truth |= (q - q_true).norm() < 1e-6;
    }
    found_truth += has_truth;
    ++total;
  }
  // The generating configuration is one of the solutions (away from
  // singular branches, i.e. essentially always).
  EXPECT_GE(found_truth, total - 1);
  EXPECT_GE(max_count, 2);
  EXPECT_LE(max_count, 8);
}

TEST(PandaAnalyticIk, Q7OutsideItsLimitsHasNoSolution) {
  const RobotModel model(panda(), "panda_link0", "panda_link8");
  const PandaIk ik(model);
  const Pose target =
      model.chain().toolPose((Eigen::VectorXd(7) << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785).finished());
  EXPECT_TRUE(ik.solve(target, 3.0).empty());
  EXPECT_FALSE(ik.solve(target, 0.785).empty());
  // Out of reach: 2 m away.
  Pose far = target;
  far.translation() = Eigen::Vector3d(2.0, 0.0, 0.5);
  EXPECT_TRUE(ik.solve(far, 0.785).empty());
}

TEST(PandaAnalyticIk, RoundTripsToOneMicrometreAndMicroradian) {
  // FK(IK(x)) = x at 1e-6 m / 1e-6 rad, from random seeds, through the
  // nearest-solution search and the auto front end.
  const RobotModel model(panda(), "panda_link0", "panda_hand_tcp");
  IkOptions tight;
  tight.position_tolerance = 1e-7;
  tight.orientation_tolerance = 1e-7;
  tight.time_budget_s = 0.0;
  const ArmIkSolver solver(model, IkSolverChoice::automatic, tight);
  ASSERT_STREQ(solver.solverName(), "analytic");
  std::mt19937_64 rng(3);
  int solved = 0;
  for (int k = 0; k < 200; ++k) {
    const Pose target = model.chain().toolPose(randomConfiguration(model.chain(), rng));
    const Eigen::VectorXd seed = randomConfiguration(model.chain(), rng);
    const IkResult r = solver.solve(target, seed);
    if (!r.solved()) continue;
    ++solved;
    const Pose X = model.chain().toolPose(r.q);
    EXPECT_LT(positionError(X, target), 1e-6);
    EXPECT_LT(orientationError(X, target), 1e-6);
    EXPECT_TRUE(model.chain().withinLimits(r.q));
  }
  EXPECT_GE(solved, 199);
}

TEST(PandaAnalyticIk, AgreesWithTheNumericSolver) {
  // Solve numerically, then analytically at the numeric solution's q7: the
  // numeric answer must be among the analytic solutions.
  const RobotModel model(panda(), "panda_link0", "panda_link8");
  const PandaIk ik(model);
  IkOptions o;
  o.position_tolerance = 1e-9;
  o.orientation_tolerance = 1e-9;
  o.time_budget_s = 0.0;
  std::mt19937_64 rng(5);
  int compared = 0;
  for (int k = 0; k < 100; ++k) {
    const Pose target = model.chain().toolPose(randomConfiguration(model.chain(), rng));
    o.seed = static_cast<std::uint64_t>(k);
    const IkResult numeric = solveIk(model.chain(), target, randomConfiguration(model.chain(), rng), o);
    if (!numeric.solved()) continue;
    ++compared;
    const auto analytic = ik.solve(target, numeric.q(6));
    double nearest = 1e9;
    for (const auto& q : analytic) nearest = std::min(nearest, (q - numeric.q).norm());
    EXPECT_LT(nearest, 1e-5) << "sample " << k << " q " << numeric.q.transpose() << " n " << analytic.size();
  }
  EXPECT_GE(compared, 95);
}

TEST(PandaIkSweep, CoversTheRedundancyRangeAndFindsTheNearest) {
  const RobotModel model(panda(), "panda_link0", "panda_link8");
  const PandaIk ik(model);
  const Eigen::VectorXd q_true = (Eigen::VectorXd(7) << 0.3, -0.5, 0.2, -2.0, 0.4, 1.8, 0.6).finished();
  const Pose target = model.chain().toolPose(q_true);
  SweepOptions sweep;
  sweep.step = 0.1;
  const auto all = sweepRedundancy(ik, target, sweep);
  ASSERT_GT(all.size(), 20u);
  double q7_min = 10, q7_max = -10;
  for (const auto& q : all) {
    EXPECT_LT(positionError(model.chain().toolPose(q), target), 1e-9);
    q7_min = std::min(q7_min, q(6));
    q7_max = std::max(q7_max, q(6));
  }
  EXPECT_GT(q7_max - q7_min, 1.0);  // solutions spread over the redundancy range
  // Seeded at the truth, the nearest analytic solution is the truth.
  const IkResult r = solveAnalyticNearest(ik, target, q_true, sweep);
  ASSERT_TRUE(r.solved());
  EXPECT_LT((r.q - q_true).norm(), 1e-9);
  // From a perturbed seed it is no farther than any swept solution.
  Eigen::VectorXd seed = q_true;
  seed(0) += 0.2;
  seed(6) += 0.13;
  const IkResult near = solveAnalyticNearest(ik, target, seed, sweep);
  ASSERT_TRUE(near.solved());
  for (const auto& q : all) {
    // The nearest search samples q7 on a grid around the seed, the sweep on a
    // grid from the lower limit: compare with a step's worth of slack.
    EXPECT_LE((near.q - seed).norm(), (q - seed).norm() + sweep.step);
  }
  // The fast variant keeps the seed's q7 when it is feasible: one solve.
  const IkResult fast = solveAnalyticFromSeed(ik, target, q_true, sweep);
  ASSERT_TRUE(fast.solved());
  EXPECT_EQ(fast.attempts, 1);
  EXPECT_LT((fast.q - q_true).norm(), 1e-9);
  const IkResult fast_near = solveAnalyticFromSeed(ik, target, seed, sweep);
  ASSERT_TRUE(fast_near.solved());
  EXPECT_NEAR(fast_near.q(6), seed(6), 1e-12);
  EXPECT_GE((fast_near.q - seed).norm(), (near.q - seed).norm() - 1e-12);  // never nearer than the search
  EXPECT_THROW((void)sweepRedundancy(ik, target, SweepOptions{0.0}), std::invalid_argument);
  EXPECT_THROW((void)solveAnalyticNearest(ik, target, Eigen::VectorXd(3), sweep), std::invalid_argument);
}

TEST(ArmIkSolverChoice, PicksNumericForOtherChainsAndRejectsForcedAnalytic) {
  const RobotModel six(panda(), "panda_link0", "panda_link6");
  const ArmIkSolver automatic(six);
  EXPECT_STREQ(automatic.solverName(), "numeric");
  EXPECT_THROW(ArmIkSolver(six, IkSolverChoice::analytic), std::invalid_argument);
  const RobotModel seven(panda(), "panda_link0", "panda_link8");
  EXPECT_STREQ(ArmIkSolver(seven, IkSolverChoice::numeric).solverName(), "numeric");
  EXPECT_EQ(parseIkSolverChoice("auto"), IkSolverChoice::automatic);
  EXPECT_EQ(parseIkSolverChoice("analytic"), IkSolverChoice::analytic);
  EXPECT_FALSE(parseIkSolverChoice("fast").has_value());
}

}  // namespace
