// Microbenchmarks of hulk's dense LP/MILP solver. Time per solve (Google Benchmark's
// default unit), with counters: simplex pivots per second (`pivots/s`), branch-and-bound
// nodes per second (`nodes/s`), and per-solve pivots and nodes.
//
//   BM_Simplex/<n>     random dense n x n LP (max c'x, A x <= b, x >= 0, entries in [1, 10])
//   BM_Knapsack/<n>    0-1 knapsack with n items, weakly correlated weights and values
//   BM_Assignment/<n>  n x n assignment as a 0-1 program (n^2 binaries, 2n equality rows)
//   BM_LargeLp/<kind>/2000  issue 11's resource limits at 2000 rows and 2000 columns, one
//                      solve under a 60 s time limit: kind 0 a seeded feasible bounded dense
//                      LP (as BM_Simplex), kind 1 a sparse transportation-like LP (1000
//                      sources, 1000 sinks, 2000 arcs). Counters: `optimal` (1, or 0 when the
//                      time limit stopped it), `pivots`, `model_MiB` (the model's dense
//                      arrays), `solve_MiB` (the solver's estimated peak beyond the model,
//                      `dense_solve_bytes`, checked against `lp_options::memory_budget`) and
//                      `peak_rss_MiB` (the process's peak resident set so far, Linux).
//   BM_Instance/<file>/<config>  one shared netlib/MIPLIB file (tests/data/milp_instances),
//                      one solve per iteration, before and after issue 12 in the same build:
//                      config 0 = `solve` with the options of the solver before issue 12:
//                      Gomory cuts only (no covers, MIR or aggregated MIR), 8 cut rounds, at
//                      most 1x the rows in cuts, no RINS, refactorization every 64 updates,
//                      no presolve (what options cannot turn off stays: the aged cut pool,
//                      the stall rule, the cut safety margin and the clean-up LP); config 1
//                      = `solve_presolved` with the defaults (what milp_solve runs). 20 s
//                      time limit. Counters: `optimal`, `nodes`; the label gives the objective.
//   BM_Backends_<family>  hulk vs cbc on one examples/milp_generate family (only when built
//                      with hulk::cbc); described at its definition below.
#include <benchmark/benchmark.h>

#include <hulk/milp.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#if defined(__linux__)
#include <sys/resource.h>
#endif

#if HULK_HAVE_CBC
#include <hulk/milp/cbc.hpp>

#include "milp_families.hpp"
#endif

