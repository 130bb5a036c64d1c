// Arc tightening: small disk twists (disk_twist.h; disks of one triangle, or of two triangles
// across a regular edge -- the smallest zippings of 7.3.1) chosen greedily to lower a potential
// of the singularity graph. A twist changes the holonomies of the disk's boundary edges, each by
// the same element carried to it: an arc crossing the disk is moved over it (edges traded for
// fewer), arcs of opposite monodromy on it cancel, a compound edge sheds an admissible part, and
// the signatures at the disk's vertices change.
//
// Not one of the thesis's operations: it stands in for the geometric clean-up of 7.4.2, which
// shrinks the noisy, zig-zagging singularity graphs of raw fields (Fig. 7.14) before and between
// the topological steps. A uniform random field (the stress test of Fig. 7.19) has singular
// edges almost everywhere; steps (1)-(5) alone then leave nodes whose every disk holds another
// singular edge (docs/repair.md, "Results").
//
// Potential: per edge, regular 0, admissible of index +-1/4 1, other admissible 2, compound or
// with a defect (meshability.h) 3; plus, per interior vertex whose signature (arcs of index 1/4,
// of -1/4, others) is not one of the interior vertex types, `vertex_weight`. A twist is kept only
// when it lowers the potential, so every sweep lowers it and the pass terminates. Feature faces,
// boundary faces and disks with an edge on a feature curve are never twisted. Deterministic:
// disks in id order, twists in group id order, one thread.
#pragma once
#include <functional>
#include <string>

#include "core/field/oct_field.h"
#include "core/field/singularity_graph.h"

namespace hexable {

struct TighteningOptions {
  int max_sweeps = 50;
  int vertex_weight = 2;
  bool two_triangle_disks = true;
  int anneal_sweeps = 1000;  // first round: sweeps of random one-triangle twists at falling temperature
  int anneal_rounds = 6;     // at most, each twice as long as the last and followed by a descent
  int anneal_patience = 2;   // rounds in a row that remove less than a fifth of the defects left
  double anneal_start = 0.6, anneal_end = 0.05;
  std::uint64_t seed = 1;
  std::function<void(const std::string&)> progress;  // one line per annealing round, may be empty
};

struct TighteningReport {
  int twists = 0, sweeps = 0, anneals = 0;
  long potential_before = 0, potential_after = 0;
};

// The potential above (for reports and tests).
long tightening_potential(const TetMesh& m, const OctField& f, const SignatureTable& table,
                          const TighteningOptions& o = {});

TighteningReport tighten_arcs(const TetMesh& m, OctField& f, const SignatureTable& table,
                              const TighteningOptions& o = {});

}  // namespace hexable
