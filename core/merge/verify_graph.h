// Verification of a merged field (issue 6): the singularity graph of the octahedral field
// (frames + matchings, core/field/) equals the prescribed one edge by edge -- every prescribed
// singular edge is admissible with the prescribed index, every other edge regular -- and the
// aligned axes follow the singular edges and boundary normals (C1, C2).
#pragma once
#include <string>
#include <vector>

#include "core/field/oct_field.h"
#include "core/merge/merge_problem.h"

namespace hexable {

struct GraphCheck {
  bool matches = false;
  int singular_edges = 0;              // prescribed
  std::vector<std::string> mismatches;  // "e12: prescribed 1/4, field regular" (first 20)
  int num_mismatches = 0;
  double max_alignment_deg = 0;
};

GraphCheck verify_graph(const MergeProblem& p, const OctField& f, double alignment_tolerance_deg = 1e-3);

}  // namespace hexable
