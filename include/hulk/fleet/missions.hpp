#pragma once
/// @file
/// From a released mission to tasks (paper, Sec. III-A.1): the sc-LTL formula is parsed,
/// split into independent parts with one minimal automaton each (ltl/mission.hpp), and its
/// posets are extracted (Liu et al., ltl/poset_extraction.hpp).
///
/// The rule among alternatives: the extraction ranks its sound posets by fewest tasks, then
/// fewest constraints, then largest width (most tasks that may run in parallel); the
/// coordinator takes the first. Fewer tasks is less work for the fleet, fewer constraints
/// and more width leave the assignment more freedom.
///
/// Acceptance of an execution: a poset's tasks happen as units (a task, or a group that
/// starts together); a unit's letter is the set of its propositions, emitted when it starts.
/// With finish-before-start relations the start order of units is a schedule the poset
/// admits (a predecessor finished, so also started, before its successor started), so it is
/// accepted by the automaton whenever the poset is sound; the completion order is not (a
/// together group's members may finish at different times). `accepts_starts` checks the
/// executed start order against the mission's automaton.

#include <algorithm>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "hulk/core/error.hpp"
#include "hulk/core/ids.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/stop.hpp"
#include "hulk/core/units.hpp"
#include "hulk/ltl/letter.hpp"
#include "hulk/ltl/mission.hpp"
#include "hulk/ltl/parser.hpp"
#include "hulk/ltl/poset.hpp"
#include "hulk/ltl/poset_extraction.hpp"

namespace hulk::fleet {

/// A mission decomposed: its automaton and the chosen poset.
struct decomposition {
  hulk::status status = hulk::status::invalid_input;
  std::string message{};
  std::optional<ltl::mission_automaton> automaton{};
  ltl::poset poset{};
  std::size_t alternatives = 0;
  duration time_s = 0.0;
};

/// Decomposes `formula` (see the file comment). `invalid_input` with a message for a formula
/// that does not parse or is not sc-LTL, an automaton beyond the state limit, or no sound
/// poset within the budget; never throws for a bad formula.
[[nodiscard]] inline decomposition decompose(const std::string& formula, const ltl::poset_options& posets = {},
                                             const ltl::automaton_options& automata = {}) {
  decomposition d;
  stopwatch watch;
  try {
    const ltl::formula f = ltl::parse(formula);
    auto a = ltl::build_mission_automaton(f, automata);
    if (!a.dfa) {
      d.message = "the mission's automaton exceeds the state limit: " + a.message;
      return d;
    }
    auto r = ltl::extract_posets(*a.dfa, posets);
    d.alternatives = r.posets.size();
    if (r.posets.empty()) {
      d.message = "no sound poset found (" + std::string(to_string(r.status)) + ")" +
                  (r.message.empty() ? "" : ": " + r.message);
      return d;
    }
    d.poset = std::move(r.posets.front());
    d.automaton = std::move(*a.dfa);
    d.status = hulk::status::optimal;
  } catch (const hulk::error& e) {
    d.message = e.what();
  }
  d.time_s = watch.elapsed();
  return d;
}

/// One started unit of a mission: the propositions that started together, and when.
struct started_unit {
  time_point time = 0.0;
  std::vector<std::string> propositions{};
};

/// True when the units, in the order given (their start order; ties broken by the caller),
/// form a word the mission's automaton accepts.
[[nodiscard]] inline bool accepts_starts(const ltl::mission_automaton& a, const std::vector<started_unit>& units) {
  std::vector<ltl::letter> word;
  for (const started_unit& u : units) {
    ltl::letter l;
    for (const std::string& p : u.propositions) {
      const auto& props = a.propositions();
      const auto it = std::find(props.begin(), props.end(), p);
      if (it == props.end()) throw invalid_argument("accepts_starts: '" + p + "' is not a proposition of the mission");
      l.insert(static_cast<std::size_t>(it - props.begin()));
    }
    word.push_back(std::move(l));
  }
  return a.accepts(word);
}

}  // namespace hulk::fleet
