#pragma once
/// @file
/// The simplex engine behind `solve_lp` and branch and bound: a bounded-variable revised
/// simplex (primal and dual) on an explicit dense basis inverse.
///
/// Internal form (Bixby, "Implementing the simplex method", 1992; Koberstein's thesis, 2005):
/// structural columns x_0..x_{n-1} and one logical s_i per row, with
///
///     minimize c'x   subject to   A x - s = 0,   lb <= (x, s) <= ub.
///
/// A nonbasic variable sits at a finite bound, or at zero when it is free. The basis
/// inverse B^-1 is kept explicitly (row-major) and updated by the product-form rank-one
/// update after each pivot; it is recomputed every `refactor_interval` updates from a dense
/// LU of the structural kernel of B (the rows whose logicals are basic drop out). By
/// default (`refactor_interval` 0) that is every max(64, m / 2) updates: a refactorization
/// costs about k^3 flops for a kernel of k <= m rows and an update m^2, so the interval
/// grows with m to keep refactorizations a fixed share of the work (degen2, m = 444, took
/// about half the time with 222 as with 64). Dense
/// kernels fit hulk's model sizes (up to a few hundred rows) and make the pivot row, the
/// dual steepest-edge weights and Gomory cuts cheap to read off B^-1.
///
/// Primal simplex: phase 1 minimises the sum of infeasibilities with a long-step ratio
/// test over its breakpoints, phase 2 uses Dantzig pricing on the scaled model; both use
/// Harris' two-pass ratio test. Dual simplex: dual steepest-edge pricing with exact weights
/// and the bound-flipping (long-step) ratio test. Degeneracy: random bound (primal) or cost
/// (dual) perturbation once stalling is seen, removed before the end, and Bland's rule as
/// the last resort, which cannot cycle.

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

#include "hulk/core/units.hpp"
#include "hulk/milp/result.hpp"

namespace hulk::milp::detail {

enum class var_status : std::uint8_t { basic, at_lower, at_upper, at_zero };

enum class lp_outcome {
  optimal,
  infeasible,
  unbounded,
  cutoff,           ///< Dual simplex: the objective passed the cutoff, the node can go.
  iteration_limit,
  interrupted,
  numerical_error,
};

/// A basis as a status per variable (structurals first, then one logical per row).
using basis_statuses = std::vector<var_status>;

/// The engine is a class template only so that a translation unit that includes it without
/// solving an LP does not compile its members (with Eigen's LU, a few seconds per unit);
/// `dense_simplex` is the one instantiation.
template <class = void>
class basic_dense_simplex {
 public:
  using matrix = Eigen::MatrixXd;
  using vector = Eigen::VectorXd;
  using row_major = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  /// `a` is m x n; `cost`, `lower`, `upper` have n + m entries (structurals, then logicals).
  basic_dense_simplex(matrix a, vector cost, vector lower, vector upper, const lp_options& options)
      : a_(std::move(a)),
        cost_(std::move(cost)),
        lb_(std::move(lower)),
        ub_(std::move(upper)),
        opt_(options),
        rng_(options.seed) {
    m_ = static_cast<int>(a_.rows());
    n_ = static_cast<int>(a_.cols());
    total_ = n_ + m_;
    x_ = vector::Zero(total_);
    d_ = vector::Zero(total_);
    status_.assign(static_cast<std::size_t>(total_), var_status::at_lower);
    head_.resize(static_cast<std::size_t>(m_));
    set_check_period();
    build_columns();
    set_slack_basis();
  }

  // ---- problem access ------------------------------------------------------------------
  [[nodiscard]] int rows() const noexcept { return m_; }
  [[nodiscard]] int cols() const noexcept { return n_; }
  [[nodiscard]] const matrix& a() const noexcept { return a_; }
  [[nodiscard]] const vector& cost() const noexcept { return cost_; }
  [[nodiscard]] const vector& lower() const noexcept { return lb_; }
  [[nodiscard]] const vector& upper() const noexcept { return ub_; }
  [[nodiscard]] const vector& values() const noexcept { return x_; }
  [[nodiscard]] const vector& reduced_costs() const noexcept { return d_; }
  [[nodiscard]] const basis_statuses& statuses() const noexcept { return status_; }
  [[nodiscard]] const std::vector<int>& basic_variables() const noexcept { return head_; }
  [[nodiscard]] const row_major& basis_inverse() const noexcept { return binv_; }
  [[nodiscard]] std::size_t iterations() const noexcept { return iterations_; }
  /// How often a singular basis had to be repaired with logicals.
  [[nodiscard]] std::size_t repairs() const noexcept { return repairs_; }
  [[nodiscard]] double objective() const { return cost_.dot(x_); }
  /// Row duals y with c_B = B'y (so d = c - [A -I]'y).
  [[nodiscard]] vector duals() const {
    vector cb(m_);
    for (int p = 0; p < m_; ++p) cb[p] = cost_[head_[p]];
    return binv_.transpose() * cb;
  }

  void set_interrupt(std::function<bool()> f) { interrupt_ = std::move(f); }
  /// Whether an optimal outcome is re-verified from recomputed values (default). Trial
  /// solves (strong branching) may skip it.
  void set_verify(bool verify) noexcept { verify_ = verify; }
  void set_iteration_limit(std::size_t limit) noexcept { iteration_limit_ = limit; }
  void set_cutoff(double cutoff) noexcept { cutoff_ = cutoff; }

  /// Changes the bounds of variable j. A nonbasic variable moves with its bound; call
  /// `refresh_primal()` (or any solve) afterwards.
  /// With `update_values` false the basic values are left stale and recomputed once at the
  /// next solve (for batches of changes).
  void set_bounds(int j, double lower, double upper, bool update_values = true) {
    lb_[j] = lower;
    ub_[j] = upper;
    if (status_[j] != var_status::basic) {
      const double before = x_[j];
      fix_nonbasic_status(j);
      const double delta = x_[j] - before;
      if (delta != 0.0 && !update_values) primal_dirty_ = true;
      // Keep the basic values current: x_B -= delta * B^-1 a_j (a sparse update), unless
      // they are recomputed anyway.
      if (delta != 0.0 && !primal_dirty_ && !factor_dirty_) {
        ftran_column(j, scratch_);
        for (int p = 0; p < m_; ++p) x_[head_[p]] -= delta * scratch_[p];
      }
    }
  }

  /// Installs a basis given by statuses (e.g. a parent node's). Statuses that do not fit
  /// the current bounds are corrected; a basis of the wrong size is replaced by the slack
  /// basis; a singular one is repaired with logicals.
  void set_basis(const basis_statuses& statuses) {
    if (statuses.size() != static_cast<std::size_t>(total_)) {
      set_slack_basis();
      return;
    }
    status_ = statuses;
    int count = 0;
    for (int j = 0; j < total_; ++j)
      if (status_[j] == var_status::basic) ++count;
    if (count != m_) {
      set_slack_basis();
      return;
    }
    int p = 0;
    for (int j = 0; j < total_; ++j)
      if (status_[j] == var_status::basic) head_[p++] = j;
      else fix_nonbasic_status(j);
    factor_dirty_ = true;
    primal_dirty_ = true;
    duals_dirty_ = true;
  }

