// Frames for the matchings of any field (a repaired field, a field file, a hex-induced field in
// any charts): the constraints of frame_constraints.h read off the field, then
// frames_for_fixed_matchings (fixed_matching_frames.h). What is read from where:
//  - alignment (thesis 5.1.4; 7.3.2 C_f, C_e): every boundary or tagged feature face aligns the
//    frame axis of its tetrahedron nearest to its normal (from the current frames: the
//    matchings do not say which axis a normal takes); a second constrained face whose normal is
//    not orthogonal to the first is not aligned (counted; chart merging splits such tetrahedra
//    first, the repair does not). A boundary singular edge, or a tagged feature curve edge, in
//    a constrained face of a tetrahedron aligns the frame axis along it (its transported axis
//    for a singular edge, else the axis nearest to it among those orthogonal to the normal's).
//    Interior arcs are not aligned: a repaired field's need not be flow aligned (7.2.2, D2).
//  - lifted holonomies (the double cover): winding_targets.h.
#pragma once
#include "core/field/frames/fixed_matching_frames.h"
#include "core/field/oct_field.h"

namespace hexable {

struct FieldFrameInputs {
  FrameConstraints constraints;
  int aligned_normal_tets = 0, aligned_edge_tets = 0;
  int unaligned_faces = 0;  // constrained faces left out (second, non-orthogonal normal; zero area)
  int free_edges = 0, flipped_edges = 0;  // winding_targets.h
  std::vector<int> unpaired_vertices;     // ... where no frames wind the targets
};

FieldFrameInputs field_frame_constraints(const TetMesh& m, const OctField& f);

// Replaces f.frames by the frames for f.matching; the matchings are not changed.
FixedFrameStats recompute_frames(const TetMesh& m, OctField& f, const FixedFrameOptions& o = {},
                                 FieldFrameInputs* inputs = nullptr);

}  // namespace hexable
