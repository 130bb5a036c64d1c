// Benchmarks of the field layer (docs/performance.md): the singularity graph of a uniform random
// field (the thesis's stress test, Fig. 7.19) on about 1M tetrahedra, and its parts. The mesh is
// a jittered 35x35x34 hex grid split into 24 tetrahedra per hexahedron (999,600 tetrahedra).
#include <benchmark/benchmark.h>

#include "core/field/random_field.h"
#include "core/field/singularity_graph.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"

namespace {
using namespace hexable;

struct Fixture {
  HexSplit split;
  OctField field;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    const HexMesh h = jittered_grid(35, 35, 34, 0.2, 3);
    Fixture x{split_hexes(h.points, h.hexes), {}};
    x.field = field_from_frames(x.split.mesh, uniform_random_frames(x.split.mesh.num_tets(), 42));
    return x;
  }();
  return f;
}

void BM_FieldSingularityGraph(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(field_singularity_graph(f.split.mesh, f.field));
  state.counters["tets"] = f.split.mesh.num_tets();
  state.counters["edges"] = f.split.mesh.num_edges();
}
BENCHMARK(BM_FieldSingularityGraph)->Unit(benchmark::kMillisecond);

// The same into one FieldGraph kept across calls (its arrays reused: no fresh pages).
void BM_FieldSingularityGraphReused(benchmark::State& state) {
  const Fixture& f = fixture();
  FieldGraph g;
  for (auto _ : state) {
    field_singularity_graph(f.split.mesh, f.field, {}, g);
    benchmark::DoNotOptimize(g.arcs.data());
  }
}
BENCHMARK(BM_FieldSingularityGraphReused)->Unit(benchmark::kMillisecond);

// With the vertex-type tables: every node looked up (core/field/node_type.h).
void BM_FieldSingularityGraphTyped(benchmark::State& state) {
  const Fixture& f = fixture();
  static const SignatureTable table = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types");
  for (auto _ : state) benchmark::DoNotOptimize(field_singularity_graph(f.split.mesh, f.field, table));
}
BENCHMARK(BM_FieldSingularityGraphTyped)->Unit(benchmark::kMillisecond);

void BM_EdgeTypes(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(edge_types(f.split.mesh, f.field));
}
BENCHMARK(BM_EdgeTypes)->Unit(benchmark::kMillisecond);

void BM_DerivedMatchings(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(field_from_frames(f.split.mesh, f.field.frames));
}
BENCHMARK(BM_DerivedMatchings)->Unit(benchmark::kMillisecond);

void BM_BuildTetMesh(benchmark::State& state) {
  const TetMesh& m = fixture().split.mesh;
  for (auto _ : state) benchmark::DoNotOptimize(build_tet_mesh(m.points, m.tets));
}
BENCHMARK(BM_BuildTetMesh)->Unit(benchmark::kMillisecond)->Iterations(1);
}  // namespace

BENCHMARK_MAIN();
