// AlignSingularGraphToFrameField of thesis 7.4.3 (Algorithms 6 and 7): the singular vertex
// relocation of 7.4.2 (singularity_relocation.h), then the tet mesh improvement of the 2-ring of
// the singularity graph (mesh_smoothing.h), which gives the next relocation room. Positions only:
// the field (matchings, frames) and the connectivity are kept. The thesis also re-smooths the
// frames of the 2-ring after the relocation; that is not done here (the frames are recomputed
// for the final matchings when the repair writes them, 5.1.4).
#pragma once
#include "core/repair/check/meshability.h"
#include "core/repair/geometric/mesh_smoothing.h"
#include "core/repair/geometric/singularity_relocation.h"
#include "core/repair/geometric/tet_quality.h"

namespace hexable {

struct AlignOptions {
  int relocation_sweeps = 0;   // per call; 0: no relocation
  int improvement_sweeps = 0;  // per call; 0: no mesh improvement
  int rings = 2;               // the region improved: the `rings`-ring of the singular vertices (< 0: all)
  RelocationWeights weights;
  bool enabled() const { return relocation_sweeps > 0 || improvement_sweeps > 0; }
};

// What the calls of a run did, added up; energies and qualities of the first call's start and
// the last call's end.
struct AlignReport {
  int calls = 0;
  int relocation_sweeps = 0, relocation_moves = 0, improvement_sweeps = 0, improvement_moves = 0;
  int singular_vertices = 0, movable_singular = 0;  // of the last call
  std::array<double, 4> energy_before{}, energy_after{};  // E_a, E_s, E_c, E_d (each call's own terms)
  double distortion_before = 0, distortion_after = 0;     // the improved region's shape distortion
  TetQuality quality_before, quality_after;
  void add(const AlignReport& r);
};

// One call on m with the field f as the check reads it now (now = check_meshability(m, f, ...)).
AlignReport align_singular_graph(TetMesh& m, const OctField& f, const SignatureTable& table, const Meshability& now,
                                 const AlignOptions& o);

}  // namespace hexable
