// Frames that agree with given matchings, for any field: the fixed-matching frames of
// thesis 5.1.4 (eigen_frames, frames.h) that chart merging computes, applied to a field whose
// matchings were edited (a repair) and whose frames therefore no longer derive them.
// eigen_frames wants the coordinate choice of 5.1.2 (a singular edge along +u in its
// tetrahedra, the boundary normal along +v); an arbitrary field is brought there by a chart
// change g_t per tetrahedron (change_gauge, oct_field.h), which leaves the field and its
// topology unchanged:
//  - a tetrahedron with a boundary face maps the normal's frame axis (closest to the outward
//    normal, from the current frames) to +v, and is aligned to that normal;
//  - a tetrahedron at a singular edge (interior or boundary, admissible) maps the edge's axis
//    (EdgeType::axis transported along the fan) to +u, the first fan tetrahedron of an interior
//    edge first, since the signed lifts read the index there; it is aligned to the edge only
//    when the edge lies in its boundary face (a boundary singular edge): interior arcs of a
//    repaired field need not be flow aligned (7.2.2, D2), and 5.1's split conditions, which an
//    arbitrary mesh does not meet, are not enforced;
//  - the index seen by the signed lifts is the edge's, negated where the first tetrahedron's
//    chart has the edge along -u.
// The frames are then mapped back (F_t = F'_t g_t), so the matchings are returned unchanged.
// Where the smoothest frames still round to other matchings (faces across which the field turns
// by 45 degrees or more, indices the lifts cannot wind), those faces are counted.
#pragma once
#include "core/field/oct_field.h"

namespace hexable {

struct MatchedFrames {
  int interior_faces = 0;
  int disagreeing_before = 0;  // faces whose matching closest() of the old frames missed
  int disagreeing_after = 0;   // ... of the new frames
  int aligned_edge_tets = 0;   // tetrahedra aligned to a singular edge
  int aligned_normal_tets = 0; // tetrahedra aligned to a boundary normal
  double energy = 0;           // (5.14) of the new frames
};

int interior_face_count(const TetMesh& m);

// Replaces f.frames by the fixed-matching frames of f.matching; the matchings are not changed.
MatchedFrames frames_for_matchings(const TetMesh& m, OctField& f);

}  // namespace hexable
