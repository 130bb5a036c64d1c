#include "core/repair/arc_tightening.h"

#include <algorithm>
#include <cmath>
#include <span>

#include "core/field/frame_smoothing.h"
#include "core/mesh/feature_tags.h"
#include "core/repair/edits/disk_twist.h"
#include "core/repair/check/edge_sectors.h"
#include "core/repair/defects/feature_polar.h"
#include "core/repair/check/meshability.h"
#include "core/util/random.h"

namespace hexable {

namespace {

bool twistable_face(const TetMesh& m, int h) {
  if (h < 0 || m.opposite[h] < 0) return false;
  if (on_feature_surface(m, h)) return false;
  for (int e : half_face_edges(m, h))
    if (on_feature_curve(m, e)) return false;
  return true;
}

struct EdgeState {
  int cost = 0;
  EdgeType type;
};

EdgeState edge_state(const TetMesh& m, const OctField& f, int e) {
  EdgeState s;
  s.type = edge_type(m, f, e);
  const EdgeType& t = s.type;
  s.cost = t.kind == EdgeKind::regular ? 0 : t.kind == EdgeKind::compound ? 3 : (t.index4 == 1 || t.index4 == -1) ? 1 : 2;
  // Regular edges too: the sectors of boundary edges and of edges at feature faces can fail.
  if (s.cost < 3 && edge_defect(m, f, e, t) != EdgeDefect::none) s.cost = 3;
  return s;
}

// Twists change the matchings of twistable faces and never a frame, so an edge's cost is fixed
// when no twistable face is in its fan (its holonomy and sectors read fixed matchings), and it
// stays 3 when one of its sectors has a defect and no twistable face inside (the sector's
// alignment and valence read frames and the matchings inside it, edge_sectors.h): a sector of a
// single tetrahedron between two feature faces, say, with a frame not aligned to them. Such
// defects are left to steps (1)-(5); annealing near them is wasted, so they are neither hot nor
// counted among the defects that keep the annealing going.
bool fixed_cost(const TetMesh& m, const OctField& f, int e, int cost) {
  const EdgeFan fan = edge_fan(m, e);
  const int n = fan.size();
  bool any = false;
  for (int k = 0; k < n && !any; ++k) any = twistable_face(m, fan.exits[k]);
  if (!any) return true;
  if (cost < 3) return false;
  for (const EdgeSector& s : edge_sectors(m, f, e)) {
    if (s.aligned && s.valence != 0) continue;
    bool inside = false;
    for (int k = 0; k + 1 < s.count && !inside; ++k) inside = twistable_face(m, fan.exits[(s.first + k) % n]);
    if (!inside) return true;
  }
  return false;
}

// The potential, kept per edge and per vertex so a twist is judged from the edges it changes
// and the vertices at their ends (a vertex's class reads only its star).
struct Potential {
  const TetMesh& m;
  const OctField& f;
  const SignatureTable& table;
  const TighteningOptions& o;
  std::vector<EdgeState> edge;
  std::vector<char> fixed;     // per edge: no twist can change its cost (fixed_cost)
  std::vector<int> vcost, vedge_offset, vedge;
  std::vector<char> on_curve;  // per vertex: on a feature curve (feature-feature polar sectors)
  std::vector<int> sing;       // scratch: singular edges at a vertex
  std::vector<EdgeType> types;  // scratch: their types

