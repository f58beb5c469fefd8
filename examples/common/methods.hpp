#pragma once
// The seven methods of the paper's comparison (Sec. V-C, Table I) on one scenario: HULK's
// method and its six baselines, each a fleet planner run by the same coordinator, world and
// local strategies (scenario::run_with), every run checked by the whole-run checker; and
// the tables (mean +- sd over seeds), CSV rows and SVG bar charts of compare / scalability.
#include <hulk/baseline/c_milp.hpp>
#include <hulk/baseline/sampling.hpp>
#include <hulk/fleet.hpp>
#include <hulk/milp/backend.hpp>
#include <hulk/scenario.hpp>
#include <hulk/scenario/run.hpp>
#if HULK_HAVE_CBC
#include <hulk/milp/cbc.hpp>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "fleet_run_checker.hpp"
#include "scenario_facts.hpp"

namespace compare {

enum class method { hulk, c_milp_1, c_milp_2, samp_1, samp_2, inf_h, greedy };

inline const std::vector<method>& all_methods() {
  static const std::vector<method> v{method::hulk,   method::c_milp_1, method::c_milp_2, method::samp_1,
                                     method::samp_2, method::inf_h,    method::greedy};
  return v;
}

inline std::string name(method m) {
  switch (m) {
    case method::hulk:
      return "Ours";
    case method::c_milp_1:
      return "C-MILP-1";
    case method::c_milp_2:
      return "C-MILP-2";
    case method::samp_1:
      return "SAMP-1";
    case method::samp_2:
      return "SAMP-2";
    case method::inf_h:
      return "Inf-H";
    case method::greedy:
      return "Greedy";
  }
  return "?";
}

inline std::optional<method> parse_method(const std::string& s) {
  for (method m : all_methods()) {
    std::string n = name(m), l = n;
    for (char& c : l) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (s == n || s == l || (m == method::hulk && (s == "hulk" || s == "HULK"))) return m;
  }
  return std::nullopt;
}

/// A row of the paper's tables (Table I, Table II), as printed there.
struct paper_row {
  std::string label;
  double response = 0, plan_mean = 0, plan_max = 0, t = 0, w = 0, x = 0, success = 0;
  std::string plan_text;  ///< When the paper prints no number (Inf-H: "> 15 min")
};

inline paper_row paper_table1(method m) {
  switch (m) {
    case method::hulk:
      return {"Ours", 62.7, 1.4, 4.9, 20, 11, 37, 100, ""};
    case method::c_milp_1:
      return {"C-MILP-1", 88.5, 100, 192, 16, 6, 26, 100, ""};
    case method::c_milp_2:
      return {"C-MILP-2", 28.3, 19, 64, 12, 10, 25, 86, ""};
    case method::samp_1:
      return {"SAMP-1", 108.3, 54, 92, 19, 8, 24, 100, ""};
    case method::samp_2:
      return {"SAMP-2", 40.7, 5.1, 16, 23, 5, 20, 85, ""};
    case method::inf_h:
      return {"Inf-H", 77.5, 0, 0, 24, 17, 31, 100, "> 15 min"};
    case method::greedy:
      return {"Greedy", 112.1, 0.3, 0.6, 33, 9, 30, 100, ""};
  }
  return {};
}

/// Work budgets per planning call, printed with every table. Work (search nodes, B&B nodes,
/// samples) rather than time keeps runs reproducible; the wall-clock caps are a safety net.
struct budgets {
  std::size_t hulk_nodes = 20000;     ///< Ours, Greedy
  std::size_t inf_h_nodes = 200000;   ///< Inf-H (all known tasks in one search)
  std::size_t milp_nodes = 200;       ///< C-MILP-1/2: branch-and-bound nodes per call
  double milp_seconds = 3.0;          ///< C-MILP-1/2: wall-clock cap per call
  std::size_t samples = 50000;        ///< SAMP-1/2: tree extensions per call
  std::string backend = "hulk";       ///< MILP backend of C-MILP-1/2: hulk or cbc
};

inline std::string describe(const budgets& b) {
  std::ostringstream o;
  o << "budgets per planning call: Ours/Greedy " << b.hulk_nodes << " search nodes; Inf-H " << b.inf_h_nodes
    << " search nodes; C-MILP-1/2 " << b.milp_nodes << " B&B nodes or " << b.milp_seconds << " s (backend "
    << b.backend << "); SAMP-1/2 " << b.samples << " samples";
  return o.str();
}

inline bool have_cbc() {
#if HULK_HAVE_CBC
  return true;
#else
  return false;
#endif
}

/// Collects the trace for the checker.
struct recorder {
  std::vector<hulk::fleet::trace_record> records;
  void on_trace(const hulk::fleet::trace_record& r) { records.push_back(r); }
};

struct outcome {
  hulk::scenario::run_metrics metrics;
  std::vector<std::string> problems;  ///< What the whole-run checker found (empty: valid)
};

template <class Planner>
outcome run_planner(const hulk::scenario::scenario& s, const hulk::scenario::run_options& ro, Planner planner) {
  recorder rec;
  outcome out;
  out.metrics = hulk::scenario::run_with(s, ro, std::move(planner), rec);
  out.problems = fleet_harness::check_run(rec.records, fleet_harness::facts_of(s, rec.records));
  return out;
}

template <class Solver>
outcome run_c_milp(const hulk::scenario::scenario& s, const hulk::scenario::run_options& ro, const budgets& b,
                   hulk::baseline::c_milp_level level, Solver solver) {
  hulk::baseline::c_milp_options o;
  o.level = level;
  o.limits.node_limit = b.milp_nodes;
  o.limits.time_limit = b.milp_seconds;
  return run_planner(s, ro, hulk::baseline::c_milp_planner<Solver>(o, std::move(solver)));
}

/// One run of `m` on `s` (seed and alpha in `ro`).
inline outcome run_method(method m, const hulk::scenario::scenario& s, hulk::scenario::run_options ro,
                          const budgets& b) {
  using hulk::baseline::c_milp_level;
  using hulk::baseline::sampling_level;
  switch (m) {
    case method::hulk: {
      ro.node_budget = b.hulk_nodes;
      return run_planner(s, ro, hulk::scenario::hulk_planner_for(s, ro));
    }
    case method::inf_h: {
      ro.node_budget = b.inf_h_nodes;
      hulk::fleet::hulk_planner p = hulk::scenario::hulk_planner_for(s, ro);
      auto o = p.options();
      o.plan.search.infinite_horizon = true;
      return run_planner(s, ro, hulk::fleet::hulk_planner(o));
    }
    case method::greedy: {
      ro.node_budget = b.hulk_nodes;
      hulk::fleet::hulk_planner p = hulk::scenario::hulk_planner_for(s, ro);
      auto o = p.options();
      o.plan.search.infinite_horizon = true;  // no horizon H (paper, VI)
      o.plan.search.max_tasks_per_subteam = 1;
      return run_planner(s, ro, hulk::fleet::hulk_planner(o));
    }
    case method::c_milp_1:
    case method::c_milp_2: {
      const c_milp_level level = m == method::c_milp_1 ? c_milp_level::tasks : c_milp_level::subtasks;
#if HULK_HAVE_CBC
      if (b.backend == "cbc") return run_c_milp(s, ro, b, level, hulk::milp::cbc_solver{});
#endif
      return run_c_milp(s, ro, b, level, hulk::milp::dense_solver{});
    }
    case method::samp_1:
    case method::samp_2: {
      hulk::baseline::sampling_options o;
      o.level = m == method::samp_1 ? sampling_level::tasks : sampling_level::subtasks;
      o.samples = b.samples;
      o.seed = ro.seed.value_or(s.seed);
      return run_planner(s, ro, hulk::baseline::sampling_planner(o));
    }
  }
  return {};
}

/// Mean and sample standard deviation.
struct stat {
  double mean = 0, sd = 0;
  std::size_t n = 0;
};
inline stat summarize(const std::vector<double>& v) {
  stat s;
  s.n = v.size();
  if (v.empty()) return s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double q = 0;
    for (double x : v) q += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(q / static_cast<double>(v.size() - 1));
  }
  return s;
}

