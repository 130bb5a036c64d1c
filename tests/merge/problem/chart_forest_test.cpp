#include "core/merge/problem/chart_forest.h"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "core/merge/inputs/from_hex.h"
#include "core/mesh/generate/grid.h"

namespace hexable {
namespace {

struct Snapshot {
  std::vector<int> root;
  std::vector<int> transport;
  std::vector<std::uint32_t> gauge;
  std::vector<char> anchored;
  int charts = 0;
  bool operator==(const Snapshot&) const = default;
};

Snapshot snapshot(const ChartForest& f, int num_tets) {
  Snapshot s;
  for (int t = 0; t < num_tets; ++t) {
    const ChartForest::Found x = f.find(t);
    s.root.push_back(x.root);
    s.transport.push_back(x.x.id());
    s.gauge.push_back(f.gauge_at(t));
    s.anchored.push_back(f.anchored(t));
  }
  s.charts = f.num_charts();
  return s;
}

// The search's probes and backtracking rely on undo(mark) restoring the forest exactly: roots,
// transports, residual gauge groups, anchoring and the chart count.
RC_GTEST_PROP(ChartForest, Undo_restores_the_forest_exactly, ()) {
  static const HexMergeInput in = merge_problem_from_hex(structured_grid(2, 1, 1));
  const TetMesh& m = in.problem.mesh;
  static const std::vector<int> interior = [&] {
    std::vector<int> h;
    for (int x = 0; x < m.num_half_faces(); ++x)
      if (m.opposite[x] >= 0) h.push_back(x);
    return h;
  }();
  ChartForest f(in.problem);
  const auto assign_random = [&](int count) {
    for (int k = 0; k < count; ++k) {
      const int h = interior[*rc::gen::inRange<std::size_t>(0, interior.size())];
      f.assign(h / 4, m.opposite[h] / 4, Oct::from_id(*rc::gen::inRange(0, Oct::order)));
    }
  };
  assign_random(*rc::gen::inRange(0, 200));
  const std::size_t mark = f.mark();
  const Snapshot before = snapshot(f, m.num_tets());
  const int more = *rc::gen::inRange(1, 400);
  assign_random(more);
  RC_ASSERT(f.mark() == mark + static_cast<std::size_t>(more));  // every merge was recorded
  RC_CLASSIFY(f.num_charts() < before.charts, "merged charts");
  f.undo(mark);
  RC_ASSERT(f.mark() == mark);
  RC_ASSERT(snapshot(f, m.num_tets()) == before);
}

TEST(ChartForest, Merging_two_charts_and_undoing_it) {
  const HexMergeInput in = merge_problem_from_hex(structured_grid(1, 1, 1));
  ChartForest f(in.problem);
  const int n = f.num_charts();
  const std::size_t mark = f.mark();
  f.assign(0, in.problem.mesh.opposite[0] / 4, Oct::rot(2, 1));
  EXPECT_EQ(f.num_charts(), n - 1);
  EXPECT_EQ(f.find(0).root, f.find(in.problem.mesh.opposite[0] / 4).root);
  f.undo(mark);
  EXPECT_EQ(f.num_charts(), n);
  EXPECT_NE(f.find(0).root, f.find(in.problem.mesh.opposite[0] / 4).root);
}

}  // namespace
}  // namespace hexable
