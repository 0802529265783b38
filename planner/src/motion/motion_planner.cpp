// RRTConnect (OMPL) in joint space, then shortcutting.
//
// How a plan stays a function of its seed without OMPL's global seed:
// OMPL 1.5 seeds every ompl::RNG from one process-wide generator
// (RNG::setSeed), so two plans in one process, or on two threads, would
// draw different numbers. Nothing random here comes from ompl::RNG:
//  * RRTConnect draws its samples only through the state sampler the space
//    allocates; the space gets SeededSampler, a std::mt19937_64 seeded from
//    options.seed for this plan alone;
//  * the trees use NearestNeighborsLinear (exact, no random pivots; the
//    default GNAT picks random pivots);
//  * termination counts iterations (a PlannerTerminationCondition on a
//    counter), never the wall clock;
//  * shortcutting is ours, on its own seeded generator (OMPL's
//    PathSimplifier uses an ompl::RNG).
// Motion checks use ResolutionMotionValidator: straight lines checked at
// most options.resolution apart in every joint, the same rule as
// straightLineValid().
#include <tandem/planner/motion/motion_planner.hpp>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <random>

namespace tandem::planner {

namespace ob = ompl::base;
namespace og = ompl::geometric;

const char* toString(MotionPlanStatus status) {
  switch (status) {
    case MotionPlanStatus::success: return "success";
    case MotionPlanStatus::invalid_start: return "invalid_start";
    case MotionPlanStatus::invalid_goal: return "invalid_goal";
    case MotionPlanStatus::no_path: return "no_path";
    case MotionPlanStatus::invalid_input: return "invalid_input";
  }
  return "?";
}

namespace {

using RealState = ob::RealVectorStateSpace::StateType;

/// The validity callback with a call counter and a scratch vector (one plan,
/// one thread).
struct Validity {
  const StateValidity& valid;
  Eigen::Index n;
  mutable Eigen::VectorXd scratch;
  mutable std::size_t calls{0};

  bool operator()(const Eigen::VectorXd& q) const {
    ++calls;
    return valid(q);
  }
  bool state(const ob::State* s) const {
    const double* v = s->as<RealState>()->values;
    for (Eigen::Index i = 0; i < n; ++i) scratch[i] = v[i];
    return (*this)(scratch);
  }
};

/// Uniform samples from the plan's own generator.
class SeededSampler : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed) : ob::StateSampler(space), gen_(seed) {}

  void sampleUniform(ob::State* state) override {
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    double* v = state->as<RealState>()->values;
    for (std::size_t i = 0; i < b.low.size(); ++i) v[i] = uniform(b.low[i], b.high[i]);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    double* v = state->as<RealState>()->values;
    const double* c = near->as<RealState>()->values;
    for (std::size_t i = 0; i < b.low.size(); ++i) {
      v[i] = uniform(std::max(b.low[i], c[i] - distance), std::min(b.high[i], c[i] + distance));
    }
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    const auto& b = space_->as<ob::RealVectorStateSpace>()->getBounds();
    double* v = state->as<RealState>()->values;
    const double* c = mean->as<RealState>()->values;
    for (std::size_t i = 0; i < b.low.size(); ++i) {
      v[i] = std::clamp(std::normal_distribution<double>(c[i], stddev)(gen_), b.low[i], b.high[i]);
    }
  }

 private:
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, std::max(lo, hi))(gen_); }
  std::mt19937_64 gen_;
};

// The steps 1..steps of a line in an order that halves the gaps: the end,
// the middle, the quarters, ... (as OMPL's DiscreteMotionValidator). A
// collision in a long line is found after a few checks, not after every
// state before it; a valid line checks the same states either way.
std::vector<int> bisectionOrder(int steps) {
  std::vector<int> order{steps};
  order.reserve(static_cast<std::size_t>(steps));
  std::deque<std::pair<int, int>> gaps{{0, steps}};  // open intervals (lo, hi) of unchecked steps
  while (!gaps.empty()) {
    const auto [lo, hi] = gaps.front();
    gaps.pop_front();
    if (hi - lo < 2) continue;
    const int mid = lo + (hi - lo) / 2;
    order.push_back(mid);
    gaps.emplace_back(lo, mid);
    gaps.emplace_back(mid, hi);
  }
  return order;
}

