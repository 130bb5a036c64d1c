// A hex mesh split into a conforming tet mesh without subdividing hex edges: each hexahedron
// becomes 24 tetrahedra (cell centre, face centre, and one hex edge of that face), face centres
// shared by the two hexahedra of a quad. Every tetrahedron gets the orthonormalised frame of its
// hexahedron, which makes the hex-mesh-induced octahedral field of thesis 4.3 ("IGM induced
// frame fields"): its singular edges are exactly the singular hex edges.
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
  std::vector<Quat> frames;  // per tetrahedron
  std::vector<int> tet_hex;  // per tetrahedron, its hexahedron
  // Per half-face: the hex mesh's own transition (thesis 4.3, eq. 4.3) from the parametric chart
  // of one hexahedron (corner 0 at the origin, 0->1, 0->3, 0->4 the unit axes) to that of its
  // neighbour across a quad, exact from the combinatorics; the identity inside a hexahedron.
  std::vector<Oct> matching;
};

// The rotation closest to the Jacobian of the trilinear map at the hexahedron's centre (polar
// decomposition), columns = the u (0->1), v (0->3), w (0->4) directions in VTK vertex order.
// Throws hexable::Error naming the hexahedron ("h5") if that Jacobian is not positive.
Quat hex_frame(const std::vector<Vec3>& points, const std::array<int, 8>& hex, int hex_id);

// Hexahedra in VTK order (0-1-2-3 bottom, 4-5-6-7 top). Errors name the hexahedron.
HexSplit split_hexes(const std::vector<Vec3>& points, const std::vector<std::array<int, 8>>& hexes);

}  // namespace hexable
