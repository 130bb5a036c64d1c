#include "core/merge/problem/chart_forest.h"

#include <array>
#include <bit>

namespace hexable {

namespace {

constexpr std::uint32_t kAll = (1u << 24) - 1;

std::uint8_t dir_bit(Dir d) { return static_cast<std::uint8_t>(1u << static_cast<int>(d)); }

std::uint8_t move_dirs(std::uint8_t dirs, Oct g) {
  std::uint8_t out = 0;
  for (int d = 0; d < 6; ++d)
    if (dirs & (1u << d)) out |= dir_bit(g.apply(static_cast<Dir>(d)));
  return out;
}

}  // namespace

// The inner loops run over set bits only: the masks are subgroups of a few elements (the search
// calls these for every candidate of every open matching).
std::uint32_t conjugate_mask(std::uint32_t mask, Oct g) {
  if (mask == kAll) return kAll;
  std::uint32_t out = 0;
  const Oct gi = g.inverse();
  for (std::uint32_t m = mask; m; m &= m - 1) out |= oct_bit(g * Oct::from_id(std::countr_zero(m)) * gi);
  return out;
}

std::uint32_t double_coset(std::uint32_t left, Oct r, std::uint32_t right) {
  if (left == kAll || right == kAll) return kAll;
  std::uint32_t rr = 0;  // r R
  for (std::uint32_t m = right; m; m &= m - 1) rr |= oct_bit(r * Oct::from_id(std::countr_zero(m)));
  std::uint32_t out = 0;
  for (std::uint32_t l = left; l; l &= l - 1) {
    const Oct a = Oct::from_id(std::countr_zero(l));
    for (std::uint32_t m = rr; m; m &= m - 1) out |= oct_bit(a * Oct::from_id(std::countr_zero(m)));
  }
  return out;
}

void chart_continuing_first(std::uint32_t d, int smooth, std::vector<int>& out) {
  out.clear();
  if ((d >> smooth) & 1u) out.push_back(smooth);
  for (std::uint32_t m = d; m; m &= m - 1)
    if (std::countr_zero(m) != smooth) out.push_back(std::countr_zero(m));
}

void double_coset_representatives(std::uint32_t d, std::uint32_t gi, std::uint32_t gj, std::vector<int>& out) {
  out.clear();
  if (gi == kAll || gj == kAll) {
    if (d) out.push_back(std::countr_zero(d));
    return;
  }
  // Two rigid charts: every double coset is one element (the common case between tubes).
  const bool rigid = gi == oct_bit(Oct::identity()) && gj == gi;
  std::uint32_t covered = 0;
  for (std::uint32_t m = d; m; m &= m - 1) {
    const int id = std::countr_zero(m);
    if ((covered >> id) & 1u) continue;
    out.push_back(id);
    if (!rigid) covered |= double_coset(gj, Oct::from_id(id), gi);
  }
}

std::uint32_t stabilizer_of_dirs(std::uint8_t dirs) {
  static const auto table = [] {
    std::vector<std::uint32_t> t(64, 0);
    for (int s = 0; s < 64; ++s)
      for (int id = 0; id < Oct::order; ++id) {
        const Oct g = Oct::from_id(id);
        bool ok = true;
        for (int d = 0; d < 6; ++d)
          if ((s & (1 << d)) && g.apply(static_cast<Dir>(d)) != static_cast<Dir>(d)) ok = false;
        if (ok) t[s] |= 1u << id;
      }
    return t;
  }();
  return table[dirs & 63];
}

std::uint32_t centralizer(Oct h) {
  static const auto table = [] {
    std::array<std::uint32_t, Oct::order> t{};
    for (int x = 0; x < Oct::order; ++x)
      for (int id = 0; id < Oct::order; ++id) {
        const Oct g = Oct::from_id(id), hx = Oct::from_id(x);
        if (g * hx == hx * g) t[x] |= 1u << id;
      }
    return t;
  }();
  return table[h.id()];
}

ChartForest::ChartForest(const MergeProblem& p) {
  const int n = p.mesh.num_tets();
  parent_.resize(n);
  size_.assign(n, 1);
  rel_.assign(n, Oct::identity());
  dirs_.assign(n, 0);
  cent_.assign(n, kAll);
  anchored_.assign(n, 0);
  charts_ = n;
  for (int t = 0; t < n; ++t) {
    parent_[t] = t;
    dirs_[t] = aligned_dirs(p, t);
    anchored_[t] = p.tet_boundary[t] >= 0;
  }
}

ChartForest::Found ChartForest::find(int t) const {
  // X_t = rel_t * X_parent, up to the root.
  Oct x;
  int s = t;
  for (; parent_[s] != s; s = parent_[s]) x = x * rel_[s];
  return {s, x};
}

void ChartForest::assign(int i, int j, Oct r) {
  const Found a = find(i), b = find(j);
  if (a.root == b.root) {
    trail_.push_back({a.root, -1, cent_[a.root], dirs_[a.root], anchored_[a.root]});
    cent_[a.root] &= centralizer(b.x.inverse() * r * a.x);
    return;
  }
  // y: chart of root(j) -> chart of root(i).
  const Oct y = a.x.inverse() * r.inverse() * b.x;
  int top = a.root, low = b.root;
  Oct low_rel = y.inverse();  // transport top -> low
  if (size_[low] > size_[top]) {
    std::swap(top, low);
    low_rel = y;
  }
  trail_.push_back({top, low, cent_[top], dirs_[top], anchored_[top]});
  parent_[low] = top;
  rel_[low] = low_rel;
  size_[top] += size_[low];
  const Oct to_top = low_rel.inverse();
  dirs_[top] |= move_dirs(dirs_[low], to_top);
  cent_[top] &= conjugate_mask(cent_[low], to_top);
  anchored_[top] = anchored_[top] || anchored_[low];
  --charts_;
}

void ChartForest::undo(std::size_t mark) {
  while (trail_.size() > mark) {
    const Change& c = trail_.back();
    cent_[c.top] = c.cent;
    dirs_[c.top] = c.dirs;
    anchored_[c.top] = c.anchored;
    if (c.low >= 0) {
      parent_[c.low] = c.low;
      rel_[c.low] = Oct::identity();
      size_[c.top] -= size_[c.low];
      ++charts_;
    }
    trail_.pop_back();
  }
}

std::uint32_t ChartForest::gauge_at(const Found& f) const {
  return conjugate_mask(stabilizer_of_dirs(dirs_[f.root]) & cent_[f.root], f.x);
}

}  // namespace hexable
