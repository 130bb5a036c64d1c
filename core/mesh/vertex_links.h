// The link of each hex-mesh vertex (thesis 2.1.3, Fig. 2.4 and 2.6): link vertex i is the i-th
// edge at v (HexTopology::vertex_edges order), each incident hexahedron gives the triangle of its
// three edges at v, ordered counter-clockwise seen from outside the small sphere around v (the
// right-handed order of hex_local::kCornerNeighbors), so all triangles are oriented alike.
// Interior vertices of a mesh that is a 3-manifold give sphere triangulations, boundary vertices
// disc triangulations; anything else (a pinched boundary vertex, a non-manifold edge) is
// "other" and such vertices are excluded from the vertex types and counted as non-manifold.
#pragma once
#include "core/mesh/hex_mesh.h"
#include "core/topology/vertex_link.h"

namespace hexable {

enum class LinkKind { sphere, disc, other };

// Fills `link` (reusing its storage) with the link of vertex v; v must be used by a hexahedron.
void vertex_link(const HexMesh& mesh, const HexTopology& topo, int v, VertexLink& link);

// Sphere: connected, closed, every link vertex's triangles form one cycle, Euler characteristic
// 2. Disc: connected, non-empty boundary, every link vertex's triangles form one cycle or one
// path, Euler characteristic 1. Everything else is `other`.
LinkKind link_kind(const VertexLink& link);

}  // namespace hexable
