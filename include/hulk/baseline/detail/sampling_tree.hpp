#pragma once
/// @file
/// The tree of the sampling baselines (baseline/sampling.hpp) and their seeded draws.
///
/// A node is a state of the product the sampler grows in: every usable agent's free time
/// and where it is then (its start position, or the region of the last task it was given
/// on the branch), and the tasks assigned on the branch with their estimated ends. Nodes
/// are stored flat (one row of agents and one row of tasks per node), so that a child is a
/// copy of its parent's rows plus the extension that made it. Nodes are kept live while
/// they may still be extended; a node found with nothing ready is retired, so that the
/// biased draw does not keep picking finished branches.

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

namespace hulk::baseline::detail {

/// The generator of the sampling baselines; the draws below use its raw output only, so a
/// seed gives the same tree with every standard library.
using sampling_engine = std::mt19937_64;

/// Uniform in [0, 1), 53 random bits.
[[nodiscard]] inline double draw_unit(sampling_engine& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

/// Uniform index below `n` (n > 0).
[[nodiscard]] inline std::size_t draw_index(sampling_engine& rng, std::size_t n) {
  const auto k = static_cast<std::size_t>(draw_unit(rng) * static_cast<double>(n));
  return k < n ? k : n - 1;
}

/// An index drawn with probability proportional to `weights` (non-negative, some > 0);
/// `weights.size()` when all are zero.
[[nodiscard]] inline std::size_t draw_weighted(sampling_engine& rng, std::span<const double> weights) {
  double total = 0.0;
  for (double w : weights) total += w;
  if (!(total > 0.0)) return weights.size();
  const double x = draw_unit(rng) * total;
  double acc = 0.0;
  std::size_t last = weights.size();
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] <= 0.0) continue;
    acc += weights[i];
    last = i;
    if (x < acc) return i;
  }
  return last;  // rounding: the last positive weight
}

/// One task placed by an extension: which task (row in the planner's task table), the
/// agents (rows in its agent table), and the estimated start and end.
struct placed_task {
  std::size_t task = 0;
  std::vector<std::size_t> members{};
  time_point start = 0.0;
  time_point end = 0.0;
};

/// The tree (see the file comment). `at` is -1 for an agent still at its start position,
/// else the task row of the region it is in.
class sampling_tree {
 public:
  static constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

  sampling_tree(std::size_t agents, std::size_t tasks) : agents_(agents), tasks_(tasks) {}

  void reserve(std::size_t nodes) {
    free_.reserve(nodes * agents_);
    at_.reserve(nodes * agents_);
    end_.reserve(nodes * tasks_);
    kept_.reserve(nodes * tasks_);
    parent_.reserve(nodes);
    depth_.reserve(nodes);
    layer_.reserve(nodes);
    makespan_.reserve(nodes);
    placed_.reserve(nodes);
  }

  /// The root: every agent at its start, nothing assigned.
  std::size_t add_root(std::span<const time_point> free) {
    free_.insert(free_.end(), free.begin(), free.end());
    at_.insert(at_.end(), agents_, -1);
    end_.insert(end_.end(), tasks_, infinity);
    kept_.insert(kept_.end(), tasks_, 0);
    return finish_node(none, 0, 0, -infinity, {});
  }

  /// A child of `parent` made by `placed` (tasks of one extension, members disjoint).
  /// `kept` says whether the extension's tasks start with fresh agents (the planner's
  /// answer keeps them; baseline/sampling.hpp).
  std::size_t add_child(std::size_t parent, std::vector<placed_task> placed, bool kept) {
    const std::size_t n = size();
    free_.resize((n + 1) * agents_);
    at_.resize((n + 1) * agents_);
    end_.resize((n + 1) * tasks_);
    kept_.resize((n + 1) * tasks_);
    std::copy_n(free_.begin() + static_cast<std::ptrdiff_t>(parent * agents_), agents_,
                free_.begin() + static_cast<std::ptrdiff_t>(n * agents_));
    std::copy_n(at_.begin() + static_cast<std::ptrdiff_t>(parent * agents_), agents_,
                at_.begin() + static_cast<std::ptrdiff_t>(n * agents_));
    std::copy_n(end_.begin() + static_cast<std::ptrdiff_t>(parent * tasks_), tasks_,
                end_.begin() + static_cast<std::ptrdiff_t>(n * tasks_));
    std::copy_n(kept_.begin() + static_cast<std::ptrdiff_t>(parent * tasks_), tasks_,
                kept_.begin() + static_cast<std::ptrdiff_t>(n * tasks_));
    double makespan = makespan_[parent];
    for (const placed_task& p : placed) {
      for (std::size_t m : p.members) {
        free_[n * agents_ + m] = p.end;
        at_[n * agents_ + m] = static_cast<std::int32_t>(p.task);
      }
      end_[n * tasks_ + p.task] = p.end;
      kept_[n * tasks_ + p.task] = kept ? 1 : 0;
      makespan = std::max(makespan, p.end);
    }
    const std::size_t added = placed.size();
    return finish_node(parent, depth_[parent] + added, layer_[parent] + (kept ? added : 0), makespan,
                       std::move(placed));
  }