namespace {

using hulk::infinity;
using namespace hulk::milp;

model dense_lp(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> a(1.0, 10.0), c(1.0, 20.0);
  model_builder b("dense", objective_sense::maximize);
  std::vector<std::size_t> x;
  for (int j = 0; j < n; ++j) x.push_back(b.add_variable({.cost = c(rng)}));
  for (int i = 0; i < n; ++i) {
    std::vector<term> row;
    for (int j = 0; j < n; ++j) row.push_back({x[static_cast<std::size_t>(j)], a(rng)});
    b.add_row(-infinity, row, 100.0 * n);
  }
  return b.build();
}

model knapsack(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> w(10, 100), noise(-10, 10);
  model_builder b("knapsack", objective_sense::maximize);
  std::vector<term> row;
  double total = 0;
  for (int i = 0; i < n; ++i) {
    const int wi = w(rng);
    total += wi;
    const auto v = b.add_variable({.upper = 1, .cost = double(wi + 10 + noise(rng)), .integer = true});
    row.push_back({v, double(wi)});
  }
  b.add_row(-infinity, row, std::floor(total / 2));
  return b.build();
}

model assignment(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> c(1, 100);
  model_builder b("assignment");
  std::vector<std::size_t> x;
  for (int k = 0; k < n * n; ++k)
    x.push_back(b.add_variable({.upper = 1, .cost = double(c(rng)), .integer = true}));
  for (int i = 0; i < n; ++i) {
    std::vector<term> row, col;
    for (int j = 0; j < n; ++j) {
      row.push_back({x[static_cast<std::size_t>(i * n + j)], 1});
      col.push_back({x[static_cast<std::size_t>(j * n + i)], 1});
    }
    b.add_row(1, row, 1);
    b.add_row(1, col, 1);
  }
  return b.build();
}

void report(benchmark::State& state, double pivots, double nodes, double solves) {
  state.counters["pivots/s"] = benchmark::Counter(pivots, benchmark::Counter::kIsRate);
  state.counters["nodes/s"] = benchmark::Counter(nodes, benchmark::Counter::kIsRate);
  state.counters["pivots"] = pivots / std::max(solves, 1.0);
  state.counters["nodes"] = nodes / std::max(solves, 1.0);
}

void BM_Simplex(benchmark::State& state) {
  const model m = dense_lp(static_cast<int>(state.range(0)), 1);
  double pivots = 0, solves = 0;
  for (auto _ : state) {
    const auto r = solve_lp(m);
    if (r.status != hulk::status::optimal) state.SkipWithError("LP not optimal");
    pivots += static_cast<double>(r.iterations);
    ++solves;
  }
  report(state, pivots, 0, solves);
}
BENCHMARK(BM_Simplex)->Arg(50)->Arg(100)->Arg(200)->Arg(300)->Unit(benchmark::kMillisecond);

void BM_Knapsack(benchmark::State& state) {
  const model m = knapsack(static_cast<int>(state.range(0)), 2);
  double pivots = 0, nodes = 0, solves = 0;
  for (auto _ : state) {
    const auto r = solve(m);
    if (r.status != hulk::status::optimal) state.SkipWithError("knapsack not optimal");
    pivots += static_cast<double>(r.iterations);
    nodes += static_cast<double>(r.nodes);
    ++solves;
  }
  report(state, pivots, nodes, solves);
}
BENCHMARK(BM_Knapsack)->Arg(20)->Arg(50)->Arg(100)->Arg(200)->Unit(benchmark::kMillisecond);

void BM_Assignment(benchmark::State& state) {
  const model m = assignment(static_cast<int>(state.range(0)), 3);
  double pivots = 0, nodes = 0, solves = 0;
  for (auto _ : state) {
    const auto r = solve(m);
    if (r.status != hulk::status::optimal) state.SkipWithError("assignment not optimal");
    pivots += static_cast<double>(r.iterations);
    nodes += static_cast<double>(r.nodes);
    ++solves;
  }
  report(state, pivots, nodes, solves);
}
BENCHMARK(BM_Assignment)->Arg(5)->Arg(10)->Arg(20)->Arg(30)->Unit(benchmark::kMillisecond);

// Transportation-like and sparse: arc j runs from source j mod s to sink (j + j / s) mod s
// (two arcs per source and per sink); sources ship at most 2, sinks need at least 1, costs
// are positive: feasible (every arc at 1/2) and bounded.
model transport_lp(int rows, unsigned seed) {
  const int s = rows / 2;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> c(1.0, 20.0);
  model_builder b("transport");
  std::vector<std::vector<term>> out(static_cast<std::size_t>(s)), in(static_cast<std::size_t>(s));
  for (int j = 0; j < rows; ++j) {
    const auto x = b.add_variable({.cost = c(rng)});
    out[static_cast<std::size_t>(j % s)].push_back({x, 1.0});
    in[static_cast<std::size_t>((j + j / s) % s)].push_back({x, 1.0});
  }
  for (const auto& row : out) b.add_row(-infinity, row, 2.0);
  for (const auto& row : in) b.add_row(1.0, row, infinity);
  return b.build();
}

double peak_rss_mib() {
#if defined(__linux__)
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) == 0) return static_cast<double>(usage.ru_maxrss) / 1024.0;
#endif
  return 0.0;
}

void BM_LargeLp(benchmark::State& state) {
  const int n = static_cast<int>(state.range(1));
  const model m = state.range(0) == 0 ? dense_lp(n, 1) : transport_lp(n, 4);
  constexpr double mib = 1024.0 * 1024.0;
  double pivots = 0, optimal = 0;
  for (auto _ : state) {
    const auto r = solve_lp(m, {}, hulk::time_limit(60.0));
    if (r.status != hulk::status::optimal && r.status != hulk::status::time_limit)
      state.SkipWithError("large LP neither optimal nor stopped by its time limit");
    pivots = static_cast<double>(r.iterations);
    optimal = r.status == hulk::status::optimal ? 1.0 : 0.0;
  }
  state.counters["optimal"] = optimal;
  state.counters["pivots"] = pivots;
  state.counters["model_MiB"] = static_cast<double>(dense_model_bytes(m.num_rows(), m.num_cols())) / mib;
  state.counters["solve_MiB"] =
      static_cast<double>(dense_solve_bytes(m.num_rows(), m.num_cols(), count_nonzeros(m))) / mib;
  state.counters["peak_rss_MiB"] = peak_rss_mib();
}
BENCHMARK(BM_LargeLp)
    ->ArgNames({"kind", "n"})
    ->Args({0, 2000})
    ->Args({1, 2000})
    ->Iterations(1)
    ->Unit(benchmark::kSecond);

