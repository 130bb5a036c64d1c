// Step (0) of the repair driver, arc tightening: small disk twists (disk_twist.h; disks of one
// triangle, or of two triangles across a regular edge -- the smallest zippings of 7.3.1) chosen
// to lower a potential of the singularity graph. A twist changes the holonomies of the disk's
// boundary edges, each by the same element carried to it: an arc crossing the disk is moved over
// it (edges traded for fewer), arcs of opposite monodromy on it cancel, a compound edge sheds an
// admissible part, and the classes of the disk's vertices change.
//
// Not one of the thesis's operations: it stands in for the geometric clean-up of 7.4.2, which
// shrinks the noisy, zig-zagging singularity graphs of raw fields (Fig. 7.14) before and between
// the topological steps. A uniform random field (the stress test of Fig. 7.19) has singular
// edges almost everywhere; steps (1)-(5) alone then leave nodes whose every disk holds another
// singular edge (docs/repair.md, "Results").
//
// Potential: per edge, regular 0, admissible of index +-1/4 1, other admissible 2, compound or
// with a defect (meshability.h) 3; per vertex that is a node of a class other than `valid`
// (classify_vertex, singularity_graph.h), `vertex_weight`; per vertex with a feature-feature polar
// sector (feature_polar.h), `polar_sector_weight`, high enough that no twist closes a sector to
// save arcs (step (2) opens them by adding arcs). Zero vertex costs and no edge of cost
// 3 is exactly "no non-meshable edge or vertex" for check_meshability().
// Search: greedy sweeps over one-triangle disks (all 23 twists each, the best kept when it lowers
// the potential), then annealing rounds of random one-triangle twists kept by the Metropolis
// rule, near the defects only, each round followed by greedy sweeps over one- and two-triangle
// disks. Feature faces, boundary faces and triangles with an edge on a feature curve are never
// twisted. Deterministic for a seed: disks in id order, twists in group id order, one thread.
#pragma once
#include <functional>
#include <string>

#include "core/field/oct_field.h"
#include "core/field/singularity_graph.h"

namespace hexable {

struct TighteningOptions {
  int max_sweeps = 50;              // per greedy descent
  int vertex_weight = 2;            // cost of a non-valid node
  int polar_sector_weight = 20;     // cost of a vertex with a feature-feature polar sector: never
                                    // traded for other costs (they are opened by step (2) only)
  bool two_triangle_disks = true;   // in the descents after annealing
  int anneal_sweeps = 1000;         // first round (0: greedy only); later rounds double
  int anneal_rounds = 6;            // at most, while many defects are left
  int anneal_patience = 2;          // rounds in a row that remove less than a fifth of the defects left
  // With at most `anneal_few_defects` left after those rounds, up to `anneal_extra_rounds` more,
  // each of which must remove a fifth of them: few defects make few faces hot, so even the
  // longer rounds cost little.
  int anneal_few_defects = 16;
  int anneal_extra_rounds = 4;
  double anneal_start = 0.6, anneal_end = 0.05;  // temperatures, in potential units
  std::uint64_t seed = 1;
  // > 0: the frames follow the twists (Algorithm 5 sweeps on the stars of each kept twist's
  // triangle, after each greedy twist and each annealing sweep), so that the readings of the
  // potential are of frames near the matchings; 0: frames fixed, as the thesis's steps keep them.
  int follow_sweeps = 0;
  std::function<void(const std::string&)> progress;  // one line per annealing round, may be empty
};

struct TighteningReport {
  int twists = 0, sweeps = 0, anneals = 0;  // twists kept, greedy sweeps, annealing rounds
  long potential_before = 0, potential_after = 0;
  long proposals = 0;  // random twists tried by the annealing
};

// The potential above (for reports and tests).
long tightening_potential(const TetMesh& m, const OctField& f, const SignatureTable& table,
                          const TighteningOptions& o = {});

TighteningReport tighten_arcs(const TetMesh& m, OctField& f, const SignatureTable& table,
                              const TighteningOptions& o = {});

}  // namespace hexable