/// Whether every state a + t (b − a), t = k / steps, k = 1..steps, is valid
/// (a is assumed valid), steps = ceil(max |b − a| / resolution), so states
/// are at most `resolution` apart in every joint. With `last`, the states run in
/// order from a and *last gets the t of the last valid one (the caller
/// needs the first invalid); without, they run in bisection order.
bool lineValid(const Validity& v, const Eigen::VectorXd& a, const Eigen::VectorXd& b, double resolution,
               double* last = nullptr) {
  const double span = (b - a).cwiseAbs().maxCoeff();
  const int steps = std::max(1, static_cast<int>(std::ceil(span / resolution)));
  if (!last) {
    for (const int k : bisectionOrder(steps)) {
      if (!v(a + (static_cast<double>(k) / steps) * (b - a))) return false;
    }
    return true;
  }
  for (int k = 1; k <= steps; ++k) {
    const double t = static_cast<double>(k) / steps;
    if (!v(a + t * (b - a))) {
      *last = static_cast<double>(k - 1) / steps;
      return false;
    }
  }
  *last = 1.0;
  return true;
}

class ResolutionMotionValidator : public ob::MotionValidator {
 public:
  ResolutionMotionValidator(const ob::SpaceInformationPtr& si, const Validity& v, double resolution)
      : ob::MotionValidator(si), v_(v), resolution_(resolution) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = lineValid(v_, vec(s1), vec(s2), resolution_);
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last) const override {
    double t = 1.0;
    const Eigen::VectorXd a = vec(s1), b = vec(s2);
    const bool ok = lineValid(v_, a, b, resolution_, &t);
    if (!ok) {
      last.second = t;
      if (last.first) {
        const Eigen::VectorXd q = a + t * (b - a);
        double* out = last.first->as<RealState>()->values;
        for (Eigen::Index i = 0; i < q.size(); ++i) out[i] = q[i];
      }
    }
    ok ? ++valid_ : ++invalid_;
    return ok;
  }

 private:
  Eigen::VectorXd vec(const ob::State* s) const {
    return Eigen::Map<const Eigen::VectorXd>(s->as<RealState>()->values, v_.n);
  }
  const Validity& v_;
  double resolution_;
};

std::string describe(const MotionPlanOptions& o, const Eigen::VectorXd& q) {
  if (!o.explain) return "";
  const std::string why = o.explain(q);
  return why.empty() ? "" : ": " + why;
}

double pathLength(const std::vector<Eigen::VectorXd>& p) {
  double L = 0.0;
  for (std::size_t k = 1; k < p.size(); ++k) L += (p[k] - p[k - 1]).norm();
  return L;
}

}  // namespace

std::size_t shortcutPath(const StateValidity& valid, std::vector<Eigen::VectorXd>& path, double resolution,
                         int attempts, std::uint64_t seed) {
  if (path.size() < 3) return 0;
  const Validity v{valid, path.front().size(), Eigen::VectorXd(path.front().size())};
  // Greedy vertex reduction: from each kept waypoint, jump to the farthest
  // later one that a valid straight line reaches.
  std::vector<Eigen::VectorXd> reduced{path.front()};
  std::size_t i = 0;
  while (i + 1 < path.size()) {
    std::size_t j = path.size() - 1;
    while (j > i + 1 && !lineValid(v, path[i], path[j], resolution)) --j;
    reduced.push_back(path[j]);
    i = j;
  }
  path = std::move(reduced);
  // Random shortcuts between points on two different segments.
  std::mt19937_64 gen(seed);
  for (int a = 0; a < attempts && path.size() >= 3; ++a) {
    const std::size_t segments = path.size() - 1;
    std::size_t s1 = std::uniform_int_distribution<std::size_t>(0, segments - 1)(gen);
    std::size_t s2 = std::uniform_int_distribution<std::size_t>(0, segments - 1)(gen);
    const double t1 = std::uniform_real_distribution<double>(0.0, 1.0)(gen);
    const double t2 = std::uniform_real_distribution<double>(0.0, 1.0)(gen);
    if (s1 == s2) continue;
    if (s1 > s2) std::swap(s1, s2);
    const Eigen::VectorXd p1 = path[s1] + t1 * (path[s1 + 1] - path[s1]);
    const Eigen::VectorXd p2 = path[s2] + t2 * (path[s2 + 1] - path[s2]);
    std::vector<Eigen::VectorXd> candidate(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(s1) + 1);
    candidate.push_back(p1);
    candidate.push_back(p2);
    candidate.insert(candidate.end(), path.begin() + static_cast<std::ptrdiff_t>(s2) + 1, path.end());
    if (pathLength(candidate) >= pathLength(path) - 1e-9) continue;
    if (!lineValid(v, p1, p2, resolution)) continue;
    // Drop the zero-length pieces where a shortcut point hit a waypoint.
    std::vector<Eigen::VectorXd> clean{candidate.front()};
    for (std::size_t k = 1; k < candidate.size(); ++k) {
      if ((candidate[k] - clean.back()).cwiseAbs().maxCoeff() > 1e-12) clean.push_back(candidate[k]);
    }
    path = std::move(clean);
  }
  return v.calls;
}

