#include "core/repair/geometric/edge_flip.h"

#include "core/field/edge_type.h"
#include "core/repair/edits/edge_collapse.h"
#include "core/util/error.h"

namespace hexable {

std::string field_flip_refusal(const TetMesh& m, const OctField& f, int e) {
  std::string why = flip_refusal(m, e);
  if (why.empty() && !(holonomy(m, f, e) == Oct::identity())) why = edge_name(e) + " is singular";
  return why;
}

void flip_mesh_edges(TetMesh& m, OctField& f, const std::vector<int>& edges) {
  if (edges.empty()) return;
  // Charts v'_k = g_k v_k with g_k the inverse of the transport from the first fan tetrahedron:
  // every matching inside the fan becomes the identity (change_gauge, oct_field.h).
  std::vector<Oct> g(m.num_tets());
  for (int e : edges) {
    const std::string why = field_flip_refusal(m, f, e);
    if (!why.empty()) throw Error("3-2 flip: " + why);
    const EdgeFan fan = edge_fan(m, e);
    for (int k = 1; k < fan.size(); ++k) g[fan.tets[k]] = fan_transport(m, f, e, 0, k).inverse();
  }
  const OctField gauged = change_gauge(m, f, g);
  TetEdit edit = flip_edges_3_2(m, edges);
  f = transfer_field(gauged, edit);
  m = std::move(edit.mesh);
}

}  // namespace hexable