// ---- shared instances, before and after issue 12 --------------------------------------
const char* const instance_files[] = {"egout", "flugpl", "gt2", "rgn", "stein27", "enigma",
                                      "misc03", "dcmulti", "blend2", "bell5", "vpm2",
                                      "pp08a", "modglob", "degen2"};

void BM_Instance(benchmark::State& state) {
  const std::string name = instance_files[state.range(0)];
  const model m = read_mps_file(std::string(HULK_BENCH_INSTANCE_DIR) + "/" + name + ".mps");
  const bool after = state.range(1) == 1;
  milp_options o;
  if (!after) {
    o.cover_cuts = false;
    o.mir_cuts = false;
    o.aggregated_mir_cuts = false;
    o.cut_rounds = 8;
    o.cut_max_rows_factor = 1.0;
    o.rins_frequency = 0;
    o.lp.refactor_interval = 64;
  }
  solve_result r;
  for (auto _ : state) {
    const hulk::time_limit limit(20.0);
    r = after ? solve_presolved(m, o, limit) : solve(m, o, limit);
  }
  state.SetLabel(name + (after ? " defaults, presolved" : " issue-11 options") + " obj " +
                 std::to_string(r.objective));
  state.counters["optimal"] = r.status == hulk::status::optimal ? 1.0 : 0.0;
  state.counters["nodes"] = static_cast<double>(r.nodes);
}
void instance_args(benchmark::internal::Benchmark* b) {
  for (int k = 0; k < static_cast<int>(std::size(instance_files)); ++k)
    for (int after : {0, 1}) b->Args({k, after});
}
BENCHMARK(BM_Instance)->Apply(instance_args)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

#if HULK_HAVE_CBC
// ---- hulk vs cbc, side by side -------------------------------------------------------
//   BM_Backends_<family>  the same seeded instances of one examples/milp_generate family
//                         (three seeds, sizes in the family's lower range) solved by both
//                         backends in every iteration. Counters: `hulk_s` and `cbc_s`,
//                         wall seconds per pass over the instances (each backend's own
//                         `time_s`), and `ratio` = hulk_s / cbc_s (below 1: hulk is faster).
//                         A status or objective disagreement (relative 1e-6) is an error.
namespace {

void compare_backends(benchmark::State& state, const std::vector<model>& instances) {
  const dense_solver hulk_solver;
  const cbc_solver cbc;
  double hulk_s = 0, cbc_s = 0, passes = 0;
  for (auto _ : state) {
    for (const model& m : instances) {
      const auto h = hulk_solver.solve(m, {});
      const auto c = cbc.solve(m, {});
      hulk_s += h.time_s;
      cbc_s += c.time_s;
      const bool agree =
          h.status == c.status &&
          (h.status != hulk::status::optimal ||
           std::abs(h.objective - c.objective) <= 1e-6 * std::max(1.0, std::abs(c.objective)));
      if (!agree) {
        state.SkipWithError(("backends disagree on " + m.name).c_str());
        return;
      }
    }
    ++passes;
  }
  passes = std::max(passes, 1.0);
  state.counters["hulk_s"] = hulk_s / passes;
  state.counters["cbc_s"] = cbc_s / passes;
  state.counters["ratio"] = cbc_s > 0 ? hulk_s / cbc_s : 0.0;
  state.counters["instances"] = static_cast<double>(instances.size());
}

std::vector<model> seeded(const std::function<model(std::uint64_t)>& make) {
  std::vector<model> out;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) out.push_back(make(seed));
  return out;
}

void BM_Backends_lp(benchmark::State& state) {
  compare_backends(state, seeded([](std::uint64_t s) { return milp_families::dense_lp(50, 50, s * 1000 + 50); }));
}
void BM_Backends_knapsack(benchmark::State& state) {
  compare_backends(state, seeded([](std::uint64_t s) { return milp_families::knapsack(50, s * 1000 + 50); }));
}
void BM_Backends_mknapsack(benchmark::State& state) {
  compare_backends(state, seeded([](std::uint64_t s) { return milp_families::multi_knapsack(5, 30, s * 1000 + 65); }));
}
void BM_Backends_setcover(benchmark::State& state) {
  compare_backends(state, seeded([](std::uint64_t s) { return milp_families::set_cover(50, 100, 0.08, s * 1000 + 150); }));
}
void BM_Backends_assign(benchmark::State& state) {
  compare_backends(state, seeded([](std::uint64_t s) { return milp_families::team_assignment(12, 3, 3, s * 1000 + 123); }));
}
BENCHMARK(BM_Backends_lp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Backends_knapsack)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Backends_mknapsack)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Backends_setcover)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Backends_assign)->Unit(benchmark::kMillisecond);

}  // namespace
#endif  // HULK_HAVE_CBC
