// What holds a field back from local meshability, by category (the categories of thesis 7.3.3
// and 7.4.1 that the repairs address), so that a report says which defect keeps each mesh from
// passing. Each non-meshable vertex of the check (meshability.h) is counted once, in the first
// category that applies:
//  - compound node, zipper node (7.2.3), as the singularity graph classes them;
//  - touching arc: a boundary node whose only singular edges are two interior ones of the same
//    index +-1/4 -- an arc touching the boundary at a vertex (Fig. 7.10c-d; thesis line 422);
//  - turning point (C4a);
//  - unmatched node (no vertex type of the tables fits), by where it is: at a feature point (a
//    CAD corner), on a feature curve, on a feature surface or the boundary, or inside; of the
//    boundary ones, those with exactly one singular edge, an interior one (an arc ending at the
//    boundary, Fig. 7.10a), and those on a singular boundary edge are also counted apart;
//  - on a non-meshable edge: one with a polar sector wedge, or another edge defect;
//  - a feature-feature polar sector (feature_sectors.h).
// Constrained polar sectors (constrained_polar.h, step (4)) are not part of the check; the
// vertices where they are detected are counted beside (not in the sum).
#pragma once
#include <nlohmann/json.hpp>

#include "core/repair/check/meshability.h"

namespace hexable {

struct DefectCategories {
  int compound = 0, zipper = 0, touching_arc = 0, turning_point = 0;
  int unmatched_corner = 0, unmatched_curve = 0, unmatched_surface = 0, unmatched_interior = 0;
  int unmatched_arc_end = 0;  // of the boundary unmatched ones: one interior singular edge only
  int unmatched_boundary_arc = 0;  // of the boundary unmatched ones: with a singular boundary edge
  int polar_wedge = 0, edge_defect = 0, feature_polar = 0;
  int constrained_polar = 0;  // vertices with a constrained polar sector (beside the sum)
  // The categories that partition the non-meshable vertices (all but the three beside).
  int total() const;
  friend bool operator==(const DefectCategories&, const DefectCategories&) = default;
};

// The categories of the non-meshable vertices of `r`, the check of (m, f).
DefectCategories defect_categories(const TetMesh& m, const OctField& f, const Meshability& r);

// As JSON, keys in the order above ("compound" ... "constrained_polar"), docs/formats.md.
nlohmann::ordered_json defect_categories_json(const DefectCategories& c);

}  // namespace hexable
