// The frame field correction of thesis 7.4.1, steps (1)-(5) in that order, without the
// geometric relocation and remeshing of 7.4.2:
//  (1) meshable edges: compound edges are split (compound_split.h), polar sector wedges opened
//      (polar_wedge.h); the collapse alternative [LLX+12] is not implemented;
//  (2) feature-feature polar sectors: not implemented;
//  (3) singular node decomposition: arcs detached from non-meshable vertices other than zipper
//      nodes (node_decomposition.h, a restricted form); detaching zipper nodes not implemented;
//  (4) constrained polar sectors: not implemented;
//  (5) zipper nodes: strategy S1, zipping the two arcs entirely (zipper_zip.h); S2 and S3 are not
//      implemented.
// Then, if asked, Algorithm 5 re-optimises the frames with the new matchings fixed. Rounds
// repeat (1), (3) and (5) until a round repairs nothing. Feature tags constrain the operations: no
// disk contains a feature face, and split edges avoid feature curves. Deterministic: elements
// are visited in id order, one thread.
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "core/operations/meshability.h"

namespace hexable {

struct CorrectionOptions {
  int max_rounds = 4;
  int smoothing_iterations = 0;  // Algorithm 5 sweeps after the topological steps
  int decompose_candidates = 4;  // step (3): detachments tried per vertex; 0 skips the step
  std::function<void(const std::string&)> progress;  // one line per step, may be empty
};

struct CorrectionReport {
  MeshabilityCounts before, after;
  std::map<std::string, int> operations;  // "split", "collapse", "zip", "unzip", ... (all keys present)
  std::map<std::string, int> failures;    // per operation: attempts that reported a reason
  std::vector<std::string> first_reasons; // up to a few failure reasons, for the report
  int rounds = 0;
};

CorrectionReport correct_field(const TetMesh& m, OctField& f, const SignatureTable& table,
                               const CorrectionOptions& options = {});

}  // namespace hexable
