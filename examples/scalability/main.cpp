// scalability: Table II of the paper (Sec. V-D). HULK's method on the larger fleets, N = 120
// (scale120.json) and N = 150 (scale150.json), at failure rates alpha = 0.05 and 0.1, over
// N seeds; every run is checked by the whole-run checker; mean +- sd next to the paper's.
//
//   scalability [--seeds N] [--scenarios DIR] [--csv FILE] [--time-limit S] [--quiet]
//
// Exit: 0 when every run passed the checker, 1 otherwise, 2 on bad input.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli.hpp"
#include "methods.hpp"
#include "scenario_json.hpp"

#ifndef HULK_SCENARIO_DIR
#define HULK_SCENARIO_DIR "examples/scenarios"
#endif

namespace {

[[noreturn]] void usage(const std::string& why) {
  std::cerr << "scalability: " << why
            << "\nusage: scalability [--seeds N] [--scenarios DIR] [--csv FILE] [--time-limit S] [--quiet]\n";
  std::exit(2);
}

double number(const std::string& flag, const char* text, double lo, double hi) {
  if (const auto v = cli::number_in(text, lo, hi)) return *v;
  usage(cli::bad_number(flag, text, lo, hi));
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t seeds = 5;
  std::string dir = HULK_SCENARIO_DIR, csv_path;
  std::optional<double> time_limit;
  bool quiet = false;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) usage(s + " needs a value");
      return argv[++i];
    };
    if (s == "--seeds") seeds = static_cast<std::size_t>(number(s, value(), 1, 1000));
    else if (s == "--scenarios") dir = value();
    else if (s == "--csv") csv_path = value();
    else if (s == "--time-limit") time_limit = number(s, value(), 0.1, 1e6);
    else if (s == "--quiet") quiet = true;
    else if (s == "--help" || s == "-h") usage("Table II");
    else usage("unknown argument '" + s + "'");
  }
  std::ofstream csv;
  if (!csv_path.empty()) {
    csv.open(csv_path);
    if (!csv) {
      std::cerr << "scalability: cannot write " << csv_path << '\n';
      return 2;
    }
    compare::write_csv_header(csv);
  }
  struct config {
    const char* file;
    double alpha;
    compare::paper_row paper;
  };
  const config configs[] = {
      {"scale120", 0.05, {"N=120 M=50 J=824 a=0.05", 95, 1.6, 4.6, 33, 10, 39, 100, ""}},
      {"scale120", 0.1, {"N=120 M=50 J=824 a=0.1", 102, 1.7, 4.9, 26, 9, 35, 100, ""}},
      {"scale150", 0.05, {"N=150 M=80 J=1319 a=0.05", 153, 1.8, 5.1, 37, 12, 37, 100, ""}},
      {"scale150", 0.1, {"N=150 M=80 J=1319 a=0.1", 165, 2.1, 6.2, 12, 11, 34, 97, ""}},
  };
  const compare::budgets budgets;
  std::cout << "Table II: HULK's method, seeds 1.." << seeds << "; " << compare::describe(budgets) << '\n';
  std::vector<compare::series> rows;
  std::vector<compare::paper_row> paper;
  bool all_valid = true;
  for (const config& c : configs) {
    hulk::scenario::scenario spec;
    const std::string path = dir + "/" + c.file + ".json";
    try {
      spec = hulk::scenario::read_scenario(path);
    } catch (const std::exception& e) {
      std::cerr << "scalability: " << e.what() << '\n';
      return 2;
    }
    std::size_t tasks = 0, subtasks = 0;
    for (const auto& m : spec.missions)
      for (const auto& t : m.tasks) {
        ++tasks;
        subtasks += t.subtasks.size();
      }
    compare::series row;
    row.label = "N=" + std::to_string(hulk::scenario::initial_fleet(spec).size()) + " M=" + std::to_string(tasks) +
                " J=" + std::to_string(subtasks) + " a=" + compare::fmt(c.alpha, 2);
    for (std::size_t k = 1; k <= seeds; ++k) {
      hulk::scenario::run_options ro;
      ro.seed = k;
      ro.alpha = c.alpha;
      ro.time_limit = time_limit;
      compare::outcome o = compare::run_method(compare::method::hulk, spec, ro, budgets);
      if (!quiet)
        std::cout << "  " << row.label << " seed " << k << ": response " << compare::fmt(o.metrics.response_time, 1)
                  << " s, plan " << compare::fmt(o.metrics.plan_time_mean, 3) << " / "
                  << compare::fmt(o.metrics.plan_time_max, 3) << " s, failures " << o.metrics.failures
                  << ", success " << compare::fmt(o.metrics.success_rate, 1) << " %, checker "
                  << (o.problems.empty() ? "ok" : "FAILED") << std::endl;
      for (const auto& p : o.problems) std::cout << "    " << p << '\n';
      all_valid = all_valid && o.problems.empty();
      if (csv) compare::write_csv_row(csv, std::string(c.file), k, c.alpha, o);
      row.runs.push_back(std::move(o));
    }
    rows.push_back(std::move(row));
    paper.push_back(c.paper);
  }
  std::cout << "\nTable II (mean +- sd over " << seeds << " seeds; 'paper' rows: the paper's Table II)\n";
  compare::print_table(std::cout, rows, paper);
  std::cout << "checker: " << (all_valid ? "every run ok" : "INVALID RUNS (see above)") << '\n';
  return all_valid ? 0 : 1;
}