  void set_slack_basis() {
    for (int j = 0; j < n_; ++j) {
      status_[j] = var_status::at_lower;
      fix_nonbasic_status(j);
    }
    for (int i = 0; i < m_; ++i) {
      status_[n_ + i] = var_status::basic;
      head_[i] = n_ + i;
    }
    factor_dirty_ = true;
    primal_dirty_ = true;
    duals_dirty_ = true;
  }

  /// Appends rows `lower <= rows * x <= upper` (over structurals) with basic logicals, so the
  /// current basis stays a basis and stays dual feasible (cuts in branch and bound).
  void add_rows(const matrix& rows, const vector& lower, const vector& upper) {
    const int k = static_cast<int>(rows.rows());
    if (k == 0) return;
    matrix a(m_ + k, n_);
    a.topRows(m_) = a_;
    a.bottomRows(k) = rows;
    a_.swap(a);
    m_ += k;
    build_columns();
    m_ -= k;
    auto grow = [&](vector& v, const vector& tail) {
      vector w(total_ + k);
      w.head(total_) = v;
      w.tail(k) = tail;
      v.swap(w);
    };
    grow(cost_, vector::Zero(k));
    grow(lb_, lower);
    grow(ub_, upper);
    grow(x_, vector::Zero(k));
    grow(d_, vector::Zero(k));
    if (perturbed_bounds_) {
      grow(saved_lb_, lower);
      grow(saved_ub_, upper);
    }
    if (perturbed_costs_) grow(saved_cost_, vector::Zero(k));
    for (int i = 0; i < k; ++i) {
      status_.push_back(var_status::basic);
      head_.push_back(total_ + i);
    }
    m_ += k;
    total_ += k;
    factor_dirty_ = true;
    primal_dirty_ = true;
    duals_dirty_ = true;
  }

  /// Removes the rows listed (indices into the current rows) whose logicals are basic.
  /// Returns false, changing nothing, if one of them has a nonbasic logical.
  bool remove_rows(const std::vector<int>& rows_to_remove) {
    if (rows_to_remove.empty()) return true;
    std::vector<char> drop(static_cast<std::size_t>(m_), 0);
    for (int r : rows_to_remove) {
      if (status_[n_ + r] != var_status::basic) return false;
      drop[r] = 1;
    }
    std::vector<int> keep_rows;
    for (int i = 0; i < m_; ++i)
      if (!drop[i]) keep_rows.push_back(i);
    const int m2 = static_cast<int>(keep_rows.size());
    matrix a(m2, n_);
    for (int i = 0; i < m2; ++i) a.row(i) = a_.row(keep_rows[i]);
    auto shrink = [&](vector& v) {
      vector w(n_ + m2);
      w.head(n_) = v.head(n_);
      for (int i = 0; i < m2; ++i) w[n_ + i] = v[n_ + keep_rows[i]];
      v.swap(w);
    };
    shrink(cost_);
    shrink(lb_);
    shrink(ub_);
    shrink(x_);
    shrink(d_);
    if (perturbed_bounds_) {
      shrink(saved_lb_);
      shrink(saved_ub_);
    }
    if (perturbed_costs_) shrink(saved_cost_);
    basis_statuses st(static_cast<std::size_t>(n_ + m2));
    for (int j = 0; j < n_; ++j) st[j] = status_[j];
    for (int i = 0; i < m2; ++i) st[n_ + i] = status_[n_ + keep_rows[i]];
    a_.swap(a);
    m_ = m2;
    total_ = n_ + m2;
    build_columns();
    x_.conservativeResize(total_);
    status_ = std::move(st);
    head_.clear();
    for (int j = 0; j < total_; ++j)
      if (status_[j] == var_status::basic) head_.push_back(j);
    factor_dirty_ = true;
    primal_dirty_ = true;
    duals_dirty_ = true;
    return static_cast<int>(head_.size()) == m_;
  }

  /// The mutable part of the engine, for cheap save/restore around trial solves (strong
  /// branching, diving). Only valid between solves (no perturbation active).
  struct state {
    vector x, d, lb, ub;
    basis_statuses status;
    std::vector<int> head;
    row_major binv;
    std::size_t updates;
    bool factor_dirty;
  };
  [[nodiscard]] state save_state() const {
    return {x_, d_, lb_, ub_, status_, head_, binv_, updates_since_refactor_, factor_dirty_};
  }
  void restore_state(const state& s) {
    x_ = s.x;
    d_ = s.d;
    lb_ = s.lb;
    ub_ = s.ub;
    status_ = s.status;
    head_ = s.head;
    binv_ = s.binv;
    updates_since_refactor_ = s.updates;
    factor_dirty_ = s.factor_dirty;
    primal_dirty_ = false;
    duals_dirty_ = false;
  }

  /// Row p of the simplex tableau, alpha_p[j] = (e_p' B^-1) a_j over all variables.
  void tableau_row(int p, vector& row) const { pivot_row(p, row); }

  // ---- solving -------------------------------------------------------------------------

  /// Solves from the current basis: dual simplex when the basis is dual feasible (after
  /// flipping boxed variables), primal simplex otherwise. Perturbations are removed and the
  /// answer re-verified before an `optimal` outcome is returned.
  lp_outcome solve() {
    if (!prepare()) return lp_outcome::interrupted;
    lp_outcome out;
    if (dual_feasible_after_flips()) out = run_dual();
    else out = run_primal();
    return finish(out);
  }

  /// Dual simplex from a dual-feasible basis (branch-and-bound re-solves after bound
  /// changes or added cuts). Falls back to the primal simplex when it is not.
  lp_outcome solve_dual() { return solve(); }

  /// Recomputes basic values from the nonbasic ones (after `set_bounds`).
  void refresh_primal() {
    if (factor_dirty_) (void)refactor();
    compute_basic_values();
  }

  /// The largest bound violation over all variables at the current values.
  [[nodiscard]] double primal_infeasibility() const {
    double worst = 0.0;
    for (int j = 0; j < total_; ++j) worst = std::max(worst, violation(j));
    return worst;
  }

 private:
  // ---- helpers -------------------------------------------------------------------------
  [[nodiscard]] double violation(int j) const {
    if (x_[j] < lb_[j]) return lb_[j] - x_[j];
    if (x_[j] > ub_[j]) return x_[j] - ub_[j];
    return 0.0;
  }

  void fix_nonbasic_status(int j) {
    const bool has_l = std::isfinite(lb_[j]), has_u = std::isfinite(ub_[j]);
    var_status& s = status_[j];
    if (s == var_status::at_lower && !has_l) s = has_u ? var_status::at_upper : var_status::at_zero;
    else if (s == var_status::at_upper && !has_u) s = has_l ? var_status::at_lower : var_status::at_zero;
    else if (s == var_status::at_zero && (has_l || has_u))
      s = has_l ? var_status::at_lower : var_status::at_upper;
    x_[j] = nonbasic_value(j);
  }

  [[nodiscard]] double nonbasic_value(int j) const {
    switch (status_[j]) {
      case var_status::at_lower: return lb_[j];
      case var_status::at_upper: return ub_[j];
      default: return 0.0;
    }
  }

  [[nodiscard]] bool is_fixed(int j) const { return lb_[j] == ub_[j]; }
  [[nodiscard]] bool is_boxed(int j) const {
    return std::isfinite(lb_[j]) && std::isfinite(ub_[j]);
  }

