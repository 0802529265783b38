#pragma once
// JSON forms of poses shared by the report and the journal (private to
// tandem_behaviors): a pose is {"xyz": [x, y, z], "quat_wxyz": [w, x, y, z]}.
#include <tandem/twin/types.hpp>

#include <nlohmann/json.hpp>

#include <map>
#include <string>

namespace tandem::behaviors::json_io {

inline nlohmann::json vec(const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); }

inline nlohmann::json pose(const twin::Pose& X) {
  const Eigen::Quaterniond q(X.linear());
  return {{"xyz", vec(X.translation())}, {"quat_wxyz", nlohmann::json::array({q.w(), q.x(), q.y(), q.z()})}};
}

inline nlohmann::json poses(const std::map<std::string, twin::Pose>& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [name, X] : m) j[name] = pose(X);
  return j;
}

/// Inverse of pose(); throws nlohmann::json::exception on a malformed value.
inline twin::Pose poseFrom(const nlohmann::json& j) {
  const auto& t = j.at("xyz");
  const auto& q = j.at("quat_wxyz");
  twin::Pose X = twin::Pose::Identity();
  X.translation() = Eigen::Vector3d(t.at(0).get<double>(), t.at(1).get<double>(), t.at(2).get<double>());
  X.linear() =
      Eigen::Quaterniond(q.at(0).get<double>(), q.at(1).get<double>(), q.at(2).get<double>(), q.at(3).get<double>())
          .normalized()
          .toRotationMatrix();
  return X;
}

}  // namespace tandem::behaviors::json_io
