// Constrained polar sectors (thesis 7.3.3, Fig. 7.11; 7.4.1 step (4)): polar sectors at a vertex
// v on a feature curve that singular node decomposition may not remove, because detaching the
// singular edge e0 from v would cross a feature tangentially or shrink a feature-feature sector
// to a polar one. Detected here from the axes at v, all brought into one chart of v's star (the
// star transported from its first tetrahedron through faces containing v, as the singularity
// graph does) -- e0 interior, admissible and off feature curves:
//  1. v interior with feature faces around it, and e0's axis tangential to all of them (the arc
//     crosses the interior feature surface tangentially at v, Fig. 7.11a);
//  2. e0 of index -1/4 and a feature edge e1 at v leaving along the same axis (Fig. 7.11b);
//  3. e0 and another singular edge e1 of index -1/4 leaving v along the same axis (Fig. 7.11c).
// The thesis also asks, for types 2 and 3, that the orthogonal feature-feature sectors be quad
// sectors; this detection does not check that condition (the sectors and their valences are
// step (2)'s, feature_polar.h, which runs before this step), so it may over-report there.
// Repair: the thesis unzips a guiding arc A1 found by marching along e0's axis on the feature
// surface (type 2) or in the volume (type 3) and then detaches the zipper node this leaves at v.
// That marching is not implemented; repair_constrained_polar instead twists one triangle at v
// (vertex_triangle_unzip.h) -- a triangle (v, a, y) on the first sector's e0 = (v, a) re-routes
// e0's arc through y, off v; other triangles unzip a +-1/4 arc at v -- and keeps the first twist
// after which v has fewer constrained sectors and no vertex of the triangle has more defects
// other than zipper nodes (the thesis's repair also leaves only zipper nodes, for step (5)).
// Otherwise it reports why.
#pragma once
#include <vector>

#include "core/field/singularity_graph.h"
#include "core/repair/edits/repair_outcome.h"

namespace hexable {

struct ConstrainedSector {
  int type = 0;         // 1, 2 or 3
  int vertex = -1, e0 = -1;
  int e1 = -1;          // the feature edge (2) or singular edge (3); -1 for type 1
};

// The constrained polar sectors at v (none unless v is on a feature curve), type 1 first.
std::vector<ConstrainedSector> constrained_polar_sectors(const TetMesh& m, const OctField& f, int v);

RepairOutcome repair_constrained_polar(const TetMesh& m, OctField& f, int v, const SignatureTable& table);

}  // namespace hexable
