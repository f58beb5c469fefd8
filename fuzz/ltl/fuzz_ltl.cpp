// libFuzzer target: hulk's sc-LTL pipeline on arbitrary bytes read as a formula: parse,
// negation normal form and co-safety check, the automaton and the mission automaton under
// a small budget, and poset extraction under small limits, so that each input takes
// milliseconds.
//
// Documented failures: hulk::parse_error from `parse` (a syntax error or a formula nested
// deeper than max_formula_depth) and co_safety_error from `to_sc_ltl` for a formula that
// is not sc-LTL; limits are statuses. Any other exception escapes and aborts. The checks
// (abort on violation):
//  - a parse error's message is printable (bytes escaped) and its column lies in the text;
//  - printing and re-parsing gives the same formula, and printing again the same text;
//  - negation normal form is idempotent and agrees with the co-safety check;
//  - `to_sc_ltl` throws exactly when a violation is found;
//  - the minimal automaton of the formula and of its printed NNF have the same size;
//  - every state's guards partition the letters (over at most 6 propositions);
//  - the shortest good continuation has the length of distance_to_accepting;
//  - the mission automaton (independent parts) gives the monolithic verdict on words taken
//    from the input bytes;
//  - a linear extension of every extracted poset, followed by idle steps, is accepted;
//  - the HOA export (over at most 12 propositions) is one complete document.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hulk/core/error.hpp"
#include "hulk/core/status.hpp"
#include "hulk/ltl/automaton.hpp"
#include "hulk/core/escape.hpp"
#include "hulk/ltl/export.hpp"
#include "hulk/ltl/formula.hpp"
#include "hulk/ltl/letter.hpp"
#include "hulk/ltl/mission.hpp"
#include "hulk/ltl/nnf.hpp"
#include "hulk/ltl/parser.hpp"
#include "hulk/ltl/poset.hpp"
#include "hulk/ltl/poset_extraction.hpp"

