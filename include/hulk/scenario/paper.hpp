#pragma once
/// @file
/// The generator of the paper's experiments (paper, Sec. V; every number in
/// docs/scenario.md). `generate(options)` builds, from `options.seed` alone:
///
///  1. The fleet: `agents` split over `types` by `type_weights` (paper: A : B : C =
///     1 : 1.5 : 1.5, so 20 / 30 / 30 for N = 80) with the largest-remainder rule, ties to
///     the earlier type. Nothing is drawn.
///  2. The number of template instances of each mission, in mission order: each draws
///     uniformly in [min_instances, max_instances] when `tasks` is 0; otherwise every
///     mission starts at min_instances and `tasks` / 3 - missions * min_instances
///     increments go one by one to a mission drawn uniformly among those below
///     max_instances.
///  3. Per mission, per instance i (numbered 1, 2, ... over the whole scenario), three tasks
///     del_i (delivery), surv_i (surveillance), cap_i (capture), in that order. Per task:
///     the region's center, uniform in the map at least `margin` from the border (x, then
///     y, rounded to `resolution`); for a template with `unknown_probability`, whether it is
///     static_unknown; the number of subtasks, uniform in the template's range; per subtask
///     n_j (uniform in the template's range), the action (uniform over the template's),
///     and the location, uniform in the disc by rejection from its bounding square (x, y
///     rounded to `resolution`, drawn again until inside the disc).
///  4. The mission's formula: the conjunction of the instances'
///     `F(del_i & F surv_i) & (!cap_i U surv_i) & F cap_i` (docs/scenario.md: the paper's
///     template plus `F cap`), and, with probability `together_probability` (drawn after
///     the tasks, when the mission has two instances or more), one start-together pair
///     `F(del_a & surv_b)` over two distinct instances a, b of the mission (a drawn first,
///     then b among the others).
///  5. With `record_releases`, every mission's release is set to `release_times` of the
///     result (releases.hpp: its own stream of the seed), so the file shows them; otherwise
///     missions have none and whoever reads the scenario draws the same times.
///
/// Only integer and IEEE arithmetic on the raw output of `std::mt19937_64`: the same seed
/// gives the same scenario on every platform (release times, drawn with libm, are rounded
/// to `releases.resolution`).

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "hulk/core/error.hpp"
#include "hulk/scenario/random.hpp"
#include "hulk/scenario/releases.hpp"
#include "hulk/scenario/scenario.hpp"

