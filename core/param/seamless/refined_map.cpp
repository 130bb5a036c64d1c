#include "core/param/seamless/refined_map.h"

#include <chrono>

#include "core/field/field_transfer.h"
#include "core/mesh/tet_edit.h"
#include "core/util/error.h"

namespace hexable {

namespace {
double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

RefinedMap refined_seamless_map(const TetMesh& m, const OctField& f, const RefinementOptions& r,
                                const SeamlessMapOptions& o, const IntegrableProgress& progress,
                                const RefineProgress& on_refine) {
  RefinedMap out;
  out.mesh = m;
  out.field = f;
  const auto start = std::chrono::steady_clock::now();  // an attempt's seconds include its edge types
  out.types = edge_types(m, f);
  out.map = seamless_map(m, f, out.types, o, progress);
  out.attempts.push_back({m.num_tets(), out.map.validity.valid, seconds_since(start), out.map.validity.failure});
  while (!out.map.validity.valid && out.refinements < r.max_refinements && 8.0 * out.mesh.num_tets() <= r.max_tets) {
    if (on_refine) on_refine(out.attempts.back(), 8 * out.mesh.num_tets());
    const auto t0 = std::chrono::steady_clock::now();
    TetEdit edit = refine_tets(out.mesh);
    OctField field = transfer_field(out.field, edit);
    // An attempt that cannot be computed (CHOLMOD out of memory on the larger mesh) ends the
    // refinement; the last map computed stands, and the attempt is listed with the error.
    try {
      std::vector<EdgeType> types = edge_types(edit.mesh, field);
      SeamlessMap map = seamless_map(edit.mesh, field, types, o, progress);
      out.attempts.push_back({edit.mesh.num_tets(), map.validity.valid, seconds_since(t0), map.validity.failure});
      out.mesh = std::move(edit.mesh);
      out.field = std::move(field);
      out.types = std::move(types);
      out.map = std::move(map);
      ++out.refinements;
    } catch (const Error& e) {
      out.attempts.push_back({edit.mesh.num_tets(), false, seconds_since(t0), std::string("not computed: ") + e.what()});
      break;
    }
  }
  return out;
}

}  // namespace hexable
