// expect: observer declares no known hook
// An observer whose only hook is misspelt would never be called: a compile error instead.
#include <hulk/assign/search.hpp>

struct typo {
  int seen = 0;
  void on_incumbnet(const hulk::assign::incumbent_event&) { ++seen; }
};

int misuse() {
  std::vector<hulk::assign::task_entry<hulk::task_spec<2>>> entries;
  std::vector<hulk::basic_agent<2>> agents(3);
  hulk::assign::assignment_problem<hulk::task_spec<2>, hulk::basic_agent<2>> p;
  p.tasks = entries;
  p.agents = agents;
  typo obs;
  const auto r = hulk::assign::assign_tasks(p, {}, hulk::never_stop{}, obs);
  return static_cast<int>(r.ranked.size()) + obs.seen;
}
