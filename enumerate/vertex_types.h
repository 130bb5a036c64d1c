// The tables of hex-mesh vertex types (thesis 2.1.3) from the exhaustive enumeration: sorted,
// with ids, mirror partners, signatures and eq. 2.3 terms; the content of data/vertex_types/.
#pragma once
#include <vector>

#include "core/topology/vertex_type_list.h"

namespace hexable::enumerate {

// Run-time bounds: above these the enumeration takes too long to be useful interactively
// (docs/vertex_types.md has the timings). kMaxHexahedra bounds the boundary (disc) types and,
// when some interior valence is 6 or more, the interior (sphere) types as well.
inline constexpr int kMaxHexahedra = 12;
inline constexpr int kMaxValenceOption = 12;

struct EnumerationBounds {
  std::vector<int> interior_valences{3, 4, 5};    // D
  std::vector<int> boundary_valences{1, 2, 3, 4};  // B
  int max_hexahedra = 8;                           // H: "fewer than 9 hexahedra"
};

// hexable::Error with a reason for empty, unsorted-duplicate, zero or out-of-range bounds.
// Returns the bounds with the valence lists sorted and deduplicated.
EnumerationBounds checked_bounds(const EnumerationBounds& bounds);

// Sphere links with degrees in D. If max D <= 5, Euler's formula (eq. 2.2) bounds them by
// itself (at most 12 vertices, 20 triangles) and H is not used; otherwise H bounds them.
VertexTypeList interior_types(const EnumerationBounds& bounds);
// Disc links with boundary counts in B, interior degrees in D, at most H triangles.
VertexTypeList boundary_types(const EnumerationBounds& bounds);

// Classes when mirror images are identified: achiral types plus one per chiral pair.
int mirror_identified_count(const VertexTypeList& list);

}  // namespace hexable::enumerate
