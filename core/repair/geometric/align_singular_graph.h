// AlignSingularGraphToFrameField of thesis 7.4.3 (Algorithms 6 and 7): the singular vertex
// relocation of 7.4.2 (singularity_relocation.h), then the tet mesh improvement of the 2-ring of
// the singularity graph (mesh_improvement.h: edge splits, 3-2 swaps, smoothing), which gives the
// next relocation room. Matchings are kept (the splits and swaps carry them, the moves leave
// them). The thesis also re-smooths the frames of the 2-ring after the relocation; that is not
// done here (the frames are recomputed for the final matchings when the repair writes them, 5.1.4).
#pragma once
#include "core/repair/check/meshability.h"
#include "core/repair/geometric/mesh_improvement.h"
#include "core/repair/geometric/singularity_relocation.h"
#include "core/repair/geometric/tet_quality.h"

namespace hexable {

struct AlignOptions {
  int relocation_sweeps = 0;   // per call; 0: no relocation
  int improvement_sweeps = 0;  // per call: vertex smoothing sweeps of the mesh improvement
  bool mesh_edits = false;     // the mesh improvement's edge splits and 3-2 swaps
  int max_splits = 200;        // per call
  int rings = 2;               // the region improved: the `rings`-ring of the singular vertices (< 0: all)
  RelocationWeights weights;
  bool guard = true;           // refuse moves that change the check's reading (graph_guard.h)
  bool enabled() const { return relocation_sweeps > 0 || improvement_sweeps > 0 || mesh_edits; }
};

// The geometric step as `--method thesis` runs it (docs/repair.md, "Methods"): relocation,
// mesh edits and smoothing in every call, moves accepted as the thesis does (no guard).
AlignOptions thesis_align_options();

// What the calls of a run did, added up; energies and qualities of the first call's start and
// the last call's end.
struct AlignReport {
  int calls = 0;
  int relocation_sweeps = 0, relocation_moves = 0, improvement_sweeps = 0, improvement_moves = 0;
  int splits = 0, flips = 0, repulsion_vertices = 0;
  int singular_vertices = 0, movable_singular = 0;  // of the last call
  std::array<double, 5> energy_before{}, energy_after{};  // E_a, E_s, E_c, E_d, E_r (each call's own terms)
  double distortion_before = 0, distortion_after = 0;     // the improved region's shape distortion
  TetQuality quality_before, quality_after;
  void add(const AlignReport& r);
};

// One call on m with the field f as the check reads it now (now = check_meshability(m, f, ...));
// the splits and swaps edit both (now is then stale: read it again).
AlignReport align_singular_graph(TetMesh& m, OctField& f, const SignatureTable& table, const Meshability& now,
                                 const AlignOptions& o);

}  // namespace hexable
