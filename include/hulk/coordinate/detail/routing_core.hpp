#pragma once
/// @file
/// The collaborative routing problem of case 1 (paper, Sec. III-B) as dense arrays, and the
/// machinery the planners share: a serial schedule decoder, a local-search heuristic and a
/// combinatorial lower bound. Times are relative to the planning instant.
///
/// A job j needs a team of k_j >= n_j capable agents that start it together at T_j, no
/// earlier than the problem's not-before time, and stay for eta_j(k_j); each agent serves its
/// jobs one after the other, taking the travel times of its navigation model (precomputed
/// here per agent: from its start to every job, and between jobs); the objective is the
/// makespan max_j T_j + eta_j.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <span>
#include <utility>
#include <vector>

#include "hulk/core/units.hpp"

namespace hulk::coordinate::detail {

inline constexpr std::size_t no_index = std::numeric_limits<std::size_t>::max();

struct routing_job {
  std::size_t required = 1;            ///< n_j
  std::vector<std::size_t> capable{};  ///< Agents (instance indices, ascending) that can serve it
  std::vector<duration> eta{};         ///< eta[k - required] for team sizes k = required, ...
  std::size_t group = 0;               ///< Action class, for the workload bound
};

struct routing_instance {
  std::size_t num_agents = 0;
  std::size_t num_jobs = 0;
  std::vector<double> ready{};            ///< Per agent, when it is free (relative)
  std::vector<double> first_arrival{};    ///< agent x job: ready + T_nav from its start
  std::vector<double> legs{};             ///< Per travel class, job x job T_nav
  std::vector<std::size_t> leg_offset{};  ///< Per agent: its class's table in `legs`
  double not_before = 0.0;                ///< No job starts earlier (relative, >= 0)
  std::vector<routing_job> jobs{};

  [[nodiscard]] double arrival0(std::size_t i, std::size_t j) const noexcept {
    return first_arrival[i * num_jobs + j];
  }
  /// T_nav of agent i from job a to job b.
  [[nodiscard]] double leg(std::size_t i, std::size_t a, std::size_t b) const noexcept {
    return legs[leg_offset[i] + a * num_jobs + b];
  }
  [[nodiscard]] std::size_t max_team(std::size_t j) const noexcept {
    return jobs[j].required + jobs[j].eta.size() - 1;
  }
};

/// Builds the arrays. `Vec` is an Eigen vector type; `travel(i, from, to)` is the T_nav of
/// agent i (infinity where it cannot go). Agents with equal `travel_class` must have the same
/// travel function: they share one job x job table. `not_before` is relative and >= 0.
template <class Vec, class Travel>
[[nodiscard]] routing_instance make_routing_instance(std::span<const Vec> agent_start,
                                                     std::span<const double> ready,
                                                     std::span<const Vec> job_location,
                                                     std::vector<routing_job> jobs,
                                                     std::span<const std::size_t> travel_class,
                                                     Travel&& travel, double not_before = 0.0) {
  routing_instance in;
  const std::size_t N = agent_start.size(), J = jobs.size();
  in.num_agents = N;
  in.num_jobs = J;
  in.not_before = not_before;
  in.ready.assign(ready.begin(), ready.end());
  in.first_arrival.resize(N * J);
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < J; ++j)
      in.first_arrival[i * J + j] = ready[i] + travel(i, agent_start[i], job_location[j]);
  std::vector<std::size_t> class_offset;
  in.leg_offset.resize(N);
  for (std::size_t i = 0; i < N; ++i) {
    const std::size_t c = travel_class[i];
    if (c >= class_offset.size()) class_offset.resize(c + 1, no_index);
    if (class_offset[c] == no_index) {
      class_offset[c] = in.legs.size();
      in.legs.resize(in.legs.size() + J * J, 0.0);
      double* table = in.legs.data() + class_offset[c];
      for (std::size_t a = 0; a < J; ++a)
        for (std::size_t b = 0; b < J; ++b)
          if (a != b) table[a * J + b] = travel(i, job_location[a], job_location[b]);
    }
    in.leg_offset[i] = class_offset[c];
  }
  in.jobs = std::move(jobs);
  return in;
}