namespace {

namespace ltl = hulk::ltl;

constexpr std::size_t max_input = std::size_t{1} << 16;
constexpr std::size_t max_enumerated_props = 6;  // guards checked on all 2^6 letters
constexpr std::size_t max_exported_props = 12;   // a guard prints as up to 2^11 cubes
constexpr std::size_t word_count = 4;
constexpr std::size_t word_length = 6;

[[noreturn]] void violated(const char* what, const std::string& detail = {}) {
  std::fprintf(stderr, "fuzz_ltl: %s %s\n", what, hulk::escape_text(detail).c_str());
  std::abort();
}

ltl::automaton_options small_budget() {
  ltl::automaton_options o;
  o.max_states = 64;
  o.max_bdd_nodes = std::size_t{1} << 13;
  o.max_work = std::size_t{1} << 16;
  o.max_variables = 64;
  return o;
}

void check_message(const hulk::parse_error& e, std::string_view text) {
  const std::string_view m = e.what();
  for (std::size_t pos = 0; pos < m.size();) {
    const std::size_t n = hulk::printable_utf8_length(m, pos);
    if (n == 0) violated("unprintable byte in a parse error message:", std::string(m));
    pos += n;
  }
  if (e.column() == 0 || e.column() > text.size() + 1) {
    violated("parse error column outside the text:", std::string(m));
  }
}

void check_guards(const ltl::automaton& a) {
  const std::size_t props = a.propositions().size();
  if (props > max_enumerated_props) return;
  for (ltl::automaton::state_type s = 0; s < a.state_count(); ++s) {
    for (std::size_t bits = 0; bits < (std::size_t{1} << props); ++bits) {
      ltl::letter l;
      for (std::size_t p = 0; p < props; ++p)
        if ((bits >> p) & 1u) l.insert(p);
      std::size_t holding = 0;
      for (const auto& e : a.edges(s)) {
        if (a.holds(e.guard, l)) {
          ++holding;
          if (a.step(s, l) != e.target) violated("step disagrees with the guard that holds");
        }
      }
      if (holding != 1) violated("guards do not partition the letters");
    }
  }
}

void check_distance(const ltl::automaton& a) {
  const std::size_t d = a.distance_to_accepting(a.initial());
  const auto w = a.good_continuation(a.initial());
  if ((d == ltl::automaton::unreachable) != !w.has_value()) violated("continuation vs distance");
  if (w && (w->size() != d || !a.accepts(*w))) violated("good continuation is not shortest/good");
}

// A word over the mission's propositions from the input bytes.
ltl::word word_from(const std::uint8_t* data, std::size_t size, std::size_t k, std::size_t props) {
  ltl::word w;
  for (std::size_t i = 0; i < word_length && props > 0; ++i) {
    const std::size_t at = (k * word_length + i) % (size == 0 ? 1 : size);
    const std::uint32_t bits = size == 0 ? 0u : data[at] * 2654435761u >> (k + i) % 8;
    ltl::letter l;
    for (std::size_t p = 0; p < props && p < 16; ++p)
      if ((bits >> p) & 1u) l.insert(p);
    w.push_back(l);
  }
  return w;
}

void check_posets(const ltl::automaton& a) {
  ltl::poset_options o;
  o.max_posets = 2;
  o.max_runs = 40;
  o.max_swap_words = 40;
  o.max_check_nodes = 2000;
  const ltl::poset_result r = ltl::extract_posets(a, o);
  for (const ltl::poset& p : r.posets) {
    const std::size_t n = p.subtask_count();
    // Units in a topological order of `before`, one per step.
    std::vector<char> placed(n, 0);
    ltl::word w;
    for (std::size_t round = 0; round < n; ++round) {
      std::size_t next = n;
      for (std::size_t u = 0; u < n && next == n; ++u) {
        if (placed[u]) continue;
        bool ready = true;
        for (std::size_t v = 0; v < n && ready; ++v) ready = placed[v] || !p.unit_before(v, u);
        if (ready) next = u;
      }
      if (next == n) violated("poset order has a cycle");
      placed[next] = 1;
      ltl::letter l;
      for (const std::string& name : p.subtasks()[next].label) {
        const auto i = ltl::index_of(a.propositions(), name);
        if (!i) violated("poset task is not a proposition:", name);
        l.insert(*i);
      }
      w.push_back(l);
    }
    ltl::automaton::state_type s = a.run(w);
    for (std::size_t k = 0; k <= a.state_count() && !a.is_accepting(s); ++k) {
      s = a.step(s, ltl::letter{});
    }
    if (!a.is_accepting(s)) violated("a linear extension of an extracted poset is not accepted");
  }
}

void run(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::optional<ltl::formula> parsed;
  try {
    parsed = ltl::parse(text);
  } catch (const hulk::parse_error& e) {
    check_message(e, text);
    return;
  }
  const ltl::formula& f = *parsed;
  const std::string printed = ltl::to_string(f);
  const ltl::formula again = ltl::parse(printed);
  if (!(again == f)) violated("print then parse changed the formula:", printed);
  if (ltl::to_string(again) != printed) violated("printing is not stable:", printed);

  std::optional<ltl::formula> made;
  try {
    made = ltl::to_nnf(f);
  } catch (const hulk::parse_error& e) {
    // Only nested '<->' can pass the NNF's node budget, and the error must say so.
    if (std::string_view(e.what()).find("nnf_node_budget") == std::string_view::npos) throw;
    if (printed.find("<->") == std::string::npos) violated("NNF budget hit without '<->'");
    check_message(e, text);
    return;
  }
  const ltl::formula& nnf = *made;
  if (!(ltl::to_nnf(nnf) == nnf)) violated("NNF is not idempotent:", ltl::to_string(nnf));
  const auto violation = ltl::find_co_safety_violation(f);
  if (ltl::is_co_safe(nnf) != !violation.has_value()) violated("co-safety differs on the NNF");
  if (violation) {
    try {
      (void)ltl::to_sc_ltl(f);
    } catch (const ltl::co_safety_error&) {
      return;
    }
    violated("to_sc_ltl accepted a formula with a violation");
  }

  const ltl::automaton_options budget = small_budget();
  const ltl::automaton_result r = ltl::build_automaton(f, budget);
  if (r.status != hulk::status::optimal) {
    if (r.status != hulk::status::node_limit || r.dfa || r.message.empty()) {
      violated("a failed construction must be node_limit with a message");
    }
    return;
  }
  const ltl::automaton& a = *r.dfa;
  const ltl::automaton_result rn = ltl::build_automaton(ltl::parse(ltl::to_string(nnf)), budget);
  if (rn.dfa && rn.dfa->state_count() != a.state_count()) {
    violated("the NNF has a different minimal automaton:", printed);
  }
  check_guards(a);
  check_distance(a);
  if (a.propositions().size() <= max_exported_props) {
    const std::string hoa = ltl::to_hoa(a);
    if (hoa.rfind("HOA: v1\n", 0) != 0 || hoa.size() < 8 ||
        hoa.compare(hoa.size() - 8, 8, "--END--\n") != 0) {
      violated("HOA export is not one document:", hoa.substr(0, 200));
    }
  }

  const ltl::mission_automaton_result mr = ltl::build_mission_automaton(f, budget);
  if (mr.dfa) {
    for (std::size_t k = 0; k < word_count; ++k) {
      const ltl::word w = word_from(data, size, k, a.propositions().size());
      if (a.verdict(w) != mr.dfa->verdict(w)) {
        violated("mission and monolithic verdicts differ on",
                 printed + " / " + ltl::to_string(w, a.propositions()));
      }
    }
  }
  check_posets(a);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > max_input) return 0;
  run(data, size);
  return 0;
}
