// Sectors of an edge between feature faces (thesis 7.3.2 "polar sector wedge", 7.3.3): the
// feature half-faces of its fan (surface tags, both sides of interior feature surfaces) and, on
// the boundary, the two boundary faces cut the fan into sectors. In each sector the outward
// normal axis of the entering face is transported through the sector and compared with the
// normal axis of the leaving face: their quarter-turn difference about the edge axis gives the
// sector valence mod 4, the parametric angle (dihedral angles minus frame twists, as for the
// edge types of core/field/edge_type.h) the valence. A meshable sector has valence >= 1 and a
// normal axis orthogonal to the edge; valence 0 is a polar sector wedge.
#pragma once
#include <vector>

#include "core/field/oct_field.h"

namespace hexable {

struct EdgeSector {
  int first = 0, count = 0;  // fan positions first .. first + count - 1 (mod the fan size)
  int valence = 0;           // parametric valence of the sector (quarter turns)
  bool aligned = true;       // false: a transported normal axis lies along the edge
};

// Empty for an interior edge without feature faces in its fan.
std::vector<EdgeSector> edge_sectors(const TetMesh& m, const OctField& f, int e);

}  // namespace hexable
