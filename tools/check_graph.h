// The picture file of `hexable check --graph-out`: the field's singularity graph as
// `hexable field --graph-out` writes it (core/field/graph_vtk.h), and after it what the check
// found and what a picture needs around it, told apart by the cell array `part`: 0 arcs, 1 nodes,
// 2 non-meshable edges (line cells; `defect` is their EdgeDefect as an integer: 1 compound,
// 2 low valence, 3 polar wedge, 4 unaligned sector), 3 feature curve edges, 4 boundary triangles
// (docs/formats.md, "Check graph"). workflow/scripts/render_graph.py draws it as thesis Fig. 7.18.
#pragma once
#include <string>

#include "core/repair/check/meshability.h"

namespace hexable::cli {

std::string write_check_graph_vtk(const TetMesh& m, const Meshability& r);

}  // namespace hexable::cli
