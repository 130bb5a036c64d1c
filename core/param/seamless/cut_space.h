// The Jacobians of piecewise-linear maps that are continuous away from a cut surface (thesis
// 7.5.1): x = basis * u, u the parameter coordinates of corner classes. They satisfy the
// integrability rows (eq. 7.2) of every glued face exactly, so only the cut faces' rows are left
// to the penalty, on about 3 unknowns per vertex instead of 9 per tetrahedron.
// - Gauge: a spanning tree of the dual graph, breadth first from the lowest tetrahedron of each
//   component; the charts are rotated (g_j = g_i R_ij^-1 across a tree face, exact group
//   arithmetic) so that every tree face has the identity matching.
// - Cut: every other interior face, then shrunk: an interior edge with a single cut face in its
//   closed fan whose matching is the identity (then the holonomy about the edge is trivial)
//   has that face glued. Around such an edge the other faces carry u continuously, so a
//   conforming map has translation 0 on the lone face too: gluing it loses no map.
// - Corner classes: the corners of a vertex joined through glued faces share one u (3 values,
//   in the gauged chart); J_i = g_i^-1 U_i E_i^-1, U_i the corner differences, E_i the edge
//   vectors of tetrahedron i.
// - Alignment, hard: a boundary or feature face in the plane u_a = const of its chart (a the
//   axis nearest its normal, seamless_system.h) has coordinate a of its three corner classes
//   merged into one column; a feature-curve edge along axis k, the two other coordinates of
//   its end classes. Every J = basis * u is then aligned (the rows of those elements vanish).
// Every aligned seamless map with the field's matchings is J = basis * u for some u (integrated
// along the tree, its translations vanish on the tree and, by the shrink, on every glued face).
#pragma once
#include <Eigen/SparseCore>
#include <vector>

#include "core/field/oct_field.h"

namespace hexable {

struct CutSpace {
  Eigen::SparseMatrix<double, Eigen::RowMajor> basis;  // 9 tets x (3 classes less the merged coordinates)
  int classes = 0;
  // The 3 columns of one corner class per component of the mesh: u is defined up to a
  // translation per component, which these fix (projected_newton.h).
  std::vector<int> pinned;
  std::vector<char> cut;  // per half-face: 1 on both half-faces of a face left cut
  int cut_faces = 0;     // interior faces left cut after the shrink
  int glued_faces = 0;   // interior faces glued (tree faces included)
  // Tetrahedra with det J = 0 for every u (the merges force them flat, e.g. all four corners
  // on boundary faces merged in one coordinate): then no aligned seamless map with the field's
  // matchings is locally injective (every one is basis * u).
  std::vector<int> flat_tets;
};

// Empty basis (0 columns) when a tetrahedron has zero or negative volume: E_i is not invertible.
CutSpace cut_space(const TetMesh& m, const OctField& f);

}  // namespace hexable
