// Benchmark of the one-ring seamless-map test (core/param/one_ring.h, docs/meshability.md) over
// the singular and feature vertices (`--vertices singular`) of a hex-induced field of about 100k
// tetrahedra: a 16x16x16 grid with 3 pillows (random_pillow, seed 5), split into 24 tetrahedra
// per hexahedron. The target (docs/performance.md): under 30 s on one core. Threads: the
// benchmark argument (OpenMP over vertices; results do not depend on it).
#include <benchmark/benchmark.h>
#include <omp.h>

#include "core/field/singularity_graph.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/hex_to_tet.h"
#include "core/param/one_ring.h"
#include "core/param/one_ring_vertices.h"

namespace {
using namespace hexable;

struct Fixture {
  HexSplit split;
  OctField field;
  std::vector<EdgeType> types;
  std::vector<int> vertices;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Rng rng(5);
    const HexMesh h = random_pillow(structured_grid(16, 16, 16), rng, 3);
    Fixture x{split_hexes(h.points, h.hexes), {}, {}, {}};
    x.field = OctField{x.split.frames, x.split.matching};
    const FieldGraph g = field_singularity_graph(x.split.mesh, x.field);
    x.types = g.types;
    x.vertices = one_ring_vertices(x.split.mesh, g, OneRingVertices::singular);
    return x;
  }();
  return f;
}

void BM_OneRingSingularVertices(benchmark::State& state) {
  const Fixture& f = fixture();
  const int threads = omp_get_max_threads();
  omp_set_num_threads(static_cast<int>(state.range(0)));
  int passed = 0;
  for (auto _ : state) {
    const auto results = one_ring_tests(f.split.mesh, f.field, f.types, f.vertices);
    passed = 0;
    for (const OneRingResult& r : results) passed += r.passed;
    benchmark::DoNotOptimize(passed);
  }
  omp_set_num_threads(threads);
  state.counters["tets"] = f.split.mesh.num_tets();
  state.counters["vertices"] = static_cast<double>(f.vertices.size());
  state.counters["passed"] = passed;
}
BENCHMARK(BM_OneRingSingularVertices)->Arg(1)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
