// expect: (LocalNavigationModel|constraints not satisfied)
// The world's navigation model must take the world's agents: a model written for a user's
// robot type cannot move (or plan for) agents that carry no robot.
#include <hulk/sim.hpp>

#include <Eigen/Core>

namespace {
struct robot {
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
  const Eigen::Vector2d& position() const { return at; }
  double max_speed() const { return 1.5; }
  hulk::capability_set capabilities() const { return {}; }
  hulk::time_point available_time() const { return 0.0; }
  const Eigen::Vector2d& available_position() const { return at; }
};
struct robot_nav {
  hulk::duration travel_time(const robot&, const Eigen::Vector2d& a,
                             const Eigen::Vector2d& b) const {
    return (b - a).norm();
  }
};
}  // namespace

double misuse() {
  hulk::sim::world<hulk::saturating_duration, 2, robot_nav> w;  // no robots: Data is void
  return w.now();
}
