// The tet mesh improvement of thesis 7.4.2 ("Mesh Improving") on the region around the
// singularity graph: edge splitting, edge swapping and vertex smoothing, each keeping the
// field's matchings (so its singularity graph), the feature tags and the boundary exactly.
//  - Splits: the target length tl_v of a vertex is the mean length of its edges
//    (target_edge_length.h); an interior edge
//    of the region with l > 5/3 (tl_i + tl_j)/2 is split at its midpoint, longest first (boundary
//    edges are not: a new boundary vertex is read by the check against the boundary, which can
//    change its counts and arcs under a field not aligned there; the thesis
//    writes 5/3 (tl_i + tl_j); we read the factor as applied to the mean, since the sum would
//    split nothing), at most max_splits per call (the rounds of the repair call this often).
//    edge_collapse.h carries the field: both halves keep the frame, new inner faces get the
//    identity, the split halves of an edge keep its type, curve and surface tags follow.
//  - Swaps: 3-2 flips of regular interior untagged edges (edge_flip.h), accepted when the worst
//    shape distortion (tet_quality.h) of the two new tetrahedra is below that of the three old,
//    on disjoint fans, best improvement first. The thesis also does 4-4 and 5-6 swaps and edge
//    collapses: not built (docs/repair.md).
//  - Smoothing: mesh_smoothing.h.
#pragma once
#include <vector>

#include "core/repair/geometric/mesh_smoothing.h"

namespace hexable {

struct ImprovementOptions {
  int smoothing_sweeps = 0;
  bool splits = true, flips = true;
  int max_splits = 200;
  bool guard = true;  // of the smoothing moves (graph_guard.h)
};

struct ImprovementReport {
  int splits = 0, flips = 0, flip_candidates = 0;
  SmoothingReport smoothing;
};

// `region` is per vertex of m; vertices made by splits join it.
ImprovementReport improve_tet_mesh(TetMesh& m, OctField& f, const SignatureTable& table, std::vector<char> region,
                                   const ImprovementOptions& o);

// The passes alone (for tests): the number of edits done.
int split_long_edges(TetMesh& m, OctField& f, std::vector<char>& region, int max_splits);
int flip_edges_3_2_improving(TetMesh& m, OctField& f, const std::vector<char>& region, int* candidates = nullptr);

}  // namespace hexable
