#include "core/repair/geometric/align_singular_graph.h"

namespace hexable {

AlignOptions thesis_align_options() {
  AlignOptions o;
  o.relocation_sweeps = 3;
  o.improvement_sweeps = 2;
  o.mesh_edits = true;
  o.guard = false;
  o.weights.min_quality = 0.1;
  return o;
}

void AlignReport::add(const AlignReport& r) {
  if (calls == 0) {
    energy_before = r.energy_before;
    distortion_before = r.distortion_before;
    quality_before = r.quality_before;
  }
  calls += r.calls;
  relocation_sweeps += r.relocation_sweeps, relocation_moves += r.relocation_moves;
  improvement_sweeps += r.improvement_sweeps, improvement_moves += r.improvement_moves;
  splits += r.splits, flips += r.flips;
  repulsion_vertices = r.repulsion_vertices;
  singular_vertices = r.singular_vertices, movable_singular = r.movable_singular;
  energy_after = r.energy_after;
  distortion_after = r.distortion_after;
  quality_after = r.quality_after;
}

AlignReport align_singular_graph(TetMesh& m, OctField& f, const SignatureTable& table, const Meshability& now,
                                 const AlignOptions& o) {
  AlignReport r;
  r.calls = 1;
  r.quality_before = tet_quality(m);
  if (o.relocation_sweeps > 0) {
    const RelocationReport rel = relocate_singular_vertices(m, f, table, now, o.relocation_sweeps, o.weights, o.guard);
    r.relocation_sweeps = rel.sweeps, r.relocation_moves = rel.moves;
    r.singular_vertices = rel.singular_vertices, r.movable_singular = rel.movable;
    r.energy_before = rel.energy_before, r.energy_after = rel.energy_after;
    r.repulsion_vertices = rel.repulsion_vertices;
  }
  if (o.improvement_sweeps > 0 || o.mesh_edits) {
    ImprovementOptions io;
    io.smoothing_sweeps = o.improvement_sweeps;
    io.splits = io.flips = o.mesh_edits;
    io.max_splits = o.max_splits;
    io.guard = o.guard;
    const ImprovementReport i = improve_tet_mesh(m, f, table, singular_region(m, now.graph.types, o.rings), io);
    r.splits = i.splits, r.flips = i.flips;
    r.improvement_sweeps = i.smoothing.sweeps, r.improvement_moves = i.smoothing.moves;
    r.distortion_before = i.smoothing.energy_before, r.distortion_after = i.smoothing.energy_after;
  }
  r.quality_after = tet_quality(m);
  return r;
}

}  // namespace hexable
