// Frames for the matchings chart merging determined (thesis 5.1.4), by the one implementation
// of core/field/frames/fixed_matching_frames.h. What chart merging adds is the constraints, in
// the coordinates of 5.1.2 (merge_problem.h):
//  - alignment: +v along the tetrahedron's boundary normal, +u along its singular edge (the
//    splits of 5.1 leave at most one of each);
//  - lifted holonomies: every interior edge of index S winds (cos pi S, sin pi S u) in the chart
//    of its first fan tetrahedron (the prescribed index, so a regular edge never gets a full
//    turn). For |S| <= 1/4 this is the thesis's rule "positive first component"; for S = -1/2
//    and -3/4 (valence 6, 7) it picks the winding the thesis rule would miss. A lift knows the
//    rotation only mod 720 degrees (S mod 2), so index -1 (valence 8) lifts like +1 and the
//    frames need not wind the long way; verify_graph reports such edges (docs/formats.md).
//  - smooth_frames: Algorithm 5 alone (FrameMethod::averaging), from frames transported along a
//    spanning forest; without lifts each neighbour's sign is the nearest one (the thesis's
//    averaging, 7.3.2), which finds the winding of valences 3-5 but not reliably of 6 and 7.
#pragma once
#include <vector>

#include "core/field/frames/fixed_matching_frames.h"
#include "core/merge/problem/merge_problem.h"

namespace hexable {

using FrameOptions = FixedFrameOptions;
using FrameStats = FixedFrameStats;

// The alignment and lifted holonomies of p (above).
FrameConstraints merge_frame_constraints(const MergeProblem& p);

// Quaternion lifts of the matchings per half-face, signed by zippering (signed_lifts.h).
std::vector<Quat> signed_lifts(const MergeProblem& p, const std::vector<Oct>& matching);

// lifts: signed_lifts(p, matching), or empty for the nearest sign per neighbour.
std::vector<Quat> smooth_frames(const MergeProblem& p, const std::vector<Oct>& matching, int iterations,
                                const std::vector<Quat>& lifts = {});
std::vector<Quat> eigen_frames(const MergeProblem& p, const std::vector<Oct>& matching,
                               const FrameOptions& options = {}, FrameStats* stats = nullptr);

// (5.14) of unit frames with each face's nearest sign (no lifts).
double dirichlet_energy(const MergeProblem& p, const std::vector<Oct>& matching, const std::vector<Quat>& frames);
double max_alignment_error_deg(const MergeProblem& p, const std::vector<Quat>& frames);

}  // namespace hexable
