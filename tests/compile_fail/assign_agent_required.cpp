// expect: (constraints not satisfied|Agent|no matching function)
// The assignment search rejects a fleet whose elements do not model Agent.
#include <hulk/assign/search.hpp>

int misuse() {
  std::vector<hulk::assign::task_entry<hulk::task_spec<2>>> entries;
  std::vector<int> agents(3);
  hulk::assign::assignment_problem<hulk::task_spec<2>, int> p;
  p.tasks = entries;
  p.agents = agents;
  const auto r = hulk::assign::assign_tasks(p);
  return static_cast<int>(r.ranked.size());
}
