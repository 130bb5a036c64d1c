#include "core/merge/patch_search.h"

#include <algorithm>
#include <bit>
#include <numeric>

#include "core/merge/merge_solver.h"

namespace hexable::merge_solver {

namespace {

using Perm = std::array<std::int8_t, 24>;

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
  const int known = s_.s_.value[v];
  if (known >= 0) return known;
  const int k = patch_[v];
  return val_[k] < 0 ? -1 : perm_[v][val_[k]];
}

Oct PatchSearch::mat(int h) const {
  const int v = s_.var_of_[h];
  if (v < 0) return Oct::identity();
  const Oct r = Oct::from_id(value_of(v));
  return s_.var_h_[v] == h ? r : r.inverse();
}

bool PatchSearch::holds(int c) const {
  Oct prod;
  for (int st = s_.con_off_[c]; st < s_.con_off_[c + 1]; ++st) {
    const int v = s_.step_var_[st];
    if (v < 0) continue;
    const Oct r = Oct::from_id(value_of(v));
    prod = (s_.step_fwd_[st] ? r : r.inverse()) * prod;
  }
  return (s_.allowed_[c] >> prod.id()) & 1u;
}

// A fan or cycle with one open patch restricts it to the values that close it (zippering, eq.
// 5.12, at the level of patches; the patch may cross the fan more than once).
bool PatchSearch::fan_step(int c) {
  int open = -1;
  for (int st = s_.con_off_[c]; st < s_.con_off_[c + 1]; ++st) {
    const int v = s_.step_var_[st];
    if (v < 0 || s_.s_.value[v] >= 0) continue;
    const int k = patch_[v];
    if (val_[k] >= 0 || k == open) continue;
    if (open >= 0) return true;  // two open patches: nothing to conclude yet
    open = k;
  }
  if (open < 0) return holds(c);
  std::uint32_t mask = 0;
  for (std::uint32_t d = dom_[open]; d; d &= d - 1) {
    val_[open] = static_cast<std::int8_t>(std::countr_zero(d));
    if (holds(c)) mask |= d & -d;
  }
  val_[open] = -1;
  return restrict(open, mask);
}

// As Solver::process_node(), with patches for matchings: the elements whose paths are
// determined, together with those whose open matchings all lie in one patch, restrict that patch.
bool PatchSearch::node_step(int c) {
  const NodeConstraint& nc = s_.p_.nodes[c - s_.ncyc_];
  const int n = static_cast<int>(nc.elements.size());
  int ep[16];
  std::uint32_t known_set = 0;
  for (int i = 0; i < n; ++i) {
    ep[i] = -1;
    for (int h : nc.elements[i].path) {
      const int v = s_.var_of_[h];
      if (v < 0 || s_.s_.value[v] >= 0) continue;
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
    std::uint32_t subset = known_set;
    bool first = true;
    for (int j = 0; j < n; ++j)
      if (ep[j] == k) {
        subset |= 1u << j;
        first = first && j >= i;
      }
    if (!first || std::popcount(subset) < 2) continue;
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
  return true;
}

// Sets patch k; every face of it joins the charts (the gauge groups of the charts it closes
// cycles in shrink, chart_forest.h), and its junctions are queued.
void PatchSearch::assign(int k, int value) {
  trail_.push_back({k, val_[k], dom_[k]});
  val_[k] = static_cast<std::int8_t>(value);
  dom_[k] = 1u << value;
  for (int q = member_off_[k]; q < member_off_[k + 1]; ++q) {
    const int v = members_[q], h = s_.var_h_[v];
    charts_.assign(h / 4, s_.m_.opposite[h] / 4, Oct::from_id(perm_[v][value]));
  }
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
    if (!(c >= s_.ncyc_ ? node_step(c) : fan_step(c))) {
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
  out.clear();
  const std::uint32_t d = dom_[k];
  const int h = s_.var_h_[root_[k]];
  const ChartForest::Found fi = charts_.find(h / 4), fj = charts_.find(s_.m_.opposite[h] / 4);
  if (fi.root == fj.root) {
    const int smooth = (fj.x * fi.x.inverse()).id();
    if ((d >> smooth) & 1u) out.push_back(smooth);
    for (std::uint32_t m = d; m; m &= m - 1)
      if (std::countr_zero(m) != smooth) out.push_back(std::countr_zero(m));
    return;
  }
  const std::uint32_t gj = charts_.gauge_at(fj), gi = charts_.gauge_at(fi);
  if (gi == kAll || gj == kAll) {
    out.push_back(std::countr_zero(d));
    return;
  }
  std::uint32_t covered = 0;
  for (std::uint32_t m = d; m; m &= m - 1) {
    const int id = std::countr_zero(m);
    if ((covered >> id) & 1u) continue;
    out.push_back(id);
    covered |= double_coset(gj, Oct::from_id(id), gi);
  }
}

PatchSearch::PatchSearch(const Solver& s) : s_(s), charts_(s.s_.charts) {
  const int nv = static_cast<int>(s.var_h_.size());
  const auto open = [&](int v) { return v >= 0 && s.s_.value[v] < 0; };
  // Ties: a fan or cycle with a single allowed holonomy and two open faces (each crossed once)
  // gives one of them as a bijection of the other.
  Ties ties(nv);
  for (int c = 0; c < s.ncyc_; ++c) {
    if (std::popcount(s.allowed_[c]) != 1) continue;
    int a = -1, b = -1, sa = -1, sb = -1, count = 0;
    for (int st = s.con_off_[c]; st < s.con_off_[c + 1] && count <= 2; ++st)
      if (open(s.step_var_[st])) {
        ++count;
        (a < 0 ? a : b) = s.step_var_[st];
        (sa < 0 ? sa : sb) = st;
      }
    if (count != 2 || a == b) continue;
    // value of b for each value x of a: the fan product after b, b, between, a, before a.
    Oct before, mid, after;
    for (int st = s.con_off_[c]; st < s.con_off_[c + 1]; ++st) {
      const int v = s.step_var_[st];
      if (v < 0 || st == sa || st == sb) continue;
      const Oct r = Oct::from_id(s.s_.value[v]);
      Oct& part = st < sa ? before : st < sb ? mid : after;
      part = (s.step_fwd_[st] ? r : r.inverse()) * part;
    }
    const Oct target = Oct::from_id(std::countr_zero(s.allowed_[c]));
    Perm f;
    for (int x = 0; x < 24; ++x) {
      const Oct ra = Oct::from_id(x);
      const Oct xa = s.step_fwd_[sa] ? ra : ra.inverse();
      // after * Xb * mid * Xa * before = target
      const Oct xb = after.inverse() * target * (mid * xa * before).inverse();
      f[x] = static_cast<std::int8_t>((s.step_fwd_[sb] ? xb : xb.inverse()).id());
    }
    ties.tie(a, b, f);
  }
  patch_.assign(nv, -1);
  perm_.assign(nv, identity_perm());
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
  }
  const int np = static_cast<int>(root_.size());
  stats_.patches = np;
  dom_.assign(np, kAll);
  val_.assign(np, -1);
  std::vector<int> count(np + 1, 0);
  for (int v = 0; v < nv; ++v)
    if (patch_[v] >= 0) {
      ++count[patch_[v] + 1];
      dom_[patch_[v]] &= preimage(perm_[v], s.s_.domain[v]);
    }
  for (int k = 0; k < np; ++k) count[k + 1] += count[k];
  member_off_ = count;
  members_.resize(count[np]);
  for (int v = 0; v < nv; ++v)
    if (patch_[v] >= 0) members_[count[patch_[v]]++] = v;
  // Junctions: constraints reading two or more patches. One that reads one is folded into its
  // domain here, once (forward checking would only ever repeat it).
  std::vector<int> last(np, -1), pats;
  con_patch_off_.push_back(0);
  for (int c = 0; c < s.num_cons_; ++c) {
    pats.clear();
    for (int st = s.con_off_[c]; st < s.con_off_[c + 1]; ++st) {
      const int v = s.step_var_[st];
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
  weight_.assign(nj, 1);
  patch_weight_.assign(np, 0);
  for (int k = 0; k < np; ++k) patch_weight_[k] = patch_con_off_[k + 1] - patch_con_off_[k];
}

MergeStatus PatchSearch::run(long max_branches, std::vector<Oct>& matching) {
  const int np = static_cast<int>(root_.size());
  for (int c : unary_)
    if (!(c >= s_.ncyc_ ? node_step(c) : fan_step(c))) return MergeStatus::infeasible;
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
  std::vector<int> cands, best;
  long cap = 64, in_attempt = 0;
  for (;;) {
    // Choose: the open patch with the fewest candidates per weight of its junctions.
    int pick = -1;
    double score = 0;
    best.clear();
    for (int k = 0; k < np; ++k) {
      if (val_[k] >= 0) continue;
      candidates(k, cands);
      const double sc = static_cast<double>(cands.size()) / static_cast<double>(1 + patch_weight_[k]);
      if (pick < 0 || cands.size() <= 1 || sc < score) {
        pick = k;
        score = sc;
        std::swap(best, cands);
        if (best.size() <= 1) break;
      }
    }
    bool ok = true;
    if (pick < 0) {
      matching.assign(s_.m_.num_half_faces(), Oct::identity());
      for (int h = 0; h < s_.m_.num_half_faces(); ++h) matching[h] = mat(h);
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
      if (s_.o_.progress && stats_.branches % 1000 == 0)
        s_.o_.progress("patches: " + std::to_string(stats_.branches) + " branch points, " +
                       std::to_string(stats_.restarts) + " restarts");
      stack.push_back({trail_.size(), charts_.mark(), pick, best, 1});
      assign(pick, best[0]);
      ok = propagate();
    }
    while (!ok) {
      ++stats_.backtracks;
      ++in_attempt;
      if (failed_ >= 0) {
        ++weight_[failed_];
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