/// A decoded schedule: per job its start time and team (CSR), plus the genes that made it.
struct routing_schedule {
  std::vector<std::size_t> order{};  ///< Jobs in decoding order
  std::vector<std::size_t> extra{};  ///< Agents beyond n_j requested per job
  std::vector<double> start{};       ///< T_j
  std::vector<std::size_t> team_size{};
  std::vector<std::size_t> team{};  ///< Concatenated teams, `max_team(j)` slots per job
  std::vector<std::size_t> team_offset{};
  double makespan = infinity;
  double total = infinity;  ///< Sum of completion times (tie-breaker of the search)
};

/// Decoder states before each position of an order, so that a neighbour that agrees with
/// the order on its first positions is decoded from there on only.
struct prefix_cache {
  std::vector<double> avail{};     ///< (J + 1) x N
  std::vector<std::size_t> at{};   ///< (J + 1) x N
  std::vector<double> makespan{};  ///< J + 1
  std::vector<double> total{};     ///< J + 1
};

/// Serial schedule generation: jobs are taken in `order`; each gets the k_j capable agents
/// that can be there first (ties to the lower index), k_j = n_j + extra_j capped by the
/// capable agents, and starts when the last of them arrives, or at the not-before time. Every
/// schedule it returns is feasible (synchronous start, capability, durations, travel times of
/// the navigation model, not-before); any feasible
/// schedule sorted by start time is an order it can be given, though its team choice is
/// greedy.
class routing_decoder {
 public:
  explicit routing_decoder(const routing_instance& in)
      : in_(&in), avail_(in.num_agents), at_(in.num_agents) {
    buf_.reserve(in.num_agents);
  }

  /// Returns (makespan, total completion); fills `out` (starts and teams) when given.
  std::pair<double, double> evaluate(std::span<const std::size_t> order,
                                     std::span<const std::size_t> extra,
                                     routing_schedule* out = nullptr) {
    return run(order, extra, 0, nullptr, nullptr, out);
  }
  /// Decodes `order` and stores the state before each position in `cache`.
  std::pair<double, double> record(std::span<const std::size_t> order,
                                   std::span<const std::size_t> extra, prefix_cache& cache) {
    const std::size_t N = in_->num_agents, J = order.size();
    cache.avail.resize((J + 1) * N);
    cache.at.resize((J + 1) * N);
    cache.makespan.resize(J + 1);
    cache.total.resize(J + 1);
    return run(order, extra, 0, nullptr, &cache, nullptr);
  }
  /// Decodes `order` from position `from` on, starting from `cache`, which must have been
  /// recorded for an order and genes equal to these before `from`.
  std::pair<double, double> evaluate_from(std::span<const std::size_t> order,
                                          std::span<const std::size_t> extra, std::size_t from,
                                          const prefix_cache& cache) {
    return run(order, extra, from, &cache, nullptr, nullptr);
  }

  /// Earliest completion of job `j` from the current decoder state with team size n_j
  /// (used by the greedy construction); commits the job when `commit`.
  double try_job(std::size_t j, bool commit) {
    const routing_instance& in = *in_;
    const routing_job& job = in.jobs[j];
    if (job.capable.size() < job.required || job.eta.empty()) return infinity;
    buf_.clear();
    for (std::size_t i : job.capable) buf_.emplace_back(arrival(i, j), i);
    const std::size_t k = job.required;
    std::nth_element(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(k - 1), buf_.end());
    const double end = std::max(buf_[k - 1].first, in.not_before) + job.eta[0];
    if (commit)
      for (std::size_t m = 0; m < k; ++m) {
        avail_[buf_[m].second] = end;
        at_[buf_[m].second] = j;
      }
    return end;
  }
  void reset() {
    for (std::size_t i = 0; i < in_->num_agents; ++i) {
      avail_[i] = in_->ready[i];
      at_[i] = no_index;
    }
  }

