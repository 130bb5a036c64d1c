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

// One attempt: the edge types and the map of `mesh` carrying `field`, its seconds counted from
// `start` (a refined attempt's include the refinement).
struct Attempt {
  std::vector<EdgeType> types;
  SeamlessMap map;
  MapAttempt record;
};

Attempt attempt(const TetMesh& mesh, const OctField& field, const SeamlessMapOptions& o,
                const IntegrableProgress& progress, std::chrono::steady_clock::time_point start) {
  Attempt a;
  a.types = edge_types(mesh, field);
  a.map = seamless_map(mesh, field, a.types, o, progress);
  a.record = {mesh.num_tets(), a.map.validity.valid, seconds_since(start), a.map.validity.failure};
  return a;
}

}  // namespace

RefinedMap refined_seamless_map(const TetMesh& m, const OctField& f, const RefinementOptions& r,
                                const SeamlessMapOptions& o, const IntegrableProgress& progress,
                                const RefineProgress& on_refine) {
  RefinedMap out;
  out.mesh = m;
  out.field = f;
  Attempt first = attempt(m, f, o, progress, std::chrono::steady_clock::now());
  out.types = std::move(first.types);
  out.map = std::move(first.map);
  out.attempts.push_back(first.record);
  while (!out.map.validity.valid && out.refinements < r.max_refinements && 8.0 * out.mesh.num_tets() <= r.max_tets) {
    if (on_refine) on_refine(out.attempts.back(), 8 * out.mesh.num_tets());
    const auto t0 = std::chrono::steady_clock::now();
    TetEdit edit = refine_tets(out.mesh);
    OctField field = transfer_field(out.field, edit);
    // An attempt that cannot be computed (CHOLMOD out of memory on the larger mesh) ends the
    // refinement; the last map computed stands, and the attempt is listed with the error.
    try {
      Attempt a = attempt(edit.mesh, field, o, progress, t0);
      out.attempts.push_back(a.record);
      out.mesh = std::move(edit.mesh);
      out.field = std::move(field);
      out.types = std::move(a.types);
      out.map = std::move(a.map);
      ++out.refinements;
    } catch (const Error& e) {
      out.attempts.push_back({edit.mesh.num_tets(), false, seconds_since(t0), std::string("not computed: ") + e.what()});
      break;
    }
  }
  return out;
}

}  // namespace hexable
