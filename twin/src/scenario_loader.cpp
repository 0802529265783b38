// loadScenario: the scenario YAML (scenarios/README.md) into plain structs.
//
// Everything is read and checked into a local Scenario that is returned only
// when the whole file is valid; the first mistake throws one InputError with
// the file, the line and the key path.
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>
#include <tandem/twin/convex_hull.hpp>
#include <tandem/twin/input_error.hpp>
#include <tandem/twin/loaders.hpp>

#include "yaml_reader.hpp"

namespace tandem::twin {
namespace {

using yaml::formatNumber;
using yaml::MapReader;
using yaml::Value;

// Below this convex-hull volume (m^3, a 1 mm cube) a mesh is flat or a line.
constexpr double kMinObjectVolume = 1e-9;
// front·top may be off by this much (vectors written with 3-4 digits).
constexpr double kPerpendicularTolerance = 1e-3;
// Joint values may sit this far past a URDF limit (rad or m): rounding in
// a value written in degrees.
constexpr double kJointLimitSlack = 1e-9;
constexpr double kMinStature = 0.5;  // m
constexpr double kMaxStature = 2.5;  // m

const std::set<std::string, std::less<>> kTasks = {"make_accessible", "show",           "give", "hide",
                                                   "place",           "pregrasp_rotate"};
// Tasks whose constraints are about one human.
const std::set<std::string, std::less<>> kTasksWithAgent = {"make_accessible", "show", "give", "hide"};

double positive(const Value& v) {
  const double x = v.asNumber();
  if (x <= 0.0) v.fail("expected a number > 0");
  return x;
}

double nonNegative(const Value& v) {
  const double x = v.asNumber();
  if (x < 0.0) v.fail("expected a number >= 0");
  return x;
}

/// An angle tolerance in [0, π] (a bare number in rad, or "Ndeg").
double angleInRange(const Value& v) {
  const double x = v.asAngle();
  if (!(x >= 0.0 && x <= M_PI)) v.fail("expected an angle in [0, 180deg], got " + formatNumber(x) + " rad");
  return x;
}

Eigen::Vector3d positiveVector(const Value& v) {
  const Eigen::Vector3d x = v.asVector3();
  for (std::size_t i = 0; i < 3; ++i) {
    if (x[static_cast<int>(i)] <= 0.0) v.element(v.node()[i], i).fail("expected a number > 0");
  }
  return x;
}

std::string joined(const std::set<std::string, std::less<>>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// The volume centroid of a convex hull, by fanning each face into triangles.
Eigen::Vector3d hullCentroid(const ConvexHull& hull) {
  TriangleMesh mesh;
  mesh.vertices = hull.vertices;
  for (const auto& f : hull.faces) {
    for (std::size_t i = 1; i + 1 < f.vertices.size(); ++i) {
      mesh.triangles.emplace_back(f.vertices[0], f.vertices[i], f.vertices[i + 1]);
    }
  }
  return volumeProperties(mesh).centroid;
}

class ScenarioReader {
 public:
  ScenarioReader(std::string path, const AssetResolver& resolver)
      : path_(std::move(path)), dir_(std::filesystem::path(path_).parent_path().string()), resolver_(resolver) {}

  Scenario read() {
    const Value root = yaml::loadFile(path_);
    if (root.isNull()) throw InputError(path_, 0, "", "the scenario file is empty");
    const MapReader top(root, {"name", "seed", "robot", "humans", "supports", "objects", "sequence", "expectations"});
    Scenario s;
    s.source_path = path_;
    s.name = top.required("name").asName();
    if (auto v = top.optional("seed")) s.seed = v->asUnsigned();
    s.scene.robot = robot(top.required("robot"));
    if (auto v = top.optional("humans")) {
      for (const auto& h : v->asSequence(true)) s.scene.humans.push_back(human(h));
    }
    if (auto v = top.optional("supports")) {
      for (const auto& sp : v->asSequence(true)) s.scene.supports.push_back(support(sp));
    }
    if (auto v = top.optional("objects")) {
      for (const auto& o : v->asSequence(true)) s.scene.objects.push_back(object(o));
    }
    const Value seq = top.required("sequence");
    for (const auto& st : seq.asSequence()) s.sequence.push_back(step(st, s.scene));
    if (s.sequence.empty()) seq.fail("expected at least one step");
    if (auto v = top.optional("expectations")) s.expectations = expectations(*v, s.scene);
    return s;
  }

 private:
  // --- assets ----------------------------------------------------------------

  std::string resolveAsset(const Value& v, const char* what) const {
    const std::string uri = v.asName();
    if (auto found = resolver_.resolve(uri, dir_)) return *found;
    std::string searched = dir_.empty() ? std::string(".") : dir_;
    for (const auto& d : resolver_.searchDirs()) searched += ", " + d;
    v.fail(std::string("cannot find the ") + what + " \"" + uri + "\" (searched " + searched + "; add a directory to " +
           AssetResolver::kEnvVar + ")");
  }

  // Loads (once per path and scale) a mesh with `scale` applied to its vertices.
  MeshPtr mesh(const Value& v, const std::string& path, const Eigen::Vector3d& scale) {
    const auto key = std::make_pair(path, std::array<double, 3>{scale.x(), scale.y(), scale.z()});
    if (auto it = meshes_.find(key); it != meshes_.end()) return it->second;
    TriangleMesh m;
    try {
      m = loadMesh(path);
    } catch (const InputError& e) { v.fail(std::string("cannot load the mesh: ") + e.what()); }
    for (auto& p : m.vertices) p = p.cwiseProduct(scale);
    auto ptr = std::make_shared<const TriangleMesh>(std::move(m));
    meshes_.emplace(key, ptr);
    return ptr;
  }

  Eigen::Vector3d scale(const MapReader& map) const {
    if (auto v = map.optional("scale")) return positiveVector(*v);
    return Eigen::Vector3d::Ones();
  }

  // Scene names are unique across humans, supports and objects: a step names
  // a body without saying which kind.
  std::string uniqueName(const Value& v) {
    const std::string name = v.asName();
    if (name == "any") v.fail("\"any\" is reserved (on_support: any)");
    if (!names_.insert(name).second) v.fail("duplicate name \"" + name + "\"");
    return name;
  }

  // --- robot -----------------------------------------------------------------

  RobotSpec robot(const Value& v) const {
    const MapReader map(v, {"urdf", "base", "joints", "arm", "gripper"});
    RobotSpec r;
    const Value urdf = map.required("urdf");
    r.urdf_path = resolveAsset(urdf, "URDF");
    try {
      r.description = std::make_shared<const RobotDescription>(loadUrdf(r.urdf_path, resolver_));
    } catch (const InputError& e) { urdf.fail(std::string("cannot load the URDF: ") + e.what()); }
    const RobotDescription& d = *r.description;
    if (auto b = map.optional("base")) r.base_pose = b->asPose();
    if (auto j = map.optional("joints")) r.initial_joints = joints(*j, d);
    arm(map.required("arm"), d, r);
    if (auto g = map.optional("gripper")) r.gripper = gripper(*g, d);
    return r;
  }

  static JointPositions joints(const Value& v, const RobotDescription& d) {
    JointPositions q;
    for (const auto& [name, value] : yaml::mapEntries(v)) {
      const Joint* j = d.findJoint(name);
      if (j == nullptr) value.fail("no joint \"" + name + "\" in the URDF");
      if (!j->movable()) value.fail("joint \"" + name + "\" is not revolute, continuous or prismatic");
      if (j->mimic) value.fail("joint \"" + name + "\" mimics \"" + j->mimic->joint + "\"; set that joint");
      // Revolute values are angles (rad or "Ndeg"); prismatic ones are metres.
      const double x = j->type == JointType::prismatic ? value.asNumber() : value.asAngle();
      if (j->type != JointType::continuous &&
          (x < j->limits.lower - kJointLimitSlack || x > j->limits.upper + kJointLimitSlack)) {
        value.fail("value " + formatNumber(x) + " is outside the URDF limits [" + formatNumber(j->limits.lower) + ", " +
                   formatNumber(j->limits.upper) + "]");
      }
      q[name] = x;
    }
    return q;
  }

  static const Link& link(const Value& v, const RobotDescription& d) {
    const std::string name = v.asName();
    const Link* l = d.findLink(name);
    if (l == nullptr) v.fail("no link \"" + name + "\" in the URDF");
    return *l;
  }

  static bool isAncestorOrSelf(const RobotDescription& d, const std::string& ancestor, std::string link) {
    for (std::size_t depth = 0; depth <= d.joints.size(); ++depth) {
      if (link == ancestor) return true;
      const Joint* j = d.parentJoint(link);
      if (j == nullptr) return false;
      link = j->parent_link;
    }
    return false;  // a cycle; urdfdom rejects those, but never loop forever
  }

  static void arm(const Value& v, const RobotDescription& d, RobotSpec& r) {
    const MapReader map(v, {"base_link", "tip_link", "tool"});
    r.arm_base_link = link(map.required("base_link"), d).name;
    const Value tip = map.required("tip_link");
    r.arm_tip_link = link(tip, d).name;
    if (!isAncestorOrSelf(d, r.arm_base_link, r.arm_tip_link)) {
      tip.fail("link \"" + r.arm_tip_link + "\" is not below base_link \"" + r.arm_base_link + "\" in the URDF");
    }
    if (auto t = map.optional("tool")) r.tool_offset = t->asPose();
  }

  static GripperSpec gripper(const Value& v, const RobotDescription& d) {
    const MapReader map(v, {"finger_joints", "max_width", "finger_depth"});
    GripperSpec g;
    if (auto f = map.optional("finger_joints")) {
      for (const auto& item : f->asSequence()) {
        const std::string name = item.asName();
        const Joint* j = d.findJoint(name);
        if (j == nullptr) item.fail("no joint \"" + name + "\" in the URDF");
        if (j->type != JointType::prismatic) item.fail("finger joint \"" + name + "\" is not prismatic");
        g.finger_joints.push_back(name);
      }
    }
    if (auto w = map.optional("max_width")) g.max_width = positive(*w);
    if (auto f = map.optional("finger_depth")) g.finger_depth = positive(*f);
    return g;
  }

  // --- humans, supports, objects --------------------------------------------

  HumanSpec human(const Value& v) {
    const MapReader map(v, {"name", "pose", "posture", "stature", "eye_pitch", "color"});
    HumanSpec h;
    h.name = uniqueName(map.required("name"));
    if (auto p = map.optional("pose")) h.pose = p->asPose();
    if (auto p = map.optional("posture")) {
      const std::string s = p->asString();
      if (s == "sitting")
        h.posture = Posture::sitting;
      else if (s == "standing")
        h.posture = Posture::standing;
      else
        p->fail("expected sitting or standing, got \"" + s + "\"");
    }
    if (auto s = map.optional("stature")) {
      h.stature = s->asNumber();
      if (h.stature < kMinStature || h.stature > kMaxStature) s->fail("expected a stature in [0.5, 2.5] m");
    }
    if (auto e = map.optional("eye_pitch")) {
      h.eye_pitch = e->asAngle();
      if (std::abs(h.eye_pitch) > std::numbers::pi / 2 + 1e-12) e->fail("expected |eye_pitch| <= 90deg");
    }
    if (auto c = map.optional("color")) h.rgba = c->asRgba();
    return h;
  }

  SupportSpec support(const Value& v) {
    const MapReader map(v, {"name", "box", "mesh", "scale", "pose", "color"});
    SupportSpec s;
    s.name = uniqueName(map.required("name"));
    const auto box = map.optional("box");
    const auto mesh_key = map.optional("mesh");
    if (box && mesh_key) mesh_key->fail("give either box or mesh, not both");
    if (!box && !mesh_key) throw InputError(path_, v.line(), v.path() + ".box", "missing required key (box or mesh)");
    if (box) {
      if (map.has("scale")) map.optional("scale")->fail("scale applies to a mesh, not a box");
      s.geometry.shape.kind = Shape::Kind::box;
      s.geometry.shape.box_size = positiveVector(*box);
    } else {
      s.geometry.shape.kind = Shape::Kind::mesh;
      s.geometry.shape.mesh = mesh(*mesh_key, resolveAsset(*mesh_key, "mesh"), scale(map));
    }
    if (auto p = map.optional("pose")) s.pose = p->asPose();
    if (auto c = map.optional("color")) s.geometry.rgba = c->asRgba();
    return s;
  }

  ObjectSpec object(const Value& v) {
    const MapReader map(v, {"name", "mesh", "scale", "mass", "com", "front", "top", "pose", "color"});
    ObjectSpec o;
    o.name = uniqueName(map.required("name"));
    const Value mesh_key = map.required("mesh");
    o.mesh_path = resolveAsset(mesh_key, "mesh");
    o.mesh = mesh(mesh_key, o.mesh_path, scale(map));
    const ConvexHull hull = computeConvexHull(o.mesh->vertices);
    if (!(hull.volume >= kMinObjectVolume)) {
      mesh_key.fail("the mesh has no volume (convex hull volume " + formatNumber(hull.volume) +
                    " m^3); an object needs a solid mesh");
    }
    o.mass = positive(map.required("mass"));
    if (auto c = map.optional("com")) {
      o.com = c->asVector3();
    } else {
      // An open or badly wound mesh gives a non-positive volume: use its hull.
      const VolumeProperties props = volumeProperties(*o.mesh);
      o.com = props.volume > kMinObjectVolume ? props.centroid : hullCentroid(hull);
    }
    o.front = map.required("front").asUnitVector();
    const Value top = map.required("top");
    o.top = top.asUnitVector();
    const double dot = o.front.dot(o.top);
    if (std::abs(dot) > kPerpendicularTolerance) {
      top.fail("front and top must be perpendicular (front·top = " + formatNumber(dot) + ")");
    }
    if (auto p = map.optional("pose")) o.pose = p->asPose();
    if (auto c = map.optional("color")) o.rgba = c->asRgba();
    return o;
  }

  // --- sequence and expectations --------------------------------------------

  // Which kinds of scene body a reference may name.
  enum Kinds : unsigned { kObject = 1u, kSupport = 2u, kHuman = 4u };

  static std::string sceneName(const Value& v, const Scene& scene, unsigned kinds, const char* expected) {
    const std::string name = v.asName();
    const bool found = ((kinds & kObject) && scene.findObject(name)) ||
                       ((kinds & kSupport) && scene.findSupport(name)) || ((kinds & kHuman) && scene.findHuman(name));
    if (!found) v.fail("unknown " + std::string(expected) + " \"" + name + "\"");
    return name;
  }

  // on_failure: abort | skip | {retry: N} | {fallback: [step, ...]}. Inside a
  // fallback (`nested`), only abort (go on to the next fallback) and retry.
  static void failurePolicy(const Value& f, const Scene& scene, bool nested, StepSpec& s) {
    const char* expected = nested ? "expected abort or {retry: N} (inside a fallback)"
                                  : "expected abort, skip, {retry: N} or {fallback: [steps]}";
    if (!f.isMap()) {
      if (f.isSequence()) f.fail(std::string(expected) + ", got a list");
      const std::string p = f.asString();
      if (p == "abort") {
        s.on_failure = FailurePolicy::abort;
      } else if (p == "skip" && !nested) {
        s.on_failure = FailurePolicy::skip;
      } else {
        f.fail(std::string(expected) + ", got \"" + p + "\"");
      }
      return;
    }
    const MapReader map(f, {"retry", "fallback"});
    const auto retry = map.optional("retry");
    const auto fallback = map.optional("fallback");
    if (retry && fallback) fallback->fail("give either retry or fallback, not both");
    if (!retry && !fallback) f.fail(expected);
    if (retry) {
      const double n = retry->asNumber();
      if (!(n >= 1 && n <= kMaxRetries) || n != std::floor(n)) {
        retry->fail("expected a whole number of retries in [1, " + std::to_string(kMaxRetries) + "], got " +
                    formatNumber(n));
      }
      s.on_failure = FailurePolicy::retry;
      s.retries = static_cast<int>(n);
      return;
    }
    if (nested) fallback->fail("a fallback step cannot have fallbacks of its own; " + std::string(expected));
    for (const auto& item : fallback->asSequence()) s.fallback.push_back(step(item, scene, true));
    if (s.fallback.empty()) fallback->fail("expected at least one fallback step");
    s.on_failure = FailurePolicy::fallback;
  }

  static StepSpec step(const Value& v, const Scene& scene, bool nested = false) {
    const MapReader map(v, {"task", "object", "agent", "support", "on_failure", "params", "pregrasp"});
    StepSpec s;
    s.line = v.line();
    const Value task = map.required("task");
    s.task = task.asName();
    if (!kTasks.contains(s.task)) { task.fail("unknown task \"" + s.task + "\"; expected one of: " + joined(kTasks)); }
    s.object = sceneName(map.required("object"), scene, kObject, "object");
    const auto agent = map.optional("agent");
    if (kTasksWithAgent.contains(s.task) && !agent) {
      throw InputError(v.file(), v.line(), v.path() + ".agent",
                       "missing required key (task " + s.task + " is about a human)");
    }
    if (agent) s.agent = sceneName(*agent, scene, kHuman, "human");
    const auto support = map.optional("support");
    if (s.task == "place" && !support) {
      throw InputError(v.file(), v.line(), v.path() + ".support", "missing required key (task place needs a support)");
    }
    if (support && s.task != "place") support->fail("only the place task takes a support");
    if (support) {
      s.support = sceneName(*support, scene, kObject | kSupport, "support or object");
      if (s.support == s.object) support->fail("an object cannot be placed on itself");
    }
    if (auto f = map.optional("on_failure")) failurePolicy(*f, scene, nested, s);
    if (auto p = map.optional("params")) {
      for (const auto& [name, value] : yaml::mapEntries(*p)) {
        s.params[name] = StepParam{value.asAngle(), value.line()};
      }
    }
    if (auto p = map.optional("pregrasp")) s.pregrasp = pregraspInsertion(*p, s.task);
    return s;
  }

  // pregrasp: {auto: BOOL, min_payload_margin_kg: KG} on a transport step.
  static PregraspInsertion pregraspInsertion(const Value& v, const std::string& task) {
    if (task != "make_accessible") { v.fail("only a transport step (make_accessible) takes pregrasp, not " + task); }
    const MapReader map(v, {"auto", "min_payload_margin_kg"});
    PregraspInsertion p;
    p.line = v.line();
    if (auto a = map.optional("auto")) p.automatic = a->asBool();
    if (auto m = map.optional("min_payload_margin_kg")) {
      const double kg = m->asNumber();
      constexpr double kMaxMarginKg = 100.0;
      if (!(kg >= 0.0 && kg <= kMaxMarginKg)) {
        m->fail("expected a mass in [0, " + formatNumber(kMaxMarginKg) + "] kg, got " + formatNumber(kg));
      }
      p.min_payload_margin_kg = kg;
    }
    return p;
  }

  static Expectations expectations(const Value& v, const Scene& scene) {
    const MapReader map(v, {"success", "objects"});
    Expectations e;
    if (auto s = map.optional("success")) e.success = s->asBool();
    if (auto objs = map.optional("objects")) {
      for (const auto& item : objs->asSequence(true)) e.objects.push_back(objectExpectation(item, scene));
    }
    return e;
  }

  static ObjectExpectation objectExpectation(const Value& v, const Scene& scene) {
    const MapReader map(v, {"object",
                            "on_support",
                            "reachable_by",
                            "min_clearance",
                            "max_settle_motion",
                            "max_turn_error",
                            "max_pivot_motion",
                            "max_tilt",
                            "faces_eye",
                            "max_front_angle",
                            "max_top_angle",
                            "min_visible_fraction",
                            "hidden_from",
                            "max_visible_fraction",
                            "hidden_effort",
                            "max_top_tilt",
                            "min_top_tilt",
                            "held",
                            "min_grasp_offset",
                            "max_grasp_offset"});
    ObjectExpectation e;
    e.object = sceneName(map.required("object"), scene, kObject, "object");
    if (auto s = map.optional("on_support")) {
      e.on_support = s->asName() == "any" ? "any" : sceneName(*s, scene, kObject | kSupport, "support or object");
      if (e.on_support == e.object) s->fail("an object cannot rest on itself");
    }
    if (auto r = map.optional("reachable_by")) { e.reachable_by = sceneName(*r, scene, kHuman, "human"); }
    if (auto c = map.optional("min_clearance")) e.min_clearance = nonNegative(*c);
    if (auto m = map.optional("max_settle_motion")) e.max_settle_motion = nonNegative(*m);
    if (auto t = map.optional("max_turn_error")) e.max_turn_error = angleInRange(*t);
    if (auto m = map.optional("max_pivot_motion")) e.max_pivot_motion = nonNegative(*m);
    if (auto t = map.optional("max_tilt")) e.max_tilt = angleInRange(*t);
    eyeExpectations(map, scene, e);
    poseExpectations(map, e);
    return e;
  }

  // A key that only means something next to `owner` (e.g. max_front_angle
  // with faces_eye): present without it is a mistake.
  static std::optional<Value> refinement(const MapReader& map, const char* key, const char* owner) {
    auto v = map.optional(key);
    if (v && !map.has(owner)) v->fail(std::string("refines ") + owner + ", which this expectation does not give");
    return v;
  }

  // faces_eye and hidden_from, with their refinements.
  static void eyeExpectations(const MapReader& map, const Scene& scene, ObjectExpectation& e) {
    if (auto h = map.optional("faces_eye")) e.faces_eye = sceneName(*h, scene, kHuman, "human");
    if (auto a = refinement(map, "max_front_angle", "faces_eye")) e.max_front_angle = angleInRange(*a);
    if (auto a = refinement(map, "max_top_angle", "faces_eye")) e.max_top_angle = angleInRange(*a);
    if (auto f = refinement(map, "min_visible_fraction", "faces_eye")) e.min_visible_fraction = fraction(*f);
    if (auto h = map.optional("hidden_from")) e.hidden_from = sceneName(*h, scene, kHuman, "human");
    if (auto f = refinement(map, "max_visible_fraction", "hidden_from")) e.max_visible_fraction = fraction(*f);
    if (auto l = refinement(map, "hidden_effort", "hidden_from")) e.hidden_effort = seeEffort(*l);
    if (!e.faces_eye.empty() && e.faces_eye == e.hidden_from) {
      map.optional("hidden_from")->fail("an object cannot both face " + e.faces_eye + "'s eye and be hidden from it");
    }
  }

  // max/min_top_tilt, held, min/max_grasp_offset.
  static void poseExpectations(const MapReader& map, ObjectExpectation& e) {
    if (auto t = map.optional("max_top_tilt")) e.max_top_tilt = angleInRange(*t);
    if (auto t = map.optional("min_top_tilt")) {
      e.min_top_tilt = angleInRange(*t);
      if (e.max_top_tilt && *e.min_top_tilt > *e.max_top_tilt) {
        t->fail("min_top_tilt " + formatNumber(*e.min_top_tilt) + " rad exceeds max_top_tilt " +
                formatNumber(*e.max_top_tilt) + " rad");
      }
    }
    if (auto h = map.optional("held")) e.held = h->asBool();
    if (auto m = map.optional("max_grasp_offset")) e.max_grasp_offset = nonNegative(*m);
    if (auto m = map.optional("min_grasp_offset")) {
      e.min_grasp_offset = nonNegative(*m);
      if (e.max_grasp_offset && *e.min_grasp_offset > *e.max_grasp_offset) {
        m->fail("min_grasp_offset " + formatNumber(*e.min_grasp_offset) + " m exceeds max_grasp_offset " +
                formatNumber(*e.max_grasp_offset) + " m");
      }
    }
    if (e.held == false && (e.min_grasp_offset || e.max_grasp_offset)) {
      map.optional(e.min_grasp_offset ? "min_grasp_offset" : "max_grasp_offset")
          ->fail("a grasp offset is measured on a held object, but this expectation says held: false");
    }
  }

  static double fraction(const Value& v) {
    const double x = v.asNumber();
    if (!(x >= 0.0 && x <= 1.0)) v.fail("expected a fraction in [0, 1], got " + formatNumber(x));
    return x;
  }

  static SeeEffort seeEffort(const Value& v) {
    const std::string name = v.asString();
    if (name == "none") return SeeEffort::none;
    if (name == "head") return SeeEffort::head;
    if (name == "torso") return SeeEffort::torso;
    if (name == "whole_body") return SeeEffort::whole_body;
    v.fail("expected an effort to see: none, head, torso or whole_body, got \"" + name + "\"");
  }

  std::string path_;
  std::string dir_;
  const AssetResolver& resolver_;
  std::set<std::string> names_;
  std::map<std::pair<std::string, std::array<double, 3>>, MeshPtr> meshes_;
};

}  // namespace

Scenario loadScenario(const std::string& path, const AssetResolver& resolver) {
  return ScenarioReader(path, resolver).read();
}

}  // namespace tandem::twin
