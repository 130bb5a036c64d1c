#include "core/repair/defects/node_decomposition.h"

#include <algorithm>
#include <map>

#include "core/repair/edits/arc_zip.h"
#include "core/repair/defects/dual_path_search.h"
#include "core/repair/edits/edge_collapse.h"
#include "core/mesh/feature_tags.h"
#include "core/repair/check/local_check.h"
#include "core/repair/check/meshability.h"

namespace hexable {

namespace {

// Interior admissible edges at v off feature curves, in id order.
std::vector<int> singular_edges_at(const TetMesh& m, const OctField& f, int v) {
  std::vector<int> out;
  for (int t : vertex_tets(m, v)) {
    for (int i = 0; i < 6; ++i) {
      const int e = m.tet_edges[t][i];
      if (m.edges[e][0] != v && m.edges[e][1] != v) continue;
      if (m.edge_boundary[e] || on_feature_curve(m, e)) continue;
      if (edge_type(m, f, e).kind == EdgeKind::admissible) out.push_back(e);
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void restore(const TetMesh& m, OctField& f, const std::vector<int>& disk, const std::vector<Oct>& saved) {
  for (std::size_t i = 0; i < disk.size(); ++i) {
    f.matching[disk[i]] = saved[i];
    f.matching[m.opposite[disk[i]]] = saved[i].inverse();
  }
}

// Tries the disks the search found for every singular edge at v: twists the disk so that
// `zero_edge(partner)` becomes regular and keeps the first result `accept` approves.
template <class Accept>
RepairOutcome detach(const TetMesh& m, OctField& f, int v, const SignatureTable& table, const DecompositionOptions& o,
                     PartnerKind kind, Accept accept) {
  RepairOutcome out;
  const std::vector<int> singular = singular_edges_at(m, f, v);
  if (singular.size() < 2) {
    out.reason = vert_name(v) + ": fewer than two interior singular edges off feature curves";
    return out;
  }
  int tried = 0, partners = 0;
  std::map<int, LocalCounts> before_at;  // per vertex, on the unchanged field (twists are undone)
  auto counts_before = [&](const std::vector<int>& verts) {
    LocalCounts c;
    for (int w : verts) {
      if (!before_at.count(w)) before_at[w] = local_counts(m, f, {w}, table);
      c.non_meshable += before_at[w].non_meshable;
      c.zipper += before_at[w].zipper;
    }
    return c;
  };
  for (int e0 : singular) {
    for (const PartnerPath& p : find_partners(m, f, v, e0, kind, o.cone_deg)) {
      ++partners;
      for (std::size_t d = 0; d < p.disks.size() && tried < o.max_candidates; ++d) {
        const std::vector<int>& disk = p.disks[d];
        std::vector<int> verts = {v};
        verts.insert(verts.end(), p.paths[d].begin(), p.paths[d].end());
        const std::vector<int> boundary = disk_boundary_edges(m, disk);
        const int edges_before = count_edge_defects(m, f, boundary);
        std::vector<Oct> saved;
        for (int h : disk) saved.push_back(f.matching[h]);
        // Arcs: e0 becomes regular (and e1 with it); zipper pairs: the partner is zipped into e0.
        const TwistOutcome z = zip_arc(m, f, disk, kind == PartnerKind::continuation ? e0 : p.partner);
        if (!z.ok) continue;
        ++tried;
        // Cheap conditions first (both edges leave v, no new edge defect), then the star checks.
        const bool detached = edge_type(m, f, e0).kind == EdgeKind::regular &&
                              edge_type(m, f, p.partner).kind == EdgeKind::regular &&
                              count_edge_defects(m, f, boundary) <= edges_before;
        if (detached) {
          const LocalCounts after = local_counts(m, f, verts, table);
          restore(m, f, disk, saved);
          const LocalCounts before = counts_before(verts);
          if (accept(before, after)) {
            zip_arc(m, f, disk, kind == PartnerKind::continuation ? e0 : p.partner);
            out.repaired = true;
            out.changed_edges = z.changed_edges;
            return out;
          }
        } else {
          restore(m, f, disk, saved);
        }
      }
    }
  }
  out.reason = vert_name(v) + ": " + std::to_string(partners) +
               (kind == PartnerKind::continuation ? " continuing" : " zipper") + " partner edges found in the cone, " +
               std::to_string(tried) + " disks twisted, none lowers the non-meshable vertices of the one-ring";
  return out;
}

}  // namespace

RepairOutcome detach_singular_arc(const TetMesh& m, OctField& f, int v, const SignatureTable& table,
                                  const DecompositionOptions& o) {
  return detach(m, f, v, table, o, PartnerKind::continuation,
                [](const LocalCounts& b, const LocalCounts& a) { return a.non_meshable < b.non_meshable; });
}

RepairOutcome detach_zipper_node(const TetMesh& m, OctField& f, int v, const SignatureTable& table,
                                 const DecompositionOptions& o) {
  return detach(m, f, v, table, o, PartnerKind::zipper, [](const LocalCounts& b, const LocalCounts& a) {
    return a.other() < b.other() && a.non_meshable <= b.non_meshable;
  });
}

}  // namespace hexable
