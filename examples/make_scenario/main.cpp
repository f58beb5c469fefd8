// make_scenario: writes, checks and sizes scenario files of the paper's experiments
// (hulk::scenario::generate; the numbers and the schema are in docs/scenario.md).
//
//   make_scenario [--agents N] [--missions M] [--tasks T] [--seed S] [--name NAME]
//                 [--free-releases] [--out FILE]
//       Generates a scenario and writes it as JSON (to stdout without --out). The file's
//       "generated_by" records the command (every option but --out). Without --tasks each
//       mission has 2 or 3 template instances at random; with it the total is T (a multiple
//       of 3). With --free-releases missions carry no release time: readers draw them from
//       the "releases" distribution with the scenario's seed (the same times the default
//       writes down).
//   make_scenario --check FILE [--out FILE2]
//       Reads and validates FILE and prints its counts (tasks, subtasks, agents by type,
//       missions with release times); also decomposes each mission's formula as the
//       coordinator does at its release (hulk::fleet::decompose), so that a mission no order
//       of tasks can satisfy (its formula orders two tasks each before the other, say) is
//       reported before a run, and checks that writing it and reading it back gives the same
//       scenario. With --out, writes it back (in canonical form) to FILE2.
//   make_scenario --closest-subtasks J [--seeds FIRST:LAST] [--paired-first P]
//                 [--agents N] [--missions M] [--tasks T]
//       Prints the first seed in FIRST..LAST (default 1:100000) whose scenario has a subtask
//       total closest to J, among those whose first P missions each carry a start-together
//       pair (default 0), as "seed S: T tasks, J subtasks". This is how the shipped files' seeds
//       were chosen (docs/scenario.md).
//
// Exit code: 0 on success, 2 for bad arguments or a bad file (one line on stderr naming the
// file, the field and what is wrong) and when memory runs out, 1 when a check finds that a
// round trip changed the scenario.

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>
#include <new>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "hulk/core/error.hpp"
#include "hulk/core/status.hpp"
#include "hulk/fleet/missions.hpp"
#include "hulk/scenario.hpp"
#include "scenario_json.hpp"

namespace {

constexpr int exit_ok = 0;
constexpr int exit_round_trip = 1;
constexpr int exit_bad_input = 2;

constexpr std::string_view usage =
    "usage: make_scenario [--agents N] [--missions M] [--tasks T] [--seed S] [--name NAME] "
    "[--free-releases] [--out FILE] | --check FILE [--out FILE] | --closest-subtasks J "
    "[--seeds FIRST:LAST] [--paired-first P] [--agents N] [--missions M] [--tasks T]";

/// A one-line complaint about the command line.
struct bad_arguments {
  std::string message;
};

struct arguments {
  hulk::scenario::generator_options options{};
  std::optional<std::string> check;
  std::optional<std::string> out;
  std::optional<std::size_t> closest;
  std::size_t paired_first = 0;
  std::uint64_t first_seed = 1;
  std::uint64_t last_seed = 100000;
  bool generation_options = false;  // any of --seed, --name, --free-releases
  bool search_options = false;      // --seeds or --paired-first
  std::string command = "make_scenario";
};

std::uint64_t parse_unsigned(std::string_view option, std::string_view text) {
  std::uint64_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) {
    std::string message(option);
    message.append(" takes a non-negative integer, not '");
    message.append(text);
    message.push_back('\'');
    throw bad_arguments{message};
  }
  return value;
}

void add_to_command(std::string& command, std::string_view option, std::string_view value) {
  command.push_back(' ');
  command.append(option);
  if (!value.empty()) {
    command.push_back(' ');
    command.append(value);
  }
}

