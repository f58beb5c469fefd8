// milp_generate: writes seeded benchmark instances for hulk's LP/MILP solver in free MPS
// format, built with hulk::milp::model_builder and written with hulk::milp::write_mps.
//
//   milp_generate OUTDIR [--seed S] [--max-size N] [--family NAME]
//
// Families (NAME), sizes from about 20 x 20 up to about 300 rows x 300 columns:
//   lp        dense LPs, feasible and bounded by construction: a random interior point x0
//             satisfies every row (L, G, E and ranged) and every column is boxed;
//   knapsack  0-1 knapsacks (one row), values weakly correlated with the weights;
//   mknapsack multi-dimensional 0-1 knapsacks (5 to 30 rows);
//   setcover  weighted set covers, every element in at least two sets;
//   assign    min-max assignments of robots to subteams as in the HULK paper's
//             "Redundancy-aware Subteam Formation" (start times t_ik of its eq. (8)):
//             minimize T s.t. T >= t_ik b_ik, each robot in at most one subteam, and each
//             subteam's per-capability lower bounds, feasible by construction.
// The sizes are chosen so that cbc 2.10.8 solves each instance in well under 10 s.
// `--max-size N` skips instances with more than N rows or columns; `--family` writes one
// family only. The same seed gives the same files on every platform: the random numbers
// come from std::mt19937_64 through our own (portable) conversions, never from
// std::uniform_*_distribution. Prints one line per file: its name, rows and columns.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <string_view>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

#include "hulk/core/units.hpp"
#include "hulk/milp/builder.hpp"
#include "hulk/milp/model.hpp"
#include "hulk/milp/mps.hpp"
#include "milp_families.hpp"

namespace {

using namespace milp_families;

struct instance {
  std::string family;
  std::string file;
  std::size_t rows, cols;  // Before generation, to honour --max-size cheaply.
  std::function<model()> make;
};

std::string pad(std::size_t v, int width) {
  std::string s = std::to_string(v);
  while (static_cast<int>(s.size()) < width) s.insert(s.begin(), '0');
  return s;
}

std::vector<instance> catalogue(std::uint64_t seed) {
  std::vector<instance> out;
  const std::string s = "_s" + std::to_string(seed);
  for (std::size_t n : {20u, 50u, 100u, 200u, 300u})
    out.push_back({"lp", "lp_dense_" + pad(n, 3) + "x" + pad(n, 3) + s + ".mps", n, n,
                   [=] { return dense_lp(n, n, seed * 1000 + n); }});
  for (std::size_t n : {20u, 50u, 100u, 200u, 300u})
    out.push_back({"knapsack", "knapsack_" + pad(n, 3) + s + ".mps", 1, n,
                   [=] { return knapsack(n, seed * 1000 + n); }});
  // Plain copies, not structured bindings: clang 14 cannot capture those in lambdas.
  for (const auto& dims :
       std::vector<std::pair<std::size_t, std::size_t>>{{5, 30}, {10, 40}, {5, 50}, {30, 30}}) {
    const std::size_t m = dims.first, n = dims.second;
    out.push_back({"mknapsack", "mknapsack_" + pad(m, 2) + "x" + pad(n, 3) + s + ".mps", m, n,
                   [=] { return multi_knapsack(m, n, seed * 1000 + m * 7 + n); }});
  }
  for (const auto& dims : std::vector<std::tuple<std::size_t, std::size_t, double>>{
           {20, 40, 0.15}, {50, 100, 0.08}, {100, 200, 0.05}, {200, 300, 0.04}, {300, 300, 0.04}}) {
    const std::size_t m = std::get<0>(dims), n = std::get<1>(dims);
    const double d = std::get<2>(dims);
    out.push_back({"setcover", "setcover_" + pad(m, 3) + "x" + pad(n, 3) + s + ".mps", m, n,
                   [=] { return set_cover(m, n, d, seed * 1000 + m + n); }});
  }
  for (const auto& dims : std::vector<std::pair<std::size_t, std::size_t>>{
           {12, 3}, {20, 3}, {30, 4}, {40, 5}, {50, 5}}) {
    const std::size_t r = dims.first, k = dims.second;
    out.push_back({"assign", "assign_r" + pad(r, 2) + "_k" + std::to_string(k) + s + ".mps",
                   r * k + r + k * 3, r * k + 1,
                   [=] { return team_assignment(r, k, 3, seed * 1000 + r * 10 + k); }});
  }
  return out;
}

bool parse_count(std::string_view text, std::uint64_t& out) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size();
}

constexpr std::string_view usage =
    "usage: milp_generate OUTDIR [--seed S] [--max-size N] [--family "
    "lp|knapsack|mknapsack|setcover|assign]";

}  // namespace

int main(int argc, char** argv) {
  std::string outdir, family;
  std::uint64_t seed = 1, max_size = 1000000;
  for (int k = 1; k < argc; ++k) {
    const std::string_view a = argv[k];
    const bool has_value = k + 1 < argc;
    if (a == "--seed" && has_value && parse_count(argv[k + 1], seed)) {
      ++k;
    } else if (a == "--max-size" && has_value && parse_count(argv[k + 1], max_size)) {
      ++k;
    } else if (a == "--family" && has_value) {
      family = argv[++k];
    } else if (!a.empty() && a.front() != '-' && outdir.empty()) {
      outdir = a;
    } else {
      std::cerr << "milp_generate: bad argument '" << a << "'; " << usage << '\n';
      return 2;
    }
  }
  if (outdir.empty()) {
    std::cerr << "milp_generate: no output folder; " << usage << '\n';
    return 2;
  }
  try {
    std::filesystem::create_directories(outdir);
    std::size_t written = 0;
    for (const instance& inst : catalogue(seed)) {
      if (!family.empty() && inst.family != family) continue;
      if (inst.rows > max_size || inst.cols > max_size) continue;
      const model m = inst.make();
      const std::string path = (std::filesystem::path(outdir) / inst.file).string();
      hulk::milp::write_mps_file(path, m);
      std::cout << inst.file << ' ' << m.num_rows() << ' ' << m.num_cols() << '\n';
      ++written;
    }
    if (written == 0) {
      std::cerr << "milp_generate: nothing to write (family '" << family << "'?)\n";
      return 2;
    }
  } catch (const std::exception& e) {
    std::cerr << "milp_generate: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
