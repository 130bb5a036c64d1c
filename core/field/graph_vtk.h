// The field's singularity graph as legacy VTK for ParaView: arcs as poly-lines (cell type 4)
// with cell data `index` (the arc's index), `compound` (1 for compound arcs) and `boundary`;
// nodes as vertex cells (type 1) with `node_class` (NodeClass as an integer: 0 valid, 1 zipper,
// 2 turning point, 3 compound, 4 unmatched; -1 on arcs), `node_type` (the number of its vertex
// type's table id, core/field/node_type.h; -1 on arcs and untyped nodes) and `index` 0.
#pragma once
#include <string>

#include "core/field/singularity_graph.h"
#include "core/io/vtk_legacy.h"

namespace hexable {

// The cells and arrays above, for callers that add cells of their own (`hexable check`).
io::VtkLegacy graph_vtk(const TetMesh& m, const FieldGraph& g);
std::string write_graph_vtk(const TetMesh& m, const FieldGraph& g);

}  // namespace hexable