namespace hulk::scenario {

/// How one of the three task kinds of the paper is drawn (docs/scenario.md, "Tasks").
struct task_template {
  std::string label{};   ///< e.g. "delivery"
  std::string prefix{};  ///< of the proposition: prefix_i
  task_kind kind = task_kind::static_known;
  /// Probability that a task of a static_known template is static_unknown instead.
  double unknown_probability = 0.0;
  std::size_t min_subtasks = 1;
  std::size_t max_subtasks = 1;
  std::size_t min_required = 1;  ///< n_j
  std::size_t max_required = 1;
  std::vector<std::string> actions{};  ///< a_j is one of these, uniformly
};

/// Delivery: 10..16 subtasks (paper: about 13), n_j 1..3, delivery or grasping (paper: two
/// kinds of subtask), static and known.
[[nodiscard]] inline task_template paper_delivery() {
  return {"delivery", "del", task_kind::static_known, 0.0, 10, 16, 1, 3, {"delivery", "grasping"}};
}
/// Surveillance: 12..18 subtasks (paper: about 15), n_j 1..2, perception, unknown with
/// probability 0.5 (paper).
[[nodiscard]] inline task_template paper_surveillance() {
  return {"surveillance", "surv", task_kind::static_known, 0.5, 12, 18, 1, 2, {"perception"}};
}
/// Capture: 14..20 moving targets (paper: about 17), n_j 2..3, delivery or grasping (paper).
[[nodiscard]] inline task_template paper_capture() {
  return {"capture", "cap", task_kind::dynamic_known, 0.0, 14, 20, 2, 3, {"delivery", "grasping"}};
}

/// The paper's agent types (counts are set by `generate`).
[[nodiscard]] inline std::vector<agent_type> paper_types() {
  return {{"A", {"perception", "delivery"}, 1.5, 0},
          {"B", {"perception", "grasping"}, 1.5, 0},
          {"C", {"delivery", "grasping"}, 1.5, 0}};
}

/// Knobs of `generate`; the defaults are the paper's experiment with N = 80 (paper and ours,
/// see docs/scenario.md), except `tasks` (0: instance counts drawn; the paper's 30 tasks
/// over 4 missions is `tasks = 30`).
struct generator_options {
  std::string name = "paper";
  std::uint64_t seed = 1;
  std::size_t agents = 80;  ///< N (paper: 80, 120, 150)
  std::vector<agent_type> types = paper_types();
  std::vector<double> type_weights = {1.0, 1.5, 1.5};  ///< paper
  std::size_t missions = 4;                            ///< paper
  /// Total tasks: a multiple of 3 (three per instance) in [3 missions min_instances,
  /// 3 missions max_instances]; 0: each mission draws its instance count.
  std::size_t tasks = 0;
  std::size_t min_instances = 2;  ///< template instances per mission (ours)
  std::size_t max_instances = 3;
  double together_probability = 0.5;  ///< of one start-together pair per mission (ours)
  task_template delivery = paper_delivery();
  task_template surveillance = paper_surveillance();
  task_template capture = paper_capture();
  double region_radius = 3.0;  ///< m (ours)
  double margin = 1.0;         ///< m between a region and the map border (ours)
  double resolution = 0.01;    ///< m: positions are rounded to it (ours); 0: not rounded
  bool record_releases = true;
  // Copied into the scenario as they are.
  std::vector<std::string> actions = paper_actions();
  std::vector<double> base_durations = paper_base_durations();
  double duration_floor = 0.5;
  std::vector<Eigen::Vector2d> bases = paper_bases();
  world_parameters world{};
  release_distribution releases{};
  method_parameters method{};
};

/// Agents per type: `agents` split by `weights` with the largest-remainder rule (ties to the
/// earlier type). Throws `hulk::invalid_argument` unless the weights are positive and finite.
[[nodiscard]] inline std::vector<std::size_t> split_fleet(std::size_t agents,
                                                          const std::vector<double>& weights) {
  double total = 0.0;
  for (double w : weights) {
    if (!(w > 0.0) || !std::isfinite(w))
      throw invalid_argument("split_fleet: type weights must be positive and finite");
    total += w;
  }
  std::vector<std::size_t> out(weights.size(), 0);
  std::vector<double> rest(weights.size(), 0.0);
  std::size_t given = 0;
  for (std::size_t k = 0; k < weights.size(); ++k) {
    const double quota = static_cast<double>(agents) * weights[k] / total;
    out[k] = static_cast<std::size_t>(std::floor(quota));
    rest[k] = quota - std::floor(quota);
    given += out[k];
  }
  for (; given < agents && !weights.empty(); ++given) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < weights.size(); ++k)
      if (rest[k] > rest[best]) best = k;
    ++out[best];
    rest[best] = -1.0;
  }
  return out;
}

