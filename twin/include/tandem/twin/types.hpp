#pragma once
// Basic value types shared by every tandem module.
// Units are SI (m, rad, kg, N·m); world z is up.
#include <Eigen/Geometry>
#include <map>
#include <string>

namespace tandem::twin {

/// A rigid transform. Monogram notation in names: X_AB is frame B seen in frame A.
using Pose = Eigen::Isometry3d;

/// Joint positions by joint name, in rad (revolute) or m (prismatic).
using JointPositions = std::map<std::string, double>;

/// RGBA colour, each channel in [0, 1].
using Rgba = Eigen::Vector4f;

/// Builds a pose from a translation (m) and a unit quaternion.
inline Pose makePose(const Eigen::Vector3d& xyz, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  Pose X = Pose::Identity();
  X.linear() = q.normalized().toRotationMatrix();
  X.translation() = xyz;
  return X;
}

}  // namespace tandem::twin
