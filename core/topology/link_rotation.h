// The rotation system of a vertex link (thesis 2.1.3): around every link vertex, the order of
// its neighbours given by the link's orientation. It exists for oriented spheres (interior hex
// vertex) and discs (boundary hex vertex), as link_shape decides (link_shape.h); everything else
// is rejected. Fixed-capacity arrays: classifying a hex mesh builds one per vertex, so no heap
// allocation here.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/topology/link_shape.h"
#include "core/topology/vertex_link.h"

namespace hexable {

// Links with more vertices are rejected: every vertex type of interest has far fewer (a sphere
// with degrees <= 5 has at most 12 vertices, a disc with H triangles at most H + 2).
inline constexpr int kMaxLinkVertices = 32;

struct LinkRotation {
  LinkShape shape = LinkShape::sphere;  // sphere or disc
  int num_vertices = 0;
  int num_triangles = 0;
  int boundary_length = 0;  // number of boundary edges (0 for a sphere)
  // succ[x * kMaxLinkVertices + a] = b when (x, a, b) is a triangle read from x: turning around
  // x in the orientation's sense, neighbour b follows a. pred is the inverse. -1 where none.
  std::array<std::int8_t, kMaxLinkVertices * kMaxLinkVertices> succ, pred;
  std::array<std::int8_t, kMaxLinkVertices> valence;  // triangles at x (the hex valence)
  // For a boundary vertex x, x -> first[x] is its outgoing boundary edge and last[x] -> x its
  // incoming one; both -1 for an interior vertex.
  std::array<std::int8_t, kMaxLinkVertices> first, last;

  int next(int x, int a) const { return succ[x * kMaxLinkVertices + a]; }
  int prev(int x, int a) const { return pred[x * kMaxLinkVertices + a]; }
  bool on_boundary(int x) const { return first[x] >= 0; }
  // The boundary cycle in the orientation's order, from the lowest boundary vertex; empty for
  // a sphere.
  std::vector<int> boundary_cycle() const;
};

// Fills `rot` and returns true iff link_shape(link) is a sphere or a disc and the link has at
// most kMaxLinkVertices vertices. Never throws; any input is accepted.
bool build_link_rotation(const VertexLink& link, LinkRotation& rot);

}  // namespace hexable
