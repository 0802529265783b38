// Static dynamics: gravity torques against the potential energy, payload
// torques, the payload margin worked by hand on a 2-link arm, and analytic
// gradients against central differences.
#include <tandem/planner/kinematics/dynamics.hpp>
#include <tandem/twin/loaders.hpp>
#include <tandem_test/chain_sampling.hpp>
#include <tandem_test/panda_description.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace {

using namespace tandem::planner;
using tandem::twin::Pose;
using tandem::twin::RobotDescription;
using tandem_test::randomConfiguration;

const RobotDescription& load(const std::string& path) {
  static std::map<std::string, RobotDescription> cache;
  auto it = cache.find(path);
  if (it == cache.end()) {
    it = cache.emplace(path, tandem::twin::loadUrdf(path, tandem::twin::AssetResolver{})).first;
  }
  return it->second;
}
const RobotDescription& panda() {
  return load(std::string(TANDEM_SOURCE_DIR) + "/scenarios/assets/robots/panda/panda.urdf");
}
const RobotDescription& twoLink() { return load(std::string(TANDEM_TEST_DATA_DIR) + "/urdf/two_link_payload.urdf"); }

constexpr double kG = 9.81;

/// V(q) = Σ m·g·z over every link's COM, from twin::linkPoses (not the
/// model's lumping), plus `payload_mass` at the tool.
double potentialEnergy(const RobotDescription& robot, const RobotModel& model, const Eigen::VectorXd& q,
                       double payload_mass = 0.0) {
  const auto poses = tandem::twin::linkPoses(robot, model.chain().toJointPositions(q), Pose::Identity());
  double V = 0.0;
  for (const auto& link : robot.links) {
    if (!link.inertial) continue;
    V += link.inertial->mass * kG * (poses.at(link.name) * link.inertial->origin).translation().z();
  }
  V += payload_mass * kG * model.chain().toolPose(q).translation().z();
  return V;
}

template <typename F>
Eigen::MatrixXd centralDifference(F&& f, const Eigen::VectorXd& q, double h = 1e-6) {
  const Eigen::VectorXd f0 = f(q);
  Eigen::MatrixXd D(f0.size(), q.size());
  for (int j = 0; j < q.size(); ++j) {
    Eigen::VectorXd qp = q, qm = q;
    qp(j) += h;
    qm(j) -= h;
    D.col(j) = (f(qp) - f(qm)) / (2 * h);
  }
  return D;
}

TEST(GravityTorques, EqualTheGradientOfThePotentialEnergyOnThePanda) {
  // The holding torque is +∂V/∂q (gravity itself pulls with −∂V/∂q).
  const RobotModel model(panda(), "panda_link0", "panda_link8");
  RobotData data = model.makeData();
  std::mt19937_64 rng(21);
  for (int k = 0; k < 10; ++k) {
    const Eigen::VectorXd q = randomConfiguration(model.chain(), rng);
    const Eigen::VectorXd tau = gravityTorques(model, data, q);
    const Eigen::VectorXd dV =
        centralDifference(
            [&](const Eigen::VectorXd& x) { return Eigen::VectorXd::Constant(1, potentialEnergy(panda(), model, x)); },
            q, 1e-5)
            .transpose();
    EXPECT_LT((tau - dV).cwiseAbs().maxCoeff(), 1e-6) << "tau " << tau.transpose() << "\ndV " << dV.transpose();
    // Joint 1 turns about the vertical: gravity never loads it.
    EXPECT_NEAR(tau(0), 0.0, 1e-12);
  }
}

TEST(GravityTorques, DerivativeMatchesCentralDifferences) {
  const RobotModel model(panda(), "panda_link0", "panda_hand_tcp");
  RobotData data = model.makeData();
  std::mt19937_64 rng(22);
  for (int k = 0; k < 5; ++k) {
    const Eigen::VectorXd q = randomConfiguration(model.chain(), rng);
    const Eigen::MatrixXd H = gravityTorqueDerivative(model, data, q);
    const Eigen::MatrixXd D =
        centralDifference([&](const Eigen::VectorXd& x) { return gravityTorques(model, data, x); }, q);
    EXPECT_LT((H - D).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-9);  // a Hessian of V
  }
}