  /// Compressed columns of A; sparse kernels are used when A is sparse enough.
  void build_columns() {
    col_start_.assign(static_cast<std::size_t>(n_) + 1, 0);
    col_row_.clear();
    col_val_.clear();
    for (int j = 0; j < n_; ++j) {
      for (int i = 0; i < static_cast<int>(a_.rows()); ++i)
        if (a_(i, j) != 0.0) {
          col_row_.push_back(i);
          col_val_.push_back(a_(i, j));
        }
      col_start_[static_cast<std::size_t>(j) + 1] = static_cast<int>(col_row_.size());
    }
    const double cells = static_cast<double>(a_.rows()) * static_cast<double>(n_);
    sparse_ = cells > 0.0 && static_cast<double>(col_row_.size()) < 0.3 * cells;
    const int rows = static_cast<int>(a_.rows());
    row_start_.assign(static_cast<std::size_t>(rows) + 1, 0);
    for (int r : col_row_) ++row_start_[static_cast<std::size_t>(r) + 1];
    for (int r = 0; r < rows; ++r) row_start_[static_cast<std::size_t>(r) + 1] += row_start_[static_cast<std::size_t>(r)];
    row_col_.assign(col_row_.size(), 0);
    row_val_.assign(col_row_.size(), 0.0);
    std::vector<int> fill(row_start_.begin(), row_start_.end() - 1);
    for (int j = 0; j < n_; ++j)
      for (int q = col_start_[j]; q < col_start_[j + 1]; ++q) {
        const int at = fill[static_cast<std::size_t>(col_row_[q])]++;
        row_col_[at] = j;
        row_val_[at] = col_val_[q];
      }
  }

 public:
  /// The nonzeros of row r of A: columns and values, as parallel index ranges
  /// [row_begin(r), row_end(r)) into `row_columns()` and `row_values()`.
  [[nodiscard]] int row_begin(int r) const { return row_start_[static_cast<std::size_t>(r)]; }
  [[nodiscard]] int row_end(int r) const { return row_start_[static_cast<std::size_t>(r) + 1]; }
  [[nodiscard]] const std::vector<int>& row_columns() const noexcept { return row_col_; }
  [[nodiscard]] const std::vector<double>& row_values() const noexcept { return row_val_; }

 private:

  /// out.head(n) = A' v.
  template <class V>
  void times_transpose(const V& v, vector& out) const {
    if (out.size() < n_) out.resize(total_);
    if (sparse_) {
      for (int j = 0; j < n_; ++j) {
        double acc = 0.0;
        for (int q = col_start_[j]; q < col_start_[j + 1]; ++q) acc += col_val_[q] * v[col_row_[q]];
        out[j] = acc;
      }
    } else {
      out.head(n_).noalias() = a_.transpose() * v;
    }
  }

  /// alpha = B^-1 a_j.
  void ftran_column(int j, vector& alpha) const {
    if (j >= n_) {
      alpha = -binv_.col(j - n_);
    } else if (sparse_) {
      alpha.setZero(m_);
      for (int q = col_start_[j]; q < col_start_[j + 1]; ++q)
        alpha.noalias() += col_val_[q] * binv_.col(col_row_[q]);
    } else {
      alpha.noalias() = binv_ * a_.col(j);
    }
  }

  /// Pivot row: alpha_r[j] = (e_r' B^-1) a_j for every variable j.
  void pivot_row(int r, vector& row) const {
    row.resize(total_);
    const auto rho = binv_.row(r).transpose();
    times_transpose(rho, row);
    row.tail(m_) = -rho;
  }

  void compute_basic_values() {
    for (int j = 0; j < total_; ++j)
      if (status_[j] != var_status::basic) x_[j] = nonbasic_value(j);
    vector xs = x_.head(n_);
    for (int p = 0; p < m_; ++p)
      if (head_[p] < n_) xs[head_[p]] = 0.0;
    vector v;
    if (sparse_) {
      v.setZero(m_);
      for (int j = 0; j < n_; ++j) {
        if (xs[j] == 0.0) continue;
        for (int q = col_start_[j]; q < col_start_[j + 1]; ++q) v[col_row_[q]] += col_val_[q] * xs[j];
      }
    } else {
      v = a_ * xs;
    }
    for (int i = 0; i < m_; ++i)
      if (status_[n_ + i] != var_status::basic) v[i] -= x_[n_ + i];
    const vector xb = -(binv_ * v);
    for (int p = 0; p < m_; ++p) x_[head_[p]] = xb[p];
    primal_dirty_ = false;
  }

  /// d = c - [A, -I]'y for row duals y.
  void reduced_costs_for(const vector& y, vector& d) const {
    times_transpose(y, d);
    d.head(n_) = cost_.head(n_) - d.head(n_);
    d.tail(m_) = cost_.tail(m_) + y;
  }

  /// Reduced costs from the row duals `y` (of `duals`), basics set to 0.
  void compute_duals(const vector& y) {
    reduced_costs_for(y, d_);
    for (int p = 0; p < m_; ++p) d_[head_[p]] = 0.0;
    duals_dirty_ = false;
  }
  void compute_duals() { compute_duals(duals()); }

  /// Recomputes B^-1 from scratch. Rows whose logical is basic contribute an identity block,
  /// so only the kernel K = A[rows without basic logical, basic structurals] is factored:
  /// B^-1 = [K^-1, 0; C K^-1, -I] in (structural, logical) x (kernel rows, logical rows).
  /// A singular kernel is repaired by swapping dependent structurals for logicals.
  /// With `interruptible` on a large model (see `set_check_period`) the interrupt is asked
  /// first and between column blocks of K^-1; an interrupted refactorization returns false
  /// and leaves B^-1 as it was, still marked dirty.
  [[nodiscard]] bool refactor(bool interruptible = false) {
    const bool may_stop = interruptible && large_;
    if (may_stop && interrupt_requested()) return false;
    for (int attempt = 0;; ++attempt) {
      std::vector<int> struct_pos, slack_pos, kernel_rows, slack_rows;
      std::vector<char> row_has_slack(static_cast<std::size_t>(m_), 0);
      for (int p = 0; p < m_; ++p) {
        if (head_[p] >= n_) {
          slack_pos.push_back(p);
          row_has_slack[head_[p] - n_] = 1;
        } else {
          struct_pos.push_back(p);
        }
      }
      for (int i = 0; i < m_; ++i) (row_has_slack[i] ? slack_rows : kernel_rows).push_back(i);
      const int k = static_cast<int>(struct_pos.size());
      if (k == 0) binv_.setZero(m_, m_);
      if (k > 0) {
        matrix kernel(k, k);
        for (int c = 0; c < k; ++c) {
          const int j = head_[struct_pos[c]];
          for (int r = 0; r < k; ++r) kernel(r, c) = a_(kernel_rows[r], j);
        }
        Eigen::PartialPivLU<matrix> lu(kernel);
        const double rcond = lu.rcond();
        if (!(rcond > 1e-13)) {
          ++repairs_;
          if (attempt < 2 && repair_basis(kernel, struct_pos, kernel_rows)) continue;
          // Give up on the structural part: slack basis, which is always regular.
          set_slack_basis_statuses();
          continue;
        }
        matrix kinv;
        if (may_stop && k >= blocked_inverse_size) {
          // K^-1 = LU \ I by blocks of columns, asking the interrupt between blocks: the
          // inverse is about three quarters of a refactorization's 8/3 k^3 flops.
          kinv.resize(k, k);
          const int block = std::clamp(static_cast<int>((std::int64_t{1} << 28) /
                                                        (std::int64_t{k} * k)),
                                       32, k);
          for (int c0 = 0; c0 < k; c0 += block) {
            if (c0 > 0 && interrupt_requested()) return false;
            const int w = std::min(block, k - c0);
            kinv.middleCols(c0, w) = lu.solve(matrix::Identity(k, k).middleCols(c0, w));
          }
        } else {
          kinv = lu.inverse();
        }
        binv_.setZero(m_, m_);
        // Rows of B^-1 for structural positions.
        for (int c = 0; c < k; ++c)
          for (int r = 0; r < k; ++r) binv_(struct_pos[c], kernel_rows[r]) = kinv(c, r);
        // Rows for logical positions: row i of A restricted to the basic structurals, times
        // K^-1, in the kernel columns; -1 on the own row.
        // The rows of A are sparse: each is a sum of a few rows of K^-1 (row-major copy),
        // nnz * k flops rather than the dense product's slacks * k^2.
        if (!slack_pos.empty()) {
          const row_major kinv_rows = kinv;
          Eigen::RowVectorXd acc(k);
          for (int p : slack_pos) {
            const int i = head_[p] - n_;
            acc.setZero();
            for (int c = 0; c < k; ++c) {
              const double a = a_(i, head_[struct_pos[c]]);
              if (a != 0.0) acc.noalias() += a * kinv_rows.row(c);
            }
            for (int r = 0; r < k; ++r) binv_(p, kernel_rows[r]) = acc[r];
          }
        }
      }
      for (int p : slack_pos) binv_(p, head_[p] - n_) = -1.0;
      break;
    }
    updates_since_refactor_ = 0;
    factor_dirty_ = false;
    primal_dirty_ = true;
    duals_dirty_ = true;
    return true;
  }