  [[nodiscard]] std::size_t size() const noexcept { return parent_.size(); }
  [[nodiscard]] std::span<const time_point> free(std::size_t node) const {
    return {free_.data() + node * agents_, agents_};
  }
  [[nodiscard]] std::span<const std::int32_t> at(std::size_t node) const {
    return {at_.data() + node * agents_, agents_};
  }
  /// Estimated end of each task on the branch (infinity: not assigned).
  [[nodiscard]] std::span<const time_point> end(std::size_t node) const {
    return {end_.data() + node * tasks_, tasks_};
  }
  [[nodiscard]] std::span<const std::uint8_t> kept(std::size_t node) const {
    return {kept_.data() + node * tasks_, tasks_};
  }
  [[nodiscard]] std::size_t parent(std::size_t node) const { return parent_[node]; }
  [[nodiscard]] std::size_t depth(std::size_t node) const { return depth_[node]; }
  [[nodiscard]] std::size_t layer(std::size_t node) const { return layer_[node]; }
  [[nodiscard]] double makespan(std::size_t node) const { return makespan_[node]; }
  [[nodiscard]] const std::vector<placed_task>& placed(std::size_t node) const { return placed_[node]; }

  /// The best node so far: most tasks assigned, then most of them kept, then the lowest
  /// makespan, then the earliest added.
  [[nodiscard]] std::size_t best() const noexcept { return best_; }

  [[nodiscard]] bool exhausted() const noexcept { return live_.empty(); }

  /// STyLuS*'s biased draw: with probability `goal_bias` a live node among those closest
  /// to acceptance (most tasks assigned), else any live node, uniformly. None when every
  /// node is retired.
  [[nodiscard]] std::size_t pick(sampling_engine& rng, double goal_bias) {
    if (live_.empty()) return none;
    if (draw_unit(rng) < goal_bias) {
      while (by_depth_[deepest_].empty()) --deepest_;  // live_ is not empty, so some bucket is not
      const auto& bucket = by_depth_[deepest_];
      return bucket[draw_index(rng, bucket.size())];
    }
    return live_[draw_index(rng, live_.size())];
  }

  /// Retires a node with nothing left to extend.
  void retire(std::size_t node) {
    if (live_pos_[node] == none) return;
    swap_remove(live_, live_pos_, node);
    swap_remove(by_depth_[depth_[node]], bucket_pos_, node);
  }

 private:
  std::size_t finish_node(std::size_t parent, std::size_t depth, std::size_t layer, double makespan,
                          std::vector<placed_task> placed) {
    const std::size_t n = parent_.size();
    parent_.push_back(parent);
    depth_.push_back(depth);
    layer_.push_back(layer);
    makespan_.push_back(makespan);
    placed_.push_back(std::move(placed));
    live_pos_.push_back(live_.size());
    live_.push_back(n);
    if (by_depth_.size() <= depth) by_depth_.resize(depth + 1);
    bucket_pos_.push_back(by_depth_[depth].size());
    by_depth_[depth].push_back(n);
    deepest_ = std::max(deepest_, depth);
    if (n == 0 || better(n, best_)) best_ = n;
    return n;
  }

  [[nodiscard]] bool better(std::size_t a, std::size_t b) const {
    if (depth_[a] != depth_[b]) return depth_[a] > depth_[b];
    if (layer_[a] != layer_[b]) return layer_[a] > layer_[b];
    return makespan_[a] < makespan_[b];
  }

  static void swap_remove(std::vector<std::size_t>& list, std::vector<std::size_t>& pos, std::size_t node) {
    const std::size_t i = pos[node];
    const std::size_t moved = list.back();
    list[i] = moved;
    pos[moved] = i;
    list.pop_back();
    pos[node] = none;
  }

  std::size_t agents_, tasks_;
  std::vector<time_point> free_{};
  std::vector<std::int32_t> at_{};
  std::vector<time_point> end_{};
  std::vector<std::uint8_t> kept_{};
  std::vector<std::size_t> parent_{}, depth_{}, layer_{};
  std::vector<double> makespan_{};
  std::vector<std::vector<placed_task>> placed_{};
  std::vector<std::size_t> live_{}, live_pos_{};
  std::vector<std::vector<std::size_t>> by_depth_{};
  std::vector<std::size_t> bucket_pos_{};
  std::size_t deepest_ = 0;
  std::size_t best_ = 0;
};

}  // namespace hulk::baseline::detail
