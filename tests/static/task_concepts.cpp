// Concept checks for the task module: MissionPoset and TaskGraph, positive and negative;
// the task and mission states are constexpr vocabulary.
#include <hulk/ltl/poset.hpp>
#include <hulk/task.hpp>

#include <string>
#include <utility>
#include <vector>

namespace {
struct region {
  double x = 0, y = 0, radius = 3;
};
struct pairs_are_ints {
  std::size_t task_count() const { return 0; }
  std::vector<int> before_pairs() const { return {}; }
  std::vector<std::vector<std::size_t>> together_groups() const { return {}; }
};
struct groups_are_flat {
  std::size_t task_count() const { return 0; }
  std::vector<std::pair<std::size_t, std::size_t>> before_pairs() const { return {}; }
  std::vector<std::size_t> together_groups() const { return {}; }
};
struct unnamed {
  std::size_t task_count() const { return 2; }
  std::vector<std::pair<int, int>> before_pairs() const { return {{0, 1}}; }
  std::vector<std::vector<int>> together_groups() const { return {}; }
};
}  // namespace

static_assert(hulk::task::MissionPoset<hulk::task::mission_poset>);
static_assert(hulk::task::MissionPoset<hulk::ltl::poset>);
static_assert(hulk::task::MissionPoset<unnamed>, "names are optional, index types may vary");
static_assert(!hulk::task::MissionPoset<pairs_are_ints>);
static_assert(!hulk::task::MissionPoset<groups_are_flat>);
static_assert(!hulk::task::MissionPoset<int>);

// The least a task graph offers, and the same without the pending part of a group (needed
// since a reopened task restarts without its partners).
namespace task_concepts_static {
struct minimal_graph {
  std::size_t task_count() const { return 0; }
  hulk::task::task_state state(hulk::task_id) const { return hulk::task::task_state::failed; }
  hulk::mission_id mission(hulk::task_id) const { return {}; }
  bool is_ready(hulk::task_id) const { return false; }
  std::vector<hulk::task_id> predecessors(hulk::task_id) const { return {}; }
  std::vector<hulk::task_id> successors(hulk::task_id) const { return {}; }
  std::vector<hulk::task_id> together_group(hulk::task_id) const { return {}; }
  std::vector<hulk::task_id> pending_together_group(hulk::task_id) const { return {}; }
  std::vector<hulk::task_id> unfinished() const { return {}; }
  std::vector<hulk::task_id> ready() const { return {}; }
};
struct no_pending_group {
  std::size_t task_count() const { return 0; }
  hulk::task::task_state state(hulk::task_id) const { return hulk::task::task_state::failed; }
  hulk::mission_id mission(hulk::task_id) const { return {}; }
  bool is_ready(hulk::task_id) const { return false; }
  std::vector<hulk::task_id> predecessors(hulk::task_id) const { return {}; }
  std::vector<hulk::task_id> successors(hulk::task_id) const { return {}; }
  std::vector<hulk::task_id> together_group(hulk::task_id) const { return {}; }
  std::vector<hulk::task_id> unfinished() const { return {}; }
  std::vector<hulk::task_id> ready() const { return {}; }
};
}  // namespace task_concepts_static

static_assert(hulk::task::TaskGraph<task_concepts_static::minimal_graph>);
static_assert(!hulk::task::TaskGraph<task_concepts_static::no_pending_group>);
static_assert(hulk::task::TaskGraph<hulk::task::task_graph<>>);
static_assert(hulk::task::TaskGraph<hulk::task::task_graph<region>>);
static_assert(!hulk::task::TaskGraph<hulk::task::mission_poset>);
static_assert(!hulk::task::TaskGraph<int>);

static_assert(hulk::task::to_string(hulk::task::task_state::failed) == "failed");
static_assert(hulk::task::to_string(hulk::task::task_state::cancelled) == "cancelled");
static_assert(hulk::task::is_terminal(hulk::task::task_state::cancelled));
static_assert(!hulk::task::is_terminal(hulk::task::task_state::executing));
static_assert(hulk::task::to_string(hulk::task::mission_status::failed) == "failed");
