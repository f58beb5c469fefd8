// hulk_sim: the paper's experiment (Sec. V) as a headless simulation. The online HULK
// coordinator (hulk::fleet) plans a heterogeneous fleet in the headless world (hulk::sim)
// while missions are released over time, and the paper's metrics (Table I) are printed.
//
//   hulk_sim [SCENARIO.json] [--seed S] [--alpha A] [--time-limit S] [--trace FILE]
//            [--svg DIR] [--check] [--quiet]
//   hulk_sim --verify TRACE.jsonl [SCENARIO.json]
//
// Default scenario: examples/scenarios/paper.json (N = 80, 4 missions). While it runs it
// prints progress (simulated time, missions released / done, subteams, replans) on one
// updating line when stdout is a terminal, plain lines otherwise; then one metric per line.
// --trace writes every record of the coordinator's trace as JSON lines; --svg writes a
// snapshot of the world at each release and a timeline of subteams and agent modes;
// --check runs the independent whole-run checker over the trace; --verify reads a trace file
// back and checks it against the scenario it was run on (exit 0 valid, 1 not). The last
// lines include trace_hash, a hash of the trace without its wall-clock fields: the same
// scenario and seed give the same hash under any build (CI compares g++ and clang++).
// Exit: 0 when every task was done, 1 when tasks were left undone, 2 on bad input.
#include <hulk/fleet.hpp>
#include <hulk/scenario.hpp>
#include <hulk/scenario/run.hpp>
#include <hulk/sim.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "fleet_run_checker.hpp"
#include "scenario_facts.hpp"
#include "scenario_json.hpp"
#include "svg.hpp"

#ifndef HULK_SCENARIO_DIR
#define HULK_SCENARIO_DIR "examples/scenarios"
#endif

namespace {

struct arguments {
  std::string scenario = std::string(HULK_SCENARIO_DIR) + "/paper.json";
  std::optional<std::uint64_t> seed;
  std::optional<double> alpha, time_limit;
  std::string trace, svg, verify;
  bool check = false, quiet = false;
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "hulk_sim: " << why
            << "\nusage: hulk_sim [SCENARIO.json] [--seed S] [--alpha A] [--time-limit S] [--trace FILE] [--svg DIR] "
               "[--check] [--quiet]\n";
  std::exit(2);
}

double number(const std::string& flag, const char* text, double lo, double hi) {
  if (const auto v = cli::number_in(text, lo, hi)) return *v;
  usage(cli::bad_number(flag, text, lo, hi));
}

arguments parse(int argc, char** argv) {
  arguments a;
  bool file = false;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage(s + " needs a value");
      return argv[++i];
    };
    if (s == "--seed") a.seed = static_cast<std::uint64_t>(number(s, value(), 0, 1e15));
    else if (s == "--alpha") a.alpha = number(s, value(), 0, 1);
    else if (s == "--time-limit") a.time_limit = number(s, value(), 0.1, 1e6);
    else if (s == "--trace") a.trace = value();
    else if (s == "--svg") a.svg = value();
    else if (s == "--check") a.check = true;
    else if (s == "--verify") a.verify = value();
    else if (s == "--quiet") a.quiet = true;
    else if (s == "--help" || s == "-h") usage("runs a scenario");
    else if (!s.empty() && s[0] == '-') usage("unknown option '" + s + "'");
    else if (file) usage("one scenario file only");
    else {
      a.scenario = s;
      file = true;
    }
  }
  return a;
}

