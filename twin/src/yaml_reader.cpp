#include "yaml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numbers>
#include <sstream>
#include <tandem/twin/input_error.hpp>

namespace tandem::twin::yaml {
namespace {

// A unit vector may be off by this much in norm (written with 3-4 digits).
constexpr double kUnitNormTolerance = 1e-3;
// Below this norm a direction or quaternion is taken as zero.
constexpr double kZeroNorm = 1e-9;

std::string joinPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

bool isOneOf(std::string_view s, std::initializer_list<std::string_view> options) {
  return std::find(options.begin(), options.end(), s) != options.end();
}

// The special floats of YAML 1.2, which from_chars does not know.
bool isYamlNan(std::string_view s) { return isOneOf(s, {".nan", ".NaN", ".NAN"}); }
bool isYamlInf(std::string_view s) {
  if (!s.empty() && (s.front() == '+' || s.front() == '-')) s.remove_prefix(1);
  return isOneOf(s, {".inf", ".Inf", ".INF"});
}

enum class NumberStatus { ok, not_a_number, nan, infinite };

// Parses all of `s` as a decimal number (a leading '+' allowed).
NumberStatus parseNumber(std::string_view s, double& out) {
  if (isYamlNan(s)) return NumberStatus::nan;
  if (isYamlInf(s)) return NumberStatus::infinite;
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return NumberStatus::not_a_number;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if (end != s.data() + s.size()) return NumberStatus::not_a_number;
  if (ec == std::errc::result_out_of_range) {
    // from_chars leaves `out` unset; strtod tells overflow ("1e999", an
    // infinity) from underflow (rounds towards zero).
    const double v = std::strtod(std::string(s).c_str(), nullptr);
    if (std::isinf(v)) return NumberStatus::infinite;
    out = v;
    return NumberStatus::ok;
  }
  if (ec != std::errc()) return NumberStatus::not_a_number;
  if (std::isnan(out)) return NumberStatus::nan;
  if (std::isinf(out)) return NumberStatus::infinite;
  return NumberStatus::ok;
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

// The YAML 1.2 core schema's booleans.
bool spellsTrue(std::string_view s) { return isOneOf(s, {"true", "True", "TRUE"}); }
bool spellsFalse(std::string_view s) { return isOneOf(s, {"false", "False", "FALSE"}); }

// Extrinsic roll (x), pitch (y), yaw (z), as URDF: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Quaterniond fromRpy(double roll, double pitch, double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
}

}  // namespace

Value::Value(YAML::Node node, std::shared_ptr<const std::string> file, std::string path)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)) {}

int Value::line() const {
  const int zero_based = node_.Mark().line;
  return zero_based < 0 ? 0 : zero_based + 1;
}

void Value::fail(const std::string& message) const { throw InputError(*file_, line(), path_, message); }

bool Value::isQuotedString() const {
  // yaml-cpp tags quoted (non-plain) scalars "!" and plain ones "?".
  return node_.IsScalar() && node_.Tag() == "!";
}

const std::string& Value::scalar(std::string_view expected) const {
  if (!node_.IsScalar()) {
    const char* got = node_.IsMap() ? "a map" : node_.IsSequence() ? "a list" : "nothing";
    fail("expected " + std::string(expected) + ", got " + got);
  }
  return node_.Scalar();
}

std::string Value::asString() const { return scalar("a string"); }

std::string Value::asName() const {
  std::string s = scalar("a name");
  if (trim(s).empty()) fail("expected a non-empty name");
  return s;
}

double Value::asNumber() const {
  const std::string& s = scalar("a number");
  if (isQuotedString()) fail("expected a number, got the string " + quoted(s));
  double value = 0.0;
  switch (parseNumber(s, value)) {
    case NumberStatus::ok: return value;
    case NumberStatus::nan: fail("expected a finite number, got NaN");
    case NumberStatus::infinite: fail("expected a finite number, got an infinite value");
    case NumberStatus::not_a_number: break;
  }
  fail("expected a number, got " + quoted(s));
}