  Potential(const TetMesh& mesh, const OctField& field, const SignatureTable& t, const TighteningOptions& opt)
      : m(mesh), f(field), table(t), o(opt), edge(mesh.num_edges()), fixed(mesh.num_edges(), 0),
        vcost(mesh.num_vertices(), 0), vedge_offset(mesh.num_vertices() + 1, 0) {
    for (int e = 0; e < m.num_edges(); ++e) {
      edge[e] = edge_state(m, f, e);
      fixed[e] = fixed_cost(m, f, e, edge[e].cost);
      for (int v : m.edges[e]) ++vedge_offset[v + 1];
    }
    for (int v = 0; v < m.num_vertices(); ++v) vedge_offset[v + 1] += vedge_offset[v];
    vedge.resize(vedge_offset.back());
    std::vector<int> fill(vedge_offset.begin(), vedge_offset.end() - 1);
    for (int e = 0; e < m.num_edges(); ++e)
      for (int v : m.edges[e]) vedge[fill[v]++] = e;
    on_curve = feature_curve_vertices(m);
    const std::vector<int> none;
    const std::vector<EdgeState> no_states;
    for (int v = 0; v < m.num_vertices(); ++v) vcost[v] = vertex_cost(v, none, no_states);
  }

  // The cost of v with the `changed` edges in states `now` and the others as kept.
  int vertex_cost(int v, const std::vector<int>& changed, const std::vector<EdgeState>& now) {
    sing.clear();
    types.clear();
    for (int k = vedge_offset[v]; k < vedge_offset[v + 1]; ++k) {
      const int e = vedge[k];
      const auto it = std::find(changed.begin(), changed.end(), e);
      const EdgeType& t = it == changed.end() ? edge[e].type : now[it - changed.begin()].type;
      if (t.kind == EdgeKind::regular) continue;
      sing.push_back(e);
      types.push_back(t);
    }
    if (on_curve[v] && feature_polar_sectors(m, f, v) > 0) return o.polar_sector_weight;
    if (sing.empty()) return 0;
    FieldNode node;
    return classify_vertex(m, f, table, v, sing, types, node) && node.cls != NodeClass::valid ? o.vertex_weight : 0;
  }

  bool open_defect(int e) const { return edge[e].cost >= 3 && !fixed[e]; }

  // Twistable faces (one half-face each) at vertices with a cost or on an edge with a defect
  // a twist can change (cost 3, not fixed), or at their neighbours: where annealing works.
  std::vector<int> hot_faces(const std::vector<int>& faces) const {
    std::vector<char> bad(m.num_vertices(), 0), hot(m.num_vertices(), 0);
    for (int v = 0; v < m.num_vertices(); ++v) bad[v] = vcost[v] > 0;
    for (int e = 0; e < m.num_edges(); ++e)
      if (open_defect(e)) bad[m.edges[e][0]] = bad[m.edges[e][1]] = 1;
    for (int e = 0; e < m.num_edges(); ++e)
      if (bad[m.edges[e][0]] || bad[m.edges[e][1]]) hot[m.edges[e][0]] = hot[m.edges[e][1]] = 1;
    std::vector<int> out;
    for (int h : faces) {
      const auto tri = m.half_face_vertices(h);
      if (hot[tri[0]] || hot[tri[1]] || hot[tri[2]]) out.push_back(h);
    }
    return out;
  }

  // Vertices with a cost and edges with a defect a twist can change.
  int defects() const {
    int n = 0;
    for (int c : vcost) n += c > 0;
    for (int e = 0; e < m.num_edges(); ++e) n += open_defect(e);
    return n;
  }

  int fixed_defects() const {
    int n = 0;
    for (int e = 0; e < m.num_edges(); ++e) n += edge[e].cost >= 3 && fixed[e];
    return n;
  }

  long total() const {
    long p = 0;
    for (const EdgeState& s : edge) p += s.cost;
    for (int c : vcost) p += c;
    return p;
  }

  // Potential change if the `edges` took the states `now`; the new vertex costs go to `vnew`.
  // Vertex costs are not evaluated (and `cutoff` is returned) when even the best vertex outcome
  // could not bring the change below `cutoff`.
  long delta(const std::vector<int>& edges, const std::vector<EdgeState>& now, std::vector<int>& verts,
             std::vector<int>& vnew, long cutoff) {
    long d = 0;
    verts.clear();
    for (std::size_t i = 0; i < edges.size(); ++i) {
      d += now[i].cost - edge[edges[i]].cost;
      for (int v : m.edges[edges[i]]) verts.push_back(v);
    }
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    long lowest = d;
    for (int v : verts) lowest -= vcost[v];
    if (lowest >= cutoff) return cutoff;
    vnew.clear();
    for (int v : verts) {
      vnew.push_back(vertex_cost(v, edges, now));
      d += vnew.back() - vcost[v];
    }
    return d;
  }