nlohmann::json to_json(const hulk::fleet::trace_record& r) {
  using kind = hulk::fleet::trace_record::kind;
  nlohmann::json j;
  j["kind"] = std::string(hulk::fleet::to_string(r.what));
  j["time"] = r.time;
  auto ids = [](const auto& v) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& x : v) a.push_back(x.value());
    return a;
  };
  if (r.mission.valid()) j["mission"] = r.mission.value();
  if (r.task.valid()) j["task"] = r.task.value();
  if (r.team.valid()) j["team"] = r.team.value();
  if (!r.agents.empty()) j["agents"] = ids(r.agents);
  if (!r.tasks.empty()) j["tasks"] = ids(r.tasks);
  switch (r.what) {
    case kind::mission_released: {
      j["formula"] = r.text;
      j["names"] = r.names;
      nlohmann::json b = nlohmann::json::array(), g = nlohmann::json::array();
      for (const auto& [x, y] : r.before) b.push_back({x.value(), y.value()});
      for (const auto& grp : r.together) g.push_back(ids(grp));
      j["before"] = b;
      j["together"] = g;
      break;
    }
    case kind::replan:
      j["trigger"] = std::string(hulk::fleet::to_string(r.why));
      j["status"] = std::string(hulk::to_string(r.status));
      j["work"] = r.work;
      j["plan_time_s"] = r.elapsed;
      break;
    case kind::team_formed:
      j["existing"] = r.flag;
      break;
    case kind::task_failed:
      j["reason"] = r.text;
      break;
    case kind::mission_done:
      j["response_time_s"] = r.value;
      j["accepted"] = r.flag;
      break;
    case kind::local_plan:
      j["plan_time_s"] = r.elapsed;
      break;
    default:
      break;
  }
  return j;
}

hulk::fleet::trace_record from_json(const nlohmann::json& j) {
  using kind = hulk::fleet::trace_record::kind;
  hulk::fleet::trace_record r;
  const std::string k = j.at("kind").get<std::string>();
  bool known = false;
  for (int q = 0; q <= static_cast<int>(kind::local_plan); ++q)
    if (hulk::fleet::to_string(static_cast<kind>(q)) == k) {
      r.what = static_cast<kind>(q);
      known = true;
    }
  if (!known) throw std::runtime_error("unknown record kind '" + k + "'");
  r.time = j.at("time").get<double>();
  if (j.contains("mission")) r.mission = hulk::mission_id{j["mission"].get<unsigned>()};
  if (j.contains("task")) r.task = hulk::task_id{j["task"].get<unsigned>()};
  if (j.contains("team")) r.team = hulk::team_id{j["team"].get<unsigned>()};
  if (j.contains("agents"))
    for (const auto& a : j["agents"]) r.agents.push_back(hulk::agent_id{a.get<unsigned>()});
  if (j.contains("tasks"))
    for (const auto& t : j["tasks"]) r.tasks.push_back(hulk::task_id{t.get<unsigned>()});
  if (j.contains("names"))
    for (const auto& n : j["names"]) r.names.push_back(n.get<std::string>());
  if (j.contains("formula")) r.text = j["formula"].get<std::string>();
  if (j.contains("before"))
    for (const auto& b : j["before"]) r.before.emplace_back(hulk::task_id{b[0].get<unsigned>()}, hulk::task_id{b[1].get<unsigned>()});
  if (j.contains("together"))
    for (const auto& g : j["together"]) {
      std::vector<hulk::task_id> group;
      for (const auto& t : g) group.push_back(hulk::task_id{t.get<unsigned>()});
      r.together.push_back(std::move(group));
    }
  if (j.contains("accepted")) r.flag = j["accepted"].get<bool>();
  if (j.contains("response_time_s")) r.value = j["response_time_s"].get<double>();
  return r;
}

/// What the checker needs to know beyond the trace: the fleet's capabilities and each
/// released task's proposition and requirement (from the scenario).
int report(const std::vector<std::string>& problems) {
  std::cout << "trace_check: " << (problems.empty() ? "ok" : "FAILED") << '\n';
  for (const auto& p : problems) std::cout << "  " << p << '\n';
  return problems.empty() ? 0 : 1;
}

struct observer {
  const arguments& args;
  const hulk::scenario::scenario& spec;
  std::ofstream trace_file;
  std::vector<hulk::fleet::trace_record> records;
  std::uint64_t trace_hash = 0xcbf29ce484222325ULL;  ///< FNV-1a 64 of the trace (see on_trace)
  bool tty = false;
  double last_line = -1e9;
  hulk_sim::timeline timeline;
  std::vector<double> releases;
  int snapshots = 0;

  void on_trace(const hulk::fleet::trace_record& r) {
    auto j = to_json(r);
    if (trace_file) trace_file << j.dump() << '\n';
    if (args.check) records.push_back(r);
    // The trace hash covers every record but its wall-clock fields, so that two builds (or
    // two machines) given the same scenario and seed must print the same hash.
    j.erase("plan_time_s");
    for (const unsigned char c : j.dump() + '\n') trace_hash = (trace_hash ^ c) * 0x100000001b3ULL;
  }

