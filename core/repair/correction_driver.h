// The frame field correction of thesis 7.4.1, steps (1)-(5) in that order, with the geometric
// step of 7.4.2 after each round if asked (CorrectionOptions::align: singular vertex relocation
// and vertex smoothing; not the thesis's remeshing passes), after an optional (on by default)
// step (0):
//  (0) arc tightening (arc_tightening.h): greedy and annealed small disk twists that simplify the
//      singularity graph, our stand-in for 7.4.2's clean-up of noisy raw fields -- not the thesis's;
//      run first and, when defects are left, once more after the rounds (tighten_after), as the
//      thesis interleaves 7.4.2 with the corrections;
//  (1) meshable edges: interior compound edges are collapsed where the collapse conditions
//      allow (edge_collapse.h, [LLX+12]; in batches of disjoint collapses, each kept only when
//      the merged vertex has fewer edge defects than both ends had), the others and every edge
//      touching the boundary are split into admissible ones (compound_split.h, [JHW+14]);
//      polar sector wedges of a single tetrahedron get the mesh split that puts a triangle
//      inside them, then every wedge is opened (polar_wedge.h);
//  (2) feature-feature polar sectors: opened by unzipping a -1/4 arc into them (feature_polar.h);
//  (3) singular node decomposition (node_decomposition.h): arcs, else zipper nodes, detached
//      with the cone-bounded dual-path search from non-meshable vertices other than zipper nodes;
//      at boundary vertices also touching arcs and arcs with no partner (boundary_arc_detach.h);
//      vertices off features in id order, those on features (or the boundary) through a queue,
//      fewer incident singular edges first, re-queueing invalidated neighbours (Fig. 7.15);
//  (4) constrained polar sectors (constrained_polar.h), type 1 first, at feature-curve vertices;
//  (5) zipper nodes: the ones 7.4.1 selects (zipper_selection.h), then the others; S2
//      unzipping (zipper_unzip.h), else S1 zipping (zipper_zip.h), else, if enabled, S3
//      polar-sector repair (zipper_polar.h).
// Then, if asked, Algorithm 5 re-optimises the frames with the new matchings fixed (until a sweep
// moves no frame, at most smoothing_iterations sweeps). Rounds
// repeat the steps until a round repairs nothing (step (3) is skipped in a round when the field
// has not changed since it last repaired nothing). Feature tags constrain the operations: no
// disk contains a feature face, split edges avoid feature curves, collapses keep to the
// features (tet_edit.h). Deterministic: elements are visited in id order, one thread.
#pragma once
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/repair/arc_tightening.h"
#include "core/repair/check/meshability.h"
#include "core/repair/defect_categories.h"
#include "core/repair/geometric/align_singular_graph.h"
#include "core/repair/io/repair_report.h"

namespace hexable {

// Which edges step (1c) splits (compound_split.h) and whose polar sector wedges it opens.
enum class EdgeSplits : std::uint8_t {
  all,       // every non-meshable edge: split, or its wedge opened (polar_wedge.h)
  compound,  // compound edges only, as [JHW+14]
  none,
};

struct CorrectionOptions {
  int max_rounds = 4;
  int smoothing_iterations = 0;  // Algorithm 5 sweeps after the topological steps
  int decompose_candidates = 4;  // step (3): disks twisted per vertex and kind; 0 skips the step
  bool boundary_arcs = true;      // step (3): touching arcs and arcs with no partner moved off boundary vertices (boundary_arc_detach.h)
  bool tighten = true;            // step (0), not the thesis's: arc_tightening.h
  bool tighten_after = true;      // step (0) once more after the rounds, if defects are left
  TighteningOptions tightening;
  bool collapse = true;          // step (1): collapse interior compound edges before splitting
  bool split_wedges = true;      // step (1): split single-tetrahedron polar wedges, then open them
  EdgeSplits splits = EdgeSplits::all;  // step (1c)
  bool feature_polar = true;     // step (2): open feature-feature polar sectors
  bool constrained_polar = true; // step (4)
  bool zipper_nodes = true;      // step (5)
  bool all_zipper_nodes = true;  // step (5): also the zipper nodes 7.4.1 does not select
  bool polar_sector_repair = false;  // step (5): S3 when S2 and S1 fail (adds two zipper nodes)
  // The geometric step of 7.4.2 (align_singular_graph.h) after the steps of each round, when
  // enabled. With first_stage_rounds = N1 > 0 the rounds follow the two-stage scheme of 7.4.3:
  // Algorithm 6 (N1 rounds without step (5), one alignment each; a round that repairs nothing
  // ends the stage), then Algorithm 7 (rounds with step (5), each followed by up to inner_aligns
  // alignments, stopping once the field is locally meshable).
  AlignOptions align;
  int first_stage_rounds = 0;
  int inner_aligns = 1;
  // The two-stage scheme as `--method thesis` runs it: thesis_align_options(), N1 = 2, N_inner = 6.
  void use_two_stage();
  std::function<void(const std::string&)> progress;  // one line per step, may be empty
};

// The methods `hexable repair --method` compares (docs/repair.md, "Methods"): the driver with
// step (0), the thesis's steps (1)-(5) alone, and the two baselines of thesis 7.6.1 (Fig. 7.17),
// each reduced to the one operation of step (1) that paper uses on compound edges.
enum class RepairMethod : std::uint8_t { full, thesis, llx12, jhw14 };
const char* repair_method_name(RepairMethod m);
// The options of a method; the caller may change others (rounds, seeds) afterwards.
CorrectionOptions method_options(RepairMethod m);

struct CorrectionReport {
  MeshabilityCounts before, after;
  DefectCategories before_categories;     // of the input field (defect_categories.h)
  std::optional<HexHopfPoincare> hopf_poincare_before;  // eq. 2.3 of the input field (meshability.h)
  OperationCounts operations;             // per operation, done (repair_report.h)
  FailureCounts failures;                 // per operation tried: attempts that reported a reason
  std::vector<StepRecord> steps;          // in the order run
  std::vector<std::string> first_reasons; // up to a few failure reasons, for the report
  int rounds = 0;
  int constrained_polar_left = 0;          // step (4): sectors detected after the last round
  TighteningReport tightening;             // step (0), when run
  AlignReport align;                       // 7.4.2, when run
  int first_stage_rounds = 0;              // rounds run as Algorithm 6
};

// The mesh is changed by step (1) (edge collapses and splits, core/mesh/tet_edit.h): `m` (with
// its feature tags, m.tags) and `f` are replaced by the edited mesh and the transferred field.
// Vertex ids stay valid (a collapsed vertex is left unused until compact_unused_vertices());
// tetrahedron, edge and half-face ids change.
CorrectionReport correct_field(TetMesh& m, OctField& f, const SignatureTable& table,
                               const CorrectionOptions& options = {});

}  // namespace hexable
