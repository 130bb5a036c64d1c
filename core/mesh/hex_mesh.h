// A hex mesh H = (V, E, Q, H) (thesis 2.1): points and hexahedra as 8 vertex ids in VTK order
// (bottom 0-1-2-3 counter-clockwise seen from the top 4-5-6-7, 4 above 0), with the derived
// connectivity built by build_topology(): quads, edges, their incident hexahedra and the
// boundary (quads in one hexahedron, and their edges and vertices).
#pragma once
#include <array>
#include <string>
#include <vector>

namespace hexable {

struct HexMesh {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<int, 8>> hexes;
};

namespace hex_local {
// The six faces of a VTK hexahedron, each listed counter-clockwise seen from outside.
inline constexpr int kFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                                     {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
inline constexpr int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                      {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
// The three corners adjacent to each corner, ordered as a right-handed frame (positive volume).
inline constexpr int kCornerNeighbors[8][3] = {{1, 3, 4}, {0, 5, 2}, {1, 6, 3}, {0, 2, 7},
                                               {0, 7, 5}, {1, 4, 6}, {2, 5, 7}, {3, 6, 4}};
}  // namespace hex_local

struct HexTopology {
  int num_vertices = 0;  // = points.size(); unused vertices keep their ids

  // Quads, oriented counter-clockwise seen from outside quad_hexes[q][0] (their first hexahedron).
  std::vector<std::array<int, 4>> quad_vertices;
  std::vector<std::array<int, 2>> quad_hexes;  // [1] = -1 on the boundary
  std::vector<std::array<int, 6>> hex_quads;   // in hex_local::kFaces order

  // Edges with their two vertices (smaller id first) and hexahedral valence val_h(e).
  std::vector<std::array<int, 2>> edge_vertices;
  std::vector<std::array<int, 12>> hex_edges;  // in hex_local::kEdges order
  std::vector<int> edge_valence;

  std::vector<char> edge_boundary, vertex_boundary, vertex_used;
  std::vector<int> boundary_quads;
  std::vector<int> unused_vertices;  // reported, not an error

  // Vertex -> incident hexahedra (CSR): hexes vertex_hexes[vertex_hex_offsets[v] ..
  // vertex_hex_offsets[v+1]).
  std::vector<int> vertex_hex_offsets, vertex_hexes;
  // Vertex -> incident edges (CSR), likewise.
  std::vector<int> vertex_edge_offsets, vertex_edges;

  int num_quads() const { return static_cast<int>(quad_vertices.size()); }
  int num_edges() const { return static_cast<int>(edge_vertices.size()); }
  int num_used_vertices() const { return num_vertices - static_cast<int>(unused_vertices.size()); }
  int hex_valence(int v) const { return vertex_hex_offsets[v + 1] - vertex_hex_offsets[v]; }
};

// Sum over the 8 corners of det(n1 - c, n2 - c, n3 - c) for the corner frames of
// hex_local::kCornerNeighbors: positive for a positively oriented (VTK order) hexahedron.
double corner_volume(const HexMesh& mesh, int h);

// Builds the connectivity. Throws hexable::Error naming the element for an empty mesh, a vertex
// id out of range (`h3: vertex id 12 is out of range 0..9`), a hexahedron with a repeated vertex,
// a quad in more than two hexahedra, and a quad used twice with the same orientation (the
// hexahedra are then not consistently oriented).
HexTopology build_topology(const HexMesh& mesh);

// build_topology() plus cross-checks of every derived incidence against the hexahedra; for tests
// after each mesh operation. Throws hexable::Error describing the first inconsistency.
HexTopology validate(const HexMesh& mesh);

}  // namespace hexable