  void set_slack_basis_statuses() {
    for (int j = 0; j < n_; ++j)
      if (status_[j] == var_status::basic) {
        status_[j] = x_[j] >= ub_[j] ? var_status::at_upper : var_status::at_lower;
        fix_nonbasic_status(j);
      }
    for (int i = 0; i < m_; ++i) {
      status_[n_ + i] = var_status::basic;
      head_[i] = n_ + i;
    }
  }

  /// Replaces the structurals that make the kernel singular by logicals of uncovered rows.
  bool repair_basis(const matrix& kernel, const std::vector<int>& struct_pos,
                    const std::vector<int>& kernel_rows) {
    Eigen::FullPivLU<matrix> lu(kernel);
    lu.setThreshold(1e-9);
    const int k = static_cast<int>(kernel.rows());
    const int rank = static_cast<int>(lu.rank());
    if (rank >= k) return false;
    const auto& q = lu.permutationQ().indices();
    const auto& p = lu.permutationP().indices();
    // P K Q = L U: columns q[rank..k) of K are dependent on the others, and the rows i with
    // p[i] >= rank are the ones the independent columns leave uncovered.
    std::vector<int> uncovered;
    for (int i = 0; i < k; ++i)
      if (p[i] >= rank) uncovered.push_back(i);
    for (int t = rank; t < k; ++t) {
      const int pos = struct_pos[q[t]];
      const int j = head_[pos];
      status_[j] = (std::isfinite(ub_[j]) && x_[j] >= ub_[j]) ? var_status::at_upper
                                                              : var_status::at_lower;
      fix_nonbasic_status(j);
      const int row = kernel_rows[uncovered[static_cast<std::size_t>(t - rank)]];
      head_[pos] = n_ + row;
      status_[n_ + row] = var_status::basic;
    }
    return true;
  }

  /// Updates between refactorizations (see the file comment).
  [[nodiscard]] std::size_t refactor_interval() const {
    return opt_.refactor_interval > 0
               ? opt_.refactor_interval
               : std::max<std::size_t>(64, static_cast<std::size_t>(m_) / 2);
  }

  /// Rank-one update of B^-1 after `entering` replaces the variable at position r.
  void update_basis(int r, int entering, const vector& alpha) {
    const double pivot = alpha[r];
    const Eigen::RowVectorXd rowr = binv_.row(r) / pivot;
    // Only rows with a nonzero entry of alpha change, and in them only the columns where
    // row r has a nonzero: a row of B^-1 has at most k + 1 of them (`refactor`'s block
    // form, k the basic structurals), often far fewer than m. Skipping the zeros of row r
    // changes no value (x - a * 0 is x).
    update_nonzeros_.clear();
    for (int c = 0; c < m_; ++c)
      if (rowr[c] != 0.0) update_nonzeros_.push_back(c);
    const bool sparse_row = 3 * update_nonzeros_.size() < static_cast<std::size_t>(m_);
    for (int i = 0; i < m_; ++i) {
      if (i == r || alpha[i] == 0.0) continue;
      if (sparse_row) {
        double* row_i = binv_.row(i).data();
        const double a = alpha[i];
        for (int c : update_nonzeros_) row_i[c] -= a * rowr[c];
      } else {
        binv_.row(i).noalias() -= alpha[i] * rowr;
      }
    }
    binv_.row(r) = rowr;
    head_[r] = entering;
    status_[entering] = var_status::basic;
    if (++updates_since_refactor_ >= refactor_interval()) factor_dirty_ = true;
  }

  /// How often the interrupt is asked. Small models (m (n + m) <= 2^17, hulk's usual sizes)
  /// ask every 32 iterations, as always. On larger ones an iteration costs about m (n + m)
  /// flops (pivot row, rank-one update), so they ask every max(1, 2^19 / (m (n + m)))
  /// iterations, and also before every refactorization and between blocks of its inverse:
  /// a time limit then overruns by at most one LU factorization of the basis kernel.
  /// Depends on the sizes only (deterministic); rows added later (cuts) do not change it.
  void set_check_period() {
    const double work = static_cast<double>(m_) * static_cast<double>(n_ + m_);
    large_ = work > large_model_work;
    check_period_ = large_ ? static_cast<std::size_t>(std::max(1.0, 4.0 * large_model_work / work))
                           : 32;
  }

  bool interrupt_requested() {
    if (interrupt_ && interrupt_()) {
      interrupted_ = true;
      return true;
    }
    return false;
  }

  bool stop_requested() {
    if (iterations_in_call_ >= iteration_limit_ || iterations_in_call_ >= opt_.max_iterations)
      return true;
    return (iterations_in_call_ % check_period_) == 0 && interrupt_requested();
  }

  /// Factorizes, computes values and duals as needed; false when interrupted.
  [[nodiscard]] bool prepare() {
    iterations_in_call_ = 0;
    interrupted_ = false;
    if (static_cast<int>(head_.size()) != m_) set_slack_basis();
    if (factor_dirty_ && !refactor(true)) return false;
    if (primal_dirty_) compute_basic_values();
    if (duals_dirty_) compute_duals();
    return true;
  }

