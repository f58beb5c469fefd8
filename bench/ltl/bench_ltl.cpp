// Mission automata and posets (paper, Sec. III-A.1): wall-clock time per call, in the
// unit Google Benchmark prints (ns/us/ms per iteration), for missions of 3, 8, 12 and 20
// tasks built as docs/scenario.md prescribes: full template instances
// F(del_i & F surv_i) & (!cap_i U surv_i) & F cap_i over distinct regions, the template
// as printed (no cap) for a last region when the task count leaves two over, and one
// start-together pair F(del_k & surv_1). The 8-task mission is the one shaped like the
// paper's first mission (8 tasks, 8 finish-before-start pairs, 1 start-together pair).
//
//   BM_Automaton/<tasks>            parse + sc-LTL check + minimal DFA of every independent
//                                   part (what hulk uses for a mission)
//   BM_Poset/<tasks>                poset extraction on that mission automaton
//   BM_AutomatonMonolithic/<tasks>  one minimal DFA for the whole conjunction (3, 8 only:
//                                   it grows like 8^templates)
//   BM_PosetMonolithic/<tasks>      poset extraction on the monolithic DFA
//   BM_Step                         one automaton step of the 8-task mission (monitoring)
#include <hulk/ltl.hpp>

#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

namespace {

std::string full(int i) {
  const std::string k = std::to_string(i);
  return "F(del_" + k + " & F surv_" + k + ") & (!cap_" + k + " U surv_" + k + ") & F cap_" + k;
}
std::string printed(int i) {
  const std::string k = std::to_string(i);
  return "F(del_" + k + " & F surv_" + k + ") & (!cap_" + k + " U surv_" + k + ")";
}

// A mission of `tasks` tasks (3k or 3k+2).
std::string mission(int tasks) {
  std::string f;
  const auto add = [&](const std::string& part) { f += (f.empty() ? "" : " & ") + part; };
  if (tasks % 3 == 0) {
    const int k = tasks / 3;
    for (int i = 1; i <= k; ++i) add(full(i));
    if (k >= 2) add("F(del_" + std::to_string(k) + " & surv_1)");
  } else {
    const int k = (tasks - 2) / 3;
    for (int i = 1; i <= k; ++i) add(full(i));
    add(printed(k + 1));
    add("F(del_" + std::to_string(k + 1) + " & surv_1)");
  }
  return f;
}

void BM_Automaton(benchmark::State& state) {
  const std::string text = mission(static_cast<int>(state.range(0)));
  std::size_t states = 0, parts = 0;
  for (auto _ : state) {
    const auto m = hulk::ltl::make_mission_automaton(text);
    states = m.state_count();
    parts = m.part_count();
    benchmark::DoNotOptimize(states);
  }
  state.counters["parts"] = static_cast<double>(parts);
  state.counters["states"] = static_cast<double>(states);
}
BENCHMARK(BM_Automaton)->Arg(3)->Arg(8)->Arg(12)->Arg(20)->Unit(benchmark::kMicrosecond);

void BM_Poset(benchmark::State& state) {
  const auto m = hulk::ltl::make_mission_automaton(mission(static_cast<int>(state.range(0))));
  std::size_t posets = 0, tasks = 0, runs = 0;
  for (auto _ : state) {
    const auto r = hulk::ltl::extract_posets(m);
    posets = r.posets.size();
    tasks = r.posets.empty() ? 0 : r.best().task_count();
    runs = r.statistics.runs;
    benchmark::DoNotOptimize(posets);
  }
  state.counters["posets"] = static_cast<double>(posets);
  state.counters["best_tasks"] = static_cast<double>(tasks);
  state.counters["runs"] = static_cast<double>(runs);
}
BENCHMARK(BM_Poset)->Arg(3)->Arg(8)->Arg(12)->Arg(20)->Unit(benchmark::kMicrosecond);

void BM_AutomatonMonolithic(benchmark::State& state) {
  const std::string text = mission(static_cast<int>(state.range(0)));
  std::size_t states = 0, edges = 0;
  for (auto _ : state) {
    const auto a = hulk::ltl::make_automaton(text);
    states = a.state_count();
    edges = a.edge_count();
    benchmark::DoNotOptimize(states);
  }
  state.counters["states"] = static_cast<double>(states);
  state.counters["edges"] = static_cast<double>(edges);
}
BENCHMARK(BM_AutomatonMonolithic)->Arg(3)->Arg(8)->Unit(benchmark::kMicrosecond);

void BM_PosetMonolithic(benchmark::State& state) {
  const auto a = hulk::ltl::make_automaton(mission(static_cast<int>(state.range(0))));
  std::size_t posets = 0, tasks = 0;
  for (auto _ : state) {
    const auto r = hulk::ltl::extract_posets(a);
    posets = r.posets.size();
    tasks = r.posets.empty() ? 0 : r.best().task_count();
    benchmark::DoNotOptimize(posets);
  }
  state.counters["posets"] = static_cast<double>(posets);
  state.counters["best_tasks"] = static_cast<double>(tasks);
}
BENCHMARK(BM_PosetMonolithic)->Arg(3)->Arg(8)->Unit(benchmark::kMillisecond);

void BM_Step(benchmark::State& state) {
  const auto a = hulk::ltl::make_automaton(mission(8));
  std::mt19937 rng(1);
  std::vector<hulk::ltl::letter> letters(256);
  for (auto& l : letters)
    for (std::size_t p = 0; p < a.propositions().size(); ++p)
      if (rng() % 4 == 0) l.insert(p);
  auto s = a.initial();
  std::size_t k = 0;
  for (auto _ : state) {
    s = a.step(s, letters[k++ & 255]);
    if (a.is_accepting(s) || a.is_rejecting(s)) s = a.initial();
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_Step);

}  // namespace
