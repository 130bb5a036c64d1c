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
#pragma once
#include <vector>

#include "core/field/oct_field.h"
#include "core/field/surface_sector.h"

namespace hexable {

using FeatureSector = SurfaceSector;  // a sector of the feature surface (surface_sector.h)

// The sectors of v (empty unless v has a feature curve edge on a surface).
std::vector<FeatureSector> feature_sectors(const TetMesh& m, const OctField& f, int v);
// A feature-feature polar sector: aligned, of valence 0.
inline bool is_polar_sector(const FeatureSector& s) { return s.aligned && s.valence == 0; }
int feature_polar_sectors(const TetMesh& m, const OctField& f, int v);

}  // namespace hexable