 private:
  std::pair<double, double> run(std::span<const std::size_t> order,
                                std::span<const std::size_t> extra, std::size_t from,
                                const prefix_cache* start, prefix_cache* rec,
                                routing_schedule* out) {
    const routing_instance& in = *in_;
    const std::size_t N = in.num_agents;
    double makespan = 0.0, total = 0.0;
    if (start != nullptr) {
      std::copy_n(start->avail.begin() + static_cast<std::ptrdiff_t>(from * N), N, avail_.begin());
      std::copy_n(start->at.begin() + static_cast<std::ptrdiff_t>(from * N), N, at_.begin());
      makespan = start->makespan[from];
      total = start->total[from];
    } else {
      reset();
    }
    if (out != nullptr) prepare(*out);
    for (std::size_t pos = from; pos < order.size(); ++pos) {
      if (rec != nullptr) save(*rec, pos, makespan, total);
      const std::size_t j = order[pos];
      const routing_job& job = in.jobs[j];
      if (job.capable.size() < job.required || job.eta.empty()) return {infinity, infinity};
      buf_.clear();
      for (std::size_t i : job.capable) buf_.emplace_back(arrival(i, j), i);
      const std::size_t k = std::min({job.required + extra[j], job.capable.size(), in.max_team(j)});
      std::nth_element(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(k - 1), buf_.end());
      const double start_time = std::max(buf_[k - 1].first, in.not_before);
      const double end = start_time + job.eta[k - job.required];
      for (std::size_t m = 0; m < k; ++m) {
        const std::size_t i = buf_[m].second;
        avail_[i] = end;
        at_[i] = j;
      }
      if (out != nullptr) {
        out->start[j] = start_time;
        out->team_size[j] = k;
        std::size_t* slot = out->team.data() + out->team_offset[j];
        for (std::size_t m = 0; m < k; ++m) slot[m] = buf_[m].second;
        std::sort(slot, slot + k);
      }
      makespan = std::max(makespan, end);
      total += end;
    }
    if (rec != nullptr) save(*rec, order.size(), makespan, total);
    if (out != nullptr) {
      out->order.assign(order.begin(), order.end());
      out->extra.assign(extra.begin(), extra.end());
      out->makespan = makespan;
      out->total = total;
    }
    return {makespan, total};
  }
  void save(prefix_cache& c, std::size_t pos, double makespan, double total) const {
    const std::size_t N = in_->num_agents;
    std::copy(avail_.begin(), avail_.end(), c.avail.begin() + static_cast<std::ptrdiff_t>(pos * N));
    std::copy(at_.begin(), at_.end(), c.at.begin() + static_cast<std::ptrdiff_t>(pos * N));
    c.makespan[pos] = makespan;
    c.total[pos] = total;
  }
  [[nodiscard]] double arrival(std::size_t i, std::size_t j) const noexcept {
    const routing_instance& in = *in_;
    return at_[i] == no_index ? in.arrival0(i, j) : avail_[i] + in.leg(i, at_[i], j);
  }
  void prepare(routing_schedule& out) const {
    const routing_instance& in = *in_;
    out.start.assign(in.num_jobs, infinity);
    out.team_size.assign(in.num_jobs, 0);
    out.team_offset.resize(in.num_jobs + 1);
    out.team_offset[0] = 0;
    for (std::size_t j = 0; j < in.num_jobs; ++j)
      out.team_offset[j + 1] = out.team_offset[j] + in.max_team(j);
    out.team.assign(out.team_offset[in.num_jobs], no_index);
  }

  const routing_instance* in_;
  std::vector<double> avail_;
  std::vector<std::size_t> at_;
  std::vector<std::pair<double, std::size_t>> buf_;
};

