// The one-ring seamless-map test of local meshability at a vertex (thesis 7.6.1, "Vertex
// Meshability": the seamless map construction of 7.5.1 restricted to the one-ring of a vertex).
// On the star of v (star_system.h) the Jacobians start locally injective (at J_i = F_i^-1, or
// the other starts of OneRingStart) and minimise
//   E = sum_i w_i S_D(J_i) + mu |C x|^2 + w_S E_S
// (eq. 7.1, volume weights w_i; C the rows of eq. 7.2 and the alignment rows, the alignment rows
// feasible at the start kept exactly (alignment_space.h); E_S the smoothness term of 7.5.1) by
// projected Newton (jacobian_energy.h) with a sparse LDL^T (Eigen's SimplicialLDLT), each step
// truncated so that no tetrahedron passes through det J = 0, for mu = 1e3, 1e4, ... and w_S =
// 1, 0.1, 0.01, ... until the residual max |C x| is below `tolerance` (a start whose residual
// stalls stops early: OneRingOptions::stall_margin). The map is then projected
// onto C x = 0 (a least-squares correction x - C^T y, (C C^T + eps I) y = C x, three times),
// which leaves a residual at round-off, and v passes when that exactly conforming map has det J_i > 0 on every tetrahedron,
// every aligned face keeps its tetrahedron on the inner side of its plane (star_system.h,
// StarSide), and the image angle about every edge {v, a} is the field's valence * pi/2 (so the
// index of every singular edge through v, and the sector count of every boundary edge, are
// reproduced).
//
// An exact shortcut (no floating point): an interior vertex off every feature whose star has
// trivial monodromy -- charts g_i found by walking the star's interior faces from its first
// tetrahedron with g_j = R_ij g_i agree on every face -- and whose edges all have field valence
// 4 passes with the single linear map J_i = g_i F_0^T: conforming (J_j = g_j J_0 = R_ij J_i),
// det J_i = 1, and the star, one ball mapped linearly, gives every edge the angle 2 pi.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/param/star_system.h"

namespace hexable {

// Starts of the optimisation, tried in order until one gives a map that passes (every one that
// passes is a certificate, so the verdict is "meshable" as soon as one does): J_i = F_i^T (the
// frames), `conforming` the frames projected onto C x = 0 (the seamless map of [NRP11] in the
// gauge of the frames; a start only when it inverts no tetrahedron), `charts` the frames
// re-derived from one tetrahedron along the matchings (star_start.h).
enum class OneRingStart : std::uint8_t { frames, conforming, charts };
const char* one_ring_start_name(OneRingStart s);

struct OneRingOptions {
  // The first stage already holds the star near conforming maps (mu = 1e3): with a loose penalty
  // the symmetric Dirichlet energy, cheaper to open a fan than to close it by the same factor,
  // can turn a valence-3 fan toward 5 quarter turns, whose conforming limit is degenerate.
  double penalty_start = 1e3, penalty_factor = 10, penalty_max = 1e11;
  double smoothness_start = 1, smoothness_factor = 0.1;  // w_S of 7.5.1, decreased per stage
  int newton_per_stage = 30;
  double tolerance = 1e-7;    // max |C x| before the projection
  double min_det = 1e-8;      // det J_i after the projection (J of unit scale)
  double angle_tolerance = 1e-3;  // radians; image angles are multiples of pi/2 up to round-off
  bool exact_shortcut = true;
  // A start stops once, at the best rate of residual decrease of its last two stages, it would
  // still miss the tolerance by this factor at penalty_max (one_ring.cpp, `stalled`); 0: never.
  double stall_margin = 100;
  std::vector<OneRingStart> starts = {OneRingStart::frames, OneRingStart::conforming, OneRingStart::charts};
};

// degenerate_tet: a tetrahedron of the star has zero or negative volume (a file's sliver), on
// which the Jacobian of eq. 7.1 is not defined.
enum class OneRingFailure : std::uint8_t { none, compound_edge, integrability, alignment, inverted, wrong_side, edge_angle, degenerate_tet };
const char* one_ring_failure_name(OneRingFailure f);

struct OneRingResult {
  int vertex = -1;
  bool boundary = false;
  bool passed = false;
  bool exact = false;             // passed by the exact shortcut
  OneRingFailure failure = OneRingFailure::none;
  double residual = 0;            // max |C x| when the continuation stopped
  bool stalled = false;           // the first start tried stopped early: its residual stalled
  double projected_residual = 0;  // after the projection
  double min_det = 0;             // min det J_i after the projection
  int newton_steps = 0;           // over all starts tried
  OneRingStart start = OneRingStart::frames;  // the start that passed, or the first one tried
  // After a pass at a boundary vertex: the turn of the boundary about v in the map, in quarter
  // turns (the sum of the image angles at v of its boundary faces; an integer up to round-off,
  // since the faces lie in coordinate planes): the boundary's full turn of the hex vertex the map
  // induces, which the frames' reading of it (node_type.h) need not be. -1 otherwise.
  double boundary_turn = -1;
  std::string reason;             // for a failure: the constraint not met, naming the element
};

OneRingResult one_ring_test(const TetMesh& m, const OctField& f, const std::vector<EdgeType>& types, int v,
                            const OneRingOptions& o = {});

// The test at every vertex listed, in parallel (OpenMP) over vertices; each result depends on
// its vertex alone, so the results are the same for any thread count.
std::vector<OneRingResult> one_ring_tests(const TetMesh& m, const OctField& f, const std::vector<EdgeType>& types,
                                          const std::vector<int>& vertices, const OneRingOptions& o = {});

}  // namespace hexable
