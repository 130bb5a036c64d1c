// The singularity graph of an octahedral field on a tet mesh (thesis 4.2 "3D Frame Field
// Singularities", 7.2.2-7.2.3): singular edges (admissible with non-zero index, or compound)
// chained into arcs through vertices where exactly two singular edges of the same kind and
// index meet with a continuing axis (tangent continuity, eq. 5.3); all other vertices on
// singular edges are nodes. Axes at a vertex are compared in one chart, reached by transport
// through the faces of the vertex star (paths in the vertex link that avoid the singular edges,
// as eq. 5.3 requires).
//
// Node classes, first that applies:
//  - compound: on a compound edge (defect D1, 7.2.2);
//  - zipper: two interior arcs of opposite index +-1/4 leaving in the same direction (a
//    fundamental zipper node, 7.2.3, which continues as a regular streamline), or three arcs
//    where two leave in the same direction and the third in the opposite one with the sum of
//    their indices (a partial zip, Fig. 7.6b);
//  - turning_point: two interior arcs of the same index whose axes do not continue (C4a);
//  - unmatched: an interior node whose signature (i, j, k) -- i arcs of index 1/4, k of -1/4,
//    j = (12 - 3i - k)/2 -- is not one of the interior vertex types, or with other indices;
//  - valid: otherwise (boundary nodes are not looked up: their table needs the whole link).
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/field/edge_type.h"

namespace hexable {

enum class NodeClass : std::uint8_t { valid, zipper, turning_point, compound, unmatched };
const char* node_class_name(NodeClass c);

// Arcs keep their edges and vertices in the graph's flat arrays (a random field on a million
// tetrahedra has about as many arcs, and one allocation each would dominate the run time).
struct FieldArc {
  int first_edge = 0, num_edges = 0;  // FieldGraph::arc_edges[first_edge ..], in order along the arc
  int first_vertex = 0;               // FieldGraph::arc_vertices[first_vertex ..], num_edges + 1
                                      // of them (first == last when closed)
  EdgeKind kind = EdgeKind::admissible;
  int index4 = 0;
  bool boundary = false;
  bool closed = false;
};

struct FieldNode {
  int vertex = -1;
  bool boundary = false;
  int plus = 0, minus = 0;  // incident interior edges of index +1/4 and -1/4
  int other = 0;            // incident singular edges of any other kind or index
  int boundary_edges = 0;   // incident singular boundary edges
  NodeClass cls = NodeClass::valid;
  bool table_match = false;  // interior signature found in the table (false on the boundary)
};

struct FieldGraph {
  std::vector<EdgeType> types;  // per edge
  std::vector<int> edge_arc;    // per edge: its arc, or -1 if regular
  std::vector<FieldArc> arcs;
  std::vector<int> arc_edges, arc_vertices;
  std::vector<FieldNode> nodes;

  std::span<const int> edges(const FieldArc& a) const {
    return {arc_edges.data() + a.first_edge, static_cast<std::size_t>(a.num_edges)};
  }
  std::span<const int> vertices(const FieldArc& a) const {
    return {arc_vertices.data() + a.first_vertex, static_cast<std::size_t>(a.num_edges + 1)};
  }
};

// Interior vertex type signatures (i, j, k) of data/vertex_types/interior.json; if the table is
// empty, the Euler condition 3i + 2j + k = 12 with j >= 0 stands in for it.
using SignatureTable = std::vector<std::array<int, 3>>;
SignatureTable load_interior_signatures(const std::string& json_path);  // empty if absent

FieldGraph field_singularity_graph(const TetMesh& m, const OctField& f,
                                   const SignatureTable& table = {});

// The classification above for one vertex v, given its singular edges `edges` (at least one)
// and their types: false when v is a pass-through vertex of an arc, else true with `node` set.
// Reads only the star of v (its transports), so repairs can judge a candidate locally.
bool classify_vertex(const TetMesh& m, const OctField& f, const SignatureTable& table, int v,
                     std::span<const int> edges, std::span<const EdgeType> types, FieldNode& node);

// "1/4", "-1/2", "0", "-5/4": an index given as 4 * index.
std::string quarter_string(int index4);

}  // namespace hexable
