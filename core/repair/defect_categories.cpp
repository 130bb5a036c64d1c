#include "core/repair/defect_categories.h"

#include "core/mesh/feature_tags.h"
#include "core/repair/defects/constrained_polar.h"

namespace hexable {

int DefectCategories::total() const {
  return compound + zipper + touching_arc + turning_point + unmatched_corner + unmatched_curve +
         unmatched_surface + unmatched_interior + polar_wedge + edge_defect + feature_polar;
}

namespace {

enum class Place : std::uint8_t { interior, surface, curve, corner };

std::vector<Place> places(const TetMesh& m) {
  std::vector<Place> p(m.num_vertices(), Place::interior);
  for (int v = 0; v < m.num_vertices(); ++v)
    if (m.vertex_boundary[v]) p[v] = Place::surface;
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (on_feature_surface(m, h))
      for (int v : m.half_face_vertices(h)) p[v] = Place::surface;
  const std::vector<char> curve = feature_curve_vertices(m);
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (curve[v]) p[v] = Place::curve;
    if (is_feature_point(m, v)) p[v] = Place::corner;
  }
  return p;
}

void count_node(const FieldNode& n, Place where, DefectCategories& c) {
  const int singular = n.plus + n.minus + n.other + n.boundary_edges;
  if (n.cls == NodeClass::compound) {
    ++c.compound;
  } else if (n.cls == NodeClass::zipper) {
    ++c.zipper;
  } else if (n.boundary && singular == 2 && (n.plus == 2 || n.minus == 2)) {
    ++c.touching_arc;
  } else if (n.cls == NodeClass::turning_point) {
    ++c.turning_point;
  } else {
    if (n.boundary && singular == 1 && n.boundary_edges == 0) ++c.unmatched_arc_end;
    if (n.boundary_edges > 0) ++c.unmatched_boundary_arc;
    switch (where) {
      case Place::corner: ++c.unmatched_corner; break;
      case Place::curve: ++c.unmatched_curve; break;
      case Place::surface: ++c.unmatched_surface; break;
      case Place::interior: ++c.unmatched_interior; break;
    }
  }
}

}  // namespace

DefectCategories defect_categories(const TetMesh& m, const OctField& f, const Meshability& r) {
  DefectCategories c;
  const int nv = m.num_vertices();
  std::vector<char> done(nv, 0);
  const std::vector<Place> where = places(m);
  for (const FieldNode& n : r.graph.nodes) {
    if (n.cls == NodeClass::valid || r.vertex_ok[n.vertex]) continue;
    count_node(n, where[n.vertex], c);
    done[n.vertex] = 1;
  }
  std::vector<EdgeDefect> worst(nv, EdgeDefect::none);  // a polar wedge before other defects
  for (int e = 0; e < m.num_edges(); ++e) {
    if (r.edge[e] == EdgeDefect::none) continue;
    for (int v : m.edges[e])
      if (worst[v] != EdgeDefect::polar_wedge) worst[v] = r.edge[e];
  }
  for (int v = 0; v < nv; ++v) {
    if (where[v] == Place::curve || where[v] == Place::corner)
      c.constrained_polar += !constrained_polar_sectors(m, f, v).empty();
    if (r.vertex_ok[v] || done[v]) continue;
    if (worst[v] == EdgeDefect::polar_wedge) ++c.polar_wedge;
    else if (worst[v] != EdgeDefect::none) ++c.edge_defect;
    else ++c.feature_polar;
  }
  return c;
}

nlohmann::ordered_json defect_categories_json(const DefectCategories& c) {
  return {{"compound", c.compound},
          {"zipper", c.zipper},
          {"touching_arc", c.touching_arc},
          {"turning_point", c.turning_point},
          {"unmatched_corner", c.unmatched_corner},
          {"unmatched_curve", c.unmatched_curve},
          {"unmatched_surface", c.unmatched_surface},
          {"unmatched_interior", c.unmatched_interior},
          {"unmatched_arc_end", c.unmatched_arc_end},
          {"unmatched_boundary_arc", c.unmatched_boundary_arc},
          {"polar_wedge", c.polar_wedge},
          {"edge_defect", c.edge_defect},
          {"feature_polar", c.feature_polar},
          {"constrained_polar", c.constrained_polar}};
}

}  // namespace hexable
