#include "core/repair/geometric/relocation_energy.h"

#include <cmath>
#include <limits>

#include "core/repair/geometric/tet_quality.h"
#include "core/util/rotation.h"

namespace hexable {

namespace {

double length(const TetMesh& m, int i, int j) { return norm(sub(m.points[i], m.points[j])); }

const Vec3& at(const TetMesh& m, int w, int v, const Vec3& x) { return w == v ? x : m.points[w]; }

double pair_energy(const RelocationEnergy::Pair& p, const Vec3& xi, const Vec3& xj) {
  const Vec3 d = sub(xi, xj);
  const Vec3 c = p.align ? cross(d, p.d) : d;
  return p.weight * dot(c, c);
}

double triple_energy(const RelocationEnergy::Triple& t, const Vec3& xi, const Vec3& xj, const Vec3& xk) {
  Vec3 c;
  for (int a = 0; a < 3; ++a) c[a] = xi[a] + xk[a] - 2 * xj[a];
  return t.weight * dot(c, c);
}

double repulsion_energy(const RepulsionTerm& t, const Vec3& x) {
  const Vec3 d = sub(x, t.target);
  return t.weight * dot(d, d);
}

double tet_log_distortion(const std::array<Vec3, 4>& p) {
  const double q = shape_distortion(p[0], p[1], p[2], p[3]);
  return std::isfinite(q) ? std::log(q) : std::numeric_limits<double>::infinity();
}

}  // namespace

Vec3 mean_edge_axis(const TetMesh& m, const OctField& f, int e, const EdgeType& t) {
  const EdgeFan fan = edge_fan(m, e);
  Vec3 sum{};
  for (int k = 0; k < fan.size(); ++k) {
    const Dir d = fan_transport(m, f, e, 0, k).apply(t.axis);
    const Vec3 w = rotate_axis(f.frames[fan.tets[k]], dir_axis(d));
    for (int a = 0; a < 3; ++a) sum[a] += dir_sign(d) * w[a];
  }
  return norm(sum) > 0 ? unit(sum) : sum;
}

RelocationEnergy relocation_energy(const TetMesh& m, const OctField& f, const Meshability& now,
                                   const RelocationWeights& w) {
  RelocationEnergy r;
  r.deformation_weight = w.deformation;
  double volume = 0;
  for (int t = 0; t < m.num_tets(); ++t) {
    const std::array<Vec3, 4> p = tet_points(m, t);
    volume += orient3d(p[0], p[1], p[2], p[3]) / 6;
  }
  r.scale = 0.1 * std::cbrt(volume);
  const std::vector<EdgeType>& types = now.graph.types;
  r.singular.assign(m.num_vertices(), 0);
  std::vector<char> zipper(m.num_vertices(), 0);
  for (const FieldNode& n : now.graph.nodes) zipper[n.vertex] = n.cls == NodeClass::zipper;
  std::vector<std::vector<int>> meshable_at(m.num_vertices());
  std::vector<int> singular_edges(m.num_vertices(), 0);
  for (int e = 0; e < m.num_edges(); ++e) {
    if (types[e].kind == EdgeKind::regular) continue;
    const int i = m.edges[e][0], j = m.edges[e][1];
    r.singular[i] = r.singular[j] = 1;
    ++singular_edges[i], ++singular_edges[j];
    const double l = length(m, i, j);
    const bool meshable = now.edge[e] == EdgeDefect::none;
    if (meshable) meshable_at[i].push_back(j), meshable_at[j].push_back(i);
    if (meshable && !m.edge_boundary[e] && types[e].kind == EdgeKind::admissible)
      r.pairs.push_back({i, j, w.align / (r.scale * l), mean_edge_axis(m, f, e, types[e]), true});
    if (types[e].kind == EdgeKind::compound || zipper[i] || zipper[j])
      r.pairs.push_back({i, j, w.shrink / (r.scale * l), {}, false});
  }
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (singular_edges[v] != 2 || meshable_at[v].size() != 2) continue;
    const int i = meshable_at[v][0], k = meshable_at[v][1];
    r.triples.push_back({i, v, k, w.curvature / (r.scale * (length(m, i, v) + length(m, v, k)))});
  }
  r.tet_weight.assign(m.num_tets(), 0);
  for (int t = 0; t < m.num_tets(); ++t)
    for (int v : m.tets[t]) r.tet_weight[t] += r.singular[v];
  r.repulsion = repulsion_terms(m, now.graph, r.scale, w.repulsion);
  r.vertex_repulsion.assign(m.num_vertices(), {});
  for (int p = 0; p < static_cast<int>(r.repulsion.size()); ++p) r.vertex_repulsion[r.repulsion[p].v].push_back(p);
  r.vertex_pairs.assign(m.num_vertices(), {});
  r.vertex_triples.assign(m.num_vertices(), {});
  for (int p = 0; p < static_cast<int>(r.pairs.size()); ++p)
    for (int v : {r.pairs[p].i, r.pairs[p].j}) r.vertex_pairs[v].push_back(p);
  for (int p = 0; p < static_cast<int>(r.triples.size()); ++p)
    for (int v : {r.triples[p].i, r.triples[p].j, r.triples[p].k}) r.vertex_triples[v].push_back(p);
  return r;
}

double RelocationEnergy::local(const TetMesh& m, int v, const Vec3& x) const {
  double e = 0;
  for (int p : vertex_pairs[v]) e += pair_energy(pairs[p], at(m, pairs[p].i, v, x), at(m, pairs[p].j, v, x));
  for (int p : vertex_triples[v]) {
    const Triple& t = triples[p];
    e += triple_energy(t, at(m, t.i, v, x), at(m, t.j, v, x), at(m, t.k, v, x));
  }
  for (int p : vertex_repulsion[v]) e += repulsion_energy(repulsion[p], x);
  for (int t : vertex_tets(m, v)) {
    const double q = tet_log_distortion(tet_points(m, t, v, x));
    if (!std::isfinite(q)) return std::numeric_limits<double>::infinity();
    e += deformation_weight * tet_weight[t] * q;
  }
  return e;
}

std::array<double, 5> RelocationEnergy::parts(const TetMesh& m) const {
  std::array<double, 5> e{};
  for (const RepulsionTerm& t : repulsion) e[4] += repulsion_energy(t, m.points[t.v]);
  for (const Pair& p : pairs) e[p.align ? 0 : 1] += pair_energy(p, m.points[p.i], m.points[p.j]);
  for (const Triple& t : triples) e[2] += triple_energy(t, m.points[t.i], m.points[t.j], m.points[t.k]);
  for (int t = 0; t < m.num_tets(); ++t)
    if (tet_weight[t]) e[3] += deformation_weight * tet_weight[t] * tet_log_distortion(tet_points(m, t));
  return e;
}

}  // namespace hexable
