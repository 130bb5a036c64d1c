#include "core/repair/geometric/mesh_improvement.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "core/repair/edits/edge_collapse.h"
#include "core/repair/geometric/edge_flip.h"
#include "core/repair/geometric/target_edge_length.h"
#include "core/repair/geometric/tet_quality.h"

namespace hexable {

namespace {

double length(const TetMesh& m, int e) { return norm(sub(m.points[m.edges[e][0]], m.points[m.edges[e][1]])); }

double worst_distortion(const TetMesh& m, std::span<const std::array<int, 4>> tets) {
  double w = 0;
  for (const auto& t : tets)
    w = std::max(w, shape_distortion(m.points[t[0]], m.points[t[1]], m.points[t[2]], m.points[t[3]]));
  return w;
}

}  // namespace

int split_long_edges(TetMesh& m, OctField& f, std::vector<char>& region, int max_splits) {
  const std::vector<double> tl = target_edge_lengths(m);
  std::vector<std::pair<double, int>> long_edges;
  for (int e = 0; e < m.num_edges(); ++e) {
    const int i = m.edges[e][0], j = m.edges[e][1];
    if (!region[i] || !region[j] || m.edge_boundary[e]) continue;
    const double l = length(m, e), target = 0.5 * (tl[i] + tl[j]);
    if (l > 5.0 / 3.0 * target) long_edges.push_back({-l, e});
  }
  std::sort(long_edges.begin(), long_edges.end());
  if (static_cast<int>(long_edges.size()) > max_splits) long_edges.resize(std::max(0, max_splits));
  if (long_edges.empty()) return 0;
  std::vector<int> edges;
  for (const auto& [l, e] : long_edges) edges.push_back(e);
  TetEdit edit = split_edges(m, edges);
  f = transfer_field(f, edit);
  m = std::move(edit.mesh);
  region.resize(m.num_vertices(), 1);
  return static_cast<int>(edges.size());
}

int flip_edges_3_2_improving(TetMesh& m, OctField& f, const std::vector<char>& region, int* candidates) {
  std::vector<std::pair<double, int>> gains;  // (-gain, edge)
  int tried = 0;
  for (int e = 0; e < m.num_edges(); ++e) {
    if (!region[m.edges[e][0]] || !region[m.edges[e][1]] || m.edge_boundary[e] || m.fan_size(e) != 3) continue;
    if (!field_flip_refusal(m, f, e).empty()) continue;
    ++tried;
    std::vector<std::array<int, 4>> old;
    for (int t : edge_fan(m, e).tets) old.push_back(m.tets[t]);
    // The refusal above checked that both new tetrahedra are positive.
    const double after = worst_distortion(m, flip_3_2_tets(m, e));
    const double before = worst_distortion(m, old);
    if (std::isfinite(after) && after < before) gains.push_back({after - before, e});
  }
  if (candidates) *candidates = tried;
  std::sort(gains.begin(), gains.end());
  std::vector<char> used(m.num_tets(), 0);
  std::vector<int> chosen;
  for (const auto& [g, e] : gains) {
    const EdgeFan fan = edge_fan(m, e);
    if (std::any_of(fan.tets.begin(), fan.tets.end(), [&](int t) { return used[t]; })) continue;
    for (int t : fan.tets) used[t] = 1;
    chosen.push_back(e);
  }
  flip_mesh_edges(m, f, chosen);
  return static_cast<int>(chosen.size());
}

ImprovementReport improve_tet_mesh(TetMesh& m, OctField& f, const SignatureTable& table, std::vector<char> region,
                                   const ImprovementOptions& o) {
  ImprovementReport r;
  if (o.splits) r.splits = split_long_edges(m, f, region, o.max_splits);
  if (o.flips) r.flips = flip_edges_3_2_improving(m, f, region, &r.flip_candidates);
  if (o.smoothing_sweeps > 0) r.smoothing = smooth_tet_mesh(m, f, table, region, o.smoothing_sweeps, o.guard);
  return r;
}

}  // namespace hexable
