#include "core/merge/solver/merge_hint.h"

#include "core/merge/problem/chart_forest.h"

#include <algorithm>
#include <array>
#include <bit>
#include <unordered_map>

namespace hexable {

namespace {

std::uint32_t aligned_stabilizer(const MergeProblem& p, int t) { return stabilizer_of_dirs(aligned_dirs(p, t)); }

}  // namespace

GaugeRelation relate_up_to_gauge(const MergeProblem& p, int start, const std::function<int(int)>& a,
                                 const std::vector<Oct>& b) {
  const TetMesh& m = p.mesh;
  // One breadth-first pass for every choice of g_start: along the tree it builds, a_h = g_j b_h
  // g_i^-1 gives g_j = (a_h P_i) g_start (Q_i b_h^-1), so g_t = P_t g_start Q_t. Every other
  // half-face met (to a tetrahedron already reached) and every tetrahedron reached is then a test
  // on g_start alone. Tests are counted by what they ask, so the choices are compared at the end
  // in O(1) per kind of test, not per test: a face x1 g y1 == x2 g y2 asks A g == g B with
  // A = x2^-1 x1, B = y2 y1^-1 (one of 576 pairs); a tetrahedron x g y in S asks g in x^-1 S y^-1.
  std::vector<int> index(m.num_tets(), -1);  // position in `tets`
  std::vector<Oct> left, right;              // P_t, Q_t per entry of tets
  std::array<int, Oct::order * Oct::order> face_tests{};
  std::unordered_map<std::uint32_t, int> tet_tests;  // mask of the passing choices -> tests
  GaugeRelation best;
  best.tets.push_back(start);
  left.push_back(Oct::identity());
  right.push_back(Oct::identity());
  index[start] = 0;
  for (std::size_t k = 0; k < best.tets.size(); ++k) {
    const int i = best.tets[k];
    const Oct pi = left[k], qi = right[k];
    for (int f = 0; f < 4; ++f) {
      const int h = 4 * i + f, o = m.opposite[h];
      const int ah = o < 0 ? -1 : a(h);
      if (ah < 0) continue;
      const int j = o / 4;
      const Oct pj = Oct::from_id(ah) * pi, qj = qi * b[h].inverse();
      if (index[j] < 0) {
        index[j] = static_cast<int>(best.tets.size());
        best.tets.push_back(j);
        left.push_back(pj);
        right.push_back(qj);
        if (const std::uint8_t dirs = aligned_dirs(p, j); dirs != 0) {  // else all of Oct: no test
          const std::uint32_t stab = stabilizer_of_dirs(dirs);
          std::uint32_t pass = 0;
          const Oct pji = pj.inverse(), qji = qj.inverse();
          for (std::uint32_t s = stab; s; s &= s - 1) pass |= oct_bit(pji * Oct::from_id(std::countr_zero(s)) * qji);
          ++tet_tests[pass];
        }
      } else {
        // Seen from both sides: a disagreeing face counts twice, for every choice.
        const Oct x = pj.inverse() * left[index[j]], y = qj * right[index[j]].inverse();
        ++face_tests[x.id() * Oct::order + y.id()];
      }
    }
  }
  // The choice with the fewest failed tests, the first in id order among equals.
  const std::uint32_t s0 = aligned_stabilizer(p, start);
  int chosen = -1;
  best.disagreements = -1;
  for (int id = 0; id < Oct::order; ++id) {
    if (!((s0 >> id) & 1u)) continue;
    const Oct g = Oct::from_id(id);
    int bad = 0;
    for (int x = 0; x < Oct::order; ++x)
      for (int y = 0; y < Oct::order; ++y)
        if (const int n = face_tests[x * Oct::order + y]; n && Oct::from_id(x) * g != g * Oct::from_id(y)) bad += n;
    for (const auto& [pass, n] : tet_tests)
      if (!((pass >> id) & 1u)) bad += n;
    if (best.disagreements < 0 || bad < best.disagreements) {
      best.disagreements = bad;
      chosen = id;
    }
  }
  const Oct g = Oct::from_id(chosen);
  for (std::size_t k = 0; k < best.tets.size(); ++k) best.gauge.push_back(left[k] * g * right[k]);
  return best;
}

GaugeRelation relate_up_to_gauge(const MergeProblem& p, int start, const std::vector<int>& a,
                                 const std::vector<Oct>& b) {
  return relate_up_to_gauge(p, start, [&a](int h) { return a[h]; }, b);
}

bool gauge_equivalent(const MergeProblem& p, const std::vector<Oct>& a, const std::vector<Oct>& b) {
  const TetMesh& m = p.mesh;
  std::vector<char> done(m.num_tets(), 0);
  std::vector<int> given(a.size());
  for (std::size_t h = 0; h < a.size(); ++h) given[h] = a[h].id();
  for (int t = 0; t < m.num_tets(); ++t) {
    if (done[t]) continue;
    const GaugeRelation r = relate_up_to_gauge(p, t, given, b);
    if (r.disagreements != 0) return false;
    for (int u : r.tets) done[u] = 1;
  }
  return true;
}

void hint_first(const MergeProblem& p, const ChartForest& charts, int h, const std::function<int(int)>& given,
                const std::vector<Oct>& hint, std::vector<int>& reps) {
  const int i = h / 4, j = p.mesh.opposite[h] / 4;
  const ChartForest::Found fi = charts.find(i), fj = charts.find(j);
  // One relation per chart (r.tets[0] is the start): inside one chart both gauges come from it.
  const GaugeRelation ri = relate_up_to_gauge(p, i, given, hint);
  const Oct gi = ri.gauge[0];
  int at = -1;
  if (fi.root == fj.root)
    for (std::size_t k = 0; k < ri.tets.size() && at < 0; ++k)
      if (ri.tets[k] == j) at = static_cast<int>(k);
  const Oct gj = at >= 0 ? ri.gauge[at] : relate_up_to_gauge(p, j, given, hint).gauge[0];
  const Oct target = gj * hint[h] * gi.inverse();
  const std::uint32_t ci = charts.gauge_at(fi), cj = charts.gauge_at(fj);
  for (std::size_t k = 0; k < reps.size(); ++k) {
    const Oct r = Oct::from_id(reps[k]);
    if (fi.root == fj.root ? r == target : ((double_coset(cj, r, ci) >> target.id()) & 1u)) {
      std::rotate(reps.begin(), reps.begin() + static_cast<long>(k), reps.begin() + static_cast<long>(k) + 1);
      return;
    }
  }
}

}  // namespace hexable
