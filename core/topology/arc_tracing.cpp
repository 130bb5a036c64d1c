#include "core/topology/arc_tracing.h"

#include <algorithm>

namespace hexable {

namespace {

// The fill, given the counts in offset[v + 2]: after the prefix sums offset[v + 1] is where the
// edges of v start and serves as the write position; after the fill it is where they end.
void fill_incidence(int num_vertices, std::span<const std::array<int, 2>> ends, std::span<const EdgeIndex> index,
                    SingularIncidence& inc) {
  const int ne = static_cast<int>(ends.size());
  for (int v = 0; v < num_vertices; ++v) inc.offset[v + 2] += inc.offset[v + 1];
  inc.edges.resize(inc.offset[num_vertices + 1]);
  int* fill = inc.offset.data() + 1;
  for (int e = 0; e < ne; ++e)
    if (index[e].singular) inc.edges[fill[ends[e][0]]++] = e, inc.edges[fill[ends[e][1]]++] = e;
  inc.offset.pop_back();
}

}  // namespace

void singular_incidence(int num_vertices, std::span<const std::array<int, 2>> ends, std::span<const EdgeIndex> index,
                        SingularIncidence& inc) {
  inc.offset.assign(num_vertices + 2, 0);
  const int ne = static_cast<int>(ends.size());
  for (int e = 0; e < ne; ++e)
    if (index[e].singular) ++inc.offset[ends[e][0] + 2], ++inc.offset[ends[e][1] + 2];
  fill_incidence(num_vertices, ends, index, inc);
}

void singular_incidence(std::span<const int> count, std::span<const std::array<int, 2>> ends,
                        std::span<const EdgeIndex> index, SingularIncidence& inc) {
  const int nv = static_cast<int>(count.size());
  inc.offset.resize(nv + 2);
  inc.offset[0] = inc.offset[1] = 0;
  std::copy(count.begin(), count.end(), inc.offset.begin() + 2);
  fill_incidence(nv, ends, index, inc);
}

SingularIncidence singular_incidence(int num_vertices, std::span<const std::array<int, 2>> ends,
                                     std::span<const EdgeIndex> index) {
  SingularIncidence inc;
  singular_incidence(num_vertices, ends, index, inc);
  return inc;
}

int SingularArcs::num_open_arcs() const {
  return static_cast<int>(std::count_if(arcs.begin(), arcs.end(), [](const SingularArc& a) { return !a.closed; }));
}

int SingularArcs::num_closed_arcs() const { return static_cast<int>(arcs.size()) - num_open_arcs(); }

std::int64_t SingularArcs::open_index4_sum() const {
  std::int64_t sum = 0;
  for (const SingularArc& a : arcs)
    if (!a.closed) sum += a.index4;
  return sum;
}

void trace_arcs(std::span<const std::array<int, 2>> ends, std::span<const EdgeIndex> index,
                const SingularIncidence& inc, std::span<const char> is_node, SingularArcs& g) {
  const int ne = static_cast<int>(ends.size());
  const std::size_t singular = inc.edges.size() / 2;
  g.arcs.clear();
  g.arcs.reserve(singular);
  // Every singular edge is on one arc, and an arc has one vertex more than edges.
  g.arc_edges.resize(singular);
  g.arc_vertices.resize(2 * singular);
  g.edge_arc.assign(ne, -1);
  // Plain pointers: the loop below runs over every singular edge of a million-tet field.
  const int* offset = inc.offset.data();
  const int* at = inc.edges.data();
  const char* node = is_node.data();
  int* edge_arc = g.edge_arc.data();
  int* arc_edges = g.arc_edges.data();
  int* arc_vertices = g.arc_vertices.data();
  int num_edges = 0, num_vertices = 0;
  // At a vertex that is not a node, the singular edge after e (there are exactly two).
  const auto next_edge = [&](int v, int e) {
    const int* ev = at + offset[v];
    return ev[0] == e ? ev[1] : ev[0];
  };
  const auto other_end = [&](int e, int v) { return ends[e][0] == v ? ends[e][1] : ends[e][0]; };
  // Walking edges in id order, the first edge of each arc met is its smallest.
  for (int e0 = 0; e0 < ne; ++e0) {
    if (!index[e0].singular || edge_arc[e0] >= 0) continue;
    const int id = static_cast<int>(g.arcs.size());
    SingularArc arc;
    arc.index4 = index[e0].index4, arc.boundary = index[e0].boundary;
    arc.first_edge = num_edges;
    arc.first_vertex = num_vertices;
    // Back up to the start: from e0's first end against the arc until a node or e0 again.
    int e = e0, v = ends[e0][0];
    while (!node[v]) {
      const int p = next_edge(v, e);
      if (p == e0) break;
      e = p;
      v = other_end(e, v);
    }
    arc.closed = !node[v] && next_edge(v, e) == e0;
    if (arc.closed) e = e0, v = ends[e0][0];
    arc_vertices[num_vertices++] = v;
    for (;;) {
      arc_edges[num_edges++] = e;
      edge_arc[e] = id;
      v = other_end(e, v);
      arc_vertices[num_vertices++] = v;
      if (node[v]) break;
      e = next_edge(v, e);
      if (edge_arc[e] == id) break;
    }
    arc.num_edges = num_edges - arc.first_edge;
    g.arcs.push_back(arc);
  }
  g.arc_vertices.resize(num_vertices);
}

}  // namespace hexable