  /// Makes the basis dual feasible by moving boxed nonbasics to the bound their reduced cost
  /// prefers; returns false if an unboxed nonbasic has the wrong sign.
  bool dual_feasible_after_flips() {
    const double tol = opt_.dual_feasibility_tolerance;
    bool flipped = false;
    for (int j = 0; j < total_; ++j) {
      if (status_[j] == var_status::basic || is_fixed(j)) continue;
      const double dj = d_[j];
      if (status_[j] == var_status::at_lower && dj < -tol) {
        if (!std::isfinite(ub_[j])) {
          if (flipped) compute_basic_values();
          return false;
        }
        status_[j] = var_status::at_upper;
        flipped = true;
      } else if (status_[j] == var_status::at_upper && dj > tol) {
        if (!std::isfinite(lb_[j])) {
          if (flipped) compute_basic_values();
          return false;
        }
        status_[j] = var_status::at_lower;
        flipped = true;
      } else if (status_[j] == var_status::at_zero && std::abs(dj) > tol) {
        if (flipped) compute_basic_values();
        return false;
      }
    }
    if (flipped) compute_basic_values();
    return true;
  }

 public:
  /// A lower bound on the objective over the box of the (unperturbed) bounds and the rows,
  /// from multipliers y = B^-T c_B of the current inverse (Neumaier & Shcherbina, "Safe
  /// bounds in linear and mixed-integer linear programming", Math. Program. 99 (2004)): for
  /// every y and every point z with A x - s = 0, c'z = d'z with d = c - [A, -I]'y, so
  /// c'z >= sum_j min(d_j l_j, d_j u_j). It holds however far the updated inverse has
  /// drifted; a reduced cost that points at an infinite bound gives -infinity, unless it is
  /// below 1e-9, where its column's current value stands in. Those are the basic columns
  /// (whose d_j is rounding noise of about 1e-15 relative) and free nonbasic ones (at 0);
  /// each such term can move the bound by at most 1e-9 |x_j|, which is not rigorous but is
  /// of the order of the cutoff's own tolerance (1e-9 relative) only for very large x_j.
  /// O(m^2 + nnz), against a refactorization's O(k^3).
  [[nodiscard]] double safe_dual_bound() const {
    const vector& lo = perturbed_bounds_ ? saved_lb_ : lb_;
    const vector& hi = perturbed_bounds_ ? saved_ub_ : ub_;
    vector d;
    reduced_costs_for(duals(), d);
    const double tiny = 1e-9;
    double bound = 0.0;
    for (int j = 0; j < total_; ++j) {
      const double dj = d[j];
      if (dj == 0.0) continue;
      const double b = dj > 0.0 ? lo[j] : hi[j];
      if (std::isfinite(b))
        bound += dj * b;
      else if (std::abs(dj) < tiny)
        bound += dj * x_[j];
      else
        return -infinity;
    }
    return bound;
  }

 private:
  // ---- perturbation --------------------------------------------------------------------
  void perturb_bounds() {
    if (perturbed_bounds_ || opt_.perturbation <= 0.0) return;
    saved_lb_ = lb_;
    saved_ub_ = ub_;
    std::uniform_real_distribution<double> u(0.5, 1.0);
    for (int j = 0; j < total_; ++j) {
      if (status_[j] != var_status::basic) continue;  // only basics: nonbasics stay exact
      const double scale = opt_.perturbation;
      if (std::isfinite(lb_[j])) lb_[j] -= scale * u(rng_) * (1.0 + std::abs(lb_[j]));
      if (std::isfinite(ub_[j])) ub_[j] += scale * u(rng_) * (1.0 + std::abs(ub_[j]));
    }
    perturbed_bounds_ = true;
  }

  void remove_bound_perturbation() {
    if (!perturbed_bounds_) return;
    lb_ = saved_lb_;
    ub_ = saved_ub_;
    perturbed_bounds_ = false;
    for (int j = 0; j < total_; ++j)
      if (status_[j] != var_status::basic) fix_nonbasic_status(j);
    compute_basic_values();
  }

  void perturb_costs() {
    if (perturbed_costs_ || opt_.perturbation <= 0.0) return;
    saved_cost_ = cost_;
    std::uniform_real_distribution<double> u(0.5, 1.0);
    double cmax = 0.0;
    for (int j = 0; j < total_; ++j) cmax = std::max(cmax, std::abs(cost_[j]));
    const double base = opt_.perturbation * std::max(1.0, cmax) * 10.0;
    for (int j = 0; j < total_; ++j) {
      if (status_[j] == var_status::basic || is_fixed(j)) continue;
      const double delta = base * u(rng_) * (1.0 + std::abs(cost_[j])) / (1.0 + cmax);
      if (status_[j] == var_status::at_lower) {
        cost_[j] += delta;
        d_[j] += delta;
      } else if (status_[j] == var_status::at_upper) {
        cost_[j] -= delta;
        d_[j] -= delta;
      }
    }
    perturbed_costs_ = true;
  }

  void remove_cost_perturbation() {
    if (!perturbed_costs_) return;
    cost_ = saved_cost_;
    perturbed_costs_ = false;
    compute_duals();
  }

  // ---- primal simplex ------------------------------------------------------------------
  lp_outcome run_primal() {
    const double ptol = opt_.primal_feasibility_tolerance;
    const double dtol = opt_.dual_feasibility_tolerance;
    std::size_t degenerate = 0;
    bool bland = false;
    bool fresh_values = false;  // the values were just recomputed from a new factorization
    vector alpha(m_), phase_cost(m_), row;
    // Devex reference weights (Forrest & Goldfarb 1992): approximate steepest-edge norms.
    vector devex = vector::Ones(total_);
    for (;;) {
      if (stop_requested())
        return interrupted_ ? lp_outcome::interrupted : lp_outcome::iteration_limit;
      if (factor_dirty_) {
        if (!refactor(true)) return lp_outcome::interrupted;
        compute_basic_values();
      }
      // Phase: infeasible basics get cost -1 (below) / +1 (above).
      bool phase1 = false;
      for (int p = 0; p < m_; ++p) {
        const int j = head_[p];
        double c = 0.0;
        if (x_[j] < lb_[j] - ptol) c = -1.0;
        else if (x_[j] > ub_[j] + ptol) c = 1.0;
        phase_cost[p] = c;
        phase1 = phase1 || c != 0.0;
      }
      if (phase1) {
        const vector y = binv_.transpose() * phase_cost;
        times_transpose(y, d_);
        d_.head(n_) = -d_.head(n_);
        d_.tail(m_) = y;
        for (int p = 0; p < m_; ++p) d_[head_[p]] = 0.0;
        duals_dirty_ = true;
      } else if (duals_dirty_) {
        compute_duals();
      }
      // Pricing.
      int q = -1;
      double best = 0.0;
      for (int j = 0; j < total_; ++j) {
        const var_status s = status_[j];
        if (s == var_status::basic || is_fixed(j)) continue;
        const double dj = d_[j];
        double score = 0.0;
        if ((s == var_status::at_lower || s == var_status::at_zero) && dj < -dtol) score = dj * dj;
        else if ((s == var_status::at_upper || s == var_status::at_zero) && dj > dtol) score = dj * dj;
        else continue;
        score /= devex[j];
        if (bland) {
          q = j;
          break;
        }
        if (score > best) {
          best = score;
          q = j;
        }
      }
      if (q < 0) {
        if (!phase1) return lp_outcome::optimal;
        // As in the dual: infeasibility is only claimed on freshly computed values.
        if (fresh_values) return lp_outcome::infeasible;
        fresh_values = true;
        factor_dirty_ = true;
        continue;
      }
      const double dir = d_[q] < 0.0 ? 1.0 : -1.0;
      ftran_column(q, alpha);
      // Ratio test.
      int leave = -1;
      double theta = infinity;
      bool leave_to_upper = false;
      ratio_test_primal(alpha, dir, phase1, bland, leave, theta, leave_to_upper);
      const double range = ub_[q] - lb_[q];
      bool flip = false;
      if (std::isfinite(range) && range <= theta) {
        flip = true;
        theta = range;
      }
      if (!flip && leave < 0) {
        if (phase1) return lp_outcome::numerical_error;
        return lp_outcome::unbounded;
      }
      ++iterations_;
      ++iterations_in_call_;
      fresh_values = false;
      // Update values.
      x_[q] += dir * theta;
      if (theta != 0.0)
        for (int p = 0; p < m_; ++p) x_[head_[p]] -= dir * theta * alpha[p];
      if (flip) {
        status_[q] = dir > 0 ? var_status::at_upper : var_status::at_lower;
        x_[q] = nonbasic_value(q);
      } else {
        const int out = head_[leave];
        pivot_row(leave, row);
        if (!phase1 && !duals_dirty_) update_duals_primal(leave, q, alpha, row);
        update_devex(devex, row, q, out, alpha[leave]);
        status_[out] = leave_to_upper ? var_status::at_upper : var_status::at_lower;
        if (!std::isfinite(leave_to_upper ? ub_[out] : lb_[out])) status_[out] = var_status::at_zero;
        x_[out] = nonbasic_value(out);
        update_basis(leave, q, alpha);
        if (!phase1 && !duals_dirty_) d_[q] = 0.0;
      }
      if (theta <= ptol * 1e-2) {
        if (++degenerate > 20) perturb_bounds();
        if (degenerate > opt_.bland_after_degenerate) bland = true;
      } else {
        degenerate = 0;
        bland = false;
      }
    }
  }

