#include <tandem/planner/pregrasp/pivot_path.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tandem::planner {

const char* toString(PoseTrackStatus status) {
  switch (status) {
    case PoseTrackStatus::success: return "success";
    case PoseTrackStatus::no_ik: return "no_ik";
    case PoseTrackStatus::joint_jump: return "joint_jump";
    case PoseTrackStatus::deviation: return "deviation";
    case PoseTrackStatus::collision: return "collision";
  }
  return "?";
}

twin::Pose rotatedAboutPivot(const twin::Pose& X_base_object, const Eigen::Vector3d& pivot_base, double angle) {
  const Eigen::Isometry3d turn = Eigen::Translation3d(pivot_base) * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()) *
                                 Eigen::Translation3d(-pivot_base);
  return turn * X_base_object;
}

namespace {

twin::Pose midpoint(const twin::Pose& A, const twin::Pose& B) {
  twin::Pose X = twin::Pose::Identity();
  X.translation() = 0.5 * (A.translation() + B.translation());
  X.linear() = Eigen::Quaterniond(A.linear()).slerp(0.5, Eigen::Quaterniond(B.linear())).toRotationMatrix();
  return X;
}

/// The in-limit solution at q7 nearest `near`, if any.
std::optional<Eigen::VectorXd> nearestAt(const PandaIk& ik, const twin::Pose& X, double q7,
                                         const Eigen::VectorXd& near) {
  PandaSolutions sols;
  const int n = ik.solve(X, q7, sols);
  std::optional<Eigen::VectorXd> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    const double d = (Eigen::VectorXd(sols.q[static_cast<std::size_t>(i)]) - near).norm();
    if (d < best_d) {
      best_d = d;
      best = Eigen::VectorXd(sols.q[static_cast<std::size_t>(i)]);
    }
  }
  return best;
}

}  // namespace

PoseTrackResult trackToolPoses(const PandaIk& ik, const std::vector<twin::Pose>& X_base_tool,
                               const std::vector<double>& q7, const Eigen::VectorXd& q_seed, const StateValidity& valid,
                               const PoseTrackOptions& o) {
  if (X_base_tool.empty() || X_base_tool.size() != q7.size()) {
    throw std::invalid_argument("trackToolPoses: expected as many q7 values as poses (at least one)");
  }
  if (q_seed.size() != 7) throw std::invalid_argument("trackToolPoses: q_seed must be dim 7");
  const KinematicChain& chain = ik.model().chain();
  PoseTrackResult r;
  Eigen::VectorXd prev = q_seed;
  for (std::size_t k = 0; k < X_base_tool.size(); ++k) {
    auto fail = [&](PoseTrackStatus status, const std::string& why) {
      r.status = status;
      r.reason = why + " at pose " + std::to_string(k + 1) + " of " + std::to_string(X_base_tool.size());
      return r;
    };
    std::optional<Eigen::VectorXd> q = nearestAt(ik, X_base_tool[k], q7[k], prev);
    // Off the schedule only when it has no solution or would jump: then the
    // solution nearest the previous posture over every q7 (branch continuity).
    if (!q || (k > 0 && (*q - prev).cwiseAbs().maxCoeff() > o.max_joint_step)) {
      const IkResult nearest = solveAnalyticNearest(ik, X_base_tool[k], prev, o.sweep);
      if (nearest.solved() && (!q || (nearest.q - prev).norm() < (*q - prev).norm())) q = nearest.q;
      if (!q) return fail(PoseTrackStatus::no_ik, "no IK");
    }
    if (k > 0) {
      if ((*q - prev).cwiseAbs().maxCoeff() > o.max_joint_step) {
        return fail(PoseTrackStatus::joint_jump,
                    "a joint jumped more than " + std::to_string(o.max_joint_step) + " rad");
      }
      const twin::Pose X_mid = chain.toolPose(0.5 * (*q + prev));
      const double dev = (X_mid.translation() - midpoint(X_base_tool[k - 1], X_base_tool[k]).translation()).norm();
      if (dev > o.max_deviation) {
        return fail(PoseTrackStatus::deviation,
                    "the tool left the path by " + std::to_string(dev) + " m between two poses");
      }
      if (!straightLineValid(valid, prev, *q, o.check_resolution)) return fail(PoseTrackStatus::collision, "collision");
    } else if (!valid(*q)) {
      return fail(PoseTrackStatus::collision, "collision");
    }
    r.waypoints.push_back(*q);
    prev = *q;
  }
  r.status = PoseTrackStatus::success;
  return r;
}