std::uint64_t Value::asUnsigned() const {
  const std::string& s = scalar("an unsigned integer");
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (isQuotedString() || ec != std::errc() || end != s.data() + s.size()) {
    fail("expected an unsigned integer, got " + quoted(s));
  }
  return value;
}

bool Value::asBool() const {
  const std::string& s = scalar("true or false");
  if (isBool()) return spellsTrue(s);
  fail("expected true or false, got " + quoted(s));
}

bool Value::isBool() const {
  if (!node_.IsScalar() || isQuotedString()) return false;
  const std::string& s = node_.Scalar();
  return spellsTrue(s) || spellsFalse(s);
}

double Value::asAngle() const {
  const std::string& s = scalar("an angle");
  if (!isQuotedString()) {
    double value = 0.0;
    if (parseNumber(s, value) == NumberStatus::ok) return value;  // radians
  }
  std::string_view text = trim(s);
  double unit = 0.0;
  for (const auto& [suffix, factor] : {std::pair<std::string_view, double>{"deg", std::numbers::pi / 180.0},
                                       std::pair<std::string_view, double>{"rad", 1.0}}) {
    if (text.ends_with(suffix)) {
      text = trim(text.substr(0, text.size() - suffix.size()));
      unit = factor;
      break;
    }
  }
  double value = 0.0;
  const NumberStatus status = unit == 0.0 ? NumberStatus::not_a_number : parseNumber(text, value);
  if (status == NumberStatus::nan) fail("expected a finite angle, got NaN");
  if (status == NumberStatus::infinite) fail("expected a finite angle, got an infinite value");
  if (status != NumberStatus::ok) {
    fail("expected an angle: a number in rad or a string such as \"30deg\", got " + quoted(s));
  }
  return value * unit;
}

std::vector<double> Value::asNumbers(std::size_t n) const {
  const std::string expected = "a list of " + std::to_string(n) + " numbers";
  if (!node_.IsSequence()) {
    fail("expected " + expected + (node_.IsScalar() ? ", got " + quoted(node_.Scalar()) : ""));
  }
  if (node_.size() != n) fail("expected " + expected + ", got " + std::to_string(node_.size()));
  std::vector<double> values;
  for (std::size_t i = 0; i < n; ++i) values.push_back(element(node_[i], i).asNumber());
  return values;
}

Eigen::Vector3d Value::asVector3() const {
  const auto v = asNumbers(3);
  return {v[0], v[1], v[2]};
}

Eigen::Vector3d Value::asUnitVector() const {
  const Eigen::Vector3d v = asVector3();
  const double norm = v.norm();
  if (norm < kZeroNorm) fail("expected a non-zero unit vector");
  if (std::abs(norm - 1.0) > kUnitNormTolerance) { fail("expected a unit vector, got norm " + formatNumber(norm)); }
  return v / norm;
}

Rgba Value::asRgba() const {
  const auto c = asNumbers(4);
  for (std::size_t i = 0; i < 4; ++i) {
    if (c[i] < 0.0 || c[i] > 1.0) element(node_[i], i).fail("expected a colour channel in [0, 1]");
  }
  return Rgba(static_cast<float>(c[0]), static_cast<float>(c[1]), static_cast<float>(c[2]), static_cast<float>(c[3]));
}

Pose Value::asPose() const {
  const MapReader map(*this, {"xyz", "rpy", "quat_wxyz"});
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  if (auto v = map.optional("xyz")) xyz = v->asVector3();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  const auto rpy = map.optional("rpy");
  const auto quat = map.optional("quat_wxyz");
  if (rpy && quat) quat->fail("give either rpy or quat_wxyz, not both");
  if (rpy) {
    if (!rpy->isSequence() || rpy->node().size() != 3) { rpy->fail("expected a list of 3 angles [roll, pitch, yaw]"); }
    double a[3];
    for (std::size_t i = 0; i < 3; ++i) a[i] = rpy->element(rpy->node()[i], i).asAngle();
    q = fromRpy(a[0], a[1], a[2]);
  }
  if (quat) {
    const auto w = quat->asNumbers(4);
    const Eigen::Quaterniond raw(w[0], w[1], w[2], w[3]);
    if (raw.norm() < kZeroNorm) quat->fail("expected a non-zero quaternion [w, x, y, z]");
    q = raw.normalized();
  }
  return makePose(xyz, q);
}