/// The per-seed outcomes of one method (or one configuration of Table II).
struct series {
  std::string label;
  std::vector<outcome> runs;
  std::vector<double> get(double hulk::scenario::run_metrics::*f) const {
    std::vector<double> v;
    for (const auto& r : runs) v.push_back(r.metrics.*f);
    return v;
  }
  std::size_t invalid() const {
    std::size_t n = 0;
    for (const auto& r : runs) n += !r.problems.empty();
    return n;
  }
  std::size_t calls() const {
    std::size_t n = 0;
    for (const auto& r : runs) n += r.metrics.plan_calls;
    return n;
  }
  std::size_t calls_at_limit() const {
    std::size_t n = 0;
    for (const auto& r : runs) n += r.metrics.plan_calls_at_limit;
    return n;
  }
};

inline std::string pm(const stat& s, int precision) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(precision) << s.mean << " +- " << s.sd;
  return o.str();
}

inline std::string fmt(double v, int precision) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(precision) << v;
  return o.str();
}

/// Prints one table: a line per series with its paper row under it.
inline void print_table(std::ostream& out, const std::vector<series>& rows, const std::vector<paper_row>& paper) {
  out << std::left << std::setw(28) << "method" << std::setw(18) << "resp. time [s]" << std::setw(36)
      << "plan time mean / max [s]" << std::setw(26) << "T / W / X agents" << std::setw(16) << "success [%]"
      << "budget hits / calls, invalid runs\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const series& r = rows[i];
    using M = hulk::scenario::run_metrics;
    const stat resp = summarize(r.get(&M::response_time)), pmean = summarize(r.get(&M::plan_time_mean)),
               pmax = summarize(r.get(&M::plan_time_max)), t = summarize(r.get(&M::travelling)),
               w = summarize(r.get(&M::waiting)), x = summarize(r.get(&M::executing)),
               succ = summarize(r.get(&M::success_rate));
    out << std::left << std::setw(28) << r.label << std::setw(18) << pm(resp, 1) << std::setw(36)
        << (pm(pmean, 3) + " / " + pm(pmax, 3) + " ") << std::setw(26)
        << (fmt(t.mean, 1) + " / " + fmt(w.mean, 1) + " / " + fmt(x.mean, 1)) << std::setw(16) << pm(succ, 1)
        << r.calls_at_limit() << " / " << r.calls() << ", " << r.invalid() << " of " << r.runs.size() << '\n';
    if (i < paper.size()) {
      const paper_row& p = paper[i];
      out << std::left << std::setw(28) << ("  paper " + p.label) << std::setw(18) << fmt(p.response, 1)
          << std::setw(36) << (p.plan_text.empty() ? fmt(p.plan_mean, 1) + " / " + fmt(p.plan_max, 1) : p.plan_text)
          << std::setw(26) << (fmt(p.t, 0) + " / " + fmt(p.w, 0) + " / " + fmt(p.x, 0)) << std::setw(16)
          << fmt(p.success, 0) << '\n';
    }
  }
}