TEST(PayloadTorques, AreTheGradientOfThePayloadPotential) {
  const RobotModel model(panda(), "panda_link0", "panda_hand_tcp");
  RobotData data = model.makeData();
  std::mt19937_64 rng(23);
  const Eigen::VectorXd q = randomConfiguration(model.chain(), rng);
  const Payload payload{1.5, Eigen::Vector3d::Zero()};
  const Eigen::VectorXd tau = payloadTorques(model, data, q, payload);
  const auto V = [&](const Eigen::VectorXd& x) {
    return Eigen::VectorXd::Constant(1, potentialEnergy(panda(), model, x, 1.5) - potentialEnergy(panda(), model, x));
  };
  EXPECT_LT((tau - centralDifference(V, q, 1e-5).transpose()).cwiseAbs().maxCoeff(), 1e-6);
  // An offset COM: the same as a tool frame moved to that COM.
  const Eigen::Vector3d offset(0.02, -0.01, 0.05);
  Pose X_tip_tool = Pose::Identity();
  X_tip_tool.translation() = offset;
  const RobotModel shifted(panda(), "panda_link0", "panda_hand_tcp", X_tip_tool);
  RobotData shifted_data = shifted.makeData();
  EXPECT_LT((payloadTorques(model, data, q, {1.5, offset}) -
             payloadTorques(shifted, shifted_data, q, {1.5, Eigen::Vector3d::Zero()}))
                .cwiseAbs()
                .maxCoeff(),
            1e-12);
}

TEST(PayloadMargin, MatchesTheTwoLinkArmWorkedByHand) {
  const RobotModel model(twoLink(), "base", "hand");
  RobotData data = model.makeData();
  // Stretched along +x. Holding torques about +y are −g·Σ m·x:
  //   τ_g,shoulder = −9.81·(2·0.25 + 1·0.7 + 0.5·0.9) = −16.1865 N·m
  //   τ_g,elbow    = −9.81·(1·0.2 + 0.5·0.4)          = −3.924 N·m
  // Per kg at the tool: −9.81·0.9 = −8.829 and −9.81·0.4 = −3.924 N·m/kg.
  // Bounds: shoulder (30 − 16.1865)/8.829 = 1.564560 kg,
  //         elbow    (8 − 3.924)/3.924    = 1.038736 kg  -> the elbow limits.
  const PayloadMargin m = payloadMargin(model, data, Eigen::Vector2d(0.0, 0.0));
  EXPECT_NEAR(m.gravity_torque(0), -16.1865, 1e-9);
  EXPECT_NEAR(m.gravity_torque(1), -3.924, 1e-9);
  EXPECT_NEAR(m.unit_torque(0), -8.829, 1e-9);
  EXPECT_NEAR(m.unit_torque(1), -3.924, 1e-9);
  EXPECT_EQ(m.status, MarginStatus::bounded);
  EXPECT_EQ(m.limiting_joint, 1);
  EXPECT_NEAR(m.mass, (8.0 - 3.924) / 3.924, 1e-9);
  // The margin is what it says: at that mass the elbow is exactly at its limit.
  const Eigen::VectorXd at_limit =
      m.gravity_torque + m.mass * payloadTorques(model, data, Eigen::Vector2d(0, 0), {1.0, {}});
  EXPECT_NEAR(std::abs(at_limit(1)), 8.0, 1e-9);
  EXPECT_LT(std::abs(at_limit(0)), 30.0);

  // Forearm hanging down (elbow at +π/2): the elbow carries no payload
  // moment, so the shoulder limits: τ_g = −9.81·(0.5 + 1.5·0.5) = −12.2625,
  // per kg −9.81·0.5 = −4.905, bound (30 − 12.2625)/4.905 = 3.616208 kg.
  const PayloadMargin down = payloadMargin(model, data, Eigen::Vector2d(0.0, std::numbers::pi / 2));
  EXPECT_EQ(down.status, MarginStatus::bounded);
  EXPECT_EQ(down.limiting_joint, 0);
  EXPECT_NEAR(down.mass, (30.0 - 12.2625) / 4.905, 1e-9);

  // Hanging straight down: no joint is loaded, the margin is unbounded.
  const PayloadMargin hang = payloadMargin(model, data, Eigen::Vector2d(std::numbers::pi / 2, 0.0));
  EXPECT_EQ(hang.status, MarginStatus::unbounded);
  EXPECT_EQ(hang.limiting_joint, -1);
  EXPECT_TRUE(std::isinf(hang.mass));
  EXPECT_EQ(std::string(toString(hang.status)), "unbounded");

  // Under 3 g the stretched arm cannot hold itself: the shoulder needs
  // 48.56 N·m (> 30, the worst excess) and the elbow 11.77 N·m (> 8).
  PayloadMarginOptions heavy;
  heavy.gravity = Eigen::Vector3d(0, 0, -3 * kG);
  const PayloadMargin over = payloadMargin(model, data, Eigen::Vector2d(0, 0), heavy);
  EXPECT_EQ(over.status, MarginStatus::overloaded);
  EXPECT_EQ(over.limiting_joint, 0);
  EXPECT_NEAR(over.gravity_torque(0), -3 * 16.1865, 1e-9);
  EXPECT_LT(over.mass, 0.0);
}

