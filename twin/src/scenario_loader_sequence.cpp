// The sequence of a scenario file: its steps, their failure policies,
// parameters and pre-grasp insertion.
#include <cctype>
#include <cmath>
#include <set>
#include <string>
#include <tandem/twin/input_error.hpp>

#include "scenario_loader_parts.hpp"

namespace tandem::twin::scenario_loader {
namespace {

using yaml::formatNumber;
using yaml::MapReader;
using yaml::Value;

const std::set<std::string, std::less<>> kTasks = {"make_accessible", "show",           "give", "hide",
                                                   "place",           "pregrasp_rotate"};
// Tasks whose constraints are about one human.
const std::set<std::string, std::less<>> kTasksWithAgent = {"make_accessible", "show", "give", "hide"};

std::string joined(const std::set<std::string, std::less<>>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// A bare word such as `torso` or `whole_body`: a letter or '_', then letters,
// digits and '_'. Anything else that is not true or false is read as a number.
bool isWord(const std::string& s) {
  const auto letter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; };
  if (s.empty() || !letter(s.front())) return false;
  for (const char c : s) {
    if (!letter(c) && !std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  return true;
}

// One entry of `params`, kept as written: which names take a number, true or
// false, or a word is up to the task that reads them (behaviors/task_config).
StepParam stepParam(const Value& v) {
  if (!v.node().IsScalar()) {
    v.fail(std::string("expected a number, true or false, or a word, got ") + (v.isMap()        ? "a map"
                                                                               : v.isSequence() ? "a list"
                                                                                                : "nothing"));
  }
  const std::string text = v.asString();
  StepParam p;
  if (v.isBool()) {
    p = StepParam::boolean(v.asBool(), v.line());
  } else if (isWord(text)) {
    p = StepParam::word(text, v.line());
  } else {
    p = StepParam::number(v.asAngle(), v.line());
  }
  p.text = text;
  return p;
}

// pregrasp: {auto: BOOL, min_payload_margin_kg: KG} on a transport step.
PregraspInsertion pregraspInsertion(const Value& v, const std::string& task) {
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

// on_failure: abort | skip | {retry: N} | {fallback: [step, ...]}. Inside a
// fallback (`nested`), only abort (go on to the next fallback) and retry.
void failurePolicy(const Value& f, const Scene& scene, bool nested, StepSpec& s) {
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

}  // namespace

StepSpec step(const Value& v, const Scene& scene, bool nested) {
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
    for (const auto& [name, value] : yaml::mapEntries(*p)) { s.params[name] = stepParam(value); }
  }
  if (auto p = map.optional("pregrasp")) s.pregrasp = pregraspInsertion(*p, s.task);
  return s;
}

}  // namespace tandem::twin::scenario_loader
