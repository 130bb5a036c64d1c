// The field's singularity graph in the one graph layout of core/mesh/graph_layout_vtk.h:
// arcs as poly-lines, nodes as vertex cells, all mesh points.
#pragma once
#include <string>

#include "core/field/singularity_graph.h"
#include "core/io/vtk_legacy.h"

namespace hexable {

// The cells and arrays above, for callers that add cells of their own (`hexable check`).
io::VtkLegacy graph_vtk(const TetMesh& m, const FieldGraph& g);
std::string write_graph_vtk(const TetMesh& m, const FieldGraph& g);

}  // namespace hexable
