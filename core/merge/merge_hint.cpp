#include "core/merge/merge_hint.h"

#include <limits>

#include "core/merge/chart_forest.h"

namespace hexable {

namespace {

std::uint32_t aligned_stabilizer(const MergeProblem& p, int t) { return stabilizer_of_dirs(aligned_dirs(p, t)); }

}  // namespace

GaugeRelation relate_up_to_gauge(const MergeProblem& p, int start, const std::vector<int>& a,
                                 const std::vector<Oct>& b) {
  const TetMesh& m = p.mesh;
  GaugeRelation best;
  best.disagreements = -1;
  std::vector<int> g(m.num_tets(), -1);
  const std::uint32_t s0 = aligned_stabilizer(p, start);
  // Pass 0 drops a choice at its first disagreement (where a agrees with b, one choice has none:
  // the common case of a hint that is a solution, found without walking the wrong choices far);
  // pass 1 counts them all, a choice ending once it has more than the best so far.
  for (int pass = 0; pass < 2 && best.disagreements != 0; ++pass)
    for (int id = 0; id < Oct::order && best.disagreements != 0; ++id) {
      if (!((s0 >> id) & 1u)) continue;
      const int limit = pass == 0 ? 0 : best.disagreements < 0 ? std::numeric_limits<int>::max() : best.disagreements;
      std::vector<int> queue{start};
      g[start] = id;
      int bad = 0;
      for (std::size_t k = 0; k < queue.size() && bad <= limit; ++k) {
        const int i = queue[k];
        for (int f = 0; f < 4; ++f) {
          const int h = 4 * i + f, o = m.opposite[h];
          const int ah = o < 0 ? -1 : a[h];
          if (ah < 0) continue;
          const int j = o / 4;
          const int gj = (Oct::from_id(ah) * Oct::from_id(g[i]) * b[h].inverse()).id();
          if (g[j] < 0) {
            g[j] = gj;
            queue.push_back(j);
            if (!((aligned_stabilizer(p, j) >> gj) & 1u)) ++bad;
          } else if (g[j] != gj) {
            ++bad;  // seen from both sides: a disagreeing face counts twice, for every choice
          }
        }
      }
      if (bad <= limit && (best.disagreements < 0 || bad < best.disagreements)) {
        best.disagreements = bad;
        best.tets = queue;
        best.gauge.clear();
        for (int t : queue) best.gauge.push_back(Oct::from_id(g[t]));
      }
      for (int t : queue) g[t] = -1;
    }
  return best;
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

}  // namespace hexable