  /// Updates reduced costs with the pivot row after (q enters at position r): d_j -=
  /// (d_q / alpha_rq) alpha_rj; the leaving variable gets -d_q / alpha_rq.
  void update_duals_primal(int r, int q, const vector& alpha, const vector& row) {
    const double factor = d_[q] / alpha[r];
    const int out = head_[r];
    for (int j = 0; j < total_; ++j)
      if (status_[j] != var_status::basic) d_[j] -= factor * row[j];
    d_[out] = -factor;
    d_[q] = 0.0;
  }

  void update_devex(vector& w, const vector& row, int q, int out, double pivot) const {
    const double wq = w[q];
    double wmax = 0.0;
    for (int j = 0; j < total_; ++j) {
      if (status_[j] == var_status::basic || j == q) continue;
      const double ratio = row[j] / pivot;
      w[j] = std::max(w[j], ratio * ratio * wq);
      wmax = std::max(wmax, w[j]);
    }
    w[out] = std::max(wq / (pivot * pivot), 1.0);
    if (wmax > 1e7) w.setOnes();  // reset the reference framework
  }

  /// Harris two-pass ratio test for the primal simplex, with the long-step rule over the
  /// breakpoints of the phase-1 objective.
  void ratio_test_primal(const vector& alpha, double dir, bool phase1, bool bland, int& leave,
                         double& theta, bool& to_upper) const {
    const double ptol = opt_.primal_feasibility_tolerance;
    const double piv = opt_.pivot_tolerance;
    // Pass 1: the relaxed step limit over the hard limits.
    double theta_max = infinity;
    struct soft {
      double t;
      double slope;
      int p;
      bool upper;
    };
    std::vector<soft> softs;
    for (int p = 0; p < m_; ++p) {
      const double delta = -dir * alpha[p];
      if (std::abs(delta) <= piv) continue;
      const int j = head_[p];
      const double xj = x_[j];
      const bool below = xj < lb_[j] - ptol, above = xj > ub_[j] + ptol;
      if (delta < 0.0) {
        if (above) {  // moves towards ub; passes it, then hard limit at lb
          if (phase1) softs.push_back({(xj - ub_[j]) / -delta, -delta, p, true});
          if (std::isfinite(lb_[j]))
            theta_max = std::min(theta_max, (xj - lb_[j] + (bland ? 0.0 : ptol)) / -delta);
        } else if (!below && std::isfinite(lb_[j])) {
          theta_max = std::min(theta_max, (xj - lb_[j] + (bland ? 0.0 : ptol)) / -delta);
        }
      } else {
        if (below) {
          if (phase1) softs.push_back({(lb_[j] - xj) / delta, delta, p, false});
          if (std::isfinite(ub_[j]))
            theta_max = std::min(theta_max, (ub_[j] - xj + (bland ? 0.0 : ptol)) / delta);
        } else if (!above && std::isfinite(ub_[j])) {
          theta_max = std::min(theta_max, (ub_[j] - xj + (bland ? 0.0 : ptol)) / delta);
        }
      }
    }
    // Phase 1: walk the breakpoints while the infeasibility still decreases.
    if (phase1 && !softs.empty()) {
      std::sort(softs.begin(), softs.end(), [&](const soft& a, const soft& b) {
        return a.t < b.t || (a.t == b.t && head_[a.p] < head_[b.p]);
      });
      // Slope of the sum of infeasibilities along the ray (equals dir * d_q < 0).
      double slope = 0.0;
      for (int p = 0; p < m_; ++p) {
        const int j = head_[p];
        const double delta = -dir * alpha[p];
        if (x_[j] < lb_[j] - ptol) slope -= delta;
        else if (x_[j] > ub_[j] + ptol) slope += delta;
      }
      for (const soft& s : softs) {
        if (s.t > theta_max) break;
        slope += s.slope;
        if (slope >= 0.0) {
          leave = s.p;
          theta = std::max(s.t, 0.0);
          to_upper = s.upper;
          return;
        }
      }
      if (!std::isfinite(theta_max)) {  // rounding kept the slope a hair below zero
        const soft& last = softs.back();
        leave = last.p;
        theta = std::max(last.t, 0.0);
        to_upper = last.upper;
        return;
      }
    }
    if (!std::isfinite(theta_max)) return;
    // Pass 2: among hard limits within theta_max, the largest |pivot|.
    double best_pivot = 0.0;
    for (int p = 0; p < m_; ++p) {
      const double delta = -dir * alpha[p];
      if (std::abs(delta) <= piv) continue;
      const int j = head_[p];
      const double xj = x_[j];
      const bool below = xj < lb_[j] - ptol, above = xj > ub_[j] + ptol;
      double t = infinity;
      bool upper = false;
      if (delta < 0.0 && std::isfinite(lb_[j]) && !below) t = (xj - lb_[j]) / -delta;
      else if (delta > 0.0 && std::isfinite(ub_[j]) && !above) {
        t = (ub_[j] - xj) / delta;
        upper = true;
      }
      if (!(t <= theta_max)) continue;
      const bool better = bland ? (leave < 0 || t < theta || (t == theta && j < head_[leave]))
                                : std::abs(delta) > best_pivot;
      if (better) {
        best_pivot = std::abs(delta);
        leave = p;
        theta = std::max(t, 0.0);
        to_upper = upper;
      }
    }
  }

