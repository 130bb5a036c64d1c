#include "core/param/seamless/refined_map.h"

#include <chrono>

#include "core/field/field_transfer.h"
#include "core/mesh/tet_edit.h"

namespace hexable {

RefinedMap refined_seamless_map(const TetMesh& m, const OctField& f, const RefinementOptions& r,
                                const SeamlessMapOptions& o, const IntegrableProgress& progress) {
  RefinedMap out;
  out.mesh = m;
  out.field = f;
  for (;;) {
    const auto start = std::chrono::steady_clock::now();
    out.types = edge_types(out.mesh, out.field);
    out.map = seamless_map(out.mesh, out.field, out.types, o, progress);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.attempts.push_back({out.mesh.num_tets(), out.map.validity.valid, seconds, out.map.validity.failure});
    if (out.map.validity.valid || out.refinements >= r.max_refinements ||
        8.0 * out.mesh.num_tets() > r.max_tets)
      return out;
    TetEdit edit = refine_tets(out.mesh);
    out.field = transfer_field(out.field, edit);
    out.mesh = std::move(edit.mesh);
    ++out.refinements;
  }
}

}  // namespace hexable
