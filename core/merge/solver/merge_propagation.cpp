#include "core/merge/solver/merge_solver.h"

namespace hexable::merge_solver {

Solver::Solver(const MergeProblem& p, const MergeOptions& o, int probe_budget, long max_backtracks,
               SearchMemory& memory)
    : p_(p), m_(p.mesh), o_(o), probe_budget_(probe_budget), max_backtracks_(max_backtracks), mem_(memory) {
  for (const NodeConstraint& c : p.nodes)
    if (c.elements.size() > 16) throw Error("node constraint at " + vert_name(c.centre) + " has more than 16 elements");
  var_of_.assign(m_.num_half_faces(), -1);
  for (int h = 0; h < m_.num_half_faces(); ++h)
    if (m_.opposite[h] > h) {
      var_of_[h] = var_of_[m_.opposite[h]] = static_cast<int>(var_h_.size());
      var_h_.push_back(h);
    }
  const int nv = static_cast<int>(var_h_.size());
  mem_.resize(nv);
  // Constraint c < E is edge c, E <= c < ncyc_ a boundary vertex cycle (boundary_cycles.h),
  // c >= ncyc_ node constraint c - ncyc_. Steps are half-faces.
  const int ne = m_.num_edges();
  con_off_.push_back(0);
  for (int e = 0; e < ne; ++e) {
    const int off = m_.fan_offset[e], n = m_.fan_size(e);
    for (int k = 0; k < (m_.edge_boundary[e] ? n - 1 : n); ++k) steps_.push_back(m_.fan_exit[off + k]);
    con_off_.push_back(static_cast<int>(steps_.size()));
    allowed_.push_back(edge_allowed(p, e));
  }
  cycles_ = boundary_vertex_cycles(p);

  for (const BoundaryCycle& c : cycles_) {
    steps_.insert(steps_.end(), c.steps.begin(), c.steps.end());
    con_off_.push_back(static_cast<int>(steps_.size()));
    allowed_.push_back(c.allowed);
  }
  ncyc_ = ne + static_cast<int>(cycles_.size());
  for (const NodeConstraint& c : p.nodes) {
    for (const AxisElement& el : c.elements) steps_.insert(steps_.end(), el.path.begin(), el.path.end());
    con_off_.push_back(static_cast<int>(steps_.size()));
  }
  num_cons_ = static_cast<int>(con_off_.size()) - 1;
  std::vector<int> count(nv + 1, 0);
  std::vector<int> last(nv, -1);
  for (int pass = 0; pass < 2; ++pass) {
    std::fill(last.begin(), last.end(), -1);
    for (int c = 0; c < num_cons_; ++c)
      for (int s = con_off_[c]; s < con_off_[c + 1]; ++s) {
        const int v = var_of_[steps_[s]];
        if (v < 0 || last[v] == c) continue;
        last[v] = c;
        if (pass == 0) ++count[v + 1];
        else var_cons_[fill_[v]++] = c;
      }
    if (pass == 0) {
      for (int v = 0; v < nv; ++v) count[v + 1] += count[v];
      var_con_off_ = count;
      var_cons_.resize(count[nv]);
      fill_.assign(count.begin(), count.end() - 1);
    }
  }
  step_var_.resize(steps_.size());
  step_fwd_.resize(steps_.size());
  for (std::size_t k = 0; k < steps_.size(); ++k) {
    step_var_[k] = var_of_[steps_[k]];
    step_fwd_[k] = step_var_[k] >= 0 && var_h_[step_var_[k]] == steps_[k];
  }
  s_.value.assign(nv, -1);
  s_.domain.resize(nv);
  s_.why.assign(nv, DecisionLevels{});
  for (int v = 0; v < nv; ++v) s_.domain[v] = face_allowed(p, var_h_[v]);
  s_.charts = ChartForest(p);
  con_stamp_.assign(num_cons_, 0);
  on_singular_edge_.assign(m_.num_vertices(), 0);
  for (int e = 0; e < ne; ++e)
    if (p.index4[e] != 0) on_singular_edge_[m_.edges[e][0]] = on_singular_edge_[m_.edges[e][1]] = 1;
  queued_.assign(num_cons_, 0);
  conflicts_.assign(num_cons_, 0);
  read_by_.assign(num_cons_, 0);
  in_work_.assign(nv, 0);
}

// A nogood with one literal left open excludes its value; with none, it is a conflict.
bool Solver::process_nogood(int n) {
  DecisionLevels why;
  int open = -1;
  for (const auto& [v, value] : mem_.nogoods[n].literals) {
    if (s_.value[v] == value) {
      why |= s_.why[v];
      continue;
    }
    if (s_.value[v] >= 0 || !((s_.domain[v] >> value) & 1u) || open >= 0) return true;  // false, or two open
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
  if (c >= num_cons_) return process_nogood(c - num_cons_);
  if (c >= ncyc_) return process_node(c);
  // One pass over the steps (the search's hottest loop): the product before the open matching
  // and after it; a second open matching ends it.
  const int b = con_off_[c], e = con_off_[c + 1];
  int unknown = -1, pos = -1;
  Oct before, after;
  for (int s = b; s < e; ++s) {
    const int v = step_var_[s];
    if (v < 0) continue;  // a boundary half-face: the identity
    const int value = s_.value[v];
    if (value < 0) {
      if (unknown >= 0) return true;  // two or more undetermined (a fan crosses a face once)
      unknown = v;
      pos = s;
      before = after;
      after = Oct::identity();
      continue;
    }
    const Oct r = Oct::from_id(value);
    after = (step_fwd_[s] ? r : r.inverse()) * after;
  }
  // The reasons (the determined matchings' decisions), gathered only when they are recorded.
  const auto reasons = [&] {
    DecisionLevels why;
    for (int s = b; s < e; ++s)
      if (s != pos && step_var_[s] >= 0) why |= s_.why[step_var_[s]];
    return why;
  };
  if (unknown < 0) {
    if ((allowed_[c] >> after.id()) & 1u) return true;
    conflict_why_ = reasons();
    return false;
  }
  // Zippering (eq. 5.12): after * R * before must be allowed.
  const Oct ai = after.inverse(), bi = before.inverse();
  const bool canonical = step_fwd_[pos];
  std::uint32_t mask = 0;
  for (std::uint32_t a = allowed_[c]; a; a &= a - 1) {
    const Oct x = ai * Oct::from_id(std::countr_zero(a)) * bi;
    mask |= oct_bit(canonical ? x : x.inverse());
  }
  if ((s_.domain[unknown] & mask) == s_.domain[unknown]) return true;
  zippering_ = c;
  const bool ok = restrict(unknown, mask, reasons());
  zippering_ = -1;
  return ok;
}

// A node constraint restricted to the elements whose paths are determined plus those whose one
// undetermined matching is v is implied by it: each such v is restricted to the values that
// satisfy the restriction (the decidable corners and patches of Algorithm 4).
bool Solver::process_node(int c) {
  const NodeConstraint& nc = p_.nodes[c - ncyc_];
  const int n = static_cast<int>(nc.elements.size());
  int ev[16];
  std::uint32_t known_set = 0;
  DecisionLevels why;  // of every determined matching on the paths (a superset of the reasons)
  for (int i = 0; i < n; ++i) {
    ev[i] = -1;
    for (int h : nc.elements[i].path) {
      if (known(h)) {
        if (var_of_[h] >= 0) why |= s_.why[var_of_[h]];
        continue;
      }
      const int v = var_of_[h];
      ev[i] = ev[i] == -1 || ev[i] == v ? v : -2;
    }
    if (ev[i] == -1) known_set |= 1u << i;
  }
  auto mat_fn = [this](int h) { return mat(h); };
  if (std::popcount(known_set) == n) {
    if (node_holds(nc, mat_fn)) return true;
    conflict_why_ = why;
    return false;
  }
  for (int i = 0; i < n; ++i) {
    const int v = ev[i];
    if (v < 0 || s_.value[v] >= 0) continue;
    const std::uint32_t subset = node_subset(ev, n, i, known_set);
    if (!subset) continue;
    const std::uint32_t d = s_.domain[v];
    std::uint32_t mask = 0;
    for (int id = 0; id < Oct::order; ++id) {
      if (!((d >> id) & 1u)) continue;
      s_.value[v] = static_cast<std::int8_t>(id);
      if (node_holds(nc, mat_fn, subset)) mask |= 1u << id;
    }
    s_.value[v] = -1;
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
  const std::uint32_t d = s_.domain[v];
  reps.clear();
  const int h = var_h_[v], i = h / 4, j = m_.opposite[h] / 4;
  const ChartForest::Found fi = s_.charts.find(i), fj = s_.charts.find(j);
  if (fi.root == fj.root) {
    chart_continuing_first(d, (fj.x * fi.x.inverse()).id(), reps);
    return;
  }
  const std::uint32_t gj = s_.charts.gauge_at(fj), gi = s_.charts.gauge_at(fi);
  const bool free_i = gi == kAll, free_j = gj == kAll;
  if ((free_i || free_j) && mode == Mode::strict && (!growth_ || !s_.charts.anchored(free_i ? fj : fi))) return;
  double_coset_representatives(d, gi, gj, reps);
}

}  // namespace hexable::merge_solver