  // ---- dual simplex --------------------------------------------------------------------
  lp_outcome run_dual() {
    const double ptol = opt_.primal_feasibility_tolerance;
    const double dtol = opt_.dual_feasibility_tolerance;
    const double piv = opt_.pivot_tolerance;
    std::size_t degenerate = 0;
    bool bland = false;
    int retries = 0;
    bool fresh_values = false;  // the values were just recomputed from a new factorization
    vector row, alpha(m_), flip_col(m_), flip_alpha(m_);
    struct cand {
      double ratio;
      int j;
    };
    std::vector<cand> cands;
    for (;;) {
      if (stop_requested())
        return interrupted_ ? lp_outcome::interrupted : lp_outcome::iteration_limit;
      if (factor_dirty_) {
        if (!refactor(true)) return lp_outcome::interrupted;
        compute_basic_values();
        compute_duals();
        if (!dual_feasible_after_flips()) return run_primal();
      }
      if (cutoff_ < infinity && !perturbed_costs_ && objective() > cutoff_) {
        // A cutoff prunes a branch-and-bound node, so the objective must be a true lower
        // bound. The bound of `safe_dual_bound` is one for any multipliers; when it does not
        // reach the cutoff, the objective of a dual-feasible basis with values and duals from
        // a fresh factorization decides (the incrementally updated ones drift, and a drifted
        // objective pruned a node holding the optimum).
        if (safe_dual_bound() > cutoff_) return lp_outcome::cutoff;
        if (!refactor(true)) return lp_outcome::interrupted;
        compute_basic_values();
        compute_duals();
        if (!dual_feasible_after_flips()) return run_primal();
        if (objective() > cutoff_) return lp_outcome::cutoff;
      }
      // Leaving row: dual steepest edge with exact weights ||e_r' B^-1||^2.
      int r = -1;
      double best = 0.0;
      for (int p = 0; p < m_; ++p) {
        const int j = head_[p];
        const double infeas = x_[j] < lb_[j] - ptol ? lb_[j] - x_[j]
                              : x_[j] > ub_[j] + ptol ? x_[j] - ub_[j]
                                                      : 0.0;
        if (infeas == 0.0) continue;
        if (bland) {
          if (r < 0 || j < head_[r]) r = p;
          continue;
        }
        const double w = std::max(binv_.row(p).squaredNorm(), 1e-12);
        const double score = infeas * infeas / w;
        if (score > best) {
          best = score;
          r = p;
        }
      }
      if (r < 0) return lp_outcome::optimal;
      const int out = head_[r];
      const bool to_lower = x_[out] < lb_[out];
      const double s = to_lower ? 1.0 : -1.0;
      double slack = to_lower ? lb_[out] - x_[out] : x_[out] - ub_[out];
      pivot_row(r, row);
      // Candidates for the bound-flipping ratio test.
      cands.clear();
      double max_abs = 0.0;
      for (int j = 0; j < total_; ++j) {
        const var_status st = status_[j];
        if (st == var_status::basic || is_fixed(j)) continue;
        const double a = s * row[j];
        if (std::abs(a) <= piv) continue;
        if ((st == var_status::at_lower && a < 0.0) || (st == var_status::at_upper && a > 0.0) ||
            st == var_status::at_zero) {
          const double dj = st == var_status::at_zero ? 0.0 : d_[j];
          const double ratio = std::max(st == var_status::at_lower ? dj / -a
                                        : st == var_status::at_upper ? -dj / a
                                                                     : 0.0,
                                        0.0);
          cands.push_back({ratio, j});
          max_abs = std::max(max_abs, std::abs(a));
        }
      }
      if (cands.empty()) {
        // A claim of infeasibility is only trusted on values from a fresh factorization:
        // incrementally updated values lose every digit after a bound flip of a column with
        // huge entries (1e16 x + y <= 4: the row's activity 1e17 + 10 minus 1e17).
        if (fresh_values) return lp_outcome::infeasible;
        fresh_values = true;
        factor_dirty_ = true;
        continue;
      }
      std::sort(cands.begin(), cands.end(), [](const cand& a, const cand& b) {
        return a.ratio < b.ratio || (a.ratio == b.ratio && a.j < b.j);
      });
      // Walk breakpoints: flip boxed candidates while the leaving row stays infeasible.
      std::size_t stop_at = 0;
      if (!bland) {
        for (; stop_at < cands.size(); ++stop_at) {
          const int j = cands[stop_at].j;
          if (!is_boxed(j)) break;
          const double drop = std::abs(row[j]) * (ub_[j] - lb_[j]);
          if (slack - drop < 0.0) break;
          slack -= drop;
        }
        if (stop_at == cands.size()) {
          // Every candidate can flip and the row is still infeasible: flipping all makes
          // progress but the row needs another entering variable; take the last one.
          stop_at = cands.size() - 1;
        }
      }
      // Harris: among candidates with ratio within tolerance of the stopping one, largest |a|.
      int q = cands[stop_at].j;
      if (!bland) {
        const double limit =
            cands[stop_at].ratio + dtol / std::max(std::abs(row[q]), 1e-12);
        double best_a = std::abs(row[q]);
        for (std::size_t k = stop_at + 1; k < cands.size() && cands[k].ratio <= limit; ++k) {
          if (std::abs(row[cands[k].j]) > best_a) {
            best_a = std::abs(row[cands[k].j]);
            q = cands[k].j;
          }
        }
        // Candidates before stop_at flip, except q itself if Harris picked an earlier one.
      }
      const double theta_d = [&] {
        const double a = s * row[q];
        const var_status st = status_[q];
        if (st == var_status::at_zero) return 0.0;
        const double t = st == var_status::at_lower ? d_[q] / -a : -d_[q] / a;
        return std::max(t, 0.0);
      }();
      // Entering column and consistency check between row and column computations.
      ftran_column(q, alpha);
      const double pivot = alpha[r];
      if (std::abs(pivot - row[q]) > 1e-7 * (1.0 + std::abs(pivot)) || std::abs(pivot) <= piv) {
        if (++retries > 3) return lp_outcome::numerical_error;
        factor_dirty_ = true;
        continue;
      }
      retries = 0;
      fresh_values = false;
      ++iterations_;
      ++iterations_in_call_;
      // Bound flips of the candidates passed.
      bool any_flip = false;
      flip_col.setZero();
      for (std::size_t k = 0; k < stop_at && !bland; ++k) {
        const int j = cands[k].j;
        if (j == q) continue;
        const double delta = status_[j] == var_status::at_lower ? ub_[j] - lb_[j] : lb_[j] - ub_[j];
        status_[j] = status_[j] == var_status::at_lower ? var_status::at_upper : var_status::at_lower;
        x_[j] = nonbasic_value(j);
        if (j < n_) {
          for (int q = col_start_[j]; q < col_start_[j + 1]; ++q)
            flip_col[col_row_[q]] += col_val_[q] * delta;
        }
        else flip_col[j - n_] -= delta;
        any_flip = true;
      }
      if (any_flip) {
        flip_alpha.noalias() = binv_ * flip_col;
        for (int p = 0; p < m_; ++p) x_[head_[p]] -= flip_alpha[p];
      }
      // Dual update.
      if (theta_d != 0.0)
        for (int j = 0; j < total_; ++j)
          if (status_[j] != var_status::basic) d_[j] += s * theta_d * row[j];
      // Primal step.
      const double target = to_lower ? lb_[out] : ub_[out];
      const double theta_p = (x_[out] - target) / pivot;
      for (int p = 0; p < m_; ++p) x_[head_[p]] -= theta_p * alpha[p];
      x_[q] += theta_p;
      update_basis(r, q, alpha);
      status_[out] = to_lower ? var_status::at_lower : var_status::at_upper;
      x_[out] = target;
      d_[out] = s * theta_d;
      d_[q] = 0.0;
      if (theta_d <= dtol * 1e-2) {
        if (++degenerate > 20) perturb_costs();
        if (degenerate > opt_.bland_after_degenerate) bland = true;
      } else {
        degenerate = 0;
        bland = false;
      }
    }
  }

