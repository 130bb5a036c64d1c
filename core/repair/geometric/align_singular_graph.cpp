#include "core/repair/geometric/align_singular_graph.h"

namespace hexable {

void AlignReport::add(const AlignReport& r) {
  if (calls == 0) {
    energy_before = r.energy_before;
    distortion_before = r.distortion_before;
    quality_before = r.quality_before;
  }
  calls += r.calls;
  relocation_sweeps += r.relocation_sweeps, relocation_moves += r.relocation_moves;
  improvement_sweeps += r.improvement_sweeps, improvement_moves += r.improvement_moves;
  singular_vertices = r.singular_vertices, movable_singular = r.movable_singular;
  energy_after = r.energy_after;
  distortion_after = r.distortion_after;
  quality_after = r.quality_after;
}

AlignReport align_singular_graph(TetMesh& m, const OctField& f, const SignatureTable& table, const Meshability& now,
                                 const AlignOptions& o) {
  AlignReport r;
  r.calls = 1;
  r.quality_before = tet_quality(m);
  if (o.relocation_sweeps > 0) {
    const RelocationReport rel = relocate_singular_vertices(m, f, table, now, o.relocation_sweeps, o.weights);
    r.relocation_sweeps = rel.sweeps, r.relocation_moves = rel.moves;
    r.singular_vertices = rel.singular_vertices, r.movable_singular = rel.movable;
    r.energy_before = rel.energy_before, r.energy_after = rel.energy_after;
  }
  if (o.improvement_sweeps > 0) {
    const SmoothingReport s = smooth_tet_mesh(m, f, table, singular_region(m, now.graph.types, o.rings), o.improvement_sweeps);
    r.improvement_sweeps = s.sweeps, r.improvement_moves = s.moves;
    r.distortion_before = s.energy_before, r.distortion_after = s.energy_after;
  }
  r.quality_after = tet_quality(m);
  return r;
}

}  // namespace hexable