struct heuristic_settings {
  std::size_t max_evaluations = 4000;
  std::size_t perturbation_moves = 3;
  std::uint64_t seed = 1;
  double tolerance = 1e-9;
};

struct heuristic_outcome {
  routing_schedule best{};
  std::size_t evaluations = 0;
};

/// Greedy construction, then first-improvement local search over the decoder's genes
/// (relocate a job in the order; one agent more or fewer for a job), iterated from seeded
/// random perturbations of the incumbent until the evaluation budget is spent (iterated
/// local search; a new local optimum replaces the incumbent unless its makespan is worse).
/// The descent compares schedules by makespan, then by total completion time.
[[nodiscard]] inline heuristic_outcome solve_heuristic(const routing_instance& in,
                                                       const heuristic_settings& set) {
  heuristic_outcome out;
  const std::size_t J = in.num_jobs;
  routing_decoder dec(in);
  std::vector<std::size_t> order, extra(J, 0);
  order.reserve(J);
  {
    std::vector<char> used(J, 0);
    dec.reset();
    for (std::size_t step = 0; step < J; ++step) {
      std::size_t pick = no_index;
      double best_end = infinity;
      for (std::size_t j = 0; j < J; ++j) {
        if (used[j]) continue;
        const double end = dec.try_job(j, false);
        if (pick == no_index || end < best_end - set.tolerance) {
          pick = j;
          best_end = end;
        }
      }
      used[pick] = 1;
      order.push_back(pick);
      (void)dec.try_job(pick, true);
    }
  }
  auto better = [&](std::pair<double, double> a, std::pair<double, double> b) {
    if (a.first < b.first - set.tolerance) return true;
    return a.first <= b.first + set.tolerance && a.second < b.second - set.tolerance;
  };
  std::size_t& evals = out.evaluations;
  auto cur = dec.evaluate(order, extra);
  ++evals;
  std::vector<std::size_t> trial;
  trial.reserve(J);

  // First-improvement descent from (order, extra); returns the value reached. Neighbours
  // are decoded from the first position where they differ from the current schedule.
  prefix_cache cache;
  std::vector<std::size_t> position(J);
  auto descend = [&](std::vector<std::size_t>& ord, std::vector<std::size_t>& ext,
                     std::pair<double, double> value) {
    auto refresh = [&] {
      (void)dec.record(ord, ext, cache);
      for (std::size_t m = 0; m < J; ++m) position[ord[m]] = m;
    };
    refresh();
    bool improved = true;
    while (improved && evals < set.max_evaluations) {
      improved = false;
      for (std::size_t j = 0; j < J && evals < set.max_evaluations; ++j) {
        const std::size_t cap = in.max_team(j) - in.jobs[j].required;
        for (int d : {+1, -1}) {
          if (d > 0 && ext[j] >= cap) continue;
          if (d < 0 && ext[j] == 0) continue;
          ext[j] = static_cast<std::size_t>(static_cast<long long>(ext[j]) + d);
          const auto v = dec.evaluate_from(ord, ext, position[j], cache);
          ++evals;
          if (better(v, value)) {
            value = v;
            improved = true;
            refresh();
            break;
          }
          ext[j] = static_cast<std::size_t>(static_cast<long long>(ext[j]) - d);
        }
      }
      for (std::size_t p = 0; p < J && evals < set.max_evaluations; ++p) {
        for (std::size_t q = 0; q < J && evals < set.max_evaluations; ++q) {
          if (q == p || q + 1 == p) continue;  // q = p - 1 is the same as moving that one
          trial = ord;
          const std::size_t job = trial[p];
          trial.erase(trial.begin() + static_cast<std::ptrdiff_t>(p));
          trial.insert(trial.begin() + static_cast<std::ptrdiff_t>(q), job);
          const auto v = dec.evaluate_from(trial, ext, std::min(p, q), cache);
          ++evals;
          if (better(v, value)) {
            value = v;
            ord.swap(trial);
            improved = true;
            refresh();
          }
        }
      }
    }
    return value;
  };

  cur = descend(order, extra, cur);
  std::vector<std::size_t> best_order = order, best_extra = extra;
  auto best = cur;
  std::mt19937_64 rng(set.seed);
  auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
  while (J >= 2 && evals < set.max_evaluations) {
    order = best_order;
    extra = best_extra;
    for (std::size_t m = 0; m < set.perturbation_moves; ++m) {
      const std::size_t p = pick(J), q = pick(J);
      const std::size_t job = order[p];
      order.erase(order.begin() + static_cast<std::ptrdiff_t>(p));
      order.insert(order.begin() + static_cast<std::ptrdiff_t>(q), job);
      const std::size_t j = pick(J);
      const std::size_t cap = in.max_team(j) - in.jobs[j].required;
      if (cap > 0) extra[j] = pick(cap + 1);
    }
    auto v = dec.evaluate(order, extra);
    ++evals;
    v = descend(order, extra, v);
    // Equal makespans are accepted too, so that the search drifts along plateaus.
    if (v.first <= best.first + set.tolerance) {
      best = v;
      best_order = order;
      best_extra = extra;
    }
  }
  (void)dec.evaluate(best_order, best_extra, &out.best);
  return out;
}

