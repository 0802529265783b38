// The candidate-independent parts of the constraint-hierarchy search: task
// validation, the stage-report sums and the failure sentence.
#include <tandem/planner/search/hierarchy_stage.hpp>

#include <algorithm>
#include <set>
#include <sstream>
#include <stdexcept>

namespace tandem::planner::detail {

void validateTask(const std::vector<StageShape>& stages, const std::vector<std::string>& levels,
                  const std::vector<std::string>& relax_order, std::size_t max_feasible) {
  auto fail = [](const std::string& what) { throw std::invalid_argument("constraint hierarchy: " + what); };
  if (stages.empty()) fail("the task has no stages");
  if (levels.empty()) fail("the task has no levels (give at least one level label)");
  if (max_feasible == 0) fail("max_feasible must be at least 1");
  std::set<std::string> names;
  std::set<std::string> relaxable;
  for (std::size_t k = 0; k < stages.size(); ++k) {
    const StageShape& s = stages[k];
    if (s.name.empty()) fail("stage " + std::to_string(k + 1) + " has no name");
    if (!names.insert(s.name).second) fail("stage '" + s.name + "' is named twice");
    if (!s.has_function) {
      fail("stage '" + s.name + "' has no " + (s.kind == StageKind::generator ? "expand" : "check") + " function");
    }
    if (!s.relaxable.empty()) {
      if (s.kind == StageKind::generator) fail("stage '" + s.name + "' is a generator and cannot be relaxable");
      relaxable.insert(s.relaxable);
    }
  }
  std::set<std::string> listed;
  for (const std::string& c : relax_order) {
    if (!relaxable.count(c)) fail("relax_order names '" + c + "', which no filter declares relaxable");
    if (!listed.insert(c).second) fail("relax_order names '" + c + "' twice");
  }
}

void accumulate(StageReport& into, const StageReport& from) {
  into.in += from.in;
  into.out += from.out;
  into.ms += from.ms;
  for (const auto& [why, n] : from.rejections) into.reject(why, n);
}

LevelFailure explainEmptiedLevel(const std::vector<StageReport>& level_stages, const std::vector<StageWording>& wording,
                                 const std::string& level) {
  LevelFailure failure{level, "", false};
  std::size_t emptied = level_stages.size();
  for (std::size_t s = level_stages.size(); s-- > 0;) {
    if (level_stages[s].in > 0 && level_stages[s].out == 0) {
      emptied = s;
      break;
    }
  }
  if (emptied == level_stages.size()) return failure;
  const StageReport& stage = level_stages[emptied];
  std::string subject = wording[emptied].subject;
  for (std::size_t at = subject.find("{level}"); at != std::string::npos; at = subject.find("{level}", at)) {
    subject.replace(at, 7, level);
    at += level.size();
    failure.names_level = true;
  }
  // Most frequent first; equal counts in the reasons' alphabetical order.
  std::vector<std::pair<std::size_t, std::string>> top;
  for (const auto& [why, n] : stage.rejections) top.emplace_back(n, why);
  std::stable_sort(top.begin(), top.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  std::ostringstream out;
  out << "every " << subject;
  for (std::size_t k = 0; k < top.size() && k < 2; ++k) {
    out << (k ? " or " : " ") << top[k].second << " (" << top[k].first << " of " << stage.in << ")";
  }
  std::size_t others = 0;
  for (std::size_t k = 2; k < top.size(); ++k) others += top[k].first;
  if (others > 0) out << " or for other reasons (" << others << " of " << stage.in << ")";
  failure.clause = out.str();
  return failure;
}

namespace {

/// "arm", "arm and torso", "arm, torso and whole_body".
std::string listLevels(const std::vector<std::string>& levels) {
  std::string out;
  for (std::size_t k = 0; k < levels.size(); ++k) {
    if (k > 0) out += k + 1 == levels.size() ? " and " : ", ";
    out += levels[k];
  }
  return out;
}

}  // namespace

std::string joinFailure(const std::vector<LevelFailure>& levels, const std::vector<std::string>& relaxed) {
  // Each distinct clause once, in the order of its first level, with every level that failed that way.
  struct Cause {
    const LevelFailure* first;
    std::vector<std::string> levels;
  };
  std::vector<Cause> causes;
  for (const LevelFailure& f : levels) {
    if (f.clause.empty()) continue;
    const auto same = std::find_if(causes.begin(), causes.end(), [&](const Cause& c) {
      return c.first->clause == f.clause && c.first->names_level == f.names_level;
    });
    if (same == causes.end()) {
      causes.push_back({&f, {f.level}});
    } else {
      same->levels.push_back(f.level);
    }
  }
  const bool several_levels = levels.size() > 1;
  std::ostringstream out;
  for (std::size_t k = 0; k < causes.size(); ++k) {
    if (k > 0) out << "; ";
    if (several_levels && !causes[k].first->names_level) out << "at " << listLevels(causes[k].levels) << " effort: ";
    out << causes[k].first->clause;
  }
  if (causes.empty()) out << "no stage received a candidate";
  if (!relaxed.empty()) {
    out << " (relaxed: ";
    for (std::size_t k = 0; k < relaxed.size(); ++k) out << (k ? ", " : "") << relaxed[k];
    out << ")";
  }
  return out.str();
}

}  // namespace tandem::planner::detail
