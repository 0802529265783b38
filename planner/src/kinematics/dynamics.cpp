#include <tandem/planner/kinematics/dynamics.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace tandem::planner {
namespace {

/// Static torques and their derivative in segment space (one entry per
/// moving chain joint, see RobotModel::segments()), for point masses: body s
/// carries `mass(s)` at `com.col(s)` (base frame). `f` is the holding force
/// per kg (−gravity). Needs data's axes and origins at the current q.
struct StaticTerms {
  Eigen::VectorXd tau;  ///< holding torque per segment
  Eigen::MatrixXd H;    ///< ∂tau/∂θ, θ the segment joint values (empty unless asked)
};

StaticTerms staticTerms(const RobotData& data, const RobotModel& model, const Eigen::VectorXd& mass,
                        const Eigen::Matrix3Xd& com, const Eigen::Vector3d& f, bool derivative) {
  const int n = model.segments();
  StaticTerms out;
  out.tau = Eigen::VectorXd::Zero(n);
  // Inward pass. M(s): mass outboard of joint s; r.col(s): its first mass
  // moment about joint s's origin, Σ m_k (c_k − p_s), so that the moment
  // about p_s of the outboard weights is r_s × f and the force is M_s·f.
  Eigen::VectorXd M(n);
  Eigen::Matrix3Xd r(3, n);
  double M_next = 0.0;
  Eigen::Vector3d r_next = Eigen::Vector3d::Zero();
  for (int s = n - 1; s >= 0; --s) {
    const Eigen::Vector3d p = data.origin.col(s);
    Eigen::Vector3d rs = mass(s) * (com.col(s) - p);
    if (s + 1 < n) rs += r_next + M_next * (data.origin.col(s + 1) - p);
    M(s) = mass(s) + M_next;
    r.col(s) = rs;
    const Eigen::Vector3d z = data.axis.col(s);
    out.tau(s) = model.segmentPrismatic(s) ? M(s) * f.dot(z) : z.dot(rs.cross(f));
    M_next = M(s);
    r_next = rs;
  }
  if (!derivative) return out;
  // Moving joint j turns (or slides) everything outboard of it. For j at or
  // outboard of i only the mass moment of joint i changes; for j inboard of
  // i, joint i's axis and mass moment turn with it rigidly. With r_j, M_j as
  // above and f fixed: ∂(z_i×r_i)/∂θ_j = z_i×(z_j×r_j) (j ≥ i, revolute),
  // z_i×M_j z_j (j ≥ i, prismatic), z_j×(z_i×r_i) (j < i, revolute); a
  // prismatic joint inboard of i only translates, which changes nothing.
  out.H = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d zi = data.axis.col(i);
    const bool pi = model.segmentPrismatic(i);
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector3d zj = data.axis.col(j);
      const bool pj = model.segmentPrismatic(j);
      double h = 0.0;
      if (j >= i) {
        if (!pi) h = pj ? M(j) * f.dot(zi.cross(zj)) : f.dot(zi.cross(zj.cross(r.col(j))));
      } else if (!pj) {
        h = pi ? M(i) * f.dot(zj.cross(zi)) : f.dot(zj.cross(zi.cross(r.col(i))));
      }
      out.H(i, j) = h;
    }
  }
  return out;
}

/// Segment space -> joint space (a mimic joint adds its multiplier times its
/// segment's entry to its leader's).
Eigen::VectorXd toJoints(const RobotModel& model, const Eigen::VectorXd& tau_s) {
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.dof());
  for (int s = 0; s < model.segments(); ++s) { tau(model.segmentJoint(s)) += model.segmentMultiplier(s) * tau_s(s); }
  return tau;
}

Eigen::MatrixXd toJoints(const RobotModel& model, const Eigen::MatrixXd& H_s) {
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(model.dof(), model.dof());
  for (int i = 0; i < model.segments(); ++i) {
    for (int j = 0; j < model.segments(); ++j) {
      H(model.segmentJoint(i), model.segmentJoint(j)) +=
          model.segmentMultiplier(i) * model.segmentMultiplier(j) * H_s(i, j);
    }
  }
  return H;
}

Eigen::VectorXd bodyMasses(const RobotModel& model) {
  Eigen::VectorXd m(model.segments());
  for (int s = 0; s < model.segments(); ++s) m(s) = model.body(s).mass;
  return m;
}

/// The payload as a 1 kg point on the last body, at the payload COM.
StaticTerms unitPayloadTerms(const RobotModel& model, const RobotData& data, const Eigen::Vector3d& com_in_tool,
                             const Eigen::Vector3d& f, bool derivative) {
  const int n = model.segments();
  Eigen::VectorXd m = Eigen::VectorXd::Zero(n);
  Eigen::Matrix3Xd c = Eigen::Matrix3Xd::Zero(3, n);
  if (n > 0) {
    m(n - 1) = 1.0;
    c.col(n - 1) = data.X_base_tool * com_in_tool;
  }
  return staticTerms(data, model, m, c, f, derivative);
}

struct MarginTerms {
  PayloadMargin margin;
  Eigen::MatrixXd dtau_g;  ///< dof × dof
  Eigen::MatrixXd dtau_u;
  int min_bound_joint{-1};  ///< the joint whose bound is margin.mass
};