arguments parse_arguments(int argc, char** argv) {
  arguments args;
  std::map<std::string_view, std::string_view> given;  // for generated_by, in a fixed order
  for (int k = 1; k < argc; ++k) {
    const std::string_view a = argv[k];
    const auto value = [&]() -> std::string_view {
      if (k + 1 >= argc) {
        std::string message(a);
        message.append(" needs a value");
        throw bad_arguments{message};
      }
      return argv[++k];
    };
    if (a == "--agents") {
      args.options.agents = static_cast<std::size_t>(parse_unsigned(a, given[a] = value()));
    } else if (a == "--missions") {
      args.options.missions = static_cast<std::size_t>(parse_unsigned(a, given[a] = value()));
    } else if (a == "--tasks") {
      args.options.tasks = static_cast<std::size_t>(parse_unsigned(a, given[a] = value()));
    } else if (a == "--seed") {
      args.options.seed = parse_unsigned(a, given[a] = value());
      args.generation_options = true;
    } else if (a == "--name") {
      args.options.name = std::string(given[a] = value());
      if (args.options.name.empty()) throw bad_arguments{"--name needs a non-empty name"};
      args.generation_options = true;
    } else if (a == "--free-releases") {
      args.options.record_releases = false;
      given[a] = "";
      args.generation_options = true;
    } else if (a == "--out") {
      args.out = std::string(value());
    } else if (a == "--check") {
      args.check = std::string(value());
    } else if (a == "--closest-subtasks") {
      args.closest = static_cast<std::size_t>(parse_unsigned(a, value()));
    } else if (a == "--paired-first") {
      args.paired_first = static_cast<std::size_t>(parse_unsigned(a, value()));
      args.search_options = true;
    } else if (a == "--seeds") {
      const std::string_view range = value();
      const auto colon = range.find(':');
      if (colon == std::string_view::npos) throw bad_arguments{"--seeds takes FIRST:LAST"};
      args.first_seed = parse_unsigned(a, range.substr(0, colon));
      args.last_seed = parse_unsigned(a, range.substr(colon + 1));
      args.search_options = true;
      if (args.first_seed > args.last_seed) throw bad_arguments{"--seeds needs FIRST <= LAST"};
    } else {
      std::string message = "unknown argument '";
      message.append(a);
      message.push_back('\'');
      throw bad_arguments{message};
    }
  }
  if (args.check && (args.closest || args.search_options || !given.empty()))
    throw bad_arguments{"--check takes no generation options"};
  if (args.closest && (args.out || args.generation_options))
    throw bad_arguments{
        "--closest-subtasks takes --seeds, --paired-first, --agents, --missions, --tasks only"};
  if (!args.closest && args.search_options)
    throw bad_arguments{"--seeds and --paired-first go with --closest-subtasks"};
  for (std::string_view option : {"--agents", "--missions", "--tasks", "--seed", "--name"})
    if (const auto it = given.find(option); it != given.end())
      add_to_command(args.command, option, it->second);
  if (given.count("--free-releases")) add_to_command(args.command, "--free-releases", "");
  return args;
}

/// Tasks per label, in order of first appearance.
std::string tasks_by_label(const hulk::scenario::scenario& s) {
  std::vector<std::pair<std::string, std::size_t>> labels;
  for (const auto& m : s.missions)
    for (const auto& t : m.tasks) {
      std::size_t k = 0;
      while (k < labels.size() && labels[k].first != t.label) ++k;
      if (k == labels.size()) labels.emplace_back(t.label, 0);
      ++labels[k].second;
    }
  std::string out;
  for (const auto& [label, n] : labels) {
    if (!out.empty()) out.append(", ");
    out.append(label);
    out.push_back(' ');
    out.append(std::to_string(n));
  }
  return out;
}

/// Throws hulk::invalid_argument naming the first mission whose formula the coordinator
/// could not decompose into tasks (no sound poset, an automaton past the state limit).
void check_decompositions(const std::string& file, const hulk::scenario::scenario& s) {
  for (std::size_t i = 0; i < s.missions.size(); ++i) {
    const hulk::fleet::decomposition d = hulk::fleet::decompose(s.missions[i].formula);
    if (d.status == hulk::status::optimal) continue;
    throw hulk::invalid_argument(file + ": missions[" + std::to_string(i) +
                                 "].formula: cannot be planned: " + d.message);
  }
}

