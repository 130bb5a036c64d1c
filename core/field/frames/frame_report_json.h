// The frames' report as JSON, one form for every command that writes frames (`hexable frames`,
// `repair --json` `frames_after`, `merge --json` `frames`; docs/formats.md, "Frames report"):
// `interior_faces`, `disagreeing_faces` (must be 0) with `first_disagreeing` (up to 8 face
// names), `forced_disagreements` with `first_forced` (faces no frames meeting the alignments can
// realize, forced_disagreements.h: `forced`, from the constraints the frames were solved with)
// and `unexplained_disagreements` (disagreeing and not forced: the solver's), 
// `full_twist_regular_edges` (must be 0) with `first_full_twist`, and the solver's
// `energy` (5.14), `relaxed_energy`, `max_alignment_deg`, `lbfgs_iterations`, `penalty_rounds`.
#pragma once
#include <nlohmann/json.hpp>

#include "core/field/frames/fixed_matching_frames.h"
#include "core/field/frames/frame_report.h"

namespace hexable {

nlohmann::ordered_json frame_report_json(const FrameAgreement& a, const FixedFrameStats& s,
                                         const std::vector<int>& forced);

}  // namespace hexable
