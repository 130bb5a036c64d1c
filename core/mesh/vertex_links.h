// The link of each hex-mesh vertex (thesis 2.1.3, Fig. 2.4 and 2.6): link vertex i is the i-th
// edge at v (HexTopology::vertex_edges order), each incident hexahedron gives the triangle of its
// three edges at v, ordered counter-clockwise seen from outside the small sphere around v (the
// right-handed order of hex_local::kCornerNeighbors), so all triangles are oriented alike.
// Its shape is decided by link_shape (core/topology/link_shape.h); vertices whose link is not
// the sphere (interior) or disc (boundary) are excluded from the vertex types and counted as
// non-manifold.
#pragma once
#include <vector>

#include "core/mesh/hex_mesh.h"
#include "core/topology/link_shape.h"
#include "core/topology/vertex_link.h"

namespace hexable {

// Fills `link` (reusing its storage) with the link of vertex v; v must be used by a hexahedron.
void vertex_link(const HexMesh& mesh, const HexTopology& topo, int v, VertexLink& link);

// The link glues two triangles along the link edge {a, b} (edges v-a, v-b) wherever both
// hexahedra have those two edges, which is their common quad in a conforming mesh. Where two
// different quads both have v with a and b as its neighbours (hexahedra that share three
// vertices of a face but not the face), the link is glued across no common face and its shape
// says nothing: such vertices, ascending (marked non-manifold by the analysis).
std::vector<int> misglued_link_vertices(const HexTopology& topo);

}  // namespace hexable