TEST(PayloadMargin, GradientMatchesCentralDifferences) {
  const RobotModel model(panda(), "panda_link0", "panda_hand_tcp");
  RobotData data = model.makeData();
  std::mt19937_64 rng(31);
  PayloadMarginOptions o;
  o.com_in_tool = Eigen::Vector3d(0.0, 0.0, 0.03);
  int checked = 0;
  for (int k = 0; k < 40 && checked < 10; ++k) {
    const Eigen::VectorXd q = randomConfiguration(model.chain(), rng);
    const PayloadMarginGradient g = payloadMarginGradient(model, data, q, o);
    if (g.margin.status != MarginStatus::bounded) continue;
    // Skip configurations where two joints' bounds nearly tie (the margin's
    // kink): there the one-sided differences disagree by construction.
    const double h = 1e-6;
    bool kink = false;
    Eigen::VectorXd fd(7);
    for (int j = 0; j < 7; ++j) {
      Eigen::VectorXd qp = q, qm = q;
      qp(j) += h;
      qm(j) -= h;
      const PayloadMargin mp = payloadMargin(model, data, qp, o);
      const PayloadMargin mm = payloadMargin(model, data, qm, o);
      kink |= mp.limiting_joint != g.margin.limiting_joint || mm.limiting_joint != g.margin.limiting_joint;
      fd(j) = (mp.mass - mm.mass) / (2 * h);
    }
    if (kink) continue;
    ++checked;
    EXPECT_LT((g.gradient - fd).cwiseAbs().maxCoeff(), 1e-5 * std::max(1.0, fd.norm()))
        << "analytic " << g.gradient.transpose() << "\nfd " << fd.transpose();
  }
  EXPECT_GE(checked, 5);
}

TEST(PayloadMargin, GradientStepRaisesTheMargin) {
  const RobotModel model(panda(), "panda_link0", "panda_hand_tcp");
  RobotData data = model.makeData();
  Eigen::VectorXd q(7);
  q << 0.0, 0.6, 0.0, -1.2, 0.0, 1.8, 0.785;  // reaching forward: shoulder loaded
  const double before = payloadMargin(model, data, q).mass;
  const Eigen::VectorXd next = payloadMarginStep(model, data, q, 1e-3);
  EXPECT_TRUE(model.chain().withinLimits(next));
  EXPECT_GT(payloadMargin(model, data, next).mass, before);
  EXPECT_THROW((void)payloadMarginStep(model, data, q, -1.0), std::invalid_argument);
}

TEST(SingleJointTorqueCost, IsTheJointTorqueMagnitudeWithAMatchingGradient) {
  const RobotModel model(panda(), "panda_link0", "panda_hand_tcp");
  RobotData data = model.makeData();
  std::mt19937_64 rng(41);
  const double mass = 1.2;
  for (int joint : {1, 4, 5}) {  // joints 2, 5, 6 in the paper's numbering
    const Eigen::VectorXd q = randomConfiguration(model.chain(), rng);
    const JointTorqueCost c = singleJointTorqueCost(model, data, q, joint, mass);
    const Eigen::VectorXd tau =
        gravityTorques(model, data, q) + payloadTorques(model, data, q, {mass, Eigen::Vector3d::Zero()});
    EXPECT_NEAR(c.torque, tau(joint), 1e-9);
    EXPECT_NEAR(c.cost, std::abs(tau(joint)), 1e-9);
    const Eigen::MatrixXd fd = centralDifference(
        [&](const Eigen::VectorXd& x) {
          return Eigen::VectorXd::Constant(1, singleJointTorqueCost(model, data, x, joint, mass).cost);
        },
        q);
    EXPECT_LT((c.gradient - fd.transpose()).cwiseAbs().maxCoeff(), 1e-6);
  }
  EXPECT_THROW((void)singleJointTorqueCost(model, data, Eigen::VectorXd::Zero(7), 7, 1.0), std::invalid_argument);
  EXPECT_THROW((void)singleJointTorqueCost(model, data, Eigen::VectorXd::Zero(7), 0, -1.0), std::invalid_argument);
}

