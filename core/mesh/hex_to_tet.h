// A hex mesh split into a conforming tet mesh without subdividing hex edges: each hexahedron
// becomes 24 tetrahedra (cell centre, face centre, and one hex edge of that face), face centres
// shared by the two hexahedra of a quad. The split carries the hex-mesh-induced octahedral field
// of thesis 4.3 ("IGM induced frame fields"): the chart of every tetrahedron is the parametric
// chart of its hexahedron (from the vertex order alone) and the matchings are the exact axis
// maps across shared quads (eqs. 4.5/4.6), so its singular edges are exactly the singular hex
// edges whatever the geometry. The geometry only gives the frames, for display and alignment.
#pragma once
#include <array>
#include <vector>

#include "core/group/octahedral.h"
#include "core/mesh/tet_mesh.h"

namespace hexable {

// Tetrahedron 24 h + 4 f + i of a split lies on face f (VTK order: bottom, top, front, right,
// back, left) of hexahedron h; that face's outward parametric axis:
inline constexpr Dir kHexFaceNormal[6] = {Dir::NegZ, Dir::PosZ, Dir::NegY, Dir::PosX, Dir::PosY, Dir::NegX};

struct HexSplit {
  TetMesh mesh;             // vertices: hex vertices first (same ids), then face and cell centres
  // Per tetrahedron (a, b, face centre, cell centre) with hex edge a-b: the rotation taking the
  // parametric axis of a -> b to the edge and the parametric normal of its quad to the outward
  // normal of its face triangle. Boundary faces and hex edges are then exactly aligned (thesis
  // 5.1.1 C1, C2) and the twists about a hex edge sum to its parametric angle (edge_type.h), so
  // the valences read off the field are the hex valences even for cells far from cubes.
  std::vector<Quat> frames;
  std::vector<int> tet_hex;  // per tetrahedron, its hexahedron
  // Per half-face: the hex mesh's own transition (thesis 4.3, eq. 4.3) from the parametric chart
  // of one hexahedron (corner 0 at the origin, 0->1, 0->3, 0->4 the unit axes) to that of its
  // neighbour across a quad, exact from the combinatorics; the identity inside a hexahedron.
  std::vector<Oct> matching;
};

// Hexahedra in VTK order (0-1-2-3 bottom, 4-5-6-7 top). The split is valid when all 24
// tetrahedra of every hexahedron are positively oriented; otherwise (inverted, flat or too
// concave cells) a hexable::Error names the hexahedron ("h5"), its face and hex edge. Other
// errors (ids out of range, a quad shared by three hexahedra) name the hexahedron too.
HexSplit split_hexes(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes);

}  // namespace hexable
