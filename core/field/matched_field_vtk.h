// The field file with matchings (docs/formats.md, "Repaired fields"): the tetrahedra with a
// `frame` per tetrahedron and the four `matching` ids of its half-faces, then the feature cells
// with their CellEntityIds. Written by `repair -o` and `smooth -o`; one call, so that a reader of
// matchings has one writer to agree with.
#pragma once
#include <string>

#include "core/field/oct_field.h"
#include "core/mesh/tet_mesh.h"

namespace hexable {

// Unused vertices (left by collapses) are dropped first, so `m` is taken by value.
std::string write_matched_field_vtk(TetMesh m, const OctField& f);

}  // namespace hexable
