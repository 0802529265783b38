#include <tandem/planner/kinematics/panda_ik.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tandem::planner {
namespace {

using twin::Pose;
constexpr double kPi = std::numbers::pi;
constexpr double kHalfPi = std::numbers::pi / 2.0;
/// Below this (m or unitless) a length or a trigonometric amplitude counts as
/// zero: the branch is singular and is skipped rather than divided by.
constexpr double kDegenerate = 1e-12;

Eigen::Matrix3d rotX(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rotZ(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

/// The expected α_{i-1} of joints 2..7, and which of a_{i-1}, d_i must be 0.
struct DhPattern {
  double alpha;
  bool a_zero;
  bool d_zero;
};
constexpr std::array<DhPattern, 6> kPattern{{{-kHalfPi, true, true},
                                             {kHalfPi, true, false},
                                             {kHalfPi, false, true},
                                             {-kHalfPi, false, false},
                                             {kHalfPi, true, true},
                                             {kHalfPi, false, true}}};

/// q wrapped by multiples of 2π into [lo, hi] when possible (tolerance tol).
bool wrapInto(double& q, double lo, double hi, double tol) {
  q = std::remainder(q, 2.0 * kPi);  // (−π, π]
  for (double c : {q, q + 2.0 * kPi, q - 2.0 * kPi}) {
    if (c >= lo - tol && c <= hi + tol) {
      q = std::clamp(c, lo, hi);
      return true;
    }
  }
  return false;
}

}  // namespace

PandaClassCheck detectPandaClass(const RobotModel& model, double tolerance) {
  const auto fail = [](std::string reason) { return PandaClassCheck{std::nullopt, std::move(reason)}; };
  if (model.dof() != 7 || model.segments() != 7) {
    return fail("the chain has " + std::to_string(model.dof()) + " joints (" + std::to_string(model.segments()) +
                " moving), a Panda-class chain has 7");
  }
  for (int s = 0; s < 7; ++s) {
    const std::string joint = "'" + model.jointNames()[s] + "'";
    if (model.segmentPrismatic(s)) return fail("joint " + joint + " is prismatic");
    if (model.segmentJoint(s) != s || model.segmentMultiplier(s) != 1.0) {
      return fail("joint " + joint + " mimics another joint");
    }
    if ((model.segmentAxis(s) - Eigen::Vector3d::UnitZ()).norm() > tolerance) {
      return fail("joint " + joint + " does not turn about +z of its frame (DH form)");
    }
  }
  PandaGeometry g;
  g.X_base_joint1 = model.segmentOrigin(0);
  std::array<double, 6> a{}, d{};
  for (int s = 1; s < 7; ++s) {
    const DhPattern& p = kPattern[s - 1];
    const Pose& X = model.segmentOrigin(s);
    const std::string joint = "'" + model.jointNames()[s] + "'";
    if ((X.linear() - rotX(p.alpha)).norm() > tolerance) {
      return fail("joint " + joint + "'s origin is not RotX(" + std::to_string(p.alpha) +
                  ") as in the Panda's DH table");
    }
    // Modified DH: translation = RotX(α)·(a, 0, d).
    const Eigen::Vector3d ad = rotX(p.alpha).transpose() * X.translation();
    if (std::abs(ad.y()) > tolerance || (p.a_zero && std::abs(ad.x()) > tolerance) ||
        (p.d_zero && std::abs(ad.z()) > tolerance)) {
      return fail("joint " + joint + "'s origin offset does not match the Panda's DH table");
    }
    a[s - 1] = ad.x();
    d[s - 1] = ad.z();
  }
  g.d3 = d[1];
  g.a3 = a[2];
  g.a4 = a[3];
  g.d5 = d[3];
  g.a6 = a[5];
  g.X_7_tool = model.lastBodyToTool();
  if (std::hypot(g.a4, g.d5) < kDegenerate || std::hypot(g.a3, g.d3) < kDegenerate) {
    return fail("the upper arm or forearm has zero length");
  }
  return PandaClassCheck{g, ""};
}

PandaIk::PandaIk(const RobotModel& model, PandaIkOptions options) : model_(model), options_(options) {
  if (!(options.position_tolerance >= 0.0) || !(options.orientation_tolerance >= 0.0) ||
      !(options.limit_tolerance >= 0.0)) {
    throw std::invalid_argument("PandaIk: the tolerances in PandaIkOptions must be >= 0");
  }
  PandaClassCheck panda = detectPandaClass(model);
  if (!panda.ok()) {
    throw std::invalid_argument("PandaIk: the chain '" + model.chain().baseLink() + "' -> '" + model.chain().tipLink() +
                                "' is not Panda-class: " + panda.why_not);
  }
  geometry_ = *panda.geometry;
  R_3_4pre_ = model.segmentOrigin(3).linear();
  t_3_4_ = model.segmentOrigin(3).translation();
  t_4_5_ = model.segmentOrigin(4).translation();
  z5_in_4pre_ = model.segmentOrigin(4).linear() * Eigen::Vector3d::UnitZ();
  X_6_7pre_ = model.segmentOrigin(6);
  X_7_tool_inv_ = geometry_.X_7_tool.inverse();
  X_joint1_base_ = geometry_.X_base_joint1.inverse();
}

int PandaIk::solve(const twin::Pose& X_base_tool, double q7, PandaSolutions& out) const {
  out.count = 0;
  const Eigen::VectorXd& lo = model_.lowerLimits();
  const Eigen::VectorXd& hi = model_.upperLimits();
  const double limit_tol = options_.limit_tolerance;
  if (!(q7 >= lo(6) - limit_tol && q7 <= hi(6) + limit_tol)) return 0;

  // Everything below is in the joint-1 frame "0": S (joints 1–3 meet there)
  // is its origin and joint 1 turns about its z.
  const Pose X_0_7 = X_joint1_base_ * X_base_tool * X_7_tool_inv_;
  Pose X_6_7 = X_6_7pre_;
  X_6_7.linear() = X_6_7pre_.linear() * rotZ(q7);
  const Pose X_0_6 = X_0_7 * X_6_7.inverse();
  const Eigen::Vector3d W = X_0_6.translation();  // wrist point: joints 5 and 6 meet there
  const Eigen::Vector3d z6 = X_0_6.linear().col(2);
  const double L = W.norm();
  if (L < kDegenerate) return 0;
  const Eigen::Vector3d u = W / L;

  // Joint 4 from |S–W|: in frame 3, W − S = k + R_3_4pre·Rz(q4)·t_4_5 with
  // k = (0, 0, d3) + t_3_4, so |W−S|² = |k|² + |t|² + 2 k'ᵀRz(q4)t, k' = R_3_4preᵀk.
  const Eigen::Vector3d k = Eigen::Vector3d(0.0, 0.0, geometry_.d3) + t_3_4_;
  const Eigen::Vector3d kp = R_3_4pre_.transpose() * k;
  const Eigen::Vector3d& t = t_4_5_;
  const double A = 2.0 * (kp.x() * t.x() + kp.y() * t.y());
  const double B = 2.0 * (kp.y() * t.x() - kp.x() * t.y());
  const double C = L * L - k.squaredNorm() - t.squaredNorm() - 2.0 * kp.z() * t.z();
  const double rho4 = std::hypot(A, B);
  if (rho4 < kDegenerate) return 0;
  const double ratio4 = C / rho4;
  if (std::abs(ratio4) > 1.0 + 1e-12) return 0;  // the wrist is out of reach
  const double base4 = std::atan2(B, A);
  const double off4 = std::acos(std::clamp(ratio4, -1.0, 1.0));

  const double pos_tol = options_.position_tolerance;
  const double rot_tol = options_.orientation_tolerance;
  Eigen::VectorXd q_check(7);
  for (int s4 = 0; s4 < 2; ++s4) {
    if (s4 == 1 && off4 < 1e-15) break;  // a double root
    double q4 = base4 + (s4 == 0 ? off4 : -off4);
    if (!wrapInto(q4, lo(3), hi(3), limit_tol)) continue;
    const Eigen::Matrix3d R_3_4 = R_3_4pre_ * rotZ(q4);
    const Eigen::Vector3d w3 = k + R_3_4 * t;  // W − S in frame 3
    const double w3n = w3.norm();
    if (w3n < kDegenerate) continue;
    // All R_03 taking w3 onto u: Rot(u, φ)·R0. Joint 5's axis is then
    // Rot(u, φ)·v and must be perpendicular to joint 6's axis z6.
    const Eigen::Matrix3d R0 = Eigen::Quaterniond::FromTwoVectors(w3 / w3n, u).toRotationMatrix();
    const Eigen::Vector3d v = R0 * (R_3_4 * z5_in_4pre_);
    const Eigen::Vector3d v_par = u.dot(v) * u;
    const double a = z6.dot(v - v_par);
    const double b = z6.dot(u.cross(v));
    const double c = z6.dot(v_par);
    const double rho = std::hypot(a, b);
    if (rho < kDegenerate) continue;  // elbow angle undetermined (singular)
    const double ratio = -c / rho;
    if (std::abs(ratio) > 1.0 + 1e-12) continue;
    const double base_phi = std::atan2(b, a);
    const double off_phi = std::acos(std::clamp(ratio, -1.0, 1.0));
    for (int sphi = 0; sphi < 2; ++sphi) {
      if (sphi == 1 && off_phi < 1e-15) break;
      const double phi = base_phi + (sphi == 0 ? off_phi : -off_phi);
      const Eigen::Matrix3d R_0_3 = Eigen::AngleAxisd(phi, u).toRotationMatrix() * R0;
      // Joints 5, 6: R_4_6 = RotX(−π/2)Rz(q5)RotX(π/2)Rz(q6) = Ry(q5)·Rz(q6).
      const Eigen::Matrix3d R_4_6 = R_3_4.transpose() * R_0_3.transpose() * X_0_6.linear();
      double q5 = std::atan2(R_4_6(0, 2), R_4_6(2, 2));
      double q6 = std::atan2(R_4_6(1, 0), R_4_6(1, 1));
      if (!wrapInto(q5, lo(4), hi(4), limit_tol) || !wrapInto(q6, lo(5), hi(5), limit_tol)) continue;
      // Joints 1–3: R_0_3 = Rz(q1)·RotX(−π/2)Rz(q2)RotX(π/2)·Rz(q3) = Rz(q1)Ry(q2)Rz(q3).
      const double s2 = std::hypot(R_0_3(0, 2), R_0_3(1, 2));
      for (int s2sign = 0; s2sign < 2; ++s2sign) {
        double q1, q2, q3;
        if (s2 < 1e-12) {  // q2 = 0: only q1 + q3 is determined; put it all on q3
          if (s2sign == 1) break;
          q1 = 0.0;
          q2 = 0.0;
          q3 = std::atan2(R_0_3(1, 0), R_0_3(0, 0));
        } else {
          const double sg = s2sign == 0 ? 1.0 : -1.0;
          q2 = std::atan2(sg * s2, R_0_3(2, 2));
          q1 = std::atan2(sg * R_0_3(1, 2), sg * R_0_3(0, 2));
          q3 = std::atan2(sg * R_0_3(2, 1), -sg * R_0_3(2, 0));
        }
        if (!wrapInto(q1, lo(0), hi(0), limit_tol) || !wrapInto(q2, lo(1), hi(1), limit_tol) ||
            !wrapInto(q3, lo(2), hi(2), limit_tol)) {
          continue;
        }
        q_check << q1, q2, q3, q4, q5, q6, std::clamp(q7, lo(6), hi(6));
        const Pose X = model_.chain().toolPose(q_check);
        const double dp = (X.translation() - X_base_tool.translation()).norm();
        const Eigen::Matrix3d dR = X.linear().transpose() * X_base_tool.linear();
        const double dr = std::acos(std::clamp(0.5 * (dR.trace() - 1.0), -1.0, 1.0));
        if (dp > pos_tol || dr > rot_tol || out.count >= 8) continue;
        out.q[out.count++] = q_check;
      }
    }
  }
  return out.count;
}

std::vector<Eigen::VectorXd> PandaIk::solve(const twin::Pose& X_base_tool, double q7) const {
  PandaSolutions s;
  solve(X_base_tool, q7, s);
  std::vector<Eigen::VectorXd> out;
  out.reserve(s.count);
  for (int i = 0; i < s.count; ++i) out.emplace_back(s.q[i]);
  return out;
}

}  // namespace tandem::planner