inline void write_csv_header(std::ostream& o) {
  o << "label,seed,alpha,response_time_s,plan_time_mean_s,plan_time_max_s,plan_calls,plan_calls_at_limit,"
       "travelling,waiting,executing,success_rate_pct,missions_done,missions,tasks_done,tasks,end_time_s,wall_s,"
       "checker_problems\n";
}

inline void write_csv_row(std::ostream& o, const std::string& label, std::uint64_t seed, double alpha,
                          const outcome& r) {
  const auto& m = r.metrics;
  o << label << ',' << seed << ',' << alpha << ',' << m.response_time << ',' << m.plan_time_mean << ','
    << m.plan_time_max << ',' << m.plan_calls << ',' << m.plan_calls_at_limit << ',' << m.travelling << ','
    << m.waiting << ',' << m.executing << ',' << m.success_rate << ',' << m.missions_done << ',' << m.missions
    << ',' << m.tasks_done << ',' << m.tasks << ',' << m.end_time << ',' << m.wall_time << ','
    << r.problems.size() << '\n';
}

/// A bar chart of one metric: a bar per series (mean) with a +-sd whisker, and the paper's
/// value as a tick when given.
inline void write_bar_chart(const std::string& path, const std::string& title, const std::vector<std::string>& labels,
                            const std::vector<stat>& values, const std::vector<std::optional<double>>& paper) {
  double top = 1e-9;
  for (std::size_t i = 0; i < values.size(); ++i) {
    top = std::max(top, values[i].mean + values[i].sd);
    if (i < paper.size() && paper[i]) top = std::max(top, *paper[i]);
  }
  top *= 1.1;
  const double w = 90, h = 260, left = 60, base = 300;
  std::ofstream f(path);
  f << "<svg xmlns='http://www.w3.org/2000/svg' width='" << left + w * static_cast<double>(labels.size()) + 20
    << "' height='360' font-family='sans-serif' font-size='12'>\n";
  f << "<text x='" << left << "' y='20' font-size='14'>" << title << " (bars: measured here, mean +- sd; red ticks: the paper)</text>\n";
  f << "<line x1='" << left << "' y1='" << base << "' x2='" << left + w * static_cast<double>(labels.size())
    << "' y2='" << base << "' stroke='black'/>\n";
  for (int k = 0; k <= 4; ++k) {
    const double v = top * k / 4.0, y = base - h * k / 4.0;
    f << "<text x='" << left - 5 << "' y='" << y + 4 << "' text-anchor='end'>" << fmt(v, v < 10 ? 2 : 0)
      << "</text>\n";
  }
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const double x = left + w * static_cast<double>(i) + 15, bh = h * values[i].mean / top;
    f << "<rect x='" << x << "' y='" << base - bh << "' width='" << w - 30 << "' height='" << bh
      << "' fill='#4c78a8'/>\n";
    const double y1 = base - h * (values[i].mean - values[i].sd) / top,
                 y2 = base - h * (values[i].mean + values[i].sd) / top, cx = x + (w - 30) / 2;
    f << "<line x1='" << cx << "' y1='" << y1 << "' x2='" << cx << "' y2='" << y2 << "' stroke='black'/>\n";
    if (i < paper.size() && paper[i]) {
      const double py = base - h * *paper[i] / top;
      f << "<line x1='" << x - 5 << "' y1='" << py << "' x2='" << x + w - 25 << "' y2='" << py
        << "' stroke='#e45756' stroke-width='3'/>\n";
    }
    f << "<text x='" << cx << "' y='" << base + 16 << "' text-anchor='middle'>" << labels[i] << "</text>\n";
    f << "<text x='" << cx << "' y='" << base - bh - 4 << "' text-anchor='middle'>"
      << fmt(values[i].mean, values[i].mean < 10 ? 3 : 1) << "</text>\n";
  }
  f << "</svg>\n";
}

}  // namespace compare
