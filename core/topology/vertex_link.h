// The link of a hex-mesh vertex (thesis 2.1.3, after [NRP11]): intersecting a small sphere
// (hemisphere at the boundary) around the vertex with the mesh gives a triangulation whose
// vertices are the incident hex edges, whose edges are the incident quads and whose triangles
// are the incident hexahedra. Interior vertices give sphere triangulations, boundary vertices
// disc triangulations. The degree (number of triangles) at a link vertex is the hex valence of
// that edge.
#pragma once
#include <array>
#include <vector>

namespace hexable {

struct VertexLink {
  int num_vertices = 0;                         // link vertices are 0 .. num_vertices-1
  std::vector<std::array<int, 3>> triangles;    // consistently oriented (one orientation class)
};

}  // namespace hexable
