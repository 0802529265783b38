#pragma once
// Strict reading of YAML input (private to tandem_twin).
//
// Every read knows where its node came from: the file, the line
// (node.Mark().line + 1) and the dotted key path such as
// `objects[1].front`. Any mistake throws one InputError naming all three,
// with what was expected. Maps reject unknown and duplicate keys, numbers
// reject NaN and infinities, and angles take radians or "30deg".
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <tandem/twin/types.hpp>
#include <utility>
#include <vector>

namespace tandem::twin::yaml {

/// One YAML node and where it sits in its file.
class Value {
 public:
  Value(YAML::Node node, std::shared_ptr<const std::string> file, std::string path);

  [[nodiscard]] const YAML::Node& node() const { return node_; }
  [[nodiscard]] const std::string& file() const { return *file_; }
  /// The dotted key path, e.g. `objects[1].pose.rpy[2]`; empty for the root.
  [[nodiscard]] const std::string& path() const { return path_; }
  /// 1-based line of the node; 0 when yaml-cpp does not know it.
  [[nodiscard]] int line() const;

  /// Throws InputError(file, line, path, message).
  [[noreturn]] void fail(const std::string& message) const;

  [[nodiscard]] bool isNull() const { return node_.IsNull(); }
  [[nodiscard]] bool isMap() const { return node_.IsMap(); }
  [[nodiscard]] bool isSequence() const { return node_.IsSequence(); }
  [[nodiscard]] bool isQuotedString() const;

  /// A scalar, as written.
  [[nodiscard]] std::string asString() const;
  /// A scalar that is not empty.
  [[nodiscard]] std::string asName() const;
  /// A finite number (plain, unquoted scalar).
  [[nodiscard]] double asNumber() const;
  [[nodiscard]] std::uint64_t asUnsigned() const;
  /// true or false.
  [[nodiscard]] bool asBool() const;
  /// Whether asBool would read this node: an unquoted true or false.
  [[nodiscard]] bool isBool() const;
  /// rad: a number is radians; a string "30deg", "30 deg" (or "0.5rad") has a unit.
  [[nodiscard]] double asAngle() const;
  /// A list of exactly `n` numbers.
  [[nodiscard]] std::vector<double> asNumbers(std::size_t n) const;
  [[nodiscard]] Eigen::Vector3d asVector3() const;
  /// A unit vector: zero is rejected, and so is |norm - 1| > 1e-3; returned normalised.
  [[nodiscard]] Eigen::Vector3d asUnitVector() const;
  /// [r, g, b, a], each in [0, 1].
  [[nodiscard]] Rgba asRgba() const;
  /// {xyz: [x, y, z], rpy: [r, p, y]} or {xyz: [...], quat_wxyz: [w, x, y, z]};
  /// xyz in m defaults to 0, rotation to identity. rpy are angles, extrinsic
  /// roll about x, then pitch about y, then yaw about z (as in URDF).
  [[nodiscard]] Pose asPose() const;
  /// The elements of a list, each with path `path[i]`. A null value is an
  /// empty list only when `null_is_empty`.
  [[nodiscard]] std::vector<Value> asSequence(bool null_is_empty = false) const;

  /// The value of a map entry or list element, with its path.
  [[nodiscard]] Value child(const YAML::Node& node, const std::string& key) const;
  [[nodiscard]] Value element(const YAML::Node& node, std::size_t index) const;
  /// Another node of the same file, with an explicit path (e.g. a map key).
  [[nodiscard]] Value at(const YAML::Node& node, std::string path) const;

 private:
  [[nodiscard]] const std::string& scalar(std::string_view expected) const;

  YAML::Node node_;
  std::shared_ptr<const std::string> file_;
  std::string path_;
};

/// A map's entries, read in file order. Keys must be non-empty scalars and
/// appear once.
[[nodiscard]] std::vector<std::pair<std::string, Value>> mapEntries(const Value& map);

/// A map whose keys must come from a fixed set (checked on construction, so
/// a typo is reported before anything else in the map).
class MapReader {
 public:
  MapReader(const Value& map, std::initializer_list<std::string_view> allowed);

  [[nodiscard]] const Value& self() const { return map_; }
  [[nodiscard]] bool has(std::string_view key) const;
  /// Throws "missing required key" at the map's line when absent.
  [[nodiscard]] Value required(std::string_view key) const;
  [[nodiscard]] std::optional<Value> optional(std::string_view key) const;

 private:
  Value map_;
  std::vector<std::pair<std::string, Value>> entries_;
};

/// A number for a message: up to 6 significant digits, no trailing zeros.
[[nodiscard]] std::string formatNumber(double x);

/// Parses a YAML file; a missing file or malformed YAML throws InputError
/// with the line of the syntax error.
[[nodiscard]] Value loadFile(const std::string& path);

}  // namespace tandem::twin::yaml
