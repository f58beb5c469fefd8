#pragma once
/// @file
/// Duration functions eta(n_j, a_j, team) (paper, eq. 1 and Remark 2): how long a subtask
/// takes when a given number of capable agents serve it. They saturate: extra agents help
/// less and less.

#include <concepts>
#include <cstddef>
#include <utility>
#include <vector>

#include "hulk/core/action.hpp"
#include "hulk/core/error.hpp"
#include "hulk/core/units.hpp"

namespace hulk {

/// A duration function.
///
/// *Syntactic*: `f(required, action_index, participants)` with `std::size_t` arguments
/// returns something convertible to `hulk::duration`.
/// *Semantic* (Remark 2): pure; `f(n, a, k) = infinity` for `k < n` (the subtask cannot
/// start); finite and > 0 for `k >= n`; non-increasing in `k` (saturating).
/// *Models*: `saturating_duration`, any such lambda.
template <class F>
concept DurationFunction = std::copy_constructible<F> &&
    requires(const F& f, std::size_t n, std::size_t a, std::size_t k) {
  { f(n, a, k) } -> std::convertible_to<duration>;
};

/// eta(k) = d_a * (floor + (1 - floor) * n / k) for k >= n (docs/scenario.md: floor = 0.5 and
/// d_perception = 2 s, d_delivery = 3 s, d_grasping = 4 s).
class saturating_duration {
 public:
  saturating_duration() = default;
  explicit saturating_duration(std::vector<duration> base, double floor = 0.5)
      : base_(std::move(base)), floor_(floor) {
    for (duration d : base_)
      if (!(d > 0.0)) throw invalid_argument("saturating_duration: base durations must be > 0");
    if (!(floor_ >= 0.0 && floor_ <= 1.0))
      throw invalid_argument("saturating_duration: floor must lie in [0, 1]");
  }

  [[nodiscard]] duration operator()(std::size_t required, std::size_t action,
                                    std::size_t participants) const {
    if (participants < required || participants == 0) return infinity;
    const duration d = action < base_.size() ? base_[action] : 1.0;
    return d * (floor_ +
                (1.0 - floor_) * static_cast<double>(required) / static_cast<double>(participants));
  }
  [[nodiscard]] const std::vector<duration>& base() const noexcept { return base_; }

 private:
  std::vector<duration> base_{};
  double floor_ = 0.5;
};

}  // namespace hulk