namespace detail {

[[nodiscard]] inline std::string numbered(const std::string& prefix, std::size_t i) {
  std::string out = prefix;
  out.push_back('_');
  out.append(std::to_string(i));
  return out;
}

inline void check_template(const task_template& t, const char* which) {
  const auto bad = [&](const char* what) {
    std::string message = "generate: the ";
    message.append(which);
    message.append(" template ");
    message.append(what);
    throw invalid_argument(message);
  };
  if (t.min_subtasks < 1 || t.min_subtasks > t.max_subtasks)
    bad("needs 1 <= min_subtasks <= max_subtasks");
  if (t.min_required < 1 || t.min_required > t.max_required)
    bad("needs 1 <= min_required <= max_required");
  if (t.actions.empty()) bad("needs at least one action");
  if (!(t.unknown_probability >= 0.0 && t.unknown_probability <= 1.0))
    bad("needs unknown_probability in [0, 1]");
  if (t.unknown_probability > 0.0 && t.kind != task_kind::static_known)
    bad("may only turn static_known tasks into static_unknown ones");
}

inline void check_options(const generator_options& o) {
  if (o.agents < 1) throw invalid_argument("generate: agents must be >= 1");
  if (o.types.empty() || o.types.size() != o.type_weights.size())
    throw invalid_argument("generate: one weight per agent type is needed");
  if (o.missions < 1) throw invalid_argument("generate: missions must be >= 1");
  if (o.min_instances < 1 || o.min_instances > o.max_instances)
    throw invalid_argument("generate: needs 1 <= min_instances <= max_instances");
  if (o.tasks != 0) {
    if (o.tasks % 3 != 0)
      throw invalid_argument(
          "generate: tasks must be a multiple of 3 (three per template instance), not " +
          std::to_string(o.tasks));
    const std::size_t lo = 3 * o.missions * o.min_instances;
    const std::size_t hi = 3 * o.missions * o.max_instances;
    if (o.tasks < lo || o.tasks > hi)
      throw invalid_argument("generate: " + std::to_string(o.missions) + " missions of " +
                             std::to_string(o.min_instances) + " to " +
                             std::to_string(o.max_instances) + " instances hold " +
                             std::to_string(lo) + " to " + std::to_string(hi) + " tasks, not " +
                             std::to_string(o.tasks));
  }
  if (!(o.together_probability >= 0.0 && o.together_probability <= 1.0))
    throw invalid_argument("generate: together_probability must lie in [0, 1]");
  if (!(o.region_radius > 0.0) || !(o.margin >= 0.0) || !(o.resolution >= 0.0))
    throw invalid_argument("generate: region_radius must be > 0, margin and resolution >= 0");
  const double reach = 2.0 * (o.margin + o.region_radius);
  if (!(o.world.width >= reach && o.world.height >= reach))
    throw invalid_argument("generate: the map is too small for a region and its margin");
  check_template(o.delivery, "delivery");
  check_template(o.surveillance, "surveillance");
  check_template(o.capture, "capture");
}

/// Step 2 of the file comment.
[[nodiscard]] inline std::vector<std::size_t> draw_instances(const generator_options& o,
                                                             random_engine& rng) {
  std::vector<std::size_t> out(o.missions, o.min_instances);
  if (o.tasks == 0) {
    for (std::size_t& n : out) n = uniform_between(rng, o.min_instances, o.max_instances);
    return out;
  }
  const std::size_t extra = o.tasks / 3 - o.missions * o.min_instances;
  std::vector<std::size_t> open;
  for (std::size_t e = 0; e < extra; ++e) {
    open.clear();
    for (std::size_t m = 0; m < out.size(); ++m)
      if (out[m] < o.max_instances) open.push_back(m);
    ++out[open[uniform_index(rng, open.size())]];
  }
  return out;
}

/// Step 3 for one task.
[[nodiscard]] inline task draw_task(const generator_options& o, const task_template& t,
                                    std::size_t instance, random_engine& rng) {
  task out;
  out.name = numbered(t.prefix, instance);
  out.label = t.label;
  out.radius = o.region_radius;
  const double lo = o.margin + o.region_radius;
  const auto coordinate = [&](double extent) {
    const double x = round_to(uniform(rng, lo, extent - lo), o.resolution);
    return x < lo ? lo : (x > extent - lo ? extent - lo : x);
  };
  const double cx = coordinate(o.world.width);
  const double cy = coordinate(o.world.height);
  out.center = Eigen::Vector2d(cx, cy);
  out.kind = t.kind;
  if (t.unknown_probability > 0.0 && bernoulli(rng, t.unknown_probability))
    out.kind = task_kind::static_unknown;
  const std::size_t n = uniform_between(rng, t.min_subtasks, t.max_subtasks);
  out.subtasks.reserve(n);
  const double r = o.region_radius;
  for (std::size_t k = 0; k < n; ++k) {
    subtask j;
    j.required = uniform_between(rng, t.min_required, t.max_required);
    j.action = t.actions[uniform_index(rng, t.actions.size())];
    do {
      // Two statements: the order of evaluation of function arguments is unspecified (g++
      // and clang++ differ), and the draws must come in one order on every compiler.
      const double x = round_to(cx + uniform(rng, -r, r), o.resolution);
      const double y = round_to(cy + uniform(rng, -r, r), o.resolution);
      j.location = Eigen::Vector2d(x, y);
    } while ((j.location - out.center).norm() > r);
    out.subtasks.push_back(std::move(j));
  }
  return out;
}

}  // namespace detail