  void commit(const std::vector<int>& edges, const std::vector<EdgeState>& now, const std::vector<int>& verts,
              const std::vector<int>& vnew) {
    for (std::size_t i = 0; i < edges.size(); ++i) edge[edges[i]] = now[i];
    for (std::size_t i = 0; i < verts.size(); ++i) vcost[verts[i]] = vnew[i];
  }
};

// Twists disks and keeps them by the potential.
struct Twister {
  const TetMesh& m;
  OctField& f;
  Potential& p;
  std::vector<int> boundary, verts, vnew, best_verts, best_vnew;
  std::vector<EdgeState> now, best_now;
  std::vector<Oct> saved, conj;

  // A lower bound of the potential change with the current (twisted) matchings, from the
  // holonomies alone: regular 0, admissible at least 1, compound 3 (boundary edges at least 0),
  // with every vertex cost dropping to zero.
  long lower_bound() const {
    long lowest = 0;
    for (int e : boundary) {
      if (p.fixed[e]) continue;  // its cost stays
      lowest -= p.edge[e].cost;
      if (m.edge_boundary[e]) continue;
      const Oct hol = holonomy(m, f, e);
      lowest += hol == Oct::identity() ? 0 : hol.admissible() ? 1 : 3;
    }
    return lowest - vertex_costs_at_ends();
  }

  // A lower bound of the change of any twist of the one triangle `tri`, from the kept costs alone
  // (no holonomy walked): a twist by g != id multiplies each edge's holonomy by a conjugate of
  // g^-1, so a regular interior edge becomes singular (at least 1), any other edge can at best
  // drop to 0, fixed edges keep their cost, and the vertex costs drop to 0 at best. It never
  // exceeds lower_bound() of the twisted triangle, so rejecting by it rejects the same twists.
  long cached_bound(const std::array<int, 3>& tri) {
    long lowest = 0;
    boundary.assign(tri.begin(), tri.end());
    for (int e : tri) {
      if (p.fixed[e]) continue;
      lowest += p.edge[e].cost == 0 && !m.edge_boundary[e] ? 1 : -p.edge[e].cost;
    }
    return lowest - vertex_costs_at_ends();
  }

  long vertex_costs_at_ends() const {
    long c = 0;
    std::array<int, 8> seen{};  // a disk of one or two triangles has at most four vertices
    int n = 0;
    for (int e : boundary)
      for (int v : m.edges[e])
        if (std::find(seen.begin(), seen.begin() + n, v) == seen.begin() + n) seen[n++] = v, c += p.vcost[v];
    return c;
  }

  // The potential change of the current matchings if below `cutoff` (else `cutoff`).
  long evaluate(long cutoff) {
    if (lower_bound() >= cutoff) return cutoff;
    now.clear();
    for (int e : boundary) now.push_back(edge_state(m, f, e));
    return p.delta(boundary, now, verts, vnew, cutoff);
  }

  void restore(std::span<const int> disk) {
    for (std::size_t i = 0; i < disk.size(); ++i) {
      f.matching[disk[i]] = saved[i];
      f.matching[m.opposite[disk[i]]] = saved[i].inverse();
    }
  }

