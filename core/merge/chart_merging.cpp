#include "core/merge/chart_merging.h"

#include <algorithm>
#include <bit>
#include <deque>
#include <map>

#include "core/merge/chart_forest.h"
#include "core/util/error.h"
#include "core/util/random.h"

namespace hexable {

const char* merge_status_name(MergeStatus s) {
  switch (s) {
    case MergeStatus::feasible: return "feasible";
    case MergeStatus::infeasible: return "infeasible";
    case MergeStatus::search_limit: return "search_limit";
  }
  return "?";
}

namespace {

constexpr std::uint32_t kAll = (1u << 24) - 1;
// Matchings probed per FindBestPatch step (each probe copies the search state).
constexpr int kProbeBudget = 64;

// The search runs as a short portfolio of exhaustive attempts (a restart keeps completeness: each
// attempt alone is exhaustive, only capped). Probing decides the patches of complete node
// constraints (hex-induced inputs: a few branches where plain branching needs thousands), but
// costs a state copy per probe and can order the branching badly where the constraints leave
// freedom (graph JSON inputs with underived node relations: 107 plain branches, > 1000 probed).
struct Attempt {
  int probe_budget;
  long max_branches;  // 0: the caller's limit
};
// Caps grow by about 5x per attempt, alternating the two orders, so an input that one order solves
// in b branches costs O(b) in all (fields' graphs, issue 16: 23 probed branches after a failed
// plain attempt of 2000 before).
constexpr Attempt kAttempts[] = {{kProbeBudget, 16}, {0, 100}, {kProbeBudget, 400}, {0, 2000}, {kProbeBudget, 0}};

// True if one g in Oct maps the targets onto the transported axes; `mat` looks matchings up.
template <class F>
bool node_holds(const NodeConstraint& c, const F& mat, std::uint32_t subset = ~0u) {
  Dir moved[16];
  const std::size_t n = std::min<std::size_t>(c.elements.size(), 16);
  for (std::size_t i = 0; i < n; ++i) {
    if (!((subset >> i) & 1u)) continue;
    Oct r;
    for (int h : c.elements[i].path) r = mat(h) * r;
    moved[i] = r.apply(c.elements[i].axis);
  }
  for (int id = 0; id < Oct::order; ++id) {
    const Oct g = Oct::from_id(id);
    bool ok = true;
    for (std::size_t i = 0; ok && i < n; ++i) ok = !((subset >> i) & 1u) || g.apply(c.elements[i].target) == moved[i];
    if (ok) return true;
  }
  return false;
}

enum class Mode { strict, relaxed, path };

struct State {
  std::vector<std::int8_t> value;
  std::vector<std::uint32_t> domain;
  ChartForest charts;
  long assigned = 0;
};

class Solver {
 public:
  Solver(const MergeProblem& p, const MergeOptions& o, int probe_budget, std::vector<double>& activity)
      : p_(p), m_(p.mesh), o_(o), probe_budget_(probe_budget), activity_(activity) {
    for (const NodeConstraint& c : p.nodes)
      if (c.elements.size() > 16) throw Error("node constraint at " + vert_name(c.centre) + " has more than 16 elements");
    var_of_.assign(m_.num_half_faces(), -1);
    for (int h = 0; h < m_.num_half_faces(); ++h)
      if (m_.opposite[h] > h) {
        var_of_[h] = var_of_[m_.opposite[h]] = static_cast<int>(var_h_.size());
        var_h_.push_back(h);
      }
    const int nv = static_cast<int>(var_h_.size());
    if (activity_.size() != var_h_.size()) activity_.assign(var_h_.size(), 0);
    // Constraint c < E is edge c; c >= E is node constraint c - E. Steps are half-faces.
    const int ne = m_.num_edges();
    con_off_.push_back(0);
    for (int e = 0; e < ne; ++e) {
      const int off = m_.fan_offset[e], n = m_.fan_size(e);
      for (int k = 0; k < (m_.edge_boundary[e] ? n - 1 : n); ++k) steps_.push_back(m_.fan_exit[off + k]);
      con_off_.push_back(static_cast<int>(steps_.size()));
      allowed_.push_back(edge_allowed(p, e));
    }
    ncyc_ = ne;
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
    s_.value.assign(nv, -1);
    s_.domain.resize(nv);
    for (int v = 0; v < nv; ++v) s_.domain[v] = face_allowed(p, var_h_[v]);
    s_.charts = ChartForest(p);
    queued_.assign(num_cons_, 0);
    in_work_.assign(nv, 0);
  }

