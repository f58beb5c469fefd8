// expect: (no matching function|candidate function template not viable|requires 2 arguments)
// The task-graph adapter has no default for the expected end of executing tasks: a default
// of 0 made their successors look startable at once.
#include <hulk/assign/graph_entries.hpp>

std::size_t misuse(const hulk::task::task_graph<hulk::task_spec<2>>& g) {
  return hulk::assign::entries_from_graph(g).size();
}