  // The flat section over `disk` is h_i = C_i h C_i^-1 for the element h at its first face, with
  // C_i the W-side transport to face i (disk_twist.h). C_i is found from the sections of two
  // generators (whose centraliser is trivial), so two transports serve all 23 twists.
  bool transports(const std::vector<int>& disk, std::vector<Oct>& conj) const {
    const Oct a = Oct::rot(0, 1), b = Oct::rot(1, 1);
    const DiskSection sa = disk_section(m, f, disk, 0, a), sb = disk_section(m, f, disk, 0, b);
    if (!sa.failure.empty() || !sb.failure.empty()) return false;  // e.g. a singular inner edge
    conj.assign(disk.size(), Oct::identity());
    for (std::size_t i = 0; i < disk.size(); ++i)
      for (int id = 0; id < Oct::order; ++id) {
        const Oct c = Oct::from_id(id);
        if (c * a * c.inverse() == sa.h[i] && c * b * c.inverse() == sb.h[i]) conj[i] = c;
      }
    return true;
  }

  void twist(const std::vector<int>& disk, const std::vector<Oct>& conj, Oct h) {
    for (std::size_t i = 0; i < disk.size(); ++i) {
      const Oct r = saved[i] * (conj[i] * h * conj[i].inverse()).inverse();  // R' = R h_i^-1
      f.matching[disk[i]] = r;
      f.matching[m.opposite[disk[i]]] = r.inverse();
    }
  }

  // Tries the 23 twists of one disk and keeps the best that lowers the potential.
  bool try_disk(const std::vector<int>& disk) {
    if (!transports(disk, conj)) return false;
    // The inner edge of a two-triangle disk keeps its holonomy under a twist of the flat
    // section, but not its angle defect (valence 4 or 8 with an identity holonomy, edge_type.h):
    // it is re-evaluated with the boundary edges.
    boundary = disk_boundary_edges(m, disk);
    for (int h : disk)
      for (int e : half_face_edges(m, h))
        if (std::find(boundary.begin(), boundary.end(), e) == boundary.end()) boundary.push_back(e);
    saved.clear();
    for (int h : disk) saved.push_back(f.matching[h]);
    long best = 0;
    int best_id = 0;
    for (int id = 1; id < Oct::order; ++id) {
      twist(disk, conj, Oct::from_id(id));
      const long d = evaluate(best);
      if (d < best) best = d, best_id = id, best_now = now, best_verts = verts, best_vnew = vnew;
      restore(disk);
    }
    if (best >= 0) return false;
    twist(disk, conj, Oct::from_id(best_id));
    p.commit(boundary, best_now, best_verts, best_vnew);
    return true;
  }

  // One random twist of the triangle h (R' = R g^-1, disk_twist.h), kept by the Metropolis rule
  // at temperature T: accepted when d <= -T ln u, with u drawn first so that hopeless twists are
  // rejected from the kept costs (cached_bound), then from the holonomies (lower_bound), before
  // any edge type is computed. Most proposals end at the first test.
  bool try_random(int h, double T, Rng& rng) {
    const Oct g = Oct::from_id(1 + rng.below(Oct::order - 1));
    const double u = rng.uniform();
    const long limit = std::max(0L, u > 0 ? static_cast<long>(std::floor(-T * std::log(u))) : 1000000L);
    if (cached_bound(half_face_edges(m, h)) > limit) return false;
    saved.assign(1, f.matching[h]);
    set_matching(m, f, h, saved[0] * g.inverse());
    if (evaluate(limit + 1) <= limit) {
      p.commit(boundary, now, verts, vnew);
      return true;
    }
    restore(std::span<const int>(&h, 1));
    return false;
  }
};

// Keeps the frames following the matchings the twists edit (`follow_frames`): the stars of a
// twisted triangle's vertices are marked, and flush() runs Algorithm 5 sweeps (nearest signs,
// the repair's projection: frame_smoothing.h) on the marked tetrahedra alone, the others held
// fixed, then re-reads every edge of those tetrahedra and every vertex at them. A twist makes
// its triangle's edges singular; the frames around them must then turn, and the check reads that
// turn (an arc's index sign, an edge's valence by angle defect: docs/fields.md, "What the check
// reads from the frames"). Without it the readings at edited faces are of frames that no
// longer realize their matchings.
struct FrameFollower {
  const TetMesh& m;
  OctField& f;
  Potential& p;
  int sweeps;
  std::vector<char> marked;
  std::vector<int> tets;