/// Lower bound on the makespan of any feasible schedule (t_nb the not-before time):
///  - per job: max(its n_j-th earliest capable arrival, t_nb) plus its shortest duration;
///  - per set G of action groups (at most 2^6 sets): the agents capable of some job of G
///    can work on G only after max(e_i, t_nb), e_i their earliest arrival at one of its jobs,
///    and each job costs at least min_k k eta_j(k) agent-seconds, so
///    C >= (W(G) + sum max(e_i, t_nb)) / |N(G)|.
[[nodiscard]] inline double routing_lower_bound(const routing_instance& in) {
  double lb = 0.0;
  std::vector<double> arr;
  std::size_t groups = 0;
  for (std::size_t j = 0; j < in.num_jobs; ++j) {
    const routing_job& job = in.jobs[j];
    if (job.capable.size() < job.required || job.eta.empty()) return infinity;
    arr.clear();
    for (std::size_t i : job.capable) arr.push_back(in.arrival0(i, j));
    std::nth_element(arr.begin(), arr.begin() + static_cast<std::ptrdiff_t>(job.required - 1),
                     arr.end());
    lb = std::max(lb, std::max(arr[job.required - 1], in.not_before) +
                          *std::min_element(job.eta.begin(), job.eta.end()));
    groups = std::max(groups, job.group + 1);
  }
  if (groups == 0 || groups > 6) return lb;
  std::vector<double> work(in.num_jobs);
  for (std::size_t j = 0; j < in.num_jobs; ++j) {
    const routing_job& job = in.jobs[j];
    double w = infinity;
    for (std::size_t m = 0; m < job.eta.size(); ++m)
      w = std::min(w, static_cast<double>(job.required + m) * job.eta[m]);
    work[j] = w;
  }
  std::vector<double> earliest(in.num_agents);
  for (std::uint32_t mask = 1; mask < (1u << groups); ++mask) {
    double w = 0.0;
    std::fill(earliest.begin(), earliest.end(), infinity);
    bool any = false;
    for (std::size_t j = 0; j < in.num_jobs; ++j) {
      if (((mask >> in.jobs[j].group) & 1u) == 0) continue;
      any = true;
      w += work[j];
      for (std::size_t i : in.jobs[j].capable)
        earliest[i] = std::min(earliest[i], in.arrival0(i, j));
    }
    if (!any) continue;
    double sum = 0.0;
    std::size_t count = 0;
    for (double e : earliest)
      if (e < infinity) {
        sum += std::max(e, in.not_before);
        ++count;
      }
    if (count > 0) lb = std::max(lb, (w + sum) / static_cast<double>(count));
  }
  return lb;
}

}  // namespace hulk::coordinate::detail