  MergeResult run();

 private:
  Oct mat(int h) const {
    const int v = var_of_[h];
    if (v < 0) return Oct::identity();
    const Oct r = Oct::from_id(s_.value[v]);
    return var_h_[v] == h ? r : r.inverse();
  }
  bool known(int h) const {
    const int v = var_of_[h];
    return v < 0 || s_.value[v] >= 0;
  }
  void push_con(int c) {
    if (!queued_[c]) {
      queued_[c] = 1;
      cons_.push_back(c);
    }
  }
  void push_var(int v) {
    if (!in_work_[v] && s_.value[v] < 0) {
      in_work_[v] = 1;
      work_.push_back(v);
    }
  }
  void push_tet_vars(int t) {
    for (int i = 0; i < 4; ++i)
      if (var_of_[4 * t + i] >= 0) push_var(var_of_[4 * t + i]);
  }
  void assign(int v, int id) {
    s_.value[v] = static_cast<std::int8_t>(id);
    s_.domain[v] = 1u << id;
    ++s_.assigned;
    const int h = var_h_[v];
    s_.charts.assign(h / 4, m_.opposite[h] / 4, Oct::from_id(id));
    for (int k = var_con_off_[v]; k < var_con_off_[v + 1]; ++k) push_con(var_cons_[k]);
    push_tet_vars(h / 4);
    push_tet_vars(m_.opposite[h] / 4);
    if (o_.progress && (s_.assigned & 0xFFFF) == 0)
      o_.progress("matchings: " + std::to_string(s_.assigned) + " of " + std::to_string(var_h_.size()) + " determined");
  }
  bool restrict(int v, std::uint32_t mask) {
    const std::uint32_t d = s_.domain[v] & mask;
    if (d == s_.domain[v]) return true;
    s_.domain[v] = d;
    if (d == 0) return false;
    if ((d & (d - 1)) == 0) {
      ++forced_;
      assign(v, std::countr_zero(d));
    } else {
      push_var(v);
    }
    return true;
  }
  bool process(int c);
  bool propagate() {
    while (!cons_.empty()) {
      const int c = cons_.front();
      cons_.pop_front();
      queued_[c] = 0;
      if (!process(c)) {
        conflict_ = c;
        return false;
      }
    }
    return true;
  }
  bool process_node(int c);
  std::vector<int> representatives(int v, Mode mode);
  bool drain(Mode mode);
  bool path_merge(int c);
  bool phases();
  void seed(std::vector<int> half_faces);
  bool backtrack();
  bool probe(int v, int id);
  std::vector<int> survivors(int v, const std::vector<int>& reps);
  Violation describe(int c) const;