  template <class View>
  std::size_t type_of(const View& v, hulk::agent_id a) const {
    (void)v;
    return hulk::scenario::type_of_agent(spec, a);
  }

  template <class View>
  void on_release(const View& v, const hulk::fleet::release_result&) {
    releases.push_back(v.world.now());
    if (args.svg.empty()) return;
    hulk_sim::snapshot s;
    s.time = v.world.now();
    s.width = spec.world.width;
    s.height = spec.world.height;
    s.bases = spec.bases;
    for (const auto& t : spec.fleet) s.type_names.push_back(t.name);
    const auto& graph = v.coordinator.graph();
    for (std::size_t t = 0; t < graph.task_count(); ++t) {
      const hulk::task_id id{t};
      const auto& p = graph.payload(id);
      const int kind = p.kind == hulk::task_kind::static_known ? 0 : p.kind == hulk::task_kind::static_unknown ? 1 : 2;
      const auto st = graph.state(id);
      const int state = st == hulk::task::task_state::pending     ? 0
                        : st == hulk::task::task_state::executing ? 1
                        : st == hulk::task::task_state::finished  ? 2
                                                                  : 3;
      s.regions.push_back({p.area.center, p.area.radius, p.name, kind, state});
    }
    for (const auto& a : v.world.agents()) {
      hulk_sim::snapshot::agent x;
      x.pos = a.pos;
      x.type = static_cast<int>(type_of(v, a.id));
      x.mode = static_cast<int>(a.activity);
      if (const auto* e = a.current()) {
        x.has_goal = true;
        x.goal = e->goal;
      }
      s.agents.push_back(x);
    }
    for (const auto& [id, t] : v.coordinator.teams()) {
      if (!t.current.valid()) continue;
      hulk_sim::snapshot::team team;
      team.region = graph.payload(t.current).area.center;
      for (auto a : t.crew) team.members.push_back(v.world.agent(a).pos);
      s.teams.push_back(std::move(team));
    }
    std::ofstream out(args.svg + "/snapshot_" + std::to_string(snapshots++) + ".svg");
    out << hulk_sim::snapshot_svg(s);
  }

  template <class View>
  void on_progress(const View& v) {
    // Timeline sample (every progress call: once per simulated second).
    const auto sample = v.world.activity_sample();
    std::array<double, 5> modes{};
    for (std::size_t k = 0; k < 5; ++k) modes[k] = static_cast<double>(sample.overall.agents[k]);
    timeline.time.push_back(v.world.now());
    timeline.modes.push_back(modes);
    std::vector<double> types(spec.fleet.size(), 0.0);
    double teams = 0;
    for (const auto& [id, t] : v.coordinator.teams()) {
      ++teams;
      for (auto a : t.current.valid() ? t.crew : t.members) types[type_of(v, a)] += 1.0;
    }
    timeline.teams.push_back(teams);
    timeline.by_type.push_back(types);
    if (args.quiet) return;
    std::size_t done = 0;
    for (const auto& [id, m] : v.coordinator.missions()) done += m.done < hulk::infinity;
    std::ostringstream line;
    line << std::fixed << std::setprecision(1) << "t = " << v.world.now() << " s, missions " << v.released << " released / "
         << done << " done, subteams " << teams << ", replans " << v.coordinator.statistics().replans;
    if (tty) {
      std::cout << '\r' << line.str() << "   " << std::flush;
    } else if (v.world.now() >= last_line + 10.0) {
      std::cout << line.str() << '\n';
      last_line = v.world.now();
    }
  }
};

}  // namespace

