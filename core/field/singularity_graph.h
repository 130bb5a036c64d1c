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
//  - unmatched: a node whose vertex type is not found in the tables (node_type.h: interior nodes
//    by signature, boundary nodes by their local configuration);
//  - valid: otherwise, with its type.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/field/edge_type.h"
#include "core/field/node_type.h"
#include "core/topology/arc_tracing.h"
#include "core/topology/quarter_index.h"

namespace hexable {

enum class NodeClass : std::uint8_t { valid, zipper, turning_point, compound, unmatched };
const char* node_class_name(NodeClass c);

struct FieldNode {
  int vertex = -1;
  bool boundary = false;
  int plus = 0, minus = 0;  // incident interior edges of index +1/4 and -1/4
  int other = 0;            // incident singular edges of any other kind or index
  int boundary_edges = 0;   // incident singular boundary edges
  NodeClass cls = NodeClass::valid;
  int type = -1;             // entry of its vertex type in the table (node_type.h), -1 if none
  int candidates = 0;        // how many types fit what the field shows (the first is `type`)
};

// Arcs (SingularArcs: arcs, their edges and vertices, edge_arc; core/topology/arc_tracing.h),
// edge types and nodes.
struct FieldGraph : SingularArcs {
  std::vector<EdgeType> types;  // per edge
  std::vector<FieldNode> nodes;
  std::shared_ptr<const VertexTypeTable> vertex_types;  // the tables FieldNode::type refers to (may be null)

  EdgeKind kind(const SingularArc& a) const { return types[arc_edges[a.first_edge]].kind; }
};

FieldGraph field_singularity_graph(const TetMesh& m, const OctField& f,
                                   const SignatureTable& table = {});
// The same into `g`, reusing its arrays: callers that recompute the graph of one mesh keep one
// FieldGraph and spare the page faults of fresh arrays (docs/performance.md).
void field_singularity_graph(const TetMesh& m, const OctField& f, const SignatureTable& table, FieldGraph& g);

// The classification above for one vertex v, given its singular edges `edges` (at least one)
// and their types: false when v is a pass-through vertex of an arc, else true with `node` set.
// Reads only the star of v (its transports), so repairs can judge a candidate locally.
bool classify_vertex(const TetMesh& m, const OctField& f, const SignatureTable& table, int v,
                     std::span<const int> edges, std::span<const EdgeType> types, FieldNode& node);

// The singular (not regular) edges at vertex v, ascending as in the graph's node pass.
std::vector<int> singular_edges_at(const TetMesh& m, const FieldGraph& g, int v);

// All types that fit node n (n.candidates of them, n.type the first), for reports.
std::vector<int> node_type_candidates(const TetMesh& m, const OctField& f, const SignatureTable& table,
                                      const FieldGraph& g, const FieldNode& n);

}  // namespace hexable
