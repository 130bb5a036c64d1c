// The lifted holonomy frames for fixed matchings wind around each interior edge (the double
// cover, thesis 5.1.4; frame_constraints.h), read off a field's matchings and, where they realize
// them, its frames:
//  - identity holonomy: +1, never a full turn (valence 4, whatever the frames wind);
//  - every face of the fan agrees with its matching (derived_matching of the frames): the frames'
//    own winding, the product of the lifts each signed nearest to the frames (a valence 7 the
//    frames wind stays 7);
//  - else (a "free" edge: the frames say nothing reliable) the shortest winding: the lift with
//    positive first component (index +-1/4; compound edges as in 5.1.4), a half turn index -1/2
//    about the axis edge_type orients along the edge (valence 6, not 2).
// Frames exist for these targets only if, at every interior vertex, an even number of its edges
// wind against the field's own signs (summing the fan equations of the edges at a vertex counts
// each face there twice). Where a vertex is odd, free edges are flipped along shortest paths of
// free edges to another odd vertex or to the boundary (a T-join); odd vertices left unpaired are
// returned: no frames with these matchings wind the targets there (a node the double cover
// cannot lift, or a twist the field forces).
#pragma once
#include <optional>
#include <vector>

#include "core/field/edge_type.h"
#include "core/util/rotation.h"

namespace hexable {

struct WindingTargets {
  std::vector<std::optional<Quat>> holonomy;  // per edge; nullopt on boundary edges
  int free_edges = 0, flipped_edges = 0;
  std::vector<int> unpaired_vertices;  // odd interior vertices no free path pairs, ascending
};

WindingTargets winding_targets(const TetMesh& m, const OctField& f, const std::vector<EdgeType>& types);

}  // namespace hexable