int main(int argc, char** argv) {
  const arguments args = parse(argc, argv);
  hulk::scenario::scenario spec;
  try {
    spec = hulk::scenario::read_scenario(args.scenario);
  } catch (const std::exception& e) {
    std::cerr << "hulk_sim: " << e.what() << '\n';
    return 2;
  }
  if (!args.verify.empty()) {
    std::ifstream in(args.verify);
    if (!in) {
      std::cerr << "hulk_sim: cannot open " << args.verify << '\n';
      return 2;
    }
    std::vector<hulk::fleet::trace_record> records;
    std::string line;
    std::size_t n = 0;
    try {
      while (std::getline(in, line)) {
        ++n;
        if (!line.empty()) records.push_back(from_json(nlohmann::json::parse(line)));
      }
      return report(fleet_harness::check_run(records, fleet_harness::facts_of(spec, records)));
    } catch (const std::exception& e) {
      std::cerr << "hulk_sim: " << args.verify << ", line " << n << ": " << e.what() << '\n';
      return 2;
    }
  }
  if (!args.svg.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(args.svg, ec);
    if (ec) {
      std::cerr << "hulk_sim: cannot create " << args.svg << ": " << ec.message() << '\n';
      return 2;
    }
  }
  observer obs{args, spec, {}, {}, 0xcbf29ce484222325ULL, static_cast<bool>(isatty(fileno(stdout))), -1e9, {}, {}, 0};
  if (!args.trace.empty()) {
    obs.trace_file.open(args.trace);
    if (!obs.trace_file) {
      std::cerr << "hulk_sim: cannot write " << args.trace << '\n';
      return 2;
    }
  }
  hulk::scenario::run_options ro;
  ro.seed = args.seed;
  ro.alpha = args.alpha;
  ro.time_limit = args.time_limit;
  const auto c = hulk::scenario::counts(spec);
  if (!args.quiet)
    std::cout << "scenario: " << spec.name << " (" << c.agents << " agents, " << c.missions << " missions, " << c.tasks
              << " tasks, " << c.subtasks << " subtasks)\n";
  hulk::scenario::run_metrics m;
  try {
    m = hulk::scenario::run(spec, ro, obs);
  } catch (const std::exception& e) {
    std::cerr << "\nhulk_sim: " << e.what() << '\n';
    return 2;
  }
  if (obs.tty && !args.quiet) std::cout << '\n';
  std::cout << std::fixed << std::setprecision(3);
  std::cout << "response_time_s: " << m.response_time << '\n';
  std::cout << "plan_time_mean_s: " << m.plan_time_mean << '\n';
  std::cout << "plan_time_max_s: " << m.plan_time_max << '\n';
  std::cout << "local_plan_time_mean_s: " << m.local_plan_time_mean << '\n';
  std::cout << std::setprecision(1) << "agents_T_W_X: " << m.travelling << '/' << m.waiting << '/' << m.executing;
  for (std::size_t t = 0; t < spec.fleet.size(); ++t)
    std::cout << (t == 0 ? " (" : ", ") << spec.fleet[t].name << ' ' << m.by_type[t][0] << '/' << m.by_type[t][1] << '/'
              << m.by_type[t][2] << (t + 1 == spec.fleet.size() ? ")" : "");
  std::cout << '\n';
  std::cout << "success_rate_pct: " << m.success_rate << '\n';
  std::cout << "replans: " << m.replans << '\n';
  std::cout << "missions_done: " << m.missions_done << '/' << m.missions << '\n';
  if (!args.quiet) {
    std::cout << "tasks_done: " << m.tasks_done << '/' << m.tasks << " (" << m.subtasks << " subtasks, " << m.tasks_failed
              << " failed)\n";
    std::cout << "agents_failed: " << m.failures << '\n';
    std::cout << "simulated_s: " << m.end_time << "\nwall_s: " << std::setprecision(2) << m.wall_time << '\n';
  }
  {
    std::ostringstream hash;
    hash << std::hex << std::setw(16) << std::setfill('0') << obs.trace_hash;
    std::cout << "trace_hash: " << hash.str() << '\n';
  }
  if (!args.svg.empty()) {
    obs.timeline.releases = obs.releases;
    obs.timeline.agents = static_cast<double>(m.agents);
    for (const auto& t : spec.fleet) obs.timeline.type_names.push_back(t.name);
    std::ofstream out(args.svg + "/timeline.svg");
    out << hulk_sim::timeline_svg(obs.timeline);
  }
  if (args.check) {
    if (report(fleet_harness::check_run(obs.records, fleet_harness::facts_of(spec, obs.records))) != 0) return 1;
  }
  if (!m.all_accepted) {
    std::cout << "warning: a mission's executed order was not accepted by its automaton\n";
    return 1;
  }
  return m.complete ? 0 : 1;
}
