#include "twin_state.hpp"

#include <tandem/twin/input_error.hpp>

#include <nlohmann/json.hpp>

#include <unistd.h>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>

namespace tandem::cli {

namespace {

using nlohmann::json;

constexpr const char* kFormat = "tandem.twin_state.v1";
/// A stored quaternion may be off unit length by rounding only.
constexpr double kUnitTolerance = 1e-6;

json poseJson(const twin::Pose& X) {
  const Eigen::Quaterniond q(X.linear());
  const Eigen::Vector3d p = X.translation();
  return {{"xyz", {p.x(), p.y(), p.z()}}, {"quat_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

/// Reads the JSON state files: every error names the file and the key.
class StateReader {
 public:
  explicit StateReader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    throw twin::InputError(path_, 0, key, why);
  }

  json parse() const {
    std::ifstream in(path_, std::ios::binary);
    if (!in) fail("--state", "cannot read the state file");
    try {
      return json::parse(in);
    } catch (const json::parse_error& e) { fail("--state", std::string("not a JSON state file: ") + e.what()); }
  }

  const json& member(const json& parent, const std::string& name, const std::string& key) const {
    const auto it = parent.find(name);
    if (it == parent.end()) fail(key, "missing");
    return *it;
  }

  double number(const json& v, const std::string& key) const {
    if (!v.is_number()) fail(key, "expected a number, got " + v.dump());
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(key, "expected a finite number");
    return x;
  }

  Eigen::VectorXd numbers(const json& v, std::size_t n, const std::string& key) const {
    if (!v.is_array() || v.size() != n)
      fail(key, "expected a list of " + std::to_string(n) + " numbers, got " + v.dump());
    Eigen::VectorXd out(static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < n; ++i) out[static_cast<Eigen::Index>(i)] = number(v[i], key);
    return out;
  }

  twin::Pose pose(const json& v, const std::string& key) const {
    if (!v.is_object()) fail(key, "expected {xyz: [X, Y, Z], quat_wxyz: [W, X, Y, Z]}");
    const Eigen::VectorXd p = numbers(member(v, "xyz", key + ".xyz"), 3, key + ".xyz");
    const Eigen::VectorXd w = numbers(member(v, "quat_wxyz", key + ".quat_wxyz"), 4, key + ".quat_wxyz");
    Eigen::Quaterniond q(w[0], w[1], w[2], w[3]);
    if (std::abs(q.norm() - 1.0) > kUnitTolerance) {
      fail(key + ".quat_wxyz", "expected a unit quaternion, its norm is " + std::to_string(q.norm()));
    }
    twin::Pose X = twin::Pose::Identity();
    X.linear() = q.normalized().toRotationMatrix();
    X.translation() = p.head<3>();
    return X;
  }

  /// `v` must be an object whose keys are exactly `expected`.
  void sameNames(const json& v, const std::set<std::string>& expected, const std::string& key, const char* what) const {
    if (!v.is_object()) fail(key, std::string("expected a map from ") + what + " names");
    for (const auto& [name, _] : v.items()) {
      if (!expected.count(name)) fail(key + "." + name, std::string("the scenario has no ") + what + " of that name");
    }
    for (const auto& name : expected) {
      if (!v.contains(name)) fail(key + "." + name, std::string("missing (the scenario's ") + what + ")");
    }
  }

 private:
  std::string path_;
};

}  // namespace

void writeTwinState(const std::string& path, const twin::Observation& state) {
  json objects = json::object();
  for (const auto& [name, X] : state.objects) objects[name] = poseJson(X);
  const json doc = {{"format", kFormat},
                    {"stamp", state.stamp},
                    {"joints", state.joints},
                    {"gripper_width", state.gripper_width},
                    {"held_object", state.held_object ? json(*state.held_object) : json(nullptr)},
                    {"objects", objects}};
  const std::string text = doc.dump(2) + "\n";

  const std::string temporary = path + ".tmp";
  auto fail = [&](const std::string& what) {
    return std::runtime_error("state file '" + path + "': " + what + ": " + std::strerror(errno));
  };
  std::FILE* f = std::fopen(temporary.c_str(), "wb");
  if (!f) throw fail("cannot create " + temporary);
  const bool written =
      std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0 && ::fsync(fileno(f)) == 0;
  if (std::fclose(f) != 0 || !written) throw fail("cannot write " + temporary);
  if (std::rename(temporary.c_str(), path.c_str()) != 0) throw fail("cannot rename " + temporary);
}

void applyTwinState(const std::string& path, twin::Scene& scene) {
  const StateReader r(path);
  const json doc = r.parse();
  if (!doc.is_object()) r.fail("--state", "expected a JSON object");
  const json& format = r.member(doc, "format", "format");
  if (format != kFormat) r.fail("format", std::string("expected \"") + kFormat + "\", got " + format.dump());

  const std::vector<std::string> active = scene.robot.description->activeJointNames();
  const std::set<std::string> joint_names(active.begin(), active.end());
  const json& joints = r.member(doc, "joints", "joints");
  r.sameNames(joints, joint_names, "joints", "robot joint");
  twin::JointPositions q;
  for (const auto& name : active) q[name] = r.number(joints.at(name), "joints." + name);

  const double width = r.number(r.member(doc, "gripper_width", "gripper_width"), "gripper_width");
  if (width < 0.0 || width > scene.robot.gripper.max_width) {
    r.fail("gripper_width",
           "expected 0.." + std::to_string(scene.robot.gripper.max_width) + " m, got " + std::to_string(width));
  }
  // As TwinDriver::gripper() sets them: each listed finger opens half the width.
  for (const auto& finger : scene.robot.gripper.finger_joints) q[finger] = 0.5 * width;

  std::set<std::string> object_names;
  for (const auto& o : scene.objects) object_names.insert(o.name);
  const json& objects = r.member(doc, "objects", "objects");
  r.sameNames(objects, object_names, "objects", "object");
  std::map<std::string, twin::Pose> poses;
  for (const auto& name : object_names) poses[name] = r.pose(objects.at(name), "objects." + name);

  // Only now, with everything checked, is the scene changed.
  scene.robot.initial_joints = q;
  for (auto& o : scene.objects) o.pose = poses.at(o.name);
}

}  // namespace tandem::cli