MarginTerms marginTerms(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                        const PayloadMarginOptions& o, bool derivative) {
  if (!(o.min_loading >= 0.0)) {
    throw std::invalid_argument("payloadMargin: min_loading must be >= 0, got " + std::to_string(o.min_loading));
  }
  model.forwardKinematics(q, data, /*jacobian=*/false);
  const Eigen::Vector3d f = -o.gravity;
  const StaticTerms g = staticTerms(data, model, bodyMasses(model), data.com, f, derivative);
  const StaticTerms u = unitPayloadTerms(model, data, o.com_in_tool, f, derivative);
  MarginTerms out;
  PayloadMargin& m = out.margin;
  m.gravity_torque = toJoints(model, g.tau);
  m.unit_torque = toJoints(model, u.tau);
  if (derivative) {
    out.dtau_g = toJoints(model, g.H);
    out.dtau_u = toJoints(model, u.H);
  }
  const Eigen::VectorXd& limit = model.effortLimits();
  double worst_excess = 0.0;
  for (int i = 0; i < model.dof(); ++i) {
    if (!(limit(i) > 0.0)) continue;
    const double tg = m.gravity_torque(i);
    const double excess = std::abs(tg) - limit(i);
    if (excess > worst_excess) {
      worst_excess = excess;
      m.status = MarginStatus::overloaded;
      m.limiting_joint = i;
    }
  }
  const bool overloaded = m.status == MarginStatus::overloaded;
  for (int i = 0; i < model.dof(); ++i) {
    const double tu = m.unit_torque(i);
    if (!(limit(i) > 0.0) || std::abs(tu) <= o.min_loading) continue;
    // |τ_g + m·τ_u| reaches the limit on the side τ_u pushes towards.
    const double bound = (std::copysign(limit(i), tu) - m.gravity_torque(i)) / tu;
    if (bound < m.mass) {
      m.mass = bound;
      out.min_bound_joint = i;
      if (!overloaded) {
        m.status = MarginStatus::bounded;
        m.limiting_joint = i;
      }
    }
  }
  return out;
}

void checkJoint(const RobotModel& model, int joint, const char* what) {
  if (joint < 0 || joint >= model.dof()) {
    throw std::invalid_argument(std::string(what) + ": joint index " + std::to_string(joint) + " is out of range [0, " +
                                std::to_string(model.dof()) + ")");
  }
}

}  // namespace

const char* toString(MarginStatus status) {
  switch (status) {
    case MarginStatus::bounded: return "bounded";
    case MarginStatus::unbounded: return "unbounded";
    case MarginStatus::overloaded: return "overloaded";
  }
  return "unknown";
}

Eigen::VectorXd gravityTorques(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                               const Eigen::Vector3d& gravity) {
  model.forwardKinematics(q, data, /*jacobian=*/false);
  return toJoints(model, staticTerms(data, model, bodyMasses(model), data.com, -gravity, false).tau);
}

Eigen::MatrixXd gravityTorqueDerivative(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                                        const Eigen::Vector3d& gravity) {
  model.forwardKinematics(q, data, /*jacobian=*/false);
  return toJoints(model, staticTerms(data, model, bodyMasses(model), data.com, -gravity, true).H);
}

Eigen::VectorXd payloadTorques(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                               const Payload& payload, const Eigen::Vector3d& gravity) {
  model.forwardKinematics(q, data, /*jacobian=*/true);
  const Eigen::Vector3d f = -payload.mass * gravity;
  const Eigen::Vector3d c = data.X_base_tool * payload.com_in_tool;
  Eigen::Matrix<double, 6, 1> F;
  F << f, (c - data.X_base_tool.translation()).cross(f);
  return data.J.transpose() * F;
}

PayloadMargin payloadMargin(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                            const PayloadMarginOptions& options) {
  return marginTerms(model, data, q, options, false).margin;
}

PayloadMarginGradient payloadMarginGradient(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q,
                                            const PayloadMarginOptions& options) {
  MarginTerms t = marginTerms(model, data, q, options, true);
  PayloadMarginGradient out;
  out.gradient = Eigen::VectorXd::Zero(model.dof());
  const PayloadMargin& m = t.margin;
  // The joint whose bound is the minimum (when overloaded it may differ from
  // limiting_joint, which then names the overloaded joint).
  const int k = t.min_bound_joint;
  if (k >= 0) {
    // mass_k = (±limit − τ_g,k)/τ_u,k  =>  ∂mass_k = −(∂τ_g,k + mass_k·∂τ_u,k)/τ_u,k.
    out.gradient = -(t.dtau_g.row(k) + m.mass * t.dtau_u.row(k)).transpose() / m.unit_torque(k);
  }
  out.margin = std::move(t.margin);
  return out;
}

Eigen::VectorXd payloadMarginStep(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q, double step,
                                  const PayloadMarginOptions& options) {
  if (!(step >= 0.0)) {
    throw std::invalid_argument("payloadMarginStep: step must be >= 0, got " + std::to_string(step));
  }
  const PayloadMarginGradient g = payloadMarginGradient(model, data, q, options);
  return model.chain().clampToLimits(q + step * g.gradient);
}

JointTorqueCost singleJointTorqueCost(const RobotModel& model, RobotData& data, const Eigen::VectorXd& q, int joint,
                                      double payload_mass, const PayloadMarginOptions& options) {
  checkJoint(model, joint, "singleJointTorqueCost");
  if (!(payload_mass >= 0.0)) {
    throw std::invalid_argument("singleJointTorqueCost: payload_mass must be >= 0 kg, got " +
                                std::to_string(payload_mass));
  }
  const MarginTerms t = marginTerms(model, data, q, options, true);
  JointTorqueCost out;
  out.torque = t.margin.gravity_torque(joint) + payload_mass * t.margin.unit_torque(joint);
  out.cost = std::abs(out.torque);
  const double sign = out.torque > 0.0 ? 1.0 : (out.torque < 0.0 ? -1.0 : 0.0);
  out.gradient = sign * (t.dtau_g.row(joint) + payload_mass * t.dtau_u.row(joint)).transpose();
  return out;
}

}  // namespace tandem::planner
