// Whether frames realize their matchings (thesis 4.2, 5.1.4), read from the frames and the
// matchings alone, sharing no code with the solver of fixed_matching_frames.h:
//  - a disagreeing face: an interior face whose matching is not closest(F_j^T F_i)
//    (derived_matching, oct_field.h);
//  - a full-twisted regular edge: an interior edge whose matchings' holonomy is the identity but
//    around which the frames turn by an odd number of full turns. Each face's step is lifted to
//    the quaternion nearest the frames, the sign making q_i Q_ij^* closest to q_j; around the fan
//    the product of those lifts is +1 or -1 (the double cover), -1 is the full turn. The reading
//    is sound where the frames agree with the matchings (each step then turns by less than 63
//    degrees, so its sign is not a tie).
#pragma once
#include <vector>

#include "core/field/oct_field.h"

namespace hexable {

struct FrameAgreement {
  int interior_faces = 0;
  std::vector<int> disagreeing_faces;  // lower half-face of each, ascending
  std::vector<int> full_twist_edges;   // regular interior edges with a full turn, ascending
};

FrameAgreement frame_agreement(const TetMesh& m, const OctField& f);

}  // namespace hexable
