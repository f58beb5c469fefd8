// ltl_tool: hulk's sc-LTL toolbox on the command line.
//
//   ltl_tool accepts   FORMULA WORD          prints accept or reject
//   ltl_tool verdict   FORMULA WORD          prints good, bad or inconclusive
//   ltl_tool automaton FORMULA [--hoa|--dot] the minimal DFA of good prefixes (HOA default)
//   ltl_tool poset     FORMULA [--json|--dot] its posets, best first (JSON default)
//
// FORMULA uses Spot/ltl2ba syntax, e.g. "F(del & F surv) & (!cap U surv)". WORD is a
// sequence of steps, each the set of propositions true at that step: "{a,b} {} {c}"; "-"
// or "" is the empty word. A word is accepted when it is a good prefix: every infinite
// continuation satisfies the formula.
//
// Exit code: 0 on success; 1 when there is no answer within the resources: an automaton
// hits a limit of `automaton_options` (states, decision-diagram nodes, work), memory runs
// out, poset extraction stops at a limit without a poset, or `poset --dot` finds no sound
// poset; 2 for bad arguments, a bad formula (also one nested deeper than
// `max_formula_depth`) or a bad word. Errors are one line on stderr, with bytes that are
// not printable shown as \xNN.

#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <string_view>

#include "hulk/core/error.hpp"
#include "hulk/ltl.hpp"
#include "hulk/core/escape.hpp"

namespace {

constexpr int exit_ok = 0;
constexpr int exit_no_answer = 1;
constexpr int exit_bad_input = 2;

constexpr std::string_view usage =
    "usage: ltl_tool accepts|verdict FORMULA WORD | automaton FORMULA [--hoa|--dot] | poset "
    "FORMULA [--json|--dot]";

struct usage_error {
  std::string message;
};

hulk::ltl::formula parse_formula(const std::string& text) {
  try {
    return hulk::ltl::parse(text);
  } catch (const hulk::parse_error& e) {
    throw hulk::parse_error(std::string("formula: ") + e.what(), 0, 0);
  }
}

hulk::ltl::word parse_word(const hulk::ltl::mission_automaton& m, const std::string& text) {
  try {
    return m.parse_word(text);
  } catch (const hulk::parse_error& e) {
    throw hulk::parse_error(std::string("word: ") + e.what(), 0, 0);
  }
}

// A limit of the automaton construction was hit: no answer within the resources.
struct no_answer {
  std::string message;
};

hulk::ltl::mission_automaton mission_of(const hulk::ltl::formula& f) {
  hulk::ltl::mission_automaton_result r = [&] {
    try {
      return hulk::ltl::build_mission_automaton(f);
    } catch (const hulk::ltl::co_safety_error& e) {
      throw hulk::parse_error(std::string("formula: ") + e.what(), 0, 0);
    }
  }();
  if (!r.dfa) throw no_answer{r.message};
  return std::move(*r.dfa);
}

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

int run(int argc, char** argv) {
  if (argc < 2) throw usage_error{"missing command"};
  const std::string command = argv[1];
  if (command != "accepts" && command != "verdict" && command != "automaton" &&
      command != "poset") {
    throw usage_error{"unknown command '" + hulk::escape_text(command) + "'"};
  }
  if (argc < 3) throw usage_error{command + " needs a FORMULA"};
  const hulk::ltl::formula f = parse_formula(argv[2]);
  if (command == "accepts" || command == "verdict") {
    if (argc != 4) throw usage_error{command + " takes FORMULA WORD"};
    const auto m = mission_of(f);
    const hulk::ltl::word w = parse_word(m, argv[3]);
    if (command == "accepts") {
      std::cout << (m.accepts(w) ? "accept" : "reject") << "\n";
    } else {
      std::cout << hulk::ltl::to_string(m.verdict(w)) << "\n";
    }
    return exit_ok;
  }
  const std::string format = argc >= 4 ? argv[3] : "";
  if (argc > 4) throw usage_error{"too many arguments"};
  if (command == "automaton") {
    if (!format.empty() && format != "--hoa" && format != "--dot") {
      throw usage_error{"automaton takes --hoa or --dot, not '" + hulk::escape_text(format) +
                        "'"};
    }
    hulk::ltl::automaton_result r = [&] {
      try {
        return hulk::ltl::build_automaton(f);
      } catch (const hulk::ltl::co_safety_error& e) {
        throw hulk::parse_error(std::string("formula: ") + e.what(), 0, 0);
      }
    }();
    if (!r.dfa) throw no_answer{r.message};
    if (format == "--dot") {
      hulk::ltl::write_dot(std::cout, *r.dfa);
    } else {
      hulk::ltl::write_hoa(std::cout, *r.dfa);
    }
    return exit_ok;
  }
  if (command == "poset") {
    if (!format.empty() && format != "--json" && format != "--dot") {
      throw usage_error{"poset takes --json or --dot, not '" + hulk::escape_text(format) +
                        "'"};
    }
    const auto m = mission_of(f);
    const hulk::ltl::poset_result r = hulk::ltl::extract_posets(m);
    if (r.posets.empty() && hulk::is_limit(r.status)) throw no_answer{r.message};
    if (format == "--dot") {
      if (r.posets.empty()) {
        std::cerr << "ltl_tool: no sound poset (" << hulk::to_string(r.status) << ")\n";
        return exit_no_answer;
      }
      hulk::ltl::write_dot(std::cout, r.best());
      return exit_ok;
    }
    std::cout << "{\"formula\":" << quoted(hulk::ltl::to_string(f)) << ",\"status\":\""
              << hulk::to_string(r.status) << "\",\"parts\":" << m.part_count() << ",\"posets\":[";
    for (std::size_t k = 0; k < r.posets.size(); ++k) {
      if (k) std::cout << ',';
      hulk::ltl::write_json(std::cout, r.posets[k]);
    }
    std::cout << "]}\n";
    return exit_ok;
  }
  throw usage_error{"unknown command '" + hulk::escape_text(command) + "'"};
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const usage_error& e) {
    std::cerr << "ltl_tool: " << e.message << "; " << usage << "\n";
  } catch (const no_answer& e) {
    std::cerr << "ltl_tool: no answer within the limits: " << e.message << "\n";
    return exit_no_answer;
  } catch (const std::bad_alloc&) {
    std::cerr << "ltl_tool: out of memory: no answer within the resources\n";
    return exit_no_answer;
  } catch (const hulk::error& e) {
    std::cerr << "ltl_tool: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "ltl_tool: " << hulk::escape_text(e.what()) << "\n";
  }
  return exit_bad_input;
}
