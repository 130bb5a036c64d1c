#include "core/merge/solver/patch_search.h"

#include <algorithm>
#include <bit>
#include <numeric>

#include "core/merge/solver/merge_hint.h"
#include "core/merge/solver/node_restriction.h"

namespace hexable::merge_solver {

namespace {

using Perm = std::array<std::int8_t, 24>;
constexpr long kGeometricBranches = 100;

Perm identity_perm() {
  Perm p;
  for (int i = 0; i < 24; ++i) p[i] = static_cast<std::int8_t>(i);
  return p;
}
Perm compose(const Perm& outer, const Perm& inner) {  // x -> outer[inner[x]]
  Perm p;
  for (int i = 0; i < 24; ++i) p[i] = outer[inner[i]];
  return p;
}
Perm invert(const Perm& a) {
  Perm p;
  for (int i = 0; i < 24; ++i) p[a[i]] = static_cast<std::int8_t>(i);
  return p;
}
// The values x with perm[x] in `mask`.
std::uint32_t preimage(const Perm& perm, std::uint32_t mask) {
  std::uint32_t out = 0;
  for (int i = 0; i < 24; ++i)
    if ((mask >> perm[i]) & 1u) out |= 1u << i;
  return out;
}

// Union-find over the open variables whose links carry the bijection between their values.
struct Ties {
  std::vector<int> up, size;
  std::vector<Perm> rel;  // value of v = rel[v][value of up[v]]
  explicit Ties(int n) : up(n), size(n, 1), rel(n, identity_perm()) { std::iota(up.begin(), up.end(), 0); }
  int find(int v) {
    if (up[v] == v) return v;
    const int r = find(up[v]);
    rel[v] = compose(rel[v], rel[up[v]]);
    up[v] = r;
    return r;
  }
  // value of b = f[value of a]
  void tie(int a, int b, const Perm& f) {
    const int ra = find(a), rb = find(b);
    if (ra == rb) return;  // a cycle of ties: its condition is a fan with one patch, folded later
    if (size[ra] >= size[rb]) {
      rel[rb] = compose(invert(rel[b]), compose(f, rel[a]));
      up[rb] = ra;
      size[ra] += size[rb];
    } else {
      rel[ra] = compose(invert(rel[a]), compose(invert(f), rel[b]));
      up[ra] = rb;
      size[rb] += size[ra];
    }
  }
};

}  // namespace

int PatchSearch::value_of(int v) const {
  const int known = state_.value(v);
  if (known >= 0) return known;
  const int k = patch_[v];
  return val_[k] < 0 ? -1 : perm_[v][val_[k]];
}

Oct PatchSearch::mat(int h) const {
  const int v = sys_.var_of[h];
  return v < 0 ? Oct::identity() : sys_.matching(h, value_of(v));
}

bool PatchSearch::holds(int c) const {
  Oct prod;
  for (int st = sys_.con_off[c]; st < sys_.con_off[c + 1]; ++st) {
    const int v = sys_.step_var[st];
    if (v >= 0) prod = sys_.step_matching(st, value_of(v)) * prod;
  }
  return (sys_.allowed[c] >> prod.id()) & 1u;
}

// A fan or cycle with one open patch restricts it to the values that close it (zippering, eq.
// 5.12, at the level of patches); with two, each to the values the other can match (arc
// consistency). Where each open patch crosses the fan once, the product is After Y2 Mid Y1 Before
// and the values follow from the allowed holonomies directly; a patch crossing it more than once
// has its values tried one by one.
bool PatchSearch::fan_step(int c) {
  int open[2] = {-1, -1}, pos[2] = {-1, -1}, crossings = 0;
  for (int st = sys_.con_off[c]; st < sys_.con_off[c + 1]; ++st) {
    const int v = sys_.step_var[st];
    if (v < 0 || !state_.open(v)) continue;
    const int k = patch_[v];
    if (val_[k] >= 0) continue;
    ++crossings;
    if (k == open[0] || k == open[1]) continue;
    if (open[1] >= 0) return true;  // three open patches: nothing to conclude yet
    (open[0] < 0 ? open[0] : open[1]) = k;
    (pos[0] < 0 ? pos[0] : pos[1]) = st;
  }
  if (open[0] < 0) return holds(c);
  const int n = open[1] < 0 ? 1 : 2;
  if (crossings > n) return brute_force_step(c, open[0], open[1]);
  Oct part[3];
  fan_parts(c, pos, part);
  // The patch value whose face at step st has step matrix y.
  const auto patch_value = [this](int st, Oct y) {
    return static_cast<int>(inv_perm_[sys_.step_var[st]][(sys_.step_fwd[st] ? y : y.inverse()).id()]);
  };
  const Oct last_inv = part[n].inverse();
  if (n == 1) {  // After Y Before = g
    std::uint32_t mask = 0;
    for (std::uint32_t a = sys_.allowed[c]; a; a &= a - 1)
      mask |= 1u << patch_value(pos[0], last_inv * Oct::from_id(std::countr_zero(a)) * part[0].inverse());
    return restrict(open[0], mask);
  }
  std::uint32_t s0 = 0, s1 = 0;
  const Perm& first = perm_[sys_.step_var[pos[0]]];
  for (std::uint32_t d = dom_[open[0]]; d; d &= d - 1) {
    const Oct rest = (part[1] * sys_.step_matching(pos[0], first[std::countr_zero(d)]) * part[0]).inverse();
    for (std::uint32_t a = sys_.allowed[c]; a; a &= a - 1) {
      // After Y2 Mid Y1 Before = g
      const int y = patch_value(pos[1], last_inv * Oct::from_id(std::countr_zero(a)) * rest);
      if ((dom_[open[1]] >> y) & 1u) {
        s0 |= d & -d;
        s1 |= 1u << y;
      }
    }
  }
  return restrict(open[0], s0) && (val_[open[1]] >= 0 || restrict(open[1], s1));
}

// The products of the determined steps of fan or cycle c around its open steps pos[0] < pos[1]
// (pos[1] = -1: one open step): before the first, between the two, after the last (part[1] with
// one open step), so that the fan's product is part[2] Y2 part[1] Y1 part[0].
void PatchSearch::fan_parts(int c, const int pos[2], Oct part[3]) const {
  const bool one = pos[1] < 0;
  for (int st = sys_.con_off[c]; st < sys_.con_off[c + 1]; ++st) {
    const int v = sys_.step_var[st];
    if (v < 0 || st == pos[0] || st == pos[1]) continue;
    Oct& p = part[st < pos[0] ? 0 : one || st < pos[1] ? 1 : 2];
    p = sys_.step_matching(st, value_of(v)) * p;
  }
}

// fan_step() where a patch crosses the fan more than once: every value (pair) is tried.
bool PatchSearch::brute_force_step(int c, int a, int b) {
  if (b < 0) {
    std::uint32_t mask = 0;
    for (std::uint32_t d = dom_[a]; d; d &= d - 1) {
      val_[a] = static_cast<std::int8_t>(std::countr_zero(d));
      if (holds(c)) mask |= d & -d;
    }
    val_[a] = -1;
    return restrict(a, mask);
  }
  std::uint32_t sa = 0, sb = 0;
  for (std::uint32_t d = dom_[a]; d; d &= d - 1) {
    val_[a] = static_cast<std::int8_t>(std::countr_zero(d));
    for (std::uint32_t e = dom_[b]; e; e &= e - 1) {
      val_[b] = static_cast<std::int8_t>(std::countr_zero(e));
      if (holds(c)) {
        sa |= d & -d;
        sb |= e & -e;
      }
    }
  }
  val_[a] = val_[b] = -1;
  return restrict(a, sa) && (val_[b] >= 0 || restrict(b, sb));
}

// As Solver::process_node(), with patches for matchings: the elements whose paths are
// determined, together with those whose open matchings all lie in one patch, restrict that patch.
bool PatchSearch::node_step(int c) {
  const NodeConstraint& nc = sys_.node(c);
  const int n = static_cast<int>(nc.elements.size());
  int ep[16];
  std::uint32_t known_set = 0;
  for (int i = 0; i < n; ++i) {
    ep[i] = -1;
    for (int h : nc.elements[i].path) {
      const int v = sys_.var_of[h];
      if (v < 0 || !state_.open(v)) continue;
      const int k = patch_[v];
      if (val_[k] >= 0) continue;
      ep[i] = ep[i] == -1 || ep[i] == k ? k : -2;
    }
    if (ep[i] == -1) known_set |= 1u << i;
  }
  const auto mat_fn = [this](int h) { return mat(h); };
  if (std::popcount(known_set) == n) return node_holds(nc, mat_fn);
  for (int i = 0; i < n; ++i) {
    const int k = ep[i];
    if (k < 0 || val_[k] >= 0) continue;
    const std::uint32_t subset = node_subset(ep, n, i, known_set);
    if (!subset) continue;
    std::uint32_t mask = 0;
    for (std::uint32_t d = dom_[k]; d; d &= d - 1) {
      val_[k] = static_cast<std::int8_t>(std::countr_zero(d));
      if (node_holds(nc, mat_fn, subset)) mask |= d & -d;
    }
    val_[k] = -1;
    if (!restrict(k, mask)) return false;
  }
  return true;
}

bool PatchSearch::restrict(int k, std::uint32_t mask) {
  const std::uint32_t d = dom_[k] & mask;
  if (d == dom_[k]) return true;
  if (d == 0) return false;
  trail_.push_back({k, val_[k], dom_[k]});
  dom_[k] = d;
  if ((d & (d - 1)) == 0) assign(k, std::countr_zero(d));
  else queue_junctions(k);  // arc consistency reads domains
  return true;
}

// Sets patch k; every face of it joins the charts (the gauge groups of the charts it closes
// cycles in shrink, chart_forest.h), and its junctions are queued.
void PatchSearch::assign(int k, int value) {
  trail_.push_back({k, val_[k], dom_[k]});
  val_[k] = static_cast<std::int8_t>(value);
  dom_[k] = 1u << value;
  for (int q = member_off_[k]; q < member_off_[k + 1]; ++q) {
    const int v = members_[q], h = sys_.var_h[v];
    charts_.assign(h / 4, sys_.mesh.opposite[h] / 4, Oct::from_id(perm_[v][value]));
  }
  queue_junctions(k);
}

void PatchSearch::queue_junctions(int k) {
  for (int q = patch_con_off_[k]; q < patch_con_off_[k + 1]; ++q)
    if (!queued_[patch_cons_[q]]) {
      queued_[patch_cons_[q]] = 1;
      queue_.push_back(patch_cons_[q]);
    }
}

bool PatchSearch::propagate() {
  for (std::size_t q = 0; q < queue_.size(); ++q) {
    const int j = queue_[q];
    queued_[j] = 0;
    const int c = con_[j];
    if (!(c >= sys_.first_node ? node_step(c) : fan_step(c))) {
      failed_ = j;
      for (std::size_t r = q + 1; r < queue_.size(); ++r) queued_[queue_[r]] = 0;
      queue_.clear();
      return false;
    }
  }
  queue_.clear();
  return true;
}

void PatchSearch::undo(std::size_t trail, std::size_t charts) {
  for (; trail_.size() > trail; trail_.pop_back()) {
    val_[trail_.back().k] = trail_.back().val;
    dom_[trail_.back().k] = trail_.back().dom;
  }
  charts_.undo(charts);
}

// One candidate per double coset of the gauge groups of the two charts the patch joins, as
// Solver::representatives() does for a face; inside one chart the chart-continuing value first.
void PatchSearch::candidates(int k, std::vector<int>& out) const {
  const int h = sys_.var_h[root_[k]];
  const ChartForest::Found fi = charts_.find(h / 4), fj = charts_.find(sys_.mesh.opposite[h] / 4);
  if (fi.root == fj.root) chart_continuing_first(dom_[k], (fj.x * fi.x.inverse()).id(), out);
  else double_coset_representatives(dom_[k], charts_.gauge_at(fi), charts_.gauge_at(fj), out);
}

PatchSearch::PatchSearch(const ConstraintSystem& sys, const SearchState& state, const MergeOptions& o,
                         SearchMemory& memory)
    : sys_(sys), state_(state), o_(o), mem_(memory), charts_(state.charts()) {
  const int nv = sys.num_vars();
  const auto open = [&](int v) { return v >= 0 && state.open(v); };
  // Ties: a fan or cycle with a single allowed holonomy and two open faces (each crossed once)
  // gives one of them as a bijection of the other.
  Ties ties(nv);
  for (int c = 0; c < sys.first_node; ++c) {
    if (std::popcount(sys.allowed[c]) != 1) continue;
    int pos[2] = {-1, -1}, count = 0;
    for (int st = sys.con_off[c]; st < sys.con_off[c + 1] && count <= 2; ++st)
      if (open(sys.step_var[st])) (count++ == 0 ? pos[0] : pos[1]) = st;
    if (count != 2) continue;  // a fan crosses a face once, so the two are two faces
    // The value of the second for each value x of the first: part[2] Y2 part[1] Y1 part[0] = g.
    Oct part[3];
    fan_parts(c, pos, part);
    const Oct g = Oct::from_id(std::countr_zero(sys.allowed[c]));
    Perm f;
    for (int x = 0; x < 24; ++x) {
      const Oct y1 = sys.step_matching(pos[0], x);
      const Oct y2 = part[2].inverse() * g * (part[1] * y1 * part[0]).inverse();
      f[x] = static_cast<std::int8_t>((sys.step_fwd[pos[1]] ? y2 : y2.inverse()).id());
    }
    ties.tie(sys.step_var[pos[0]], sys.step_var[pos[1]], f);
  }
  patch_.assign(nv, -1);
  perm_.assign(nv, identity_perm());
  inv_perm_.assign(nv, identity_perm());
  std::vector<int> of_root(nv, -1);
  for (int v = 0; v < nv; ++v) {
    if (!open(v)) continue;
    const int r = ties.find(v);
    if (of_root[r] < 0) {
      of_root[r] = static_cast<int>(root_.size());
      root_.push_back(r);
    }
    patch_[v] = of_root[r];
    perm_[v] = ties.rel[v];
    if (r == v) perm_[v] = identity_perm();
    inv_perm_[v] = invert(perm_[v]);
  }
  const int np = static_cast<int>(root_.size());
  stats_.patches = np;
  stats_.faces = std::count_if(patch_.begin(), patch_.end(), [](int k) { return k >= 0; });
  dom_.assign(np, kAll);
  val_.assign(np, -1);
  std::vector<int> count(np + 1, 0);
  for (int v = 0; v < nv; ++v)
    if (patch_[v] >= 0) {
      ++count[patch_[v] + 1];
      dom_[patch_[v]] &= preimage(perm_[v], state.domain(v));
    }
  for (int k = 0; k < np; ++k) count[k + 1] += count[k];
  member_off_ = count;
  members_.resize(count[np]);
  for (int v = 0; v < nv; ++v)
    if (patch_[v] >= 0) members_[count[patch_[v]]++] = v;
  // Junctions: constraints reading two or more patches. One that reads one is folded into its
  // domain at the start of run(), once (propagating it again would only repeat it).
  std::vector<int> last(np, -1), pats;
  con_patch_off_.push_back(0);
  for (int c = 0; c < sys.num_constraints; ++c) {
    pats.clear();
    for (int st = sys.con_off[c]; st < sys.con_off[c + 1]; ++st) {
      const int v = sys.step_var[st];
      if (!open(v) || last[patch_[v]] == c) continue;
      last[patch_[v]] = c;
      pats.push_back(patch_[v]);
    }
    if (pats.empty()) continue;
    if (pats.size() == 1) {
      unary_.push_back(c);
      continue;
    }
    con_.push_back(c);
    con_patches_.insert(con_patches_.end(), pats.begin(), pats.end());
    con_patch_off_.push_back(static_cast<int>(con_patches_.size()));
  }
  const int nj = static_cast<int>(con_.size());
  stats_.junctions = nj;
  std::vector<int> pc(np + 1, 0);
  for (int q : con_patches_) ++pc[q + 1];
  for (int k = 0; k < np; ++k) pc[k + 1] += pc[k];
  patch_con_off_ = pc;
  patch_cons_.resize(pc[np]);
  for (int j = 0; j < nj; ++j)
    for (int q = con_patch_off_[j]; q < con_patch_off_[j + 1]; ++q) patch_cons_[pc[con_patches_[q]]++] = j;
  queued_.assign(nj, 0);
  patch_weight_.assign(np, 0);
  for (int k = 0; k < np; ++k) patch_weight_[k] = patch_con_off_[k + 1] - patch_con_off_[k];
}

// The first attempt tries first, at its first kGeometricBranches branch points, the candidate that
// agrees with the smooth field of the boundary (geometric_hint.h, as the search over faces does at
// boundary fans): of the gauge-inequivalent solutions (5.1.3) it looks for one near the smoothest.
// Later branch points and restarted attempts follow the failures instead: the relation walks
// whole charts, too slow for every branch point of a long search.
void PatchSearch::order_geometric(int k, std::vector<int>& cands) const {
  if (!o_.geometric_order || stats_.restarts > 0 || stats_.branches > kGeometricBranches) return;
  const int h = sys_.var_h[root_[k]];
  const std::vector<Oct>& geometric = mem_.geometric_order(sys_.problem);
  if (geometric.empty()) return;
  const auto given = [this](int g) {
    const int v = sys_.var_of[g];
    return v < 0 || value_of(v) >= 0 ? mat(g).id() : -1;
  };
  hint_first(sys_.problem, charts_, h, given, geometric, cands);
}

// The open patch with the fewest candidates per weight (its junctions and their failures:
// dom/wdeg), its candidates into `best`; -1 when every patch is set.
int PatchSearch::choose(std::vector<int>& best) {
  int pick = -1;
  double score = 0;
  best.clear();
  for (int k = 0; k < static_cast<int>(root_.size()); ++k) {
    if (val_[k] >= 0) continue;
    candidates(k, cands_);
    const double sc = static_cast<double>(cands_.size()) / static_cast<double>(1 + patch_weight_[k]);
    if (pick < 0 || cands_.size() <= 1 || sc < score) {
      pick = k;
      score = sc;
      std::swap(best, cands_);
      if (best.size() <= 1) break;
    }
  }
  return pick;
}

MergeStatus PatchSearch::run(long max_branches, std::vector<Oct>& matching) {
  for (int c : unary_)
    if (!(c >= sys_.first_node ? node_step(c) : fan_step(c))) return MergeStatus::infeasible;
  for (int j = 0; j < static_cast<int>(con_.size()); ++j) queue_.push_back(j), queued_[j] = 1;
  if (!propagate()) return MergeStatus::infeasible;
  const std::size_t root_trail = trail_.size(), root_charts = charts_.mark();
  struct Level {
    std::size_t trail, charts;
    int k;
    std::vector<int> cands;
    std::size_t next;
  };
  std::vector<Level> stack;
  std::vector<int> best;
  long cap = 64, in_attempt = 0;
  for (;;) {
    const int pick = choose(best);
    bool ok = true;
    if (pick < 0) {
      matching.assign(sys_.mesh.num_half_faces(), Oct::identity());
      for (int h = 0; h < sys_.mesh.num_half_faces(); ++h) matching[h] = mat(h);
      return MergeStatus::feasible;
    }
    if (best.empty()) {
      ok = false;
      failed_ = -1;
    } else if (best.size() == 1) {
      assign(pick, best[0]);
      ok = propagate();
    } else {
      if (++stats_.branches > max_branches) return MergeStatus::search_limit;
      if (o_.progress && stats_.branches % 1000 == 0)
        o_.progress("patches: " + std::to_string(stats_.branches) + " branch points, " +
                    std::to_string(stats_.restarts) + " restarts");
      order_geometric(pick, best);
      stack.push_back({trail_.size(), charts_.mark(), pick, best, 1});
      assign(pick, best[0]);
      ok = propagate();
    }
    while (!ok) {
      ++stats_.backtracks;
      ++in_attempt;
      if (failed_ >= 0) {
        for (int q = con_patch_off_[failed_]; q < con_patch_off_[failed_ + 1]; ++q) ++patch_weight_[con_patches_[q]];
      }
      if (in_attempt >= cap) {
        // Restart: the weights stay, so the next attempt starts where the failures were.
        ++stats_.restarts;
        stack.clear();
        undo(root_trail, root_charts);
        cap *= 2;
        in_attempt = 0;
        break;
      }
      while (!stack.empty() && stack.back().next == stack.back().cands.size()) stack.pop_back();
      if (stack.empty()) return MergeStatus::infeasible;
      Level& top = stack.back();
      undo(top.trail, top.charts);
      assign(top.k, top.cands[top.next++]);
      ok = propagate();
    }
  }
}

}  // namespace hexable::merge_solver
