// The link of each hex-mesh vertex (thesis 2.1.3, Fig. 2.4 and 2.6): link vertex i is the i-th
// edge at v (HexTopology::vertex_edges order), each incident hexahedron gives the triangle of its
// three edges at v, ordered counter-clockwise seen from outside the small sphere around v (the
// right-handed order of hex_local::kCornerNeighbors), so all triangles are oriented alike.
// Its shape is decided by link_shape (core/topology/link_shape.h); vertices whose link is not
// the sphere (interior) or disc (boundary) are excluded from the vertex types and counted as
// non-manifold.
#pragma once
#include "core/mesh/hex_mesh.h"
#include "core/topology/link_shape.h"
#include "core/topology/vertex_link.h"

namespace hexable {

// Fills `link` (reusing its storage) with the link of vertex v; v must be used by a hexahedron.
void vertex_link(const HexMesh& mesh, const HexTopology& topo, int v, VertexLink& link);

}  // namespace hexable
