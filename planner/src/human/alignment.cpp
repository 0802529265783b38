// Alignment angles from a human's eye; see alignment.hpp for the reading of
// Pandey et al. (2012), §III-F.
#include <tandem/planner/human/alignment.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tandem::planner {

namespace {

Eigen::Vector3d unit(const Eigen::Vector3d& v, const char* what) {
  const double n = v.norm();
  if (!v.allFinite() || !(n > 1e-12)) {
    throw std::invalid_argument(std::string("alignment: the ") + what + " vector must be finite and non-zero");
  }
  return v / n;
}

// Angle between unit vectors, rad in [0, π]; atan2 keeps it accurate near 0.
double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

AlignmentAngles alignmentAngles(const Eigen::Vector3d& p_W, const Eigen::Vector3d& front_W,
                                const Eigen::Vector3d& top_W, const twin::Pose& X_W_eye) {
  const Eigen::Vector3d front = unit(front_W, "front");
  const Eigen::Vector3d top = unit(top_W, "top");
  if (!p_W.allFinite()) throw std::invalid_argument("alignment: the position must be finite");
  const Eigen::Vector3d to_eye = unit(X_W_eye.translation() - p_W, "object-to-eye");
  const Eigen::Vector3d eye_up = unit(X_W_eye.linear().col(2), "eye z");
  // The eye's up as seen at the object: perpendicular to the line of sight.
  Eigen::Vector3d seen_up = eye_up - eye_up.dot(to_eye) * to_eye;
  seen_up = seen_up.norm() > 1e-9 ? Eigen::Vector3d(seen_up.normalized()) : eye_up;
  return {angleBetween(front, to_eye), angleBetween(top, seen_up)};
}

AlignmentAngles objectAlignment(const twin::ObjectSpec& object, const twin::Pose& X_W_object,
                                const twin::Pose& X_W_eye) {
  return alignmentAngles(X_W_object.translation(), X_W_object.linear() * object.front, X_W_object.linear() * object.top,
                         X_W_eye);
}

AlignmentAngles wristAlignment(const twin::Pose& X_W_wrist, const twin::Pose& X_W_eye, const WristAxes& axes) {
  return alignmentAngles(X_W_wrist.translation(), X_W_wrist.linear() * axes.front, X_W_wrist.linear() * axes.top,
                         X_W_eye);
}

}  // namespace tandem::planner