std::vector<Value> Value::asSequence(bool null_is_empty) const {
  if (null_is_empty && node_.IsNull()) return {};
  if (!node_.IsSequence()) {
    fail(std::string("expected a list, got ") + (node_.IsMap()      ? "a map"
                                                 : node_.IsScalar() ? quoted(node_.Scalar())
                                                                    : "nothing"));
  }
  std::vector<Value> items;
  for (std::size_t i = 0; i < node_.size(); ++i) items.push_back(element(node_[i], i));
  return items;
}

Value Value::child(const YAML::Node& node, const std::string& key) const {
  return Value(node, file_, joinPath(path_, key));
}

Value Value::element(const YAML::Node& node, std::size_t index) const {
  return Value(node, file_, path_ + "[" + std::to_string(index) + "]");
}

Value Value::at(const YAML::Node& node, std::string path) const { return Value(node, file_, std::move(path)); }

std::vector<std::pair<std::string, Value>> mapEntries(const Value& map) {
  if (!map.isMap()) {
    const YAML::Node& n = map.node();
    map.fail(std::string("expected a map, got ") + (n.IsSequence() ? "a list"
                                                    : n.IsScalar() ? quoted(n.Scalar())
                                                                   : "nothing"));
  }
  std::vector<std::pair<std::string, Value>> entries;
  for (const auto& kv : map.node()) {
    if (!kv.first.IsScalar() || trim(kv.first.Scalar()).empty()) {
      map.at(kv.first, map.path()).fail("expected a non-empty name as key");
    }
    const std::string name = kv.first.Scalar();
    const Value value = map.child(kv.second, name);
    const bool seen = std::any_of(entries.begin(), entries.end(), [&](const auto& e) { return e.first == name; });
    // Reported at the second occurrence's line.
    if (seen) map.at(kv.first, value.path()).fail("duplicate key");
    entries.emplace_back(name, value);
  }
  return entries;
}

MapReader::MapReader(const Value& map, std::initializer_list<std::string_view> allowed)
    : map_(map), entries_(mapEntries(map)) {
  std::string expected;
  for (const auto& a : allowed) expected += (expected.empty() ? "" : ", ") + std::string(a);
  for (const auto& kv : map_.node()) {
    const std::string name = kv.first.Scalar();
    if (!isOneOf(name, allowed)) {
      // Reported at the key's own line, which is where the typo is.
      map_.at(kv.first, joinPath(map_.path(), name)).fail("unknown key; expected one of: " + expected);
    }
  }
}

bool MapReader::has(std::string_view key) const { return optional(key).has_value(); }

Value MapReader::required(std::string_view key) const {
  if (auto v = optional(key)) return *v;
  throw InputError(map_.file(), map_.line(), joinPath(map_.path(), std::string(key)), "missing required key");
}

std::optional<Value> MapReader::optional(std::string_view key) const {
  for (const auto& [name, value] : entries_) {
    if (name == key) return value;
  }
  return std::nullopt;
}

std::string formatNumber(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

Value loadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open the file");
  std::stringstream text;
  text << in.rdbuf();
  auto file = std::make_shared<const std::string>(path);
  try {
    return Value(YAML::Load(text.str()), file, "");
  } catch (const YAML::Exception& e) {
    const int line = e.mark.line < 0 ? 0 : e.mark.line + 1;
    throw InputError(path, line, "", "malformed YAML: " + e.msg);
  }
}

}  // namespace tandem::twin::yaml