  // ---- finishing -----------------------------------------------------------------------
  /// Removes perturbations, re-verifies primal and dual feasibility from a fresh
  /// factorization, and continues with the method that fits if one of them broke.
  lp_outcome finish(lp_outcome out) {
    for (int round = 0; round < 6; ++round) {
      if (out == lp_outcome::unbounded && perturbed_bounds_) {
        // The ray was found in the enlarged region: confirm it on the true bounds.
        remove_bound_perturbation();
        out = run_primal();
        continue;
      }
      if (out != lp_outcome::optimal) {
        // Infeasibility proven on enlarged bounds or under any costs holds for the model.
        remove_bound_perturbation();
        remove_cost_perturbation();
        return out;
      }
      const bool was_perturbed = perturbed_bounds_ || perturbed_costs_;
      remove_bound_perturbation();
      remove_cost_perturbation();
      // Values and reduced costs are updated incrementally between refactorizations; verify
      // them from scratch when the solve did real work or perturbations were removed.
      // Long after the last factorization, the values and duals are recomputed from the
      // updated inverse and a refactorization follows only when they do not solve their
      // systems (`inverse_residuals_small`).
      const bool must_refactor = was_perturbed || round > 0;
      if (must_refactor || updates_since_refactor_ > refactor_interval() / 2) {
        if ((must_refactor || !inverse_residuals_small()) && !refactor(true))
          return lp_outcome::interrupted;
      }
      const bool recheck = verify_ && (round > 0 || iterations_in_call_ > 0);
      if (was_perturbed || recheck || primal_dirty_) compute_basic_values();
      if (was_perturbed || recheck || duals_dirty_) compute_duals();
      const double ptol = opt_.primal_feasibility_tolerance;
      bool primal_ok = true;
      for (int p = 0; p < m_; ++p)
        if (violation(head_[p]) > ptol) primal_ok = false;
      const bool dual_ok = dual_is_feasible();
      if (primal_ok && dual_ok) return lp_outcome::optimal;
      if (dual_ok || dual_feasible_after_flips()) out = run_dual();
      else out = run_primal();
    }
    return lp_outcome::numerical_error;
  }

  /// Recomputes values and reduced costs from the current (updated) inverse and tells
  /// whether they solve their systems: every row's |(A x)_i - s_i| and every basic column's
  /// |c_j - a_j'y| (y = B^-T c_B) within 1e-9 of 1 + the magnitude of their terms. Each
  /// check is a pass over the nonzeros, and the two products with B^-1 cost m^2 each.
  [[nodiscard]] bool inverse_residuals_small() {
    compute_basic_values();
    const vector y = duals();
    compute_duals(y);
    const double tol = 1e-9;
    vector act = vector::Zero(m_), mag = vector::Zero(m_);
    for (int j = 0; j < n_; ++j) {
      const double xj = x_[j];
      if (xj == 0.0) continue;
      if (sparse_) {
        for (int q = col_start_[j]; q < col_start_[j + 1]; ++q) {
          act[col_row_[q]] += col_val_[q] * xj;
          mag[col_row_[q]] += std::abs(col_val_[q] * xj);
        }
      } else {
        act.noalias() += xj * a_.col(j);
        mag.noalias() += std::abs(xj) * a_.col(j).cwiseAbs();
      }
    }
    for (int i = 0; i < m_; ++i)
      if (std::abs(act[i] - x_[n_ + i]) > tol * (1.0 + mag[i] + std::abs(x_[n_ + i])))
        return false;
    for (int p = 0; p < m_; ++p) {
      const int j = head_[p];
      double r = cost_[j], size = std::abs(cost_[j]);
      if (j >= n_) {
        r += y[j - n_];
        size += std::abs(y[j - n_]);
      } else if (sparse_) {
        for (int q = col_start_[j]; q < col_start_[j + 1]; ++q) {
          r -= col_val_[q] * y[col_row_[q]];
          size += std::abs(col_val_[q] * y[col_row_[q]]);
        }
      } else {
        r -= a_.col(j).dot(y);
        size += a_.col(j).cwiseAbs().dot(y.cwiseAbs());
      }
      if (std::abs(r) > tol * (1.0 + size)) return false;
    }
    return true;
  }

  [[nodiscard]] bool dual_is_feasible() const {
    const double tol = opt_.dual_feasibility_tolerance;
    for (int j = 0; j < total_; ++j) {
      const var_status s = status_[j];
      if (s == var_status::basic || is_fixed(j)) continue;
      if (s == var_status::at_lower && d_[j] < -tol) return false;
      if (s == var_status::at_upper && d_[j] > tol) return false;
      if (s == var_status::at_zero && std::abs(d_[j]) > tol) return false;
    }
    return true;
  }

  matrix a_;
  std::vector<int> col_start_, col_row_, row_start_, row_col_;
  std::vector<double> col_val_, row_val_;
  vector scratch_;
  bool sparse_ = false;
  vector cost_, lb_, ub_;
  lp_options opt_;
  std::mt19937 rng_;
  int m_ = 0, n_ = 0, total_ = 0;
  vector x_, d_;
  basis_statuses status_;
  std::vector<int> head_;
  row_major binv_;
  std::vector<int> update_nonzeros_;  ///< Scratch of `update_basis`: nonzeros of the pivot row.
  std::size_t updates_since_refactor_ = 0;
  std::size_t iterations_ = 0;
  std::size_t iterations_in_call_ = 0;
  std::size_t iteration_limit_ = std::numeric_limits<std::size_t>::max();
  double cutoff_ = infinity;
  bool factor_dirty_ = true, primal_dirty_ = true, duals_dirty_ = true;
  bool perturbed_bounds_ = false, perturbed_costs_ = false;
  bool interrupted_ = false;
  bool verify_ = true;
  /// Models with more work per iteration than this ask the interrupt more often (see
  /// `set_check_period`); kernels from this size on are inverted by interruptible blocks.
  static constexpr double large_model_work = double(1 << 17);
  static constexpr int blocked_inverse_size = 512;
  bool large_ = false;
  std::size_t check_period_ = 32;
  std::size_t repairs_ = 0;
  vector saved_lb_, saved_ub_, saved_cost_;
  std::function<bool()> interrupt_;
};

using dense_simplex = basic_dense_simplex<>;

}  // namespace hulk::milp::detail