/// True when mission `m`, as written by `generate` with options `o`, carries a
/// start-together pair (step 4 of the file comment: `F(del_a & surv_b)`, the only conjunct
/// with a surveillance proposition right after `&`).
[[nodiscard]] inline bool has_together_pair(const mission& m, const generator_options& o = {}) {
  std::string pair_mark = " & ";
  pair_mark.append(o.surveillance.prefix);
  pair_mark.push_back('_');
  return m.formula.find(pair_mark) != std::string::npos;
}

/// The scenario of `o` (see the file comment). Throws `hulk::invalid_argument` for
/// inconsistent options.
[[nodiscard]] inline scenario generate(const generator_options& o) {
  detail::check_options(o);
  scenario s;
  s.name = o.name;
  s.seed = o.seed;
  s.actions = o.actions;
  s.base_durations = o.base_durations;
  s.duration_floor = o.duration_floor;
  s.bases = o.bases;
  s.world = o.world;
  s.releases = o.releases;
  s.method = o.method;
  const std::vector<std::size_t> per_type = split_fleet(o.agents, o.type_weights);
  for (std::size_t k = 0; k < o.types.size(); ++k) {
    if (per_type[k] == 0) continue;
    agent_type t = o.types[k];
    t.count = per_type[k];
    s.fleet.push_back(std::move(t));
  }

  random_engine rng(o.seed);
  const std::vector<std::size_t> instances = detail::draw_instances(o, rng);
  std::size_t next_instance = 1;
  for (std::size_t m = 0; m < o.missions; ++m) {
    mission ms;
    ms.name = detail::numbered("mission", m + 1);
    const std::size_t first = next_instance;
    for (std::size_t k = 0; k < instances[m]; ++k, ++next_instance) {
      const std::size_t i = next_instance;
      ms.tasks.push_back(detail::draw_task(o, o.delivery, i, rng));
      ms.tasks.push_back(detail::draw_task(o, o.surveillance, i, rng));
      ms.tasks.push_back(detail::draw_task(o, o.capture, i, rng));
      const std::string del = detail::numbered(o.delivery.prefix, i);
      const std::string surv = detail::numbered(o.surveillance.prefix, i);
      const std::string cap = detail::numbered(o.capture.prefix, i);
      if (k > 0) ms.formula.append(" & ");
      ms.formula.append("F(" + del + " & F " + surv + ") & (!" + cap + " U " + surv + ") & F " +
                        cap);
    }
    if (instances[m] >= 2 && bernoulli(rng, o.together_probability)) {
      const std::size_t a = uniform_index(rng, instances[m]);
      std::size_t b = uniform_index(rng, instances[m] - 1);
      if (b >= a) ++b;
      ms.formula.append(" & F(" + detail::numbered(o.delivery.prefix, first + a) + " & " +
                        detail::numbered(o.surveillance.prefix, first + b) + ")");
    }
    s.missions.push_back(std::move(ms));
  }
  if (o.record_releases) {
    const std::vector<double> times = release_times(s);
    for (std::size_t m = 0; m < s.missions.size(); ++m) s.missions[m].release = times[m];
  }
  return s;
}

}  // namespace hulk::scenario