  const MergeProblem& p_;
  const TetMesh& m_;
  MergeOptions o_;
  int probe_budget_;
  // Conflict activity per variable (VSIDS-like): the variables of a constraint that failed are
  // bumped, older bumps decay; branching prefers active variables. Kept across the attempts, so a
  // restart starts where the failed branches pointed. Changes the order only, never the answer.
  std::vector<double>& activity_;
  double bump_ = 1;
  std::vector<int> active_;   // the variables with activity, most active first (ties by id)
  bool active_stale_ = true;  // activity changed since active_ was sorted
  void bump(int c) {
    active_stale_ = true;
    for (int k = con_off_[c]; k < con_off_[c + 1]; ++k)
      if (var_of_[steps_[k]] >= 0) activity_[var_of_[steps_[k]]] += bump_;
    bump_ /= 0.95;
    if (bump_ > 1e100) {
      for (double& a : activity_) a *= 1e-100;
      bump_ *= 1e-100;
    }
  }
  std::vector<int> var_of_, var_h_;
  std::vector<int> con_off_, steps_, var_con_off_, var_cons_, fill_;
  std::vector<std::uint32_t> allowed_;
  int num_cons_ = 0, ncyc_ = 0;  // ncyc_: the edge constraints
  State s_;
  std::deque<int> cons_, work_;
  std::vector<char> queued_, in_work_;
  struct Branch {
    State state;
    int var;
    std::vector<int> rest;
  };
  std::vector<Branch> stack_;
  int conflict_ = -1;
  bool growth_ = false;  // free charts may join boundary charts (after the node paths)
  std::map<int, int> conflicts_;
  long forced_ = 0, chosen_ = 0, decided_ = 0, branches_ = 0, backtracks_ = 0;
};

bool Solver::process(int c) {
  if (c >= ncyc_) return process_node(c);
  const int b = con_off_[c], e = con_off_[c + 1];
  int unknown = -1, pos = -1;
  for (int s = b; s < e; ++s)
    if (!known(steps_[s])) {
      if (unknown >= 0) return true;  // two or more undetermined (a fan crosses a face once)
      unknown = var_of_[steps_[s]];
      pos = s;
    }
  if (unknown < 0) {
    Oct r;
    for (int s = b; s < e; ++s) r = mat(steps_[s]) * r;
    return (allowed_[c] >> r.id()) & 1u;
  }
  // Zippering (eq. 5.12): after * R * before must be allowed.
  Oct before, after;
  for (int s = b; s < pos; ++s) before = mat(steps_[s]) * before;
  for (int s = pos + 1; s < e; ++s) after = mat(steps_[s]) * after;
  const Oct ai = after.inverse(), bi = before.inverse();
  const bool canonical = var_h_[unknown] == steps_[pos];
  std::uint32_t mask = 0;
  for (int id = 0; id < Oct::order; ++id)
    if ((allowed_[c] >> id) & 1u) {
      const Oct x = ai * Oct::from_id(id) * bi;
      mask |= oct_bit(canonical ? x : x.inverse());
    }
  return restrict(unknown, mask);
}

// A node constraint restricted to the elements whose paths are determined plus those whose one
// undetermined matching is v is implied by it: each such v is restricted to the values that
// satisfy the restriction (the decidable corners and patches of Algorithm 4).
bool Solver::process_node(int c) {
  const NodeConstraint& nc = p_.nodes[c - ncyc_];
  const int n = static_cast<int>(nc.elements.size());
  int ev[16];
  std::uint32_t known_set = 0;
  for (int i = 0; i < n; ++i) {
    ev[i] = -1;
    for (int h : nc.elements[i].path) {
      if (known(h)) continue;
      const int v = var_of_[h];
      ev[i] = ev[i] == -1 || ev[i] == v ? v : -2;
    }
    if (ev[i] == -1) known_set |= 1u << i;
  }
  auto mat_fn = [this](int h) { return mat(h); };
  if (std::popcount(known_set) == n) return node_holds(nc, mat_fn);
  for (int i = 0; i < n; ++i) {
    const int v = ev[i];
    if (v < 0 || s_.value[v] >= 0) continue;
    std::uint32_t subset = known_set;
    bool first = true;
    for (int j = 0; j < n; ++j)
      if (ev[j] == v) {
        subset |= 1u << j;
        first = first && j >= i;
      }
    if (!first || std::popcount(subset) < 2) continue;
    const std::uint32_t d = s_.domain[v];
    std::uint32_t mask = 0;
    for (int id = 0; id < Oct::order; ++id) {
      if (!((d >> id) & 1u)) continue;
      s_.value[v] = static_cast<std::int8_t>(id);
      if (node_holds(nc, mat_fn, subset)) mask |= 1u << id;
    }
    s_.value[v] = -1;
    if (!restrict(v, mask)) return false;
  }
  return true;
}

// Candidate values of v up to the gauge of the two charts it would merge: one per double coset
// G_j r G_i of its allowed values. A free chart (no aligned axis) joins only a chart that reaches
// the boundary (the volume forest of Algorithm 4 grows from the boundary charts), except
// along node paths (constrained chart-merging sets the other matchings of a path first) and when
// nothing else is left; an empty list means "not now".
std::vector<int> Solver::representatives(int v, Mode mode) {
  const std::uint32_t d = s_.domain[v];
  std::vector<int> reps;
  const int h = var_h_[v], i = h / 4, j = m_.opposite[h] / 4;
  if (s_.charts.find(i).root == s_.charts.find(j).root) {
    for (int id = 0; id < Oct::order; ++id)
      if ((d >> id) & 1u) reps.push_back(id);
    return reps;
  }
  const std::uint32_t gj = s_.charts.gauge_at(j), gi = s_.charts.gauge_at(i);
  const bool free_i = gi == kAll, free_j = gj == kAll;
  if (free_i || free_j) {
    if (mode == Mode::strict && (!growth_ || !(free_i ? s_.charts.anchored(j) : s_.charts.anchored(i)))) return reps;
    return {std::countr_zero(d)};
  }
  std::uint32_t covered = 0;
  for (int id = 0; id < Oct::order; ++id) {
    if (!((d >> id) & 1u) || ((covered >> id) & 1u)) continue;
    reps.push_back(id);
    const Oct r = Oct::from_id(id);
    for (int a = 0; a < Oct::order; ++a) {
      if (!((gj >> a) & 1u)) continue;
      const Oct ar = Oct::from_id(a) * r;
      for (int b = 0; b < Oct::order; ++b)
        if ((gi >> b) & 1u) covered |= oct_bit(ar * Oct::from_id(b));
    }
  }
  return reps;
}

bool Solver::drain(Mode mode) {
  while (!work_.empty()) {
    const int v = work_.front();
    work_.pop_front();
    in_work_[v] = 0;
    if (s_.value[v] >= 0) continue;
    const std::vector<int> reps = representatives(v, mode);
    if (reps.size() != 1) continue;
    ++chosen_;
    assign(v, reps[0]);
    if (!propagate()) return false;
  }
  return true;
}

bool Solver::path_merge(int c) {
  for (int s = con_off_[ncyc_ + c]; s < con_off_[ncyc_ + c + 1]; ++s) {
    const int v = var_of_[steps_[s]];
    if (v < 0 || s_.value[v] >= 0) continue;
    const std::vector<int> reps = representatives(v, Mode::path);
    if (reps.size() != 1) continue;
    ++chosen_;
    assign(v, reps[0]);
    if (!propagate()) return false;
  }
  return true;
}

bool Solver::phases() {
  const int ne = m_.num_edges();
  for (int c = 0; c < num_cons_; ++c) push_con(c);
  if (!propagate()) return false;
  std::vector<int> list;
  // Algorithm 2: singular edge fans, then tangent continuity and sector paths.
  for (int e = 0; e < ne; ++e)
    if (p_.index4[e] != 0) list.insert(list.end(), steps_.begin() + con_off_[e], steps_.begin() + con_off_[e + 1]);
  seed(std::move(list));
  if (!drain(Mode::strict)) return false;
  // Tangent continuity and sector paths join the tubes of arcs (Algorithm 2); corner, star and
  // normal paths join tubes at nodes and to the boundary before the volume forest exists, while
  // the tetrahedra of their vertex stars are still free (Algorithm 4, lines 1-5 and 13-14).
  for (int pass = 0; pass < 2; ++pass)
    for (std::size_t c = 0; c < p_.nodes.size(); ++c) {
      const bool arc = p_.nodes[c].kind == NodeKind::tangent || p_.nodes[c].kind == NodeKind::sector;
      if (arc == (pass == 0) && !path_merge(static_cast<int>(c))) return false;
    }
  if (!drain(Mode::strict)) return false;
  growth_ = true;
  // Algorithm 3: boundary fans (the interior dual paths of boundary dual edges).
  list.clear();
  for (int e = 0; e < ne; ++e)
    if (m_.edge_boundary[e] && p_.index4[e] == 0)
      list.insert(list.end(), steps_.begin() + con_off_[e], steps_.begin() + con_off_[e + 1]);
  seed(std::move(list));
  if (!drain(Mode::strict)) return false;
  // Algorithm 4: the volume forest grown from the boundary tetrahedra.
  list.clear();
  std::vector<char> seen(m_.num_tets(), 0);
  std::vector<int> order;
  for (int t = 0; t < m_.num_tets(); ++t)
    if (p_.tet_boundary[t] >= 0) {
      seen[t] = 1;
      order.push_back(t);
    }
  for (std::size_t k = 0; k < order.size(); ++k)
    for (int i = 0; i < 4; ++i) {
      const int o = m_.opposite[4 * order[k] + i];
      list.push_back(4 * order[k] + i);
      if (o >= 0 && !seen[o / 4]) {
        seen[o / 4] = 1;
        order.push_back(o / 4);
      }
    }
  seed(std::move(list));
  return drain(Mode::strict);
}

void Solver::seed(std::vector<int> half_faces) {
  if (o_.shuffle_seed) {
    Rng rng(o_.shuffle_seed ^ half_faces.size());
    for (int k = static_cast<int>(half_faces.size()) - 1; k > 0; --k) std::swap(half_faces[k], half_faces[rng.below(k + 1)]);
  }
  for (int h : half_faces)
    if (var_of_[h] >= 0) push_var(var_of_[h]);
}

Violation Solver::describe(int c) const {
  const int ne = m_.num_edges();
  if (c < ne)
    return {ViolationKind::edge_holonomy, c,
            "fan holonomy for index " + std::to_string(p_.index4[c]) + "/4 (eq. 5.6) between " + vert_name(m_.edges[c][0]) +
                " and " + vert_name(m_.edges[c][1])};
  return {ViolationKind::node, c - ncyc_,
          "node constraint (eqs. 5.7-5.9) in the chart of " + tet_name(p_.nodes[c - ncyc_].common_tet)};
}

bool Solver::probe(int v, int id) {
  const State saved = s_;
  const long forced = forced_;
  assign(v, id);
  const bool ok = propagate();
  for (int c : cons_) queued_[c] = 0;
  cons_.clear();
  conflict_ = -1;
  s_ = saved;
  forced_ = forced;
  return ok;
}

std::vector<int> Solver::survivors(int v, const std::vector<int>& reps) {
  std::vector<int> out;
  for (int id : reps)
    if (probe(v, id)) out.push_back(id);
  return out;
}

bool Solver::backtrack() {
  if (conflict_ >= 0) {
    ++conflicts_[conflict_];
    bump(conflict_);
  }
  conflict_ = -1;
  ++backtracks_;
  while (!stack_.empty()) {
    Branch& top = stack_.back();
    if (top.rest.empty()) {
      stack_.pop_back();
      continue;
    }
    const int id = top.rest.back();
    top.rest.pop_back();
    s_ = top.state;
    cons_.clear();
    work_.clear();
    std::fill(queued_.begin(), queued_.end(), 0);
    std::fill(in_work_.begin(), in_work_.end(), 0);
    for (int v = 0; v < static_cast<int>(var_h_.size()); ++v) push_var(v);
    assign(top.var, id);
    return true;
  }
  return false;
}

MergeResult Solver::run() {
  MergeResult res;
  const long total = static_cast<long>(var_h_.size());
  bool ok = phases();
  for (;;) {
    ok = ok && propagate() && drain(Mode::strict);
    if (ok && s_.assigned < total) {
      for (int v = 0; v < total; ++v) push_var(v);
      ok = drain(Mode::relaxed);
    }
    if (ok && s_.assigned == total) {
      std::vector<Oct> matching(m_.num_half_faces(), Oct::identity());
      for (int h = 0; h < m_.num_half_faces(); ++h) matching[h] = mat(h);
      if (check_matchings(p_, matching).empty()) {
        res.status = MergeStatus::feasible;
        res.matching = std::move(matching);
        break;
      }
      ok = false;
    }
    if (ok) {
      // FindBestPatch: the undetermined matching with the fewest candidates that survive
      // propagation. A matching with one survivor is a decidable patch (its degree of freedom is
      // fixed by the constraints that zippering reaches from it) and is set without branching;
      // none means the current branch is infeasible.
      int best = -1;
      std::vector<int> best_reps;
      int probed = 0;
      // Active variables first (most active first), then the others in id order; a later
      // variable replaces the best only with strictly fewer candidates.
      if (active_stale_) {
        // Re-sorted only after conflicts, not at every step (this loop is the search's hot path).
        active_.clear();
        for (int v = 0; v < total; ++v)
          if (activity_[v] > 0) active_.push_back(v);
        std::stable_sort(active_.begin(), active_.end(), [&](int a, int b) { return activity_[a] > activity_[b]; });
        active_stale_ = false;
      }
      const std::size_t num_active = active_.size();
      for (std::size_t k = 0; k < num_active + static_cast<std::size_t>(total); ++k) {
        const int v = k < num_active ? active_[k] : static_cast<int>(k - num_active);
        if (s_.value[v] >= 0 || (k >= num_active && activity_[v] > 0)) continue;
        std::vector<int> reps = representatives(v, Mode::relaxed);
        if (reps.size() > 1 && probed < probe_budget_) {
          ++probed;
          reps = survivors(v, reps);
        }
        if (best < 0 || reps.size() < best_reps.size()) {
          best = v;
          best_reps = std::move(reps);
          if (best_reps.size() <= 1) break;
        }
      }
      if (best_reps.empty()) {
        ok = false;
        continue;
      }
      if (best_reps.size() == 1) {
        ++decided_;
        assign(best, best_reps[0]);
        continue;
      }
      if (++branches_ > o_.max_branches) {
        res.status = MergeStatus::search_limit;
        break;
      }
      if (o_.progress && branches_ % 100 == 0) o_.progress("matchings: " + std::to_string(branches_) + " branch points");
      std::vector<int> rest(best_reps.rbegin(), best_reps.rend() - 1);
      stack_.push_back({s_, best, std::move(rest)});
      assign(best, best_reps[0]);
      continue;
    }
    if (!backtrack()) {
      res.status = MergeStatus::infeasible;
      std::vector<std::pair<int, int>> by_count;
      for (const auto& [c, n] : conflicts_) by_count.push_back({-n, c});
      std::sort(by_count.begin(), by_count.end());
      for (std::size_t k = 0; k < by_count.size() && k < 20; ++k) res.unmet.push_back(describe(by_count[k].second));
      break;
    }
    ok = true;
  }
  res.branches = branches_;
  res.backtracks = backtracks_;
  res.forced = forced_;
  res.chosen = chosen_;
  res.decided = decided_;
  return res;
}

}  // namespace

MergeResult determine_matchings(const MergeProblem& p, const MergeOptions& options) {
  MergeResult res;
  long branches = 0, backtracks = 0;
  std::vector<double> activity;
  for (const Attempt& a : kAttempts) {
    MergeOptions o = options;
    const bool last = a.max_branches == 0 || a.max_branches >= options.max_branches;
    if (!last) o.max_branches = a.max_branches;
    Solver s(p, o, a.probe_budget, activity);
    res = s.run();
    branches += res.branches;
    backtracks += res.backtracks;
    if (res.status != MergeStatus::search_limit || last) break;
  }
  res.branches = branches;
  res.backtracks = backtracks;
  return res;
}

}  // namespace hexable
