// compare: Table I of the paper (Sec. V-C). HULK's method and its six baselines (C-MILP-1,
// C-MILP-2, SAMP-1, SAMP-2, Inf-H, Greedy) on the same scenario, world and seeds; every run
// is checked by the whole-run checker; the table shows mean +- sd over the seeds next to
// the paper's figures.
//
//   compare [SCENARIO.json] [--seeds N] [--methods LIST] [--backend hulk|cbc] [--csv FILE]
//           [--svg DIR] [--milp-nodes N] [--milp-seconds S] [--samples N] [--inf-h-nodes N]
//           [--time-limit S] [--quiet]
//
// Default scenario: examples/scenarios/paper.json; seeds 1..N (default 5). LIST is a comma
// list of method names (ours, c-milp-1, c-milp-2, samp-1, samp-2, inf-h, greedy). Exit: 0
// when every run passed the checker, 1 otherwise, 2 on bad input.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"
#include "methods.hpp"
#include "scenario_json.hpp"

#ifndef HULK_SCENARIO_DIR
#define HULK_SCENARIO_DIR "examples/scenarios"
#endif

namespace {

struct arguments {
  std::string scenario = std::string(HULK_SCENARIO_DIR) + "/paper.json";
  std::size_t seeds = 5;
  std::vector<compare::method> methods = compare::all_methods();
  compare::budgets budgets;
  std::string csv, svg;
  std::optional<double> time_limit;
  bool quiet = false;
};

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "compare: " << why
            << "\nusage: compare [SCENARIO.json] [--seeds N] [--methods LIST] [--backend hulk|cbc] [--csv FILE] "
               "[--svg DIR] [--milp-nodes N] [--milp-seconds S] [--samples N] [--inf-h-nodes N] [--time-limit S] "
               "[--quiet]\n";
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
    if (s == "--seeds") a.seeds = static_cast<std::size_t>(number(s, value(), 1, 1000));
    else if (s == "--methods") {
      a.methods.clear();
      std::string list = value(), item;
      std::istringstream in(list);
      while (std::getline(in, item, ',')) {
        const auto m = compare::parse_method(item);
        if (!m) usage("unknown method '" + item + "' (ours, c-milp-1, c-milp-2, samp-1, samp-2, inf-h, greedy)");
        a.methods.push_back(*m);
      }
      if (a.methods.empty()) usage("--methods needs at least one method");
    } else if (s == "--backend") {
      a.budgets.backend = value();
      if (a.budgets.backend != "hulk" && a.budgets.backend != "cbc") usage("--backend is hulk or cbc");
      if (a.budgets.backend == "cbc" && !compare::have_cbc())
        usage("--backend cbc: this build has no CBC (install coinor-libcbc-dev and reconfigure)");
    } else if (s == "--csv") a.csv = value();
    else if (s == "--svg") a.svg = value();
    else if (s == "--milp-nodes") a.budgets.milp_nodes = static_cast<std::size_t>(number(s, value(), 1, 1e9));
    else if (s == "--milp-seconds") a.budgets.milp_seconds = number(s, value(), 0.01, 1e5);
    else if (s == "--samples") a.budgets.samples = static_cast<std::size_t>(number(s, value(), 1, 1e9));
    else if (s == "--inf-h-nodes") a.budgets.inf_h_nodes = static_cast<std::size_t>(number(s, value(), 1, 1e10));
    else if (s == "--time-limit") a.time_limit = number(s, value(), 0.1, 1e6);
    else if (s == "--quiet") a.quiet = true;
    else if (s == "--help" || s == "-h") usage("compares the seven methods");
    else if (!s.empty() && s[0] == '-') usage("unknown option '" + s + "'");
    else if (file) usage("one scenario file only");
    else {
      a.scenario = s;
      file = true;
    }
  }
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  const arguments args = parse(argc, argv);
  hulk::scenario::scenario spec;
  try {
    spec = hulk::scenario::read_scenario(args.scenario);
  } catch (const std::exception& e) {
    std::cerr << "compare: " << e.what() << '\n';
    return 2;
  }
  std::ofstream csv;
  if (!args.csv.empty()) {
    csv.open(args.csv);
    if (!csv) {
      std::cerr << "compare: cannot write " << args.csv << '\n';
      return 2;
    }
    compare::write_csv_header(csv);
  }
  if (!args.svg.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(args.svg, ec);
    if (ec) {
      std::cerr << "compare: cannot create " << args.svg << ": " << ec.message() << '\n';
      return 2;
    }
  }
  std::cout << "scenario: " << args.scenario << " (" << hulk::scenario::initial_fleet(spec).size() << " agents, "
            << spec.missions.size() << " missions), seeds 1.." << args.seeds << '\n'
            << compare::describe(args.budgets) << '\n';
  std::vector<compare::series> rows;
  std::vector<compare::paper_row> paper;
  bool all_valid = true;
  for (compare::method m : args.methods) {
    compare::series row;
    row.label = compare::name(m);
    if (m == compare::method::c_milp_1 || m == compare::method::c_milp_2) row.label += " [" + args.budgets.backend + "]";
    for (std::size_t k = 1; k <= args.seeds; ++k) {
      hulk::scenario::run_options ro;
      ro.seed = k;
      ro.time_limit = args.time_limit;
      compare::outcome o = compare::run_method(m, spec, ro, args.budgets);
      if (!args.quiet)
        std::cout << "  " << row.label << " seed " << k << ": response " << compare::fmt(o.metrics.response_time, 1)
                  << " s, plan " << compare::fmt(o.metrics.plan_time_mean, 3) << " / "
                  << compare::fmt(o.metrics.plan_time_max, 3) << " s (" << o.metrics.plan_calls_at_limit << " of "
                  << o.metrics.plan_calls << " calls at budget), success "
                  << compare::fmt(o.metrics.success_rate, 1) << " %, missions " << o.metrics.missions_done << "/"
                  << o.metrics.missions << ", wall " << compare::fmt(o.metrics.wall_time, 1) << " s, checker "
                  << (o.problems.empty() ? "ok" : "FAILED") << std::endl;
      for (const auto& p : o.problems) std::cout << "    " << p << '\n';
      all_valid = all_valid && o.problems.empty();
      if (csv) compare::write_csv_row(csv, compare::name(m), k, spec.method.alpha, o);
      row.runs.push_back(std::move(o));
    }
    rows.push_back(std::move(row));
    paper.push_back(compare::paper_table1(m));
  }
  std::cout << "\nTable I (mean +- sd over " << args.seeds << " seeds; 'paper' rows: the paper's Table I)\n";
  compare::print_table(std::cout, rows, paper);
  if (!args.svg.empty()) {
    using M = hulk::scenario::run_metrics;
    struct chart {
      const char* file;
      const char* title;
      double M::*field;
      double compare::paper_row::*paper_field;
    };
    const chart charts[] = {
        {"response_time.svg", "response time [s]", &M::response_time, &compare::paper_row::response},
        {"plan_time_mean.svg", "mean plan time [s]", &M::plan_time_mean, &compare::paper_row::plan_mean},
        {"plan_time_max.svg", "max plan time [s]", &M::plan_time_max, &compare::paper_row::plan_max},
        {"travelling.svg", "travelling agents", &M::travelling, &compare::paper_row::t},
        {"waiting.svg", "waiting agents", &M::waiting, &compare::paper_row::w},
        {"executing.svg", "executing agents", &M::executing, &compare::paper_row::x},
        {"success_rate.svg", "success rate [%]", &M::success_rate, &compare::paper_row::success},
    };
    for (const chart& c : charts) {
      std::vector<std::string> labels;
      std::vector<compare::stat> values;
      std::vector<std::optional<double>> ref;
      for (std::size_t i = 0; i < rows.size(); ++i) {
        labels.push_back(compare::name(args.methods[i]));
        values.push_back(compare::summarize(rows[i].get(c.field)));
        if (paper[i].plan_text.empty() || c.paper_field == &compare::paper_row::response ||
            c.paper_field == &compare::paper_row::success || c.paper_field == &compare::paper_row::t ||
            c.paper_field == &compare::paper_row::w || c.paper_field == &compare::paper_row::x)
          ref.push_back(paper[i].*c.paper_field);
        else
          ref.push_back(std::nullopt);
      }
      compare::write_bar_chart((std::filesystem::path(args.svg) / c.file).string(), c.title, labels, values, ref);
    }
    std::cout << "svg: " << args.svg << '\n';
  }
  std::cout << "checker: " << (all_valid ? "every run ok" : "INVALID RUNS (see above)") << '\n';
  return all_valid ? 0 : 1;
}
