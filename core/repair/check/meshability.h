// The local meshability check (thesis 7.1.2 C1-C3 lifted to 3D in 7.2.2-7.2.3, discrete form
// 7.3). What it decides, per element, from matchings, frames and feature tags alone:
//  - edges: interior edges must be regular or admissible of valence >= 3 (index <= 1/4; valence
//    2 would be a digon, compound monodromy is defect D1); boundary edges and edges with feature
//    faces in their fan must split into sectors (edge_sectors.h) that are all aligned and of
//    valence >= 1 -- valence 0 is a polar sector wedge (D4 in a feature sector);
//  - vertices: a vertex is meshable when it is not a node of the field's singularity graph or a
//    node of class `valid` there (core/field/singularity_graph.h): every node must have a vertex
//    type of the tables (interior by signature, boundary by its local configuration against the
//    237 boundary types, core/field/node_type.h), zipper nodes, turning points and compound nodes
//    fail; when no incident edge fails; and, at a vertex on feature curves, when no
//    feature-feature polar sector is there (feature_sectors.h, 7.3.3: two curves leaving v along
//    one frame axis).
// What it does not decide (the one-ring seamless-map test of the thesis would add it): whether a
// seamless parametrisation of the vertex's one-ring exists -- the full link of a node (only what
// the field shows of it is matched), constrained polar sectors at feature vertices
// (constrained_polar.h detects them for step (4); they are not counted here), and whether arcs
// are flow aligned (D2) or have a constant footprint (D3). A `true` here is therefore
// necessary, not sufficient.
#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "core/field/field_hopf_poincare.h"
#include "core/field/singularity_graph.h"

namespace hexable {

enum class EdgeDefect : std::uint8_t { none, compound, low_valence, polar_wedge, unaligned_sector };
const char* edge_defect_name(EdgeDefect d);

struct MeshabilityCounts {
  int non_meshable_edges = 0, non_meshable_vertices = 0, zipper_nodes = 0, compound_edges = 0;
  int polar_wedges = 0;  // edges with a polar sector wedge
  int feature_polar_sectors = 0;  // at vertices on feature curves (feature_sectors.h)
  friend bool operator==(const MeshabilityCounts&, const MeshabilityCounts&) = default;
};

struct Meshability {
  FieldGraph graph;
  std::vector<EdgeDefect> edge;   // per edge
  std::vector<char> vertex_ok;    // per vertex
  MeshabilityCounts counts;
  std::optional<HexHopfPoincare> hopf_poincare;  // eq. 2.3 of the graph (field_hopf_poincare.h)
};

EdgeDefect edge_defect(const TetMesh& m, const OctField& f, int e, const EdgeType& t);
Meshability check_meshability(const TetMesh& m, const OctField& f, const SignatureTable& table);

}  // namespace hexable
