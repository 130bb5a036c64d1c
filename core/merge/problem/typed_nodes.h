// Node constraints (thesis 5.1.1, C4) derived from a hex-mesh vertex type (2.1.3) instead of
// from a reference solution: the type's link fixes which singular edges meet at a node, with
// which indices, and how they are arranged.
//  - The type's singular link vertices (valence != 4 inside the link, != 2 on the disc boundary;
//    index 4 S = 4 - valence, resp. 2 - valence, as edge_index4) are matched one to one
//    with the singular tet edges at the node: same index, same boundary class, the boundary ones
//    in the same cyclic order around the boundary, and every triangle of the type whose three
//    vertices are singular realised by a positively oriented spherical triangle of the edge
//    directions that contains no other singular edge direction (small exhaustive search).
//  - Emitted: one corner (eq. 5.8) per such triangle with an interior link vertex, its dual paths
//    inside the tetrahedra of the star whose centroid lies in that spherical triangle (so they
//    stay in the corner's region of the link, as C4b asks); one sector (eq. 5.9) per pair of
//    consecutive boundary singular edges, with the angle given by the boundary edges of the link
//    between them (each a boundary quad, 90 degrees); and, when a node has exactly two interior
//    singular edges (I02, I05: a straight arc) or exactly one interior singular edge at the
//    boundary, the angle between them (or with the normal) read off the developed link, a
//    relation that no dual path in the star can change.
// Not derived (the system is then weaker than the type, never stronger): the relations of
// interior singular edges that no all-singular triangle covers when there are more than two
// (type I07, one boundary type), and the tie of interior singular edges to the normal at boundary
// nodes with two or more of them (from_hex.cpp's star constraints have it); such nodes get their
// corners and sectors only.
#pragma once
#include <string>

#include "core/merge/problem/merge_problem.h"
#include "core/topology/vertex_type_list.h"

namespace hexable {

// Adds the constraints of vertex v of type `type`. p.tet_edge / tet_boundary must be assigned.
// hexable::Error prefixed with `where` ("g.json: nodes[2]") when the type's kind, its singular
// edges or their arrangement do not fit the edges at v.
void add_type_constraints(MergeProblem& p, int v, const VertexTypeEntry& type, const std::string& where);

// True for the types of points inside an arc, which a graph file may leave out: two interior
// singular edges and nothing else, or two boundary singular edges splitting the boundary into
// two straight (180 degree) sectors with no interior singular edge.
bool is_arc_point_type(const VertexTypeEntry& type);

// Constraints of a vertex with singular edges that is not a node: tangent continuity (eq. 5.7)
// of two interior singular edges, or two straight sectors of two boundary singular edges.
// hexable::Error naming the vertex for any other configuration (it needs a type).
void add_arc_point_constraints(MergeProblem& p, int v, const std::string& where);

}  // namespace hexable
