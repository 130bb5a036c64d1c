// The feature-aligned smooth octahedral field of a tet mesh ([RSL16]; the input the thesis
// repairs, 7.4 and 7.6.1): split the tetrahedra with two or more feature faces (thesis 5.1,
// "Splitting the input mesh": split the edge joining the vertices the two faces do not share,
// so each piece keeps one), constrain the vertices (feature_constraints.h), solve for smooth
// vertex frames (smooth_solver.h), then per tetrahedron average the four vertex coefficients
// and project (seeded by the four vertex frames); a tetrahedron with a feature face takes the
// exact nearest frame with an axis along that face's normal, and if the face has a crease edge,
// the frame with axes along the normal and that edge. Matchings by field_from_frames.
#pragma once
#include <vector>

#include "core/field/edge_type.h"
#include "core/field/oct_field.h"
#include "core/field/sh/feature_constraints.h"
#include "core/field/sh/smooth_solver.h"

namespace hexable::sh {

struct AlignedOptions {
  ConstraintOptions constraints;
  SmoothOptions smooth;
  int max_split_rounds = 8;
};

struct AlignmentStats {
  double max_deg = 0, mean_deg = 0;
  int count = 0;
};

struct AlignedField {
  TetMesh mesh;  // the input after the splits, tags carried
  OctField field;
  FeatureConstraints constraints;
  SmoothStats smooth;
  int splits = 0;
  int unresolved_tets = 0;  // still with two feature faces after the splits
  double seconds_split = 0, seconds_constraints = 0, seconds_cells = 0;
};

AlignedField aligned_field(const TetMesh& input, const AlignedOptions& o = {});

// The per-tetrahedron step of aligned_field(): from vertex frames (smooth_vertex_frames) to one
// frame per tetrahedron, exact on feature faces and creases as described above.
std::vector<Quat> tet_frames(const TetMesh& m, const FeatureConstraints& c, const std::vector<Quat>& vertex_frames);

// Splits until no tetrahedron has two feature faces, at most max_rounds rounds; returns the
// number of edge splits and sets `unresolved` to the tetrahedra left with two or more after the
// last round (none on every mesh tried, a lone tetrahedron included). Those are snapped to their
// first feature face only.
int split_feature_tets(TetMesh& m, int max_rounds = 8, int* unresolved = nullptr);

// The edges where the field is singular against the geometry: compound edges, interior edges of
// non-zero index, and boundary edges whose valence is not the number of quarter turns nearest to
// their dihedral angle (at least 1). A 90-degree convex crease has valence 1 (index 1/4) in
// every hex mesh, so it is not a singularity of an aligned field; docs/sh_frames.md.
std::vector<int> singular_edges(const TetMesh& m, const std::vector<EdgeType>& types);

// Angle in degrees between each feature triangle's normal and the nearest axis of the frame of
// each tetrahedron it bounds.
AlignmentStats face_alignment(const TetMesh& m, const std::vector<Quat>& frames, const FeatureConstraints& c);
// The same for tagged curve segments that are creases, against the frames of the tetrahedra
// that have a feature face containing the segment.
AlignmentStats curve_alignment(const TetMesh& m, const std::vector<Quat>& frames, const FeatureConstraints& c);

}  // namespace hexable::sh
