// The vertex types (thesis 2.1.3, data/vertex_types/) of the nodes of a field's singularity
// graph, looked up from what the field shows at the node (docs/field.md, "Node types"):
//  - interior nodes by their signature (i, j, k): i singular edges of index 1/4, k of -1/4 and
//    no other, j = (12 - 3i - k)/2 (eq. 2.2); each realised signature has exactly one type, so
//    the lookup is exact;
//  - boundary nodes by their local configuration: the singular edges at the node with their
//    indices and boundary class, their directions, their cyclic order around the boundary and
//    the parametric angle of each boundary sector between consecutive boundary singular edges
//    (or of the whole boundary around the node when there is none), matched against every
//    boundary type with the same classes by the search of core/topology/type_match.h. Several
//    types can show the same configuration (they differ in link vertices of index 0): all are
//    candidates, and the node's type is the first of them in table order.
#pragma once
#include <array>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "core/field/edge_type.h"
#include "core/topology/type_match.h"
#include "core/topology/vertex_type_table.h"

namespace hexable {

// The tables indexed for the lookups above. Empty (no tables): interior signatures are checked
// against the Euler condition 3i + 2j + k = 12 with j >= 0 alone, and nodes get no type.
struct SignatureTable {
  std::shared_ptr<const VertexTypeTable> types;
  std::map<std::array<int, 3>, int> interior;     // signature -> entry of types->interior()
  std::map<ClassKey, std::vector<int>> boundary;  // classes -> entries of types->boundary(), ascending
  bool empty() const { return types == nullptr; }
};

// The tables in the folder of `path` (interior.json, or the folder itself) with boundary.json
// beside it; empty when interior.json is absent, hexable::Error when a present table is broken.
SignatureTable load_signature_tables(const std::string& path);
SignatureTable index_vertex_types(std::shared_ptr<const VertexTypeTable> types);

// The entry of the interior type with i = plus, k = minus; -1 when it is not in the table.
int interior_node_type(const SignatureTable& table, int plus, int minus);

// The singular edges `ev` (of types `types`) at vertex v as seen from there (type_match.h).
std::vector<VisibleEdge> visible_edges(const TetMesh& m, int v, std::span<const int> ev, std::span<const EdgeType> types);
// The boundary ring of boundary vertex v as the frames read it: its boundary singular edges
// counter-clockwise with the sector angles between them (or the full turn when there is none);
// false when a sector is not aligned or the walk does not close.
bool boundary_ring(const TetMesh& m, const OctField& f, int v, const std::vector<VisibleEdge>& edges, VisibleRing& ring);

// The singular (not regular) edges at vertex v by the mesh's edge types, ascending.
std::vector<int> singular_edges_at(const TetMesh& m, std::span<const EdgeType> types, int v);

// The frames' reading of the boundary's turn about boundary vertex v in quarter turns: the sum
// of the sectors of boundary_ring on v's singular edges (of the mesh's edge types `types`), or
// its full turn; -1 when the ring cannot be read.
int frames_boundary_turn(const TetMesh& m, const OctField& f, std::span<const EdgeType> types, int v);

// The entries of the boundary types that fit boundary vertex v with singular edges `edges` of
// types `types` (ascending; empty when none fits or the table is empty).
std::vector<int> boundary_node_types(const TetMesh& m, const OctField& f, const SignatureTable& table, int v,
                                     std::span<const int> edges, std::span<const EdgeType> types);

// The table id of a node's type ("I03", "B017"), "" for -1.
std::string node_type_id(const SignatureTable& table, bool boundary, int type);

}  // namespace hexable
