// The seamless map as a legacy VTK file for ParaView and for a later quantisation step
// (docs/formats.md, "Seamless map"): the tetrahedra with their corners unshared (point 4 t + k
// is corner k of tetrahedron t, at its world position), so that each point carries the
// parameter coordinates u of its own chart as point data `u`; point data `vertex` (the mesh
// vertex of the corner) restores the shared mesh; cell data `tet`, `det` (det J from the
// corners) and `tree` (number of the tetrahedron's faces on the integration tree).
#pragma once
#include <string>

#include "core/param/seamless/map_integration.h"

namespace hexable {

std::string write_map_vtk(const TetMesh& m, const ParamMap& p);

}  // namespace hexable
