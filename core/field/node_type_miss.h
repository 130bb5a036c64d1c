// Why a node of a field's singularity graph has no vertex type in a table (thesis 2.1.3), so that
// a report can tell "beyond the table's bounds" from "no hex-mesh vertex at all" from "the frames'
// reading of the node fits no type" (docs/meshability.md, "Why a node has no type").
//
// The count of hexahedra is fixed by the singular edges alone: Euler's formula on the vertex
// link (eq. 2.2 for the sphere, its disc analogue for the boundary) gives
//   H = 8 - sum q (interior vertex),  H = 4 - sum q (boundary vertex),
// q the quarter indices (edge_index4: 4 - valence inside, 2 - valence on the boundary) of the
// singular edges at the vertex, the regular ones adding 0. A table enumerated under bounds
// (D, B, H) holds every type within them, so a node whose edges and H are within the bounds and
// whose singular edges (indices and boundary classes) no type of the table shows is not the
// configuration of any hex-mesh vertex (when D holds 4 and B holds 2, as every table here does:
// a hex vertex's regular edges are then within the bounds too). The reasons, first that applies:
//  - beyond_bounds: an edge valence outside D (interior edges) or B (boundary edges), or H above
//    the table's bound (or, inside, where only D > 5 needs it) -- combinatorial, exact;
//  - no_hex_vertex: within the bounds, no type has these singular edges (H < 1, an interior
//    signature that violates eq. 2.2 or is not realised, or no disc type) -- exact;
//  - ring_unread: boundary, the frames' sectors between its boundary singular edges could not be
//    read (a sector not aligned, the walk not closing);
//  - sector_angles: boundary, a type fits the edges, their directions and cyclic order but not
//    the sector angles the frames read (which can differ only by full turns: the matchings fix
//    them mod 4);
//  - placement: boundary, types with these edges exist, none fits their directions and cyclic
//    order (the matcher's geometric reading, type_match.h).
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/field/node_type.h"
#include "core/field/singularity_graph.h"

namespace hexable {

enum class TypeMiss : std::uint8_t { typed, beyond_bounds, no_hex_vertex, ring_unread, sector_angles, placement };
const char* type_miss_name(TypeMiss m);

struct NodeTypeMiss {
  TypeMiss miss = TypeMiss::typed;
  int hexahedra = 0;   // H of Euler's formula above
  int closest = -1;    // sector_angles: the first type that fits all but the sector angles
  std::string detail;  // the bound exceeded, the sectors read against the closest type's, ...
};

// The reason for a node at vertex v with singular edges `edges` (visible_edges) against `table`
// (not empty). `ring` is the boundary ring the frames read (boundary_ring), nullptr when it could
// not be read; unused inside. Pure: no mesh, so tests can pose any configuration.
NodeTypeMiss type_miss(const SignatureTable& table, bool boundary, const std::vector<VisibleEdge>& edges,
                       const VisibleRing* ring);

// The same for vertex v of a field, its singular edges `ev` of types `types` (a node whose edges
// are all admissible: not compound, not a zipper or turning point).
NodeTypeMiss node_type_miss(const TetMesh& m, const OctField& f, const SignatureTable& table, int v,
                            std::span<const int> ev, std::span<const EdgeType> types);
// ... for node vertex v of graph g, its singular edges and their types read from g.
NodeTypeMiss node_type_miss(const TetMesh& m, const OctField& f, const SignatureTable& table, const FieldGraph& g, int v);

}  // namespace hexable
