// Feature-feature polar sectors (thesis 7.3.3 "Feature-feature Polar Sector Repair", 7.4.1 step
// 2). At a vertex v on feature curves, the feature surface around v (tagged half-faces and the
// boundary; each side of an interior feature surface separately) is cut by the feature curve
// edges at v into sectors. A sector is the chain of surface triangles (v, x_0, x_1), (v, x_1, x_2),
// ..., (v, x_{k-1}, x_k) counter-clockwise about their outward normal, from the curve edge
// {v, x_0} to the next curve edge {v, x_k}, with the charts of consecutive triangles linked through
// the tetrahedra around {v, x_i} on that side. Its parametric angle is the sum of the triangle
// angles at v minus the frame twists about the normal; the quarter-turn difference between the
// frame axis of {v, x_0} transported to the last chart and the axis of {v, x_k} there gives its
// valence mod 4, the angle the valence (as for edge sectors, edge_sectors.h). Valence 0 is a
// feature-feature polar sector: the two curves leave v along the same frame axis.
//
// Repair: unzip an arc of index -1/4 about the normal axis into the sector. The disk is one
// non-feature triangle (v, x_i, y) on a regular edge {v, x_i} inside the sector, its third vertex y
// off every feature and the boundary; a sector of a single triangle gets a split of its outer edge
// {x_0, x_1} first (core/mesh/tet_edit.h), which makes the inner edge. The twist is searched over
// the 23 non-trivial elements (the thesis's rot(u, -pi/2), u the normal axis, among them): kept
// is the one that opens the sector (fewer polar sectors at v) and leaves the triangle's edges
// meshable, preferring {v, y} of index -1/4. The zipper node this creates at y is for step (5).
#pragma once
#include <vector>

#include "core/field/oct_field.h"
#include "core/field/surface_sector.h"
#include "core/operations/repair_outcome.h"

namespace hexable {

using FeatureSector = SurfaceSector;  // a sector of the feature surface (surface_sector.h)

// The sectors of v (empty unless v has a feature curve edge on a surface).
std::vector<FeatureSector> feature_sectors(const TetMesh& m, const OctField& f, int v);
int feature_polar_sectors(const TetMesh& m, const OctField& f, int v);

// Repairs one polar sector at v (the mesh may be split, vertex ids stay valid); otherwise the
// reason, with m and f untouched.
RepairOutcome repair_feature_polar_sector(TetMesh& m, OctField& f, int v);

}  // namespace hexable
