#include <tandem/planner/collision/never_colliding.hpp>

#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>

namespace tandem::planner {

const char* toString(DisabledReason reason) {
  switch (reason) {
    case DisabledReason::always: return "always";
    case DisabledReason::never: return "never";
  }
  return "?";
}

std::vector<std::pair<std::string, std::string>> NeverCollidingPairs::linkPairs() const {
  std::vector<std::pair<std::string, std::string>> out;
  out.reserve(disabled.size());
  for (const auto& p : disabled) out.emplace_back(p.link_a, p.link_b);
  return out;
}

NeverCollidingPairs computeNeverCollidingPairs(const twin::World& world, const NeverCollidingOptions& options) {
  if (options.samples < 1) throw std::invalid_argument("computeNeverCollidingPairs: samples must be at least 1");
  if (!(options.always_fraction > 0.0 && options.always_fraction <= 1.0)) {
    throw std::invalid_argument("computeNeverCollidingPairs: always_fraction must be in (0, 1]");
  }
  const twin::RobotDescription& robot = *world.scene().robot.description;
  twin::RobotCollisionQuerySpec spec;
  spec.joints = robot.activeJointNames();
  std::vector<double> lower, upper;
  for (const auto& name : spec.joints) {
    const twin::Joint& j = *robot.findJoint(name);
    const bool continuous = j.type == twin::JointType::continuous || !(j.limits.upper > j.limits.lower);
    lower.push_back(continuous ? -M_PI : j.limits.lower);
    upper.push_back(continuous ? M_PI : j.limits.upper);
  }
  const std::vector<std::string> links = twin::RobotCollisionQuery(world, spec).collisionLinks();
  // Counts per pair, keyed by URDF positions so the output order is stable.
  std::map<std::pair<std::size_t, std::size_t>, int> counts;
  auto position = [&](const std::string& link) {
    for (std::size_t i = 0; i < links.size(); ++i) {
      if (links[i] == link) return i;
    }
    throw std::logic_error("computeNeverCollidingPairs: unknown link " + link);
  };
  // The pairs World checks: those seen at all in a first pass with every
  // pair in contact would be the same list, so take it from the query's
  // rules by asking at a margin that makes every checked pair touch.
  {
    twin::RobotCollisionQuerySpec everything = spec;
    everything.margin = 1e3;  // m: every box overlaps, every pair "collides"
    twin::RobotCollisionQuery all(world, everything);
    for (const auto& [a, b] :
         all.allSelfContacts(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(spec.joints.size())))) {
      const std::size_t pa = position(a), pb = position(b);
      counts[{std::min(pa, pb), std::max(pa, pb)}] = 0;
    }
  }
  // A pair seen colliding, and free in more samples than "always" allows, is
  // decided (checked by planning): it stops being sampled, which halves the
  // cost and changes no classification. Decided pairs are dropped from the
  // query every kRecheck samples.
  constexpr int kRecheck = 250;
  const double max_free_for_always = (1.0 - options.always_fraction) * options.samples;
  std::map<std::pair<std::size_t, std::size_t>, int> free_count;
  std::set<std::pair<std::size_t, std::size_t>> decided;
  std::unique_ptr<twin::RobotCollisionQuery> sampler = std::make_unique<twin::RobotCollisionQuery>(world, spec);
  std::mt19937_64 rng(options.seed);
  Eigen::VectorXd q(static_cast<Eigen::Index>(spec.joints.size()));
  for (int s = 0; s < options.samples; ++s) {
    for (std::size_t i = 0; i < spec.joints.size(); ++i) {
      q[static_cast<Eigen::Index>(i)] = std::uniform_real_distribution<double>(lower[i], upper[i])(rng);
    }
    std::set<std::pair<std::size_t, std::size_t>> hit;
    for (const auto& [a, b] : sampler->allSelfContacts(q)) {
      const std::size_t pa = position(a), pb = position(b);
      hit.emplace(std::min(pa, pb), std::max(pa, pb));
    }
    for (auto& [key, n] : counts) {
      if (decided.count(key)) continue;
      if (hit.count(key)) {
        ++n;
      } else if (++free_count[key] > max_free_for_always && n > 0) {
        decided.insert(key);
      }
    }
    if ((s + 1) % kRecheck == 0 && !decided.empty()) {
      twin::RobotCollisionQuerySpec fewer = spec;
      for (const auto& [a, b] : decided) fewer.skipped_link_pairs.emplace_back(links[a], links[b]);
      sampler = std::make_unique<twin::RobotCollisionQuery>(world, fewer);
    }
  }
  NeverCollidingPairs out;
  out.samples = options.samples;
  const double always = options.always_fraction * options.samples;
  for (const auto& [key, n] : counts) {
    LinkPair p{links[key.first], links[key.second], DisabledReason::never, n};
    if (n > 0) out.seen_colliding.push_back(p);
    if (n == 0) {
      out.disabled.push_back(p);
    } else if (n >= always) {
      p.reason = DisabledReason::always;
      out.disabled.push_back(p);
    }
  }
  return out;
}

}  // namespace tandem::planner
