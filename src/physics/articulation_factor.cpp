// The articulated solver's joint-space inertia M on the tree's pattern (articulation.hpp's
// TreeMatrix): its shape, M factored as L^T D L in place, and the solves with the factors.
#include "articulation.hpp"

#include <algorithm>

namespace sinew {

void Articulation::shape_matrix() {
  const int dofs = dof_count();
  m_.start.assign(dofs, 0);
  m_.depth.assign(dofs, 0);
  m_.at.assign(static_cast<std::size_t>(dofs) * dofs, -1);
  auto at = [&](int row, int col) -> int& {
    return m_.at[static_cast<std::size_t>(row) * dofs + col];
  };
  int size = 36;  // the root's six rows, 6 x 6
  for (int k = 0; k < std::min(dofs, 6); ++k) {
    m_.start[k] = 6 * k;
    for (int j = 0; j <= k; ++j) at(k, j) = 6 * k + j;
  }
  for (int k = 6; k < dofs; ++k) {
    const std::span<const int> up = ancestors(k);
    const int depth = static_cast<int>(up.size());
    m_.start[k] = size;
    m_.depth[k] = depth;
    at(k, k) = size;
    for (int m = 0; m < depth; ++m) at(k, up[m]) = size + 1 + m;
    for (int j = 0; j < 6; ++j) at(k, j) = size + 1 + depth + j;
    size += 7 + depth;
  }
  for (int k = 0; k < dofs; ++k) {
    for (int j = 0; j < k; ++j) at(j, k) = at(k, j);
  }
  m_.v.assign(static_cast<std::size_t>(size), 0.0);
}

void Articulation::factor() {
  // L^T D L in place (Featherstone 2005, LTDL): no fill-in beyond the tree's own pattern. Row k
  // updates its ancestors' rows, deepest first: ancestor up[m]'s row is k's from entry 1 + m on
  // (its diagonal, its own ancestors, the root's six), so each update is one contiguous run,
  // which the compiler vectorises; the root's six rows, 5 down to 0, last.
  const int dofs = dof_count();
  double* const v = m_.v.data();
  auto root_block = [v](const double* __restrict row_k, double inv, int top) {
#pragma GCC unroll 6
    for (int i = top; i >= 0; --i) {
      const double a = row_k[i] * inv;
      double* __restrict row_i = v + 6 * i;
#pragma GCC unroll 6
      for (int j = 0; j <= i; ++j) row_i[j] -= a * row_k[j];
    }
  };
  for (int k = dofs - 1; k >= 6; --k) {
    double* __restrict row_k = v + m_.start[k];
    const int depth = m_.depth[k];
    const int* up = anc_.data() + anc_start_[k];
    const double inv = 1.0 / row_k[0];
    for (int m = 0; m < depth; ++m) {
      const double a = row_k[1 + m] * inv;
      double* __restrict row_i = v + m_.start[up[m]];
      const double* __restrict from = row_k + 1 + m;
      const int count = depth - m + 6;
      for (int q = 0; q < count; ++q) row_i[q] -= a * from[q];
      row_k[1 + m] = a;
    }
    double* root = row_k + 1 + depth;
    root_block(root, inv, 5);
    for (int i = 0; i < 6; ++i) root[i] *= inv;
  }
  for (int k = std::min(dofs, 6) - 1; k >= 1; --k) {
    double* row_k = v + 6 * k;
    const double inv = 1.0 / row_k[k];
    root_block(row_k, inv, k - 1);
    for (int i = 0; i < k; ++i) row_k[i] *= inv;
  }
  for (int k = 0; k < dofs; ++k) inv_diag_[k] = 1.0 / m_.v[static_cast<std::size_t>(m_.at[static_cast<std::size_t>(k) * dofs + k])];
}

void Articulation::backward(double* x) const {
  backward_hinges(nullptr, dof_count() - 6, x);
  backward_root(x);
}

void Articulation::backward_hinges(const int* order, int count, double* x) const {
  // (The root's six entries, which every step updates, are summed in registers and stored once:
  // the same operations in the same order as in x.)
  double root_x[6];
  for (int i = 0; i < 6; ++i) root_x[i] = x[i];
  const int last = dof_count() - 1;
  for (int n = 0; n < count; ++n) {
    const int k = order ? order[n] : last - n;
    const double xk = x[k];
    if (xk == 0.0) continue;  // a contact's J^T is zero off its bone's chain
    const double* row_k = m_.row(k);
    const int depth = m_.depth[k];
    const int* up = anc_.data() + anc_start_[k];
    for (int m = 0; m < depth; ++m) x[up[m]] -= row_k[1 + m] * xk;
    const double* root = row_k + 1 + depth;
    for (int i = 0; i < 6; ++i) root_x[i] -= root[i] * xk;
  }
  for (int i = 0; i < 6; ++i) x[i] = root_x[i];
}

void Articulation::backward_root(double* x) const {
  const double* v = m_.v.data();
#pragma GCC unroll 5
  for (int k = 5; k >= 1; --k) {
    if (x[k] == 0.0) continue;
    const double* row_k = v + 6 * k;
    const double xk = x[k];
#pragma GCC unroll 5
    for (int i = 0; i < k; ++i) x[i] -= row_k[i] * xk;
  }
}

void Articulation::solve(double* x) const {
  const int dofs = dof_count();
  backward(x);
  for (int k = 0; k < dofs; ++k) x[k] *= inv_diag_[k];
  const double* v = m_.v.data();
  for (int k = 1; k < std::min(dofs, 6); ++k) {
    const double* row_k = v + 6 * k;
    double xk = x[k];
    for (int i = k - 1; i >= 0; --i) xk -= row_k[i] * x[i];
    x[k] = xk;
  }
  for (int k = 6; k < dofs; ++k) {
    const double* row_k = m_.row(k);
    const int depth = m_.depth[k];
    const int* up = anc_.data() + anc_start_[k];
    double xk = x[k];
    for (int m = 0; m < depth; ++m) xk -= row_k[1 + m] * x[up[m]];
    const double* root = row_k + 1 + depth;
    for (int i = 5; i >= 0; --i) xk -= root[i] * x[i];
    x[k] = xk;
  }
}

bool Articulation::decouple_prescribed(double* rhs) {
  const int dofs = dof_count();
  bool any = false;
  for (int k = 0; k < dofs; ++k) {
    if (!prescribed_[k] || (k < 6 && fixed_root_)) continue;  // (a fixed root is decoupled)
    any = true;
    for (int j = 0; j < dofs; ++j) {
      const int at = m_.at[static_cast<std::size_t>(j) * dofs + k];
      if (j == k) continue;
      if (rhs) rhs[j] -= (at >= 0 ? m_.v[static_cast<std::size_t>(at)] : 0.0) * prescribed_u_[k];
      if (at >= 0) m_.v[static_cast<std::size_t>(at)] = 0.0;
    }
  }
  for (int k = 0; k < dofs && any; ++k) {
    if (!prescribed_[k] || (k < 6 && fixed_root_)) continue;
    m_[static_cast<std::size_t>(k) * dofs + k] = 1.0;
    if (rhs) rhs[k] = prescribed_u_[k];
  }
  return any;
}

std::vector<double> Articulation::mass_matrix() const {
  Articulation copy = *this;
  copy.composite(Vec3(0.0));
  const std::size_t entries = copy.m_.at.size();
  std::vector<double> full(entries, 0.0);
  for (std::size_t i = 0; i < entries; ++i) {
    if (copy.m_.at[i] >= 0) full[i] = copy.m_.v[static_cast<std::size_t>(copy.m_.at[i])];
  }
  return full;
}

}  // namespace sinew
