// milp_solve: reads an MPS file (fixed or free format) and solves it with hulk's dense
// LP/MILP solver (hulk::milp::solve: bounded-variable simplex, branch and bound).
//
//   milp_solve FILE.mps [--time-limit S] [--no-presolve] [--marker-integers binary|nonnegative]
//
// The model is presolved first (hulk::milp::solve_presolved, presolve.hpp; --no-presolve
// calls hulk::milp::solve directly). Integer columns between MARKER lines without BOUNDS
// entries are binary, as CBC and GLPK read them (--marker-integers nonnegative: [0, +inf)).
//
// Prints four lines:
//   status: <optimal | infeasible | unbounded | time_limit | ...>
//   objective: <12 significant digits, in the file's sense, offset included>
//   nodes: <branch-and-bound nodes>
//   time_s: <wall-clock seconds of the solve>
// and, when a limit stopped the search of a model with integers, two more:
//   bound: <the proven bound on the optimum, same sense>
//   gap: <|objective - bound| / max(1, |objective|)>
// Without a solution the objective line shows the value of the empty problem: inf for an
// infeasible minimization (-inf when maximizing), -inf for an unbounded one (inf when
// maximizing), and nan when a limit stopped the search before any incumbent.
//
// Exit code: 0 when the model was solved to optimality, 1 when it is infeasible or
// unbounded or the search stopped (limit, numerical trouble), 2 for bad arguments, a bad
// file or a model too large for memory (one line on stderr: "milp_solve: FILE: line L,
// column C: what is wrong" for a malformed file, "milp_solve: FILE: invalid model: ..." for
// one that reads but cannot be solved as given).

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <iomanip>
#include <iostream>
#include <limits>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>

#include "hulk/core/error.hpp"
#include "hulk/core/status.hpp"
#include "hulk/core/stop.hpp"
#include "hulk/milp/model.hpp"
#include "hulk/milp/mps.hpp"
#include "hulk/milp/presolve.hpp"
#include "hulk/milp/result.hpp"
#include "hulk/milp/solve.hpp"

namespace {

constexpr int exit_solved = 0;
constexpr int exit_not_solved = 1;
constexpr int exit_bad_input = 2;

constexpr std::string_view usage =
    "usage: milp_solve FILE.mps [--time-limit SECONDS] [--no-presolve] "
    "[--marker-integers binary|nonnegative]";

struct arguments {
  std::string file;
  std::optional<double> time_limit;
  bool presolve = true;
  hulk::milp::mps_marker_integers marker_integers = hulk::milp::mps_marker_integers::binary;
};

/// Parses the command line; returns nothing after printing a one-line error.
std::optional<arguments> parse_arguments(int argc, char** argv) {
  arguments args;
  for (int k = 1; k < argc; ++k) {
    const std::string_view a = argv[k];
    if (a == "--time-limit") {
      if (k + 1 >= argc) {
        std::cerr << "milp_solve: --time-limit needs a number of seconds; " << usage << '\n';
        return std::nullopt;
      }
      const std::string_view v = argv[++k];
      double seconds = 0.0;
      const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), seconds);
      if (ec != std::errc() || end != v.data() + v.size() || !std::isfinite(seconds) ||
          seconds <= 0.0) {
        std::cerr << "milp_solve: --time-limit takes a positive number of seconds, not '" << v
                  << "'\n";
        return std::nullopt;
      }
      args.time_limit = seconds;
    } else if (a == "--no-presolve") {
      args.presolve = false;
    } else if (a == "--marker-integers") {
      const std::string_view v = k + 1 < argc ? std::string_view(argv[++k]) : std::string_view();
      if (v == "binary") {
        args.marker_integers = hulk::milp::mps_marker_integers::binary;
      } else if (v == "nonnegative") {
        args.marker_integers = hulk::milp::mps_marker_integers::nonnegative;
      } else {
        std::cerr << "milp_solve: --marker-integers takes binary or nonnegative; " << usage
                  << '\n';
        return std::nullopt;
      }
    } else if (!a.empty() && a.front() == '-') {
      std::cerr << "milp_solve: unknown option '" << a << "'; " << usage << '\n';
      return std::nullopt;
    } else if (args.file.empty()) {
      args.file = a;
    } else {
      std::cerr << "milp_solve: more than one file given; " << usage << '\n';
      return std::nullopt;
    }
  }
  if (args.file.empty()) {
    std::cerr << "milp_solve: no MPS file given; " << usage << '\n';
    return std::nullopt;
  }
  return args;
}

double shown_objective(const hulk::milp::model& m, const hulk::milp::solve_result& r) {
  const double inf = std::numeric_limits<double>::infinity();
  const bool minimize = m.sense == hulk::milp::objective_sense::minimize;
  if (r.status == hulk::status::optimal || r.has_incumbent) return r.objective;
  if (r.status == hulk::status::infeasible) return minimize ? inf : -inf;
  if (r.status == hulk::status::unbounded) return minimize ? -inf : inf;
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

int main(int argc, char** argv) {
  const auto args = parse_arguments(argc, argv);
  if (!args) return exit_bad_input;

  hulk::milp::model m;
  hulk::milp::solve_result r;
  try {
    m = hulk::milp::read_mps_file(
        args->file, hulk::milp::mps_read_options{hulk::milp::mps_format::automatic,
                                                 args->marker_integers});
    if (auto problem = hulk::milp::check_model(m)) {
      r.status = hulk::status::invalid_input;
      r.message = *problem;
    } else {
      auto run = [&](const auto& stop) {
        return args->presolve ? hulk::milp::solve_presolved(m, {}, stop)
                              : hulk::milp::solve(m, {}, stop);
      };
      r = args->time_limit ? run(hulk::time_limit(*args->time_limit)) : run(hulk::never_stop{});
    }
  } catch (const hulk::error& e) {
    std::cerr << "milp_solve: " << args->file << ": " << e.what() << '\n';
    return exit_bad_input;
  } catch (const std::bad_alloc&) {
    std::cerr << "milp_solve: " << args->file << ": out of memory (" << m.num_rows() << " rows, "
              << m.num_cols() << " columns read)\n";
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::cerr << "milp_solve: " << args->file << ": " << e.what() << '\n';
    return exit_bad_input;
  }
  if (r.status == hulk::status::invalid_input) {
    std::cerr << "milp_solve: " << args->file << ": invalid model: " << r.message << '\n';
    return exit_bad_input;
  }

  std::cout << "status: " << hulk::to_string(r.status) << '\n'
            << "objective: " << std::setprecision(12) << shown_objective(m, r) << '\n'
            << "nodes: " << r.nodes << '\n'
            << "time_s: " << std::setprecision(6) << r.time_s << '\n';
  // A search stopped by a limit still proves something about the optimum.
  if (m.has_integers() && (r.status == hulk::status::time_limit ||
                           r.status == hulk::status::node_limit ||
                           r.status == hulk::status::iteration_limit)) {
    std::cout << "bound: " << std::setprecision(12) << r.bound << '\n'
              << "gap: " << std::setprecision(6) << r.gap << '\n';
  }
  return r.status == hulk::status::optimal ? exit_solved : exit_not_solved;
}
