// trace_arcs on hand-made graphs: numbering by smallest edge, direction, closed cycles, loops
// through a node (core/topology/arc_tracing.h).
#include "core/topology/arc_tracing.h"

#include <gtest/gtest.h>

#include <vector>

using namespace hexable;

namespace {

struct Traced {
  SingularArcs g;
  std::vector<int> edges(int a) const { return {g.edges(g.arcs[a]).begin(), g.edges(g.arcs[a]).end()}; }
  std::vector<int> vertices(int a) const { return {g.vertices(g.arcs[a]).begin(), g.vertices(g.arcs[a]).end()}; }
};

// All edges singular with index 1/4, interior.
Traced trace(int nv, const std::vector<std::array<int, 2>>& ends, const std::vector<int>& nodes) {
  const std::vector<EdgeIndex> index(ends.size(), EdgeIndex{1, true, false});
  std::vector<char> is_node(nv, 0);
  for (int v : nodes) is_node[v] = 1;
  Traced t;
  trace_arcs(ends, index, singular_incidence(nv, ends, index), is_node, t.g);
  return t;
}

}  // namespace

TEST(ArcTracing, IncidenceListsSingularEdgesAscending) {
  const std::vector<std::array<int, 2>> ends{{0, 1}, {1, 2}, {0, 2}, {1, 3}};
  const std::vector<EdgeIndex> index{{1, true, false}, {0, false, false}, {-1, true, false}, {2, true, true}};
  const SingularIncidence inc = singular_incidence(4, ends, index);
  EXPECT_EQ(std::vector<int>(inc.at(0).begin(), inc.at(0).end()), (std::vector<int>{0, 2}));
  EXPECT_EQ(std::vector<int>(inc.at(1).begin(), inc.at(1).end()), (std::vector<int>{0, 3}));
  EXPECT_EQ(std::vector<int>(inc.at(2).begin(), inc.at(2).end()), (std::vector<int>{2}));
  EXPECT_EQ(std::vector<int>(inc.at(3).begin(), inc.at(3).end()), (std::vector<int>{3}));
}

TEST(ArcTracing, OpenArcRunsAlongItsSmallestEdge) {
  // The path 3 - 2 - 1 - 0 with nodes at its ends; edge 0 is (1, 0), so the arc runs 3 -> 0.
  const Traced t = trace(4, {{1, 0}, {2, 1}, {3, 2}}, {0, 3});
  ASSERT_EQ(t.g.arcs.size(), 1u);
  EXPECT_FALSE(t.g.arcs[0].closed);
  EXPECT_EQ(t.g.arcs[0].index4, 1);
  EXPECT_EQ(t.edges(0), (std::vector<int>{2, 1, 0}));
  EXPECT_EQ(t.vertices(0), (std::vector<int>{3, 2, 1, 0}));
  EXPECT_EQ(t.g.edge_arc, (std::vector<int>{0, 0, 0}));
  EXPECT_EQ(t.g.num_open_arcs(), 1);
  EXPECT_EQ(t.g.open_index4_sum(), 1);
}

TEST(ArcTracing, CycleWithoutNodesIsClosedFromItsSmallestEdge) {
  const Traced t = trace(4, {{2, 3}, {1, 2}, {3, 1}}, {});
  ASSERT_EQ(t.g.arcs.size(), 1u);
  EXPECT_TRUE(t.g.arcs[0].closed);
  EXPECT_EQ(t.edges(0), (std::vector<int>{0, 2, 1}));
  EXPECT_EQ(t.vertices(0), (std::vector<int>{2, 3, 1, 2}));
  EXPECT_EQ(t.g.num_closed_arcs(), 1);
  EXPECT_EQ(t.g.open_index4_sum(), 0);  // closed arcs have no term in eq. 2.3
}

TEST(ArcTracing, LoopThroughANodeIsOpen) {
  const Traced t = trace(3, {{0, 1}, {1, 2}, {2, 0}}, {0});
  ASSERT_EQ(t.g.arcs.size(), 1u);
  EXPECT_FALSE(t.g.arcs[0].closed);
  EXPECT_EQ(t.vertices(0), (std::vector<int>{0, 1, 2, 0}));
}

TEST(ArcTracing, ArcsAreNumberedByTheirSmallestEdge) {
  // A star: node 0 with three arms 0-1-4, 0-2-5, 0-3-6; the leaves are nodes too.
  const Traced t = trace(7, {{2, 5}, {0, 3}, {0, 1}, {1, 4}, {0, 2}, {3, 6}}, {0, 4, 5, 6});
  ASSERT_EQ(t.g.arcs.size(), 3u);
  EXPECT_EQ(t.edges(0), (std::vector<int>{4, 0}));  // arm 0-2-5 holds edge 0
  EXPECT_EQ(t.edges(1), (std::vector<int>{1, 5}));  // arm 0-3-6 holds edge 1
  EXPECT_EQ(t.edges(2), (std::vector<int>{2, 3}));  // arm 0-1-4
  EXPECT_EQ(t.vertices(0), (std::vector<int>{0, 2, 5}));
  EXPECT_EQ(t.g.edge_arc, (std::vector<int>{0, 1, 2, 2, 0, 1}));
}