/// A tilted arm with a prismatic joint and a mimic joint on the chain:
/// revolute (about a slanted axis) -> prismatic (along x) -> a revolute that
/// mimics the first (×0.5 + 0.1 rad) -> revolute about y. Every link has mass.
RobotDescription prismaticMimicArm() {
  using tandem::twin::JointType;
  using tandem_test::addJoint;
  RobotDescription robot = tandem_test::startRobot("prismatic_mimic", "base");
  addJoint(robot, "r1", JointType::revolute, "base", "l1", tandem_test::xyzRpy(0, 0, 0.2, 0.3, 0, 0),
           Eigen::Vector3d(0.2, 1.0, 0.1).normalized(), -2.0, 2.0);
  addJoint(robot, "p", JointType::prismatic, "l1", "l2", tandem_test::xyzRpy(0.3, 0, 0), Eigen::Vector3d::UnitX(), -0.2,
           0.4);
  auto& m = addJoint(robot, "r_mimic", JointType::revolute, "l2", "l3", tandem_test::xyzRpy(0.1, 0.05, 0, 0, 0.4, 0),
                     Eigen::Vector3d::UnitZ(), -3.0, 3.0);
  m.mimic = tandem::twin::Mimic{"r1", 0.5, 0.1};
  addJoint(robot, "r4", JointType::revolute, "l3", "l4", tandem_test::xyzRpy(0.25, 0, 0), Eigen::Vector3d::UnitY(),
           -2.0, 2.0);
  const double masses[] = {1.0, 0.7, 0.5, 0.9};
  for (int i = 0; i < 4; ++i) {
    tandem::twin::Inertial in;
    in.mass = masses[i];
    in.origin = tandem_test::xyzRpy(0.1 + 0.02 * i, 0.03, -0.01 * i);
    in.inertia = 0.01 * Eigen::Matrix3d::Identity();
    robot.links[static_cast<std::size_t>(i) + 1].inertial = in;
  }
  return robot;
}

TEST(GravityTorques, HandlePrismaticAndMimicJointsOnTheChain) {
  const RobotDescription robot = prismaticMimicArm();
  const RobotModel model(robot, "base", "l4");
  ASSERT_EQ(model.dof(), 3);  // r1, p, r4: the mimic joint follows r1
  ASSERT_EQ(model.segments(), 4);
  RobotData data = model.makeData();
  std::mt19937_64 rng(51);
  for (int k = 0; k < 5; ++k) {
    const Eigen::VectorXd q = randomConfiguration(model.chain(), rng);
    const Eigen::VectorXd tau = gravityTorques(model, data, q);
    const Eigen::VectorXd dV =
        centralDifference(
            [&](const Eigen::VectorXd& x) { return Eigen::VectorXd::Constant(1, potentialEnergy(robot, model, x)); }, q,
            1e-5)
            .transpose();
    EXPECT_LT((tau - dV).cwiseAbs().maxCoeff(), 1e-7) << tau.transpose() << " vs " << dV.transpose();
    const Eigen::MatrixXd H = gravityTorqueDerivative(model, data, q);
    const Eigen::MatrixXd D =
        centralDifference([&](const Eigen::VectorXd& x) { return gravityTorques(model, data, x); }, q);
    EXPECT_LT((H - D).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(Dynamics, RejectsAWrongSizedConfiguration) {
  const RobotModel model(twoLink(), "base", "hand");
  RobotData data = model.makeData();
  EXPECT_THROW((void)gravityTorques(model, data, Eigen::VectorXd::Zero(3)), std::invalid_argument);
  const RobotModel other(panda(), "panda_link0", "panda_link8");
  RobotData foreign = other.makeData();
  EXPECT_THROW((void)gravityTorques(model, foreign, Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

}  // namespace
