#include "core/repair/check/feature_sectors.h"

#include "core/mesh/feature_tags.h"

#include <algorithm>

namespace hexable {

namespace {

bool surface_face(const TetMesh& m, int h) { return is_surface_face(m, h, SurfaceKind::boundary_and_features); }

bool curve_edge(const TetMesh& m, int a, int b) {
  const int e = find_edge(m, a, b);
  return e >= 0 && on_feature_curve(m, e);
}

FeatureSector walk_sector(const TetMesh& m, const OctField& f, int v, int h0) {
  return walk_surface_sector(m, f, v, h0, SurfaceKind::boundary_and_features, [&](int x) { return curve_edge(m, v, x); });
}

}  // namespace

std::vector<FeatureSector> feature_sectors(const TetMesh& m, const OctField& f, int v) {
  std::vector<FeatureSector> out;
  for (int t : vertex_tets(m, v)) {
    for (int i = 0; i < 4; ++i) {
      const int h = half_face(t, i);
      if (m.tets[t][i] == v || !surface_face(m, h)) continue;
      if (curve_edge(m, v, face_from_vertex(m, h, v)[1])) out.push_back(walk_sector(m, f, v, h));
    }
  }
  return out;
}

int feature_polar_sectors(const TetMesh& m, const OctField& f, int v) {
  const std::vector<FeatureSector> all = feature_sectors(m, f, v);
  return static_cast<int>(std::count_if(all.begin(), all.end(), is_polar_sector));
}

}  // namespace hexable
