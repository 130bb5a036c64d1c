// Chart-merging inputs made from fields (issue 16): the singularity graph of an octahedral field
// on a tet mesh that is not a split of hexahedra, as the inputs of [LZC+18] were made (graphs
// extracted from fields). The field fixes the index of every edge (edge types, thesis 4.2); the
// nodes get a vertex type (2.1.3) each, the first table type whose derived constraints
// (typed_nodes.h) fit the node's singular edges -- one function for every caller, until field
// nodes are typed from the tables in core/field/. The result is written as graph JSON and
// libSCOF and merged back by the claim merge_field_graphs and bench_merge.
#pragma once
#include <array>
#include <vector>

#include "core/field/oct_field.h"
#include "core/merge/graph_json.h"
#include "core/merge/merge_problem.h"
#include "core/topology/vertex_type_table.h"
#include "core/util/random.h"

namespace hexable {

// The prescribed graph of field f on m: index4 per edge of m (admissible edges' indices; a
// compound edge is a hexable::Error naming it).
std::vector<int> field_edge_indices(const TetMesh& m, const OctField& f);

// The nodes of the graph (m, index4) with their table types: every vertex at a singular edge
// that is not a point inside an arc (is_arc_point_type), typed on the split problem of 5.1
// (vertex ids are kept). hexable::Error naming the vertex when no type fits.
std::vector<GraphNode> type_graph_nodes(const TetMesh& m, const std::vector<int>& index4, const VertexTypeTable& table);

// Points of a box [0,a]x[0,b]x[0,c] for a Delaunay mesh (core/cgal/delaunay.h): a lattice of
// about n points, jittered inside, on the faces within their plane and on the edges along them,
// so that the box's faces and edges are unions of mesh faces and edges.
std::vector<Vec3> box_points(Rng& rng, std::array<double, 3> size, int n);

}  // namespace hexable
