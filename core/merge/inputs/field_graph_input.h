// The graph JSON of a field: the singularity graph of an octahedral field on a tet
// mesh that is not a split of hexahedra, as the inputs of [LZC+18] were made (graphs extracted
// from fields). The field fixes the index of every edge (edge types, thesis 4.2) and the vertex
// type (2.1.3) of every node (core/field/node_type.h: what the field shows at the node). Written
// by `hexable merge FIELD --from-field --write-graph`; the exact constraints of the same field
// are core/merge/inputs/from_field.h. Also the Delaunay boxes of the claim merge_field_graphs.
#pragma once
#include <array>
#include <vector>

#include "core/field/node_type.h"
#include "core/field/oct_field.h"
#include "core/merge/inputs/typed_graph.h"
#include "core/merge/problem/merge_problem.h"
#include "core/util/random.h"

namespace hexable {

// The prescribed graph of field f on m: index4 per edge of m (admissible edges' indices; a
// compound edge is a hexable::Error naming it).
std::vector<int> field_edge_indices(const TetMesh& m, const OctField& f);

struct FieldGraphInput {
  std::vector<int> index4;       // per edge of m
  std::vector<GraphNode> nodes;  // the typed nodes, arc points (is_arc_point_type) left out
};

// The graph of field f on m for chart merging. Every node must be valid and typed, as at a
// locally meshable field (7.2.3); a boundary node that several types fit gets the first whose
// constraints (typed_nodes.h) fit the split problem of 5.1 (vertex ids are kept).
// hexable::Error naming the edge or node (with its class) otherwise, prefixed with `where`.
FieldGraphInput field_graph_input(const TetMesh& m, const OctField& f, const SignatureTable& table,
                                  const std::string& where);

// Points of a box [0,a]x[0,b]x[0,c] for a Delaunay mesh (core/cgal/delaunay.h): a lattice of
// about n points, jittered inside, on the faces within their plane and on the edges along them,
// so that the box's faces and edges are unions of mesh faces and edges.
std::vector<Vec3> box_points(Rng& rng, std::array<double, 3> size, int n);

}  // namespace hexable
