// The libSCOF input format of the 2018 singularity-constrained octahedral fields paper
// (docs/formats.md, "Chart merging inputs"): an OpenVolumeMesh ASCII tet mesh (core/io/ovm.h)
// with the constraints as properties -- `EProp int "edge_valance"` (hex valence minus the regular
// one, -4 S(e): -1/0/1 inside, -1/0/1/2 on the boundary), corners (`corner_vertices`,
// `corner_dual_paths`), tangent continuity (`tangent_continuity_vertices`, `tangent_continuity_dual_paths`), sectors (`sector_vertices`,
// `sector_angles`) -- plus the hexable extension `hexable_star_constraints` for node constraints
// of other shapes (interior arcs meeting the boundary, nodes whose edges span no frame).
#pragma once
#include <string>

#include "core/merge/problem/merge_problem.h"

namespace hexable {

std::string write_libscof(const MergeProblem& p);

// Errors name the file, the line and the property (and entry, path and step) at fault. Cells
// are ordered and dual paths read by OpenVolumeMesh's conventions (docs/formats.md, "libSCOF").
MergeProblem read_libscof(const std::string& path);
MergeProblem read_libscof_text(const std::string& text, const std::string& file_name);

}  // namespace hexable
