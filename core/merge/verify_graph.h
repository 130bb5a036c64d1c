// Verification of a merged field: the singularity graph of the octahedral field
// (frames + matchings, core/field/) equals the prescribed one edge by edge -- every prescribed
// singular edge is admissible with the prescribed index, every other edge regular -- and the
// aligned axes follow the singular edges and boundary normals (C1, C2).
#pragma once
#include <string>
#include <vector>

#include "core/field/edge_type.h"
#include "core/field/field_io.h"
#include "core/field/oct_field.h"
#include "core/merge/problem/merge_problem.h"

namespace hexable {

// An edge whose field type differs from the prescribed index.
struct GraphMismatch {
  int edge = -1;
  int prescribed4 = 0;      // 4 S(e) prescribed
  EdgeKind field = EdgeKind::regular;
  int field4 = 0;           // 4 S(e) of the field, when admissible
};
// "e12 (v3-v40): prescribed 1/4, field regular".
std::string mismatch_text(const MergeProblem& p, const GraphMismatch& g);

struct GraphCheck {
  bool matches = false;
  int singular_edges = 0;                 // prescribed
  std::vector<GraphMismatch> mismatches;  // the first 20
  int num_mismatches = 0;
  double max_alignment_deg = 0;
};

GraphCheck verify_graph(const MergeProblem& p, const OctField& f, double alignment_tolerance_deg = 1e-3);
// The text of the first mismatch, "" if none (for messages).
std::string first_mismatch(const MergeProblem& p, const GraphCheck& g);

// The same check on a field file read back (`text`, the legacy VTK of write_field_vtk, named
// `file` in errors): its mesh must be p's, tetrahedron by tetrahedron, and the field checked is
// the file's (frames and matchings, core/field/field_io.h). Claims use it so that the field
// checked is the one written.
GraphCheck verify_written_field(const MergeProblem& p, const std::string& text, const std::string& file,
                                double alignment_tolerance_deg = 1e-3);
// The same on a field file already read (for callers that check more of the file).
GraphCheck verify_read_field(const MergeProblem& p, const FieldFile& f, const std::string& file,
                             double alignment_tolerance_deg = 1e-3);

}  // namespace hexable
