// The correction of correction_driver.h ending with frames that realize its matchings (thesis
// 5.1.4), so that its verdict is the check of the field as written. The driver edits matchings,
// not frames: after it the frames disagree with the matchings on the faces it edited (on most
// faces of a repaired random field), and the check's angle readings there are no reading of the
// field -- the sign of the index of an interior arc that is not flow aligned (7.2.2, D2: the
// monodromy gives the axis and the index only up to sign, the frames' alignment with the edge
// decides it) and the valence by angle defect (4.2). Rounds: recompute the frames for the
// matchings (core/field/frames/field_frames.h) and check; when that is not locally meshable, run
// the driver again from those frames (its readings are now those of frames realizing every
// matching but the ones it edits), at most `frame_rounds` recomputations. The field kept is that
// of the round whose recomputed frames the check finds best (fewest non-meshable edges plus
// vertices, the earliest on a tie), with those frames; `after` is their check.
#pragma once
#include <vector>

#include "core/field/frames/field_frames.h"
#include "core/repair/correction_driver.h"

namespace hexable {

struct ReframedRepair {
  CorrectionReport report;               // all driver runs; report.after is the check of the frames kept
  Meshability written;                   // the check of the field kept, with its recomputed frames
  MeshabilityCounts after_repair_frames; // the kept round's field with the driver's own frames
  int disagreeing_repair_frames = 0;     // interior faces those frames disagree on
  FixedFrameStats stats;                 // of the recomputed frames kept
  FieldFrameInputs inputs;
  std::vector<MeshabilityCounts> rounds; // the check of each round's recomputed frames
  int kept_round = 0;                    // index into `rounds`
};

// As correct_field (the mesh edited, unused vertices dropped: compact_unused_vertices), then the
// rounds above; frame_rounds >= 1.
ReframedRepair correct_field_reframed(TetMesh& m, OctField& f, const SignatureTable& table,
                                      const CorrectionOptions& options, int frame_rounds);

}  // namespace hexable
