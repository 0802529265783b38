#include <tandem/planner/motion/time_parametrization.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tandem::planner {

namespace {

// Franka Control Interface documentation, "Robot and interface
// specifications" (limits for Panda), rad/s², joints 1 … 7.
constexpr std::array<double, 7> kPandaAcceleration{15.0, 7.5, 10.0, 12.5, 15.0, 20.0, 20.0};
// Other arms: reach the velocity limit in this time.
constexpr double kDefaultRampTime = 0.5;  // s

const twin::Joint& joint(const twin::RobotDescription& robot, const std::string& name) {
  const twin::Joint* j = robot.findJoint(name);
  if (!j) throw std::invalid_argument("time parameterization: unknown joint '" + name + "'");
  return *j;
}

/// One segment's profile in its own parameter s ∈ [0, 1]: accelerate at a
/// for t_a, coast at v for t_c, decelerate for t_a.
struct Profile {
  double v{0.0}, a{0.0}, t_a{0.0}, t_c{0.0};
  [[nodiscard]] double duration() const { return 2.0 * t_a + t_c; }
  [[nodiscard]] double at(double t) const {
    if (t <= t_a) return 0.5 * a * t * t;
    if (t <= t_a + t_c) return 0.5 * a * t_a * t_a + v * (t - t_a);
    const double r = std::max(0.0, duration() - t);
    return 1.0 - 0.5 * a * r * r;
  }
};

Profile profileFor(const Eigen::VectorXd& delta, const Eigen::VectorXd& vmax, const Eigen::VectorXd& amax) {
  // q = q0 + s·delta: joint j runs at ṡ·|delta_j|, so ṡ ≤ v_j/|delta_j| and s̈ ≤ a_j/|delta_j|.
  double v = std::numeric_limits<double>::infinity();
  double a = std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < delta.size(); ++j) {
    const double d = std::abs(delta[j]);
    if (d <= 0.0) continue;
    v = std::min(v, vmax[j] / d);
    a = std::min(a, amax[j] / d);
  }
  Profile p;
  p.a = a;
  if (v * v / a >= 1.0) {  // never reaches v: triangle
    p.t_a = std::sqrt(1.0 / a);
    p.v = a * p.t_a;
    p.t_c = 0.0;
  } else {
    p.v = v;
    p.t_a = v / a;
    p.t_c = (1.0 - v * v / a) / v;
  }
  return p;
}

}  // namespace

Eigen::VectorXd defaultAccelerationLimits(const twin::RobotDescription& robot,
                                          const std::vector<std::string>& joint_names) {
  Eigen::VectorXd a(static_cast<Eigen::Index>(joint_names.size()));
  for (std::size_t i = 0; i < joint_names.size(); ++i) {
    const twin::Joint& j = joint(robot, joint_names[i]);
    double value = 0.0;
    for (std::size_t k = 0; k < kPandaAcceleration.size(); ++k) {
      if (j.name == "panda_joint" + std::to_string(k + 1)) value = kPandaAcceleration[k];
    }
    if (value == 0.0) value = (j.limits.velocity > 0.0 ? j.limits.velocity : 1.0) / kDefaultRampTime;
    a[static_cast<Eigen::Index>(i)] = value;
  }
  return a;
}

Eigen::VectorXd velocityLimits(const twin::RobotDescription& robot, const std::vector<std::string>& joint_names) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(joint_names.size()));
  for (std::size_t i = 0; i < joint_names.size(); ++i) {
    const twin::Joint& j = joint(robot, joint_names[i]);
    v[static_cast<Eigen::Index>(i)] = j.limits.velocity > 0.0 ? j.limits.velocity : 1.0;
  }
  return v;
}

twin::JointTrajectory timeParametrizeTrapezoidal(const std::vector<Eigen::VectorXd>& waypoints,
                                                 const std::vector<std::string>& joint_names,
                                                 const Eigen::VectorXd& velocity_limits,
                                                 const Eigen::VectorXd& acceleration_limits,
                                                 const TimeParametrizationOptions& options) {
  const auto n = static_cast<Eigen::Index>(joint_names.size());
  if (waypoints.empty()) throw std::invalid_argument("timeParametrizeTrapezoidal: the path has no waypoint");
  if (velocity_limits.size() != n || acceleration_limits.size() != n) {
    throw std::invalid_argument("timeParametrizeTrapezoidal: limits must have one value per joint");
  }
  if ((velocity_limits.array() <= 0.0).any() || (acceleration_limits.array() <= 0.0).any() ||
      !velocity_limits.allFinite() || !acceleration_limits.allFinite()) {
    throw std::invalid_argument("timeParametrizeTrapezoidal: velocity and acceleration limits must be positive");
  }
  if (!(options.velocity_scale > 0.0 && options.velocity_scale <= 1.0) ||
      !(options.acceleration_scale > 0.0 && options.acceleration_scale <= 1.0) || !(options.sample_period > 0.0)) {
    throw std::invalid_argument(
        "timeParametrizeTrapezoidal: velocity_scale and acceleration_scale must be in (0, 1], sample_period > 0");
  }
  for (const auto& w : waypoints) {
    if (w.size() != n) throw std::invalid_argument("timeParametrizeTrapezoidal: a waypoint has the wrong size");
  }
  const Eigen::VectorXd vmax = options.velocity_scale * velocity_limits;
  const Eigen::VectorXd amax = options.acceleration_scale * acceleration_limits;

  twin::JointTrajectory traj;
  traj.joint_names = joint_names;
  traj.positions.push_back(waypoints.front());
  traj.time_from_start.push_back(0.0);
  double t0 = 0.0;
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    const Eigen::VectorXd delta = waypoints[k] - traj.positions.back();
    if (delta.cwiseAbs().maxCoeff() <= 1e-12) continue;
    const Eigen::VectorXd start = traj.positions.back();
    const Profile p = profileFor(delta, vmax, amax);
    // Samples: each phase cut into equal steps no longer than sample_period.
    const std::array<std::pair<double, double>, 3> phases{
        {{0.0, p.t_a}, {p.t_a, p.t_a + p.t_c}, {p.t_a + p.t_c, p.duration()}}};
    for (std::size_t ph = 0; ph < phases.size(); ++ph) {
      const auto [from, to] = phases[ph];
      if (to - from <= 1e-12) continue;
      const int steps = std::max(1, static_cast<int>(std::ceil((to - from) / options.sample_period)));
      for (int i = 1; i <= steps; ++i) {
        const double t = from + (to - from) * i / steps;
        const bool last = ph + 1 == phases.size() && i == steps;
        traj.positions.push_back(last ? waypoints[k] : Eigen::VectorXd(start + p.at(t) * delta));
        traj.time_from_start.push_back(t0 + t);
      }
    }
    t0 += p.duration();
  }
  return traj;
}

}  // namespace tandem::planner
