// The simplified algebraic system of chart merging (thesis 5.1.1-5.1.2, eqs. 5.6-5.9): a tet mesh
// with a prescribed singularity graph, in the coordinate choice of 5.1.2 where every singular
// edge maps to +u (oriented edges[e][0] -> edges[e][1]) in the charts of its incident
// tetrahedra and every boundary normal to +v in the chart of its tetrahedron. The unknowns are
// the matchings (OctField convention: matching[h] maps the chart of tetrahedron h/4 to that of
// its neighbour across h). Constraints:
//  - edge holonomy (5.6): the product of the matchings around the fan of every edge, from the
//    chart of its first fan tetrahedron, is rot(u, 2 pi S(e)) for singular edges, the identity
//    for regular interior edges and a rotation about the normal axis v for regular boundary
//    edges (eq. 5.2 with S(e) = 0: the normal axis continues, the edge is not an axis);
//  - fan alignment (C2): the matchings between two tetrahedra of one singular fan fix u;
//  - node constraints (5.7-5.9, C4): axis elements transported along dual paths into a common
//    chart must equal one rotation g in Oct applied to prescribed directions. Tangent continuity
//    is [d0, d1] -> [+x, -x], a corner [d0, d1, d2] -> [+x, +y, +z] (5.8), a sector with angle
//    k pi/2 pairs of (edge, normal), and `normal` ties an interior arc to the boundary normal.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/group/octahedral.h"
#include "core/mesh/tet_mesh.h"

namespace hexable {

// The chart axes of the simplified system.
inline constexpr Dir kEdgeAxis = Dir::PosX;    // u: a singular edge, edges[e][0] -> edges[e][1]
inline constexpr Dir kNormalAxis = Dir::PosY;  // v: the outward boundary normal

struct AxisElement {
  int tet = -1;            // the tetrahedron whose chart aligns `axis`
  std::vector<int> path;   // half-faces crossed from `tet` to the constraint's common tetrahedron
  Dir axis = kEdgeAxis;    // +-u for an edge leaving the centre vertex, +v for a normal
  Dir target = Dir::PosX;  // its direction in the common chart, up to one rotation in Oct
};

enum class NodeKind : std::uint8_t { tangent, corner, sector, normal, star };
const char* node_kind_name(NodeKind k);

struct NodeConstraint {
  NodeKind kind = NodeKind::star;
  int centre = -1;            // the vertex of the singularity graph it belongs to
  std::vector<int> far;       // far ends of its singular edges (libSCOF order)
  int common_tet = -1;
  int sector_quarters = 0;    // sectors: the angle in quarter turns
  std::vector<AxisElement> elements;
};

struct MergeProblem {
  TetMesh mesh;
  std::vector<int> index4;        // per edge: 4 S(e)
  std::vector<int> tet_edge;      // per tetrahedron: its singular edge, or -1
  std::vector<int> tet_boundary;  // per tetrahedron: its boundary half-face, or -1
  std::vector<NodeConstraint> nodes;
};

// Fills tet_edge and tet_boundary from mesh and index4 and checks the split conditions that the
// coordinate choice needs (5.1, "Splitting the input mesh"): at most one singular edge and one
// boundary face per tetrahedron, a boundary face containing the singular edge of its
// tetrahedron, no interior singular edge at a tetrahedron with a boundary face. Throws
// hexable::Error naming the tetrahedron; split_for_merging() (mesh_split.h) establishes them.
void assign_alignment(MergeProblem& p);

// The chart change into the coordinates of 5.1.2 for tetrahedron t of an aligned problem, given
// the axes that its singular edge (edges[e][0] -> edges[e][1]) and its boundary normal have in the
// current chart: edge_dir to +u, normal to +v (either unused when t has none; the identity when
// it has neither). hexable::Error if both are given on one axis.
Oct alignment_gauge(const MergeProblem& p, int t, Dir edge_dir, Dir normal);

// Allowed values of the fan product of edge e (5.6) and of the matching across half-face h, as
// bit masks over Oct ids.
std::uint32_t edge_allowed(const MergeProblem& p, int e);
std::uint32_t face_allowed(const MergeProblem& p, int h);

// The transport R_D along a dual path (product of the matchings crossed, first factor rightmost).
Oct path_transport(const std::vector<Oct>& matching, const std::vector<int>& path);
// The end tetrahedron of a path starting at `tet`; throws hexable::Error if a step is not a
// half-face of the current tetrahedron or crosses the boundary.
int path_end(const TetMesh& m, int tet, const std::vector<int>& path);

// The axes that the coordinates of 5.1.2 fix in the chart of tetrahedron t, a bit per Dir: +u if
// it has a singular edge, +v if it has a boundary face (assign_alignment() first).
// Inline: the search's hint relation reads it for every tetrahedron of a chart at every branch point.
inline std::uint8_t aligned_dirs(const MergeProblem& p, int t) {
  std::uint8_t dirs = 0;
  if (p.tet_edge[t] >= 0) dirs |= 1u << static_cast<int>(kEdgeAxis);
  if (p.tet_boundary[t] >= 0) dirs |= 1u << static_cast<int>(kNormalAxis);
  return dirs;
}

// True if tetrahedron t has vertex v.
bool tet_has(const TetMesh& m, int t, int v);

// True if some g in Oct maps every target to the transported axis.
bool node_satisfied(const NodeConstraint& c, const std::vector<Oct>& matching);

// A violated constraint, by kind and element; its name (`where`) is made only for reports.
enum class ViolationKind : std::uint8_t {
  matching_count,  // the matchings do not cover the half-faces (element unused)
  inverse_pair,    // element: a half-face whose opposite's matching is not its inverse
  face_axis,       // element: a half-face whose matching moves its singular edge's axis (C2)
  edge_holonomy,   // element: an edge whose fan product is not allowed (eq. 5.6)
  node,            // element: an index into MergeProblem::nodes (eqs. 5.7-5.9)
};

struct Violation {
  ViolationKind kind = ViolationKind::node;
  int element = -1;
  std::string detail;
};

// "edge e12", "corner at v7", "face f31", "pair f8/f45".
std::string violation_where(const MergeProblem& p, const Violation& v);
// "where: detail" of the first violation, "" if none (for messages).
std::string first_violation(const MergeProblem& p, const std::vector<Violation>& v);

// The checker of eqs. 5.6-5.9 with the alignment conditions above, for any matchings (one per
// half-face). Every violation is listed, located.
std::vector<Violation> check_matchings(const MergeProblem& p, const std::vector<Oct>& matching);

// Structural checks of a problem read from a file: sizes, path validity and common tetrahedra,
// element axes aligned in their tetrahedra. Throws hexable::Error naming the constraint.
void validate(const MergeProblem& p);
// The checks of validate() that need no alignment: ids in range, paths valid and ending in the
// common tetrahedron (inputs that still need the splits of mesh_split.h).
void validate_paths(const MergeProblem& p);

std::uint32_t oct_bit(Oct g);
std::uint32_t stabilizer_mask(Dir d);
int popcount24(std::uint32_t mask);

}  // namespace hexable