int check(const std::string& file, const std::optional<std::string>& out) {
  using namespace hulk::scenario;
  const scenario s = read_scenario(file);
  check_decompositions(file, s);
  const scenario_counts c = counts(s);
  std::cout << "name: " << s.name << '\n';
  if (!s.generated_by.empty()) std::cout << "generated_by: " << s.generated_by << '\n';
  std::cout << "seed: " << s.seed << '\n';
  std::cout << "tasks: " << c.tasks << " (" << tasks_by_label(s) << "; " << c.unknown_tasks
            << " static_unknown, " << c.dynamic_tasks << " dynamic_known)\n";
  std::cout << "subtasks: " << c.subtasks << '\n';
  std::cout << "agents: " << c.agents << " (";
  for (std::size_t k = 0; k < s.fleet.size(); ++k)
    std::cout << (k ? ", " : "") << s.fleet[k].name << ' ' << s.fleet[k].count;
  std::cout << ")\nbases: " << s.bases.size() << '\n';
  const std::vector<double> releases = release_times(s);
  std::cout << "missions: " << c.missions << '\n';
  for (std::size_t i = 0; i < s.missions.size(); ++i) {
    const mission& m = s.missions[i];
    std::size_t subtasks = 0;
    for (const auto& t : m.tasks) subtasks += t.subtasks.size();
    std::cout << "  " << m.name << ": release " << releases[i] << " s"
              << (m.release ? "" : " (drawn)") << ", " << m.tasks.size() << " tasks, " << subtasks
              << " subtasks\n";
  }
  const std::string text = to_json(s);
  if (!(parse_scenario(text) == s)) {
    std::cerr << "make_scenario: " << file << ": writing and reading back changed the scenario\n";
    return exit_round_trip;
  }
  if (out) {
    std::ofstream os(*out, std::ios::binary);
    os << text;
    if (!os) throw hulk::invalid_argument(*out + ": cannot write the file");
  }
  return exit_ok;
}

int closest(const arguments& args) {
  hulk::scenario::generator_options o = args.options;
  o.record_releases = false;  // releases do not change the counts
  std::uint64_t best_seed = args.first_seed;
  hulk::scenario::scenario_counts best{};
  std::size_t best_distance = static_cast<std::size_t>(-1);
  for (std::uint64_t seed = args.first_seed;; ++seed) {
    o.seed = seed;
    const hulk::scenario::scenario s = hulk::scenario::generate(o);
    bool paired = args.paired_first <= s.missions.size();
    for (std::size_t m = 0; m < args.paired_first && paired; ++m)
      paired = hulk::scenario::has_together_pair(s.missions[m], o);
    if (!paired) {
      if (seed == args.last_seed) break;
      continue;
    }
    const auto c = hulk::scenario::counts(s);
    const std::size_t distance =
        c.subtasks > *args.closest ? c.subtasks - *args.closest : *args.closest - c.subtasks;
    if (distance < best_distance) {
      best_distance = distance;
      best_seed = seed;
      best = c;
    }
    if (distance == 0 || seed == args.last_seed) break;
  }
  if (best_distance == static_cast<std::size_t>(-1))
    throw hulk::invalid_argument(
        "no seed in the range pairs the first missions as --paired-first asks");
  std::cout << "seed " << best_seed << ": " << best.tasks << " tasks, " << best.subtasks
            << " subtasks\n";
  return exit_ok;
}

int generate(const arguments& args) {
  hulk::scenario::scenario s = hulk::scenario::generate(args.options);
  s.generated_by = args.command;
  if (!args.out) {
    hulk::scenario::write_scenario(std::cout, s);
    return exit_ok;
  }
  std::ostringstream text;
  hulk::scenario::write_scenario(text, s);
  std::ofstream os(*args.out, std::ios::binary);
  os << text.str();
  if (!os) throw hulk::invalid_argument(*args.out + ": cannot write the file");
  return exit_ok;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const arguments args = parse_arguments(argc, argv);
    if (args.check) return check(*args.check, args.out);
    if (args.closest) return closest(args);
    return generate(args);
  } catch (const bad_arguments& e) {
    std::cerr << "make_scenario: " << e.message << "; " << usage << '\n';
  } catch (const hulk::error& e) {
    std::cerr << "make_scenario: " << e.what() << '\n';
  } catch (const std::bad_alloc&) {
    std::cerr
        << "make_scenario: out of memory (the input or the requested scenario is too large)\n";
  } catch (const std::exception& e) {
    std::cerr << "make_scenario: " << e.what() << '\n';
  }
  return exit_bad_input;
}