MotionPlanResult planMotion(const StateValidity& valid, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                            const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                            const MotionPlanOptions& options) {
  MotionPlanResult r;
  const Eigen::Index n = start.size();
  if (n == 0 || goal.size() != n || lower.size() != n || upper.size() != n || !lower.allFinite() ||
      !upper.allFinite() || !(options.resolution > 0.0) || !(options.range > 0.0) || options.max_iterations < 1) {
    r.status = MotionPlanStatus::invalid_input;
    r.reason =
        "planMotion: start, goal and limits must share one dimension, limits be finite, and resolution, "
        "range and max_iterations be positive";
    return r;
  }
  const Validity v{valid, n, Eigen::VectorXd(n)};
  auto inBox = [&](const Eigen::VectorXd& q) {
    return (q.array() >= lower.array() - 1e-9).all() && (q.array() <= upper.array() + 1e-9).all();
  };
  if (!inBox(start) || !v(start)) {
    r.status = MotionPlanStatus::invalid_start;
    r.reason = "the start is out of limits or in collision" + describe(options, start);
    r.states_checked = v.calls;
    return r;
  }
  if (!inBox(goal) || !v(goal)) {
    r.status = MotionPlanStatus::invalid_goal;
    r.reason = "the goal is out of limits or in collision" + describe(options, goal);
    r.states_checked = v.calls;
    return r;
  }
  if (lineValid(v, start, goal, options.resolution)) {
    r.status = MotionPlanStatus::success;
    r.path = {start, goal};
    r.raw_waypoints = 2;
    r.states_checked = v.calls;
    return r;
  }

  // OMPL prints an info line per plan otherwise; warnings and errors stay.
  // (OMPL's log level is process-wide; this only ever lowers the noise.)
  if (ompl::msg::getLogLevel() < ompl::msg::LOG_WARN) ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned int>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    bounds.setLow(static_cast<unsigned int>(i), lower[i]);
    bounds.setHigh(static_cast<unsigned int>(i), std::max(upper[i], lower[i]));
  }
  space->setBounds(bounds);
  const std::uint64_t seed = options.seed;
  space->setStateSamplerAllocator([seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&v](const ob::State* s) { return v.state(s); });
  si->setMotionValidator(std::make_shared<ResolutionMotionValidator>(si, v, options.resolution));
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> s0(space), s1(space);
  for (Eigen::Index i = 0; i < n; ++i) {
    s0[static_cast<unsigned int>(i)] = start[i];
    s1[static_cast<unsigned int>(i)] = goal[i];
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s0, s1);
  auto rrt = std::make_shared<og::RRTConnect>(si);
  rrt->setRange(options.range);
  rrt->setProblemDefinition(pdef);
  rrt->setNearestNeighbors<ompl::NearestNeighborsLinear>();

  int iterations = 0;
  const int max_iterations = options.max_iterations;
  const ob::PlannerTerminationCondition ptc([&iterations, max_iterations] { return ++iterations > max_iterations; });
  const ob::PlannerStatus status = rrt->solve(ptc);
  r.iterations = std::min(iterations, max_iterations);
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
    r.status = MotionPlanStatus::no_path;
    r.reason = "RRTConnect found no path in " + std::to_string(max_iterations) + " iterations (" +
               std::to_string(v.calls) + " states checked)";
    r.states_checked = v.calls;
    return r;
  }
  auto* geometric = pdef->getSolutionPath()->as<og::PathGeometric>();
  std::vector<Eigen::VectorXd> path;
  for (const ob::State* s : geometric->getStates()) {
    path.emplace_back(Eigen::Map<const Eigen::VectorXd>(s->as<RealState>()->values, n));
  }
  r.raw_waypoints = path.size();
  path.front() = start;  // exact ends, not round-tripped copies
  path.back() = goal;
  const std::size_t shortcut_calls =
      shortcutPath(valid, path, options.resolution, options.shortcut_attempts, seed ^ 0x5DEECE66DULL);
  r.states_checked = v.calls + shortcut_calls;
  r.path = std::move(path);
  r.status = MotionPlanStatus::success;
  return r;
}

}  // namespace tandem::planner
