// Propagation of the search over faces: zippering (eq. 5.12) at fans and boundary vertex cycles,
// node restriction (eqs. 5.7-5.9), learned nogoods, and the gauge step that sets a matching free up
// to the gauge of its two charts (5.1.3).
#include "core/merge/solver/node_restriction.h"
#include "core/merge/solver/solver.h"

namespace hexable::merge_solver {

// A nogood with one literal left open excludes its value; with none, it is a conflict.
bool Solver::process_nogood(int n) {
  DecisionLevels why;
  int open = -1;
  for (const auto& [v, value] : mem_.nogoods[n].literals) {
    if (state_.value(v) == value) {
      why |= state_.why(v);
      continue;
    }
    if (!state_.open(v) || !((state_.domain(v) >> value) & 1u) || open >= 0) return true;  // false, or two open
    open = v;
  }
  if (open < 0) {
    conflict_why_ = why;
    return false;
  }
  for (const auto& [v, value] : mem_.nogoods[n].literals)
    if (v == open) return restrict(v, ~(1u << value), why);
  return true;
}

bool Solver::process(int c) {
  if (c >= sys_.num_constraints) return process_nogood(c - sys_.num_constraints);
  if (c >= sys_.first_node) return process_node(c);
  // One pass over the steps (the search's hottest loop): the product before the open matching
  // and after it; a second open matching ends it.
  const int b = sys_.con_off[c], e = sys_.con_off[c + 1];
  int unknown = -1, pos = -1;
  Oct before, after;
  for (int s = b; s < e; ++s) {
    const int v = sys_.step_var[s];
    if (v < 0) continue;  // a boundary half-face: the identity
    const int value = state_.value(v);
    if (value < 0) {
      if (unknown >= 0) return true;  // two or more undetermined (a fan crosses a face once)
      unknown = v;
      pos = s;
      before = after;
      after = Oct::identity();
      continue;
    }
    after = sys_.step_matching(s, value) * after;
  }
  // The reasons (the determined matchings' decisions), gathered only when they are recorded.
  const auto reasons = [&] {
    DecisionLevels why;
    for (int s = b; s < e; ++s)
      if (s != pos && sys_.step_var[s] >= 0) why |= state_.why(sys_.step_var[s]);
    return why;
  };
  if (unknown < 0) {
    if ((sys_.allowed[c] >> after.id()) & 1u) return true;
    conflict_why_ = reasons();
    return false;
  }
  // Zippering (eq. 5.12): after * R * before must be allowed.
  const Oct ai = after.inverse(), bi = before.inverse();
  const bool canonical = sys_.step_fwd[pos];
  std::uint32_t mask = 0;
  for (std::uint32_t a = sys_.allowed[c]; a; a &= a - 1) {
    const Oct x = ai * Oct::from_id(std::countr_zero(a)) * bi;
    mask |= oct_bit(canonical ? x : x.inverse());
  }
  if ((state_.domain(unknown) & mask) == state_.domain(unknown)) return true;
  zippering_ = c;
  const bool ok = restrict(unknown, mask, reasons());
  zippering_ = -1;
  return ok;
}

// A node constraint restricted to the elements whose paths are determined plus those whose one
// undetermined matching is v is implied by it: each such v is restricted to the values that
// satisfy the restriction (node_restriction.h).
bool Solver::process_node(int c) {
  const NodeConstraint& nc = sys_.node(c);
  const int n = static_cast<int>(nc.elements.size());
  int ev[16];
  std::uint32_t known_set = 0;
  DecisionLevels why;  // of every determined matching on the paths (a superset of the reasons)
  for (int i = 0; i < n; ++i) {
    ev[i] = -1;
    for (int h : nc.elements[i].path) {
      const int v = sys_.var_of[h];
      if (known(h)) {
        if (v >= 0) why |= state_.why(v);
        continue;
      }
      ev[i] = ev[i] == -1 || ev[i] == v ? v : -2;
    }
    if (ev[i] == -1) known_set |= 1u << i;
  }
  if (std::popcount(known_set) == n) {
    if (node_holds(nc, [this](int h) { return mat(h); })) return true;
    conflict_why_ = why;
    return false;
  }
  for (int i = 0; i < n; ++i) {
    const int v = ev[i];
    if (v < 0 || !state_.open(v)) continue;
    const std::uint32_t subset = node_subset(ev, n, i, known_set);
    if (!subset) continue;
    std::uint32_t mask = 0;
    for (std::uint32_t d = state_.domain(v); d; d &= d - 1) {
      const int id = std::countr_zero(d);
      // The matchings with v set to id (its half-faces read id, the others the state).
      const auto with_id = [&](int h) { return sys_.var_of[h] == v ? sys_.matching(h, id) : mat(h); };
      if (node_holds(nc, with_id, subset)) mask |= 1u << id;
    }
    if (!restrict(v, mask, why)) return false;
  }
  return true;
}

// Candidate values of v up to the gauge of the two charts it would merge, into `reps`: one per
// double coset G_j r G_i of its allowed values. A free chart (no aligned axis) joins only a chart
// that reaches the boundary (the volume forest of Algorithm 4 grows from the boundary charts), except
// along node paths (constrained chart-merging sets the other matchings of a path first) and when
// nothing else is left; an empty list means "not now".
void Solver::representatives(int v, Mode mode, std::vector<int>& reps) {
  const std::uint32_t d = state_.domain(v);
  reps.clear();
  const int h = sys_.var_h[v], i = h / 4, j = sys_.mesh.opposite[h] / 4;
  const ChartForest& charts = state_.charts();
  const ChartForest::Found fi = charts.find(i), fj = charts.find(j);
  if (fi.root == fj.root) {
    chart_continuing_first(d, (fj.x * fi.x.inverse()).id(), reps);
    return;
  }
  const std::uint32_t gj = charts.gauge_at(fj), gi = charts.gauge_at(fi);
  const bool free_i = gi == kAll, free_j = gj == kAll;
  if ((free_i || free_j) && mode == Mode::strict && (!growth_ || !charts.anchored(free_i ? fj : fi))) return;
  double_coset_representatives(d, gi, gj, reps);
}

// The gauge step over the queued matchings: one with a single representative is set.
bool Solver::drain(Mode mode) {
  while (!work_.empty()) {
    const int v = work_.front();
    work_.pop_front();
    in_work_[v] = 0;
    if (!state_.open(v)) continue;
    representatives(v, mode, reps_);
    if (reps_.size() != 1) continue;
    ++chosen_;
    assign(v, reps_[0], state_.why(v));
    if (!propagate()) return false;
  }
  return true;
}

bool Solver::merge_free(const int* first, const int* last) {
  for (const int* h = first; h != last; ++h) {
    const int v = sys_.var_of[*h];
    if (v < 0 || !state_.open(v)) continue;
    representatives(v, Mode::path, reps_);
    if (reps_.size() != 1) continue;
    ++chosen_;
    assign(v, reps_[0], state_.why(v));
    if (!propagate()) return false;
  }
  return true;
}

}  // namespace hexable::merge_solver