PoseTrackResult trackStraightLine(const PandaIk& ik, const twin::Pose& X_from, const twin::Pose& X_to,
                                  const Eigen::VectorXd& q_seed, const StateValidity& valid, double step,
                                  const PoseTrackOptions& options) {
  if (!(step > 0.0)) throw std::invalid_argument("trackStraightLine: step must be positive");
  const double distance = (X_to.translation() - X_from.translation()).norm();
  const double angle = Eigen::AngleAxisd(X_from.linear().transpose() * X_to.linear()).angle();
  constexpr double kRotationStep = 0.05;  // rad
  const int n =
      std::max({1, static_cast<int>(std::ceil(distance / step)), static_cast<int>(std::ceil(angle / kRotationStep))});
  std::vector<twin::Pose> poses;
  const Eigen::Quaterniond qa(X_from.linear()), qb(X_to.linear());
  for (int k = 0; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    twin::Pose X = twin::Pose::Identity();
    X.translation() = (1.0 - s) * X_from.translation() + s * X_to.translation();
    X.linear() = qa.slerp(s, qb).toRotationMatrix();
    poses.push_back(X);
  }
  return trackToolPoses(ik, poses, std::vector<double>(poses.size(), q_seed[6]), q_seed, valid, options);
}

namespace {
PivotPath planPivotPathAtStep(const PandaIk& ik, const twin::Pose& X_base_object0, const Eigen::Vector3d& pivot_base,
                              const twin::Pose& X_object_tool, double angle_from, double angle_to, double q7_from,
                              double q7_to, const Eigen::VectorXd& q_seed, const StateValidity& valid,
                              const PivotPathOptions& o);
}  // namespace

PivotPath planPivotPath(const PandaIk& ik, const twin::Pose& X_base_object0, const Eigen::Vector3d& pivot_base,
                        const twin::Pose& X_object_tool, double angle_from, double angle_to, double q7_from,
                        double q7_to, const Eigen::VectorXd& q_seed, const StateValidity& valid,
                        const PivotPathOptions& o) {
  if (!(o.angle_step > 0.0)) throw std::invalid_argument("planPivotPath: angle_step must be positive");
  // Where the arm moves fast (near a wrist singularity) the joint-space chord
  // between two IK points leaves the arc: plan again at half the angle step.
  constexpr int kMaxHalvings = 3;
  PivotPathOptions finer = o;
  PivotPath path;
  for (int h = 0; h <= kMaxHalvings; ++h, finer.angle_step *= 0.5) {
    path = planPivotPathAtStep(ik, X_base_object0, pivot_base, X_object_tool, angle_from, angle_to, q7_from, q7_to,
                               q_seed, valid, finer);
    if (path.track.status != PoseTrackStatus::deviation) break;
  }
  return path;
}

namespace {

PivotPath planPivotPathAtStep(const PandaIk& ik, const twin::Pose& X_base_object0, const Eigen::Vector3d& pivot_base,
                              const twin::Pose& X_object_tool, double angle_from, double angle_to, double q7_from,
                              double q7_to, const Eigen::VectorXd& q_seed, const StateValidity& valid,
                              const PivotPathOptions& o) {
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(angle_to - angle_from) / o.angle_step)));
  PivotPath path;
  std::vector<twin::Pose> poses;
  std::vector<double> q7;
  for (int k = 0; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    const double angle = angle_from + s * (angle_to - angle_from);
    path.angles.push_back(angle);
    poses.push_back(rotatedAboutPivot(X_base_object0, pivot_base, angle) * X_object_tool);
    q7.push_back(q7_from + s * (q7_to - q7_from));
  }
  path.track = trackToolPoses(ik, poses, q7, q_seed, valid, o.track);
  path.angles.resize(path.track.waypoints.size());
  return path;
}

}  // namespace

}  // namespace tandem::planner
