// Sectors of a surface around a vertex v (thesis 7.3.3 for feature surfaces; 2.1.3 for the
// boundary sectors of a node): the surface around v (boundary half-faces, optionally also the
// tagged half-faces of interior feature surfaces, each side separately) is cut by some edges at
// v into sectors. A sector is the chain of surface triangles (v, x_0, x_1), (v, x_1, x_2), ...,
// (v, x_{k-1}, x_k) counter-clockwise about their outward normal, from the cut edge {v, x_0} to
// the next cut edge {v, x_k} -- or once around back to {v, x_0} when no other edge cuts --, with
// the charts of consecutive triangles linked through the tetrahedra around {v, x_i} on that
// side. Its parametric angle is the sum of the triangle angles at v minus the frame twists about
// the normal; the quarter-turn difference between the frame axis of {v, x_0} transported to the
// last chart and the axis of {v, x_k} there gives its valence mod 4, the angle the valence (as
// for edge sectors, core/repair/check/edge_sectors.h, and the edge types of edge_type.h). Once
// around v with no cut, the walk is closed through the tetrahedra around {v, x_0} back to the
// first chart: the class mod 4 is then the loop's holonomy about the normal, exact.
#pragma once
#include <functional>
#include <vector>

#include "core/field/oct_field.h"

namespace hexable {

struct SurfaceSector {
  std::vector<int> faces;  // surface half-faces in order; faces[i] = (v, x_i, x_{i+1}) cyclically
  int valence = 0;         // parametric valence of the sector angle (quarter turns)
  bool aligned = true;     // false: a cut edge's frame axis lies along the normal axis
};

enum class SurfaceKind : unsigned char { boundary, boundary_and_features };

bool is_surface_face(const TetMesh& m, int h, SurfaceKind kind);
// The outward vertex order of half-face h rotated to start at v.
std::array<int, 3> face_from_vertex(const TetMesh& m, int h, int v);

// The sector that starts with surface half-face h0 = (v, x_0, x_1); `cut(x)` tells whether the
// edge {v, x} ends a sector.
SurfaceSector walk_surface_sector(const TetMesh& m, const OctField& f, int v, int h0, SurfaceKind kind,
                                  const std::function<bool(int)>& cut);

}  // namespace hexable