  void mark(int h) {
    if (sweeps <= 0) return;
    for (int v : m.half_face_vertices(h))
      for (int t : vertex_tets(m, v))
        if (!marked[t]) marked[t] = 1, tets.push_back(t);
  }

  void flush() {
    if (tets.empty()) return;
    std::sort(tets.begin(), tets.end());
    locally_aligned_smooth_tets(m, f.matching, f.frames, tets, sweeps,
                                [this](int t, const Quat& q) { return project_to_constrained_faces(m, t, q); });
    std::vector<int> edges, verts;
    for (int t : tets) {
      marked[t] = 0;
      edges.insert(edges.end(), m.tet_edges[t].begin(), m.tet_edges[t].end());
      verts.insert(verts.end(), m.tets[t].begin(), m.tets[t].end());
    }
    tets.clear();
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::sort(verts.begin(), verts.end());
    verts.erase(std::unique(verts.begin(), verts.end()), verts.end());
    for (int e : edges) p.edge[e] = edge_state(m, f, e);
    const std::vector<int> none;
    const std::vector<EdgeState> no_states;
    for (int v : verts) p.vcost[v] = p.vertex_cost(v, none, no_states);
  }
};

}  // namespace

long tightening_potential(const TetMesh& m, const OctField& f, const SignatureTable& table,
                          const TighteningOptions& o) {
  return Potential(m, f, table, o).total();
}

TighteningReport tighten_arcs(const TetMesh& m, OctField& f, const SignatureTable& table,
                              const TighteningOptions& o) {
  TighteningReport r;
  Potential p(m, f, table, o);
  r.potential_before = p.total();
  Twister tw{m, f, p, {}, {}, {}, {}, {}, {}, {}, {}, {}};
  FrameFollower follow{m, f, p, o.follow_sweeps, std::vector<char>(m.num_tets(), 0), {}};
  auto dirty = [&](const std::array<int, 3>& tri) {
    for (int e : tri)
      if (p.edge[e].cost) return true;
    return false;
  };
  // The twistable faces, one half-face each, listed once: every sweep and refresh reads them.
  std::vector<int> faces;
  for (int h = 0; h < m.num_half_faces(); ++h)
    if (h < m.opposite[h] && twistable_face(m, h)) faces.push_back(h);
  // Greedy sweeps until one keeps no twist (at most max_sweeps).
  auto descend = [&](bool two_triangles) {
    for (int sweep = 0, changed = 1; changed && sweep < o.max_sweeps; ++sweep, ++r.sweeps) {
      changed = 0;
      for (int h : faces) {
        if (!dirty(half_face_edges(m, h))) continue;
        if (!tw.try_disk({h})) continue;
        ++r.twists, changed = 1;
        follow.mark(h);
        follow.flush();
      }
      if (!two_triangles) continue;
      std::vector<int> ring, front, back;  // third vertices of the triangles around x, their faces
      for (int x = 0; x < m.num_edges(); ++x) {
        if (m.edge_boundary[x] || p.edge[x].cost || on_feature_curve(m, x)) continue;
        // A pair needs a dirty triangle, and every triangle at x is the exit face of a fan tet.
        const EdgeFan fan = edge_fan(m, x);
        bool any = false;
        for (int k = 0; k < fan.size() && !any; ++k) any = dirty(half_face_edges(m, fan.exits[k]));
        if (!any) continue;
        const int a = m.edges[x][0], b = m.edges[x][1];
        ring.clear();
        for (int h : fan.exits)
          for (int v : m.half_face_vertices(h))
            if (v != a && v != b) ring.push_back(v);
        front.clear(), back.clear();
        for (int v : ring) front.push_back(oriented_half_face(m, a, b, v)), back.push_back(oriented_half_face(m, b, a, v));
        for (std::size_t i = 0; i < ring.size(); ++i)
          for (std::size_t j = i + 1; j < ring.size(); ++j) {
            const int h0 = front[i], h1 = back[j];
            if (!twistable_face(m, h0) || !twistable_face(m, h1)) continue;
            if (!dirty(half_face_edges(m, h0)) && !dirty(half_face_edges(m, h1))) continue;
            if (!tw.try_disk({h0, h1})) continue;
            ++r.twists, changed = 1;
            follow.mark(h0), follow.mark(h1);
            follow.flush();
          }
      }
    }
  };
  descend(false);
  // Annealing rounds, each twice as long as the one before, while defects are left, until
  // `anneal_patience` rounds in a row fail to remove a fifth of them or the rounds allowed are
  // spent (more when few defects are left: uniform random balls still removed the last 2-8 in
  // their sixth round, docs/repair.md, "Results"): random one-triangle twists
  // at a temperature falling geometrically, on the faces near defects (refreshed every 16
  // sweeps: the defects move slowly), then a greedy descent.
  Rng rng(o.seed);
  std::vector<int> hot_faces;
  // The best state so far (fewest defects, then lowest potential): annealing may end a round
  // worse than it began, and the pass must not return a field worse than its greedy descent.
  struct Best {
    int defects;
    long potential;
    std::vector<Oct> matching;
    std::vector<Quat> frames;
    std::vector<EdgeState> edge;
    std::vector<int> vcost;
  } best{p.defects(), p.total(), f.matching, f.frames, p.edge, p.vcost};
  auto keep_best = [&] {
    const int d = p.defects();
    const long t = p.total();
    if (d < best.defects || (d == best.defects && t < best.potential))
      best = {d, t, f.matching, f.frames, p.edge, p.vcost};
  };
  const auto rounds_allowed = [&o](int defects) {
    return o.anneal_rounds + (o.anneal_rounds > 0 && defects <= o.anneal_few_defects ? o.anneal_extra_rounds : 0);
  };
  for (int defects = p.defects(), stalled = 0; r.anneals < rounds_allowed(defects) && defects > 0;) {
    const int sweeps = o.anneal_sweeps << std::min(r.anneals, 16);  // each round twice as long
    for (int k = 0; k < sweeps; ++k) {
      const double T = o.anneal_start * std::pow(o.anneal_end / o.anneal_start, k / std::max(1.0, sweeps - 1.0));
      if (k % 16 == 0) hot_faces = p.hot_faces(faces);
      for (int h : hot_faces)
        if (tw.try_random(h, T, rng)) ++r.twists, follow.mark(h);
      follow.flush();  // once per sweep: the sweep's proposals read the frames at its start
      r.proposals += static_cast<long>(hot_faces.size());
    }
    descend(o.two_triangle_disks);
    keep_best();
    ++r.anneals;
    const int left = p.defects();
    if (o.progress)
      o.progress("step (0): annealing round " + std::to_string(r.anneals) + ", " + std::to_string(left) +
                 " vertices and edges with a defect left (and " + std::to_string(p.fixed_defects()) +
                 " edges no twist can change), " + std::to_string(r.proposals) + " twists proposed");
    if (5 * left <= 4 * defects) {  // a round counts when it removes a fifth of what is left
      stalled = 0;
      defects = left;
    } else if (++stalled >= o.anneal_patience || r.anneals > o.anneal_rounds) {
      break;  // an extra round (few defects left) that removes too little ends the annealing
    }
  }
  if (p.defects() != best.defects || p.total() != best.potential) {
    f.matching = std::move(best.matching);
    f.frames = std::move(best.frames);
    p.edge = std::move(best.edge);
    p.vcost = std::move(best.vcost);
  }
  r.potential_after = p.total();
  return r;
}

}  // namespace hexable
