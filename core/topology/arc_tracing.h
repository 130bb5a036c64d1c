// Arcs of a singularity graph, traced once for hex meshes (thesis 2.1.2) and for octahedral
// fields on tet meshes (4.2, 7.2.2-7.2.3). The graphs differ only in which vertices are nodes
// (core/mesh/hex_singularity_graph.h, core/field/singularity_graph.h decide that); given the
// singular edges and the nodes, an arc is a maximal chain of singular edges whose inner
// vertices are not nodes, and a closed arc is a cycle of singular edges without a node.
//
// Conventions, shared by both graphs and relied on by their outputs:
//  - arcs are numbered by their smallest edge id;
//  - an open arc runs from node to node in the direction in which its smallest edge goes from
//    its first to its second end; a closed arc starts with its smallest edge at that edge's
//    first end;
//  - vertices along an arc: num_edges + 1 of them, the first repeated at the end when closed.
// Arcs keep their edges and vertices in flat arrays: a random field on a million tetrahedra
// has about as many arcs, and one allocation each would dominate the run time.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace hexable {

// What tracing needs of an edge. `index4` is 4 * idx(e) (quarter_index.h); a singular edge may
// have index 0 (a compound edge of a field).
struct EdgeIndex {
  std::int16_t index4 = 0;
  bool singular = false;
  bool boundary = false;
};

// The singular edges at each vertex, ascending by edge id (CSR).
struct SingularIncidence {
  std::vector<int> offset;  // num_vertices + 1 entries
  std::vector<int> edges;
  std::span<const int> at(int v) const {
    return {edges.data() + offset[v], static_cast<std::size_t>(offset[v + 1] - offset[v])};
  }
};

SingularIncidence singular_incidence(int num_vertices, std::span<const std::array<int, 2>> ends,
                                     std::span<const EdgeIndex> index);
// The same into `inc`, reusing its arrays (callers that trace repeatedly keep one).
void singular_incidence(int num_vertices, std::span<const std::array<int, 2>> ends, std::span<const EdgeIndex> index,
                        SingularIncidence& inc);
// The same from the number of singular edges at each vertex (count[v], num_vertices entries),
// which a caller that fills `index` can count on the way: one pass over the edges instead of two.
void singular_incidence(std::span<const int> count, std::span<const std::array<int, 2>> ends,
                        std::span<const EdgeIndex> index, SingularIncidence& inc);

struct SingularArc {
  int first_edge = 0, num_edges = 0;  // SingularArcs::arc_edges[first_edge ..], in order along the arc
  int first_vertex = 0;               // SingularArcs::arc_vertices[first_vertex ..], num_edges + 1
  int index4 = 0;                     // of its edges (all equal: nodes break arcs elsewhere)
  bool boundary = false;              // made of boundary edges
  bool closed = false;                // a cycle without nodes
};

struct SingularArcs {
  std::vector<SingularArc> arcs;
  std::vector<int> arc_edges, arc_vertices;
  std::vector<int> edge_arc;  // per edge: its arc, or -1 if regular

  std::span<const int> edges(const SingularArc& a) const {
    return {arc_edges.data() + a.first_edge, static_cast<std::size_t>(a.num_edges)};
  }
  std::span<const int> vertices(const SingularArc& a) const {
    return {arc_vertices.data() + a.first_vertex, static_cast<std::size_t>(a.num_edges + 1)};
  }
  int num_open_arcs() const;
  int num_closed_arcs() const;
  // 4 * the sum of the indices of the open arcs (the arc terms of eq. 2.3 with their sign
  // flipped; closed arcs contribute nothing).
  std::int64_t open_index4_sum() const;
};

// Traces the arcs of the singular edges in `inc`. Every vertex on a singular edge that is not a
// node must have exactly two singular edges (the graphs' node rules guarantee it).
void trace_arcs(std::span<const std::array<int, 2>> ends, std::span<const EdgeIndex> index,
                const SingularIncidence& inc, std::span<const char> is_node, SingularArcs& out);

}  // namespace hexable
