// Benchmarks of the seamless map (docs/performance.md, "Seamless map"): the whole pipeline of
// core/param/seamless/seamless_map.h (rows, integrable Jacobian optimisation, integration,
// validity) on hex-induced fields of jittered pillowed grids (seed 7) of growing size, the
// largest about 100k tetrahedra.
#include <benchmark/benchmark.h>

#include "core/mesh/generate/distort.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/hex_to_tet.h"
#include "core/param/seamless/seamless_map.h"

namespace {
using namespace hexable;

// The jitter of the rows of docs/performance.md ("Seamless map") for each size: at 16 pillow
// layers the cells are thin enough that a jitter of 0.1 inverts hexahedra.
double jitter_of(int n) { return n <= 3 ? 0.03 : n <= 6 ? 0.1 : n <= 10 ? 0.02 : 0.01; }

HexSplit field_of(int n) {
  Rng rng(7);
  const HexMesh h = jittered(random_pillow(structured_grid(n, n, n), rng, n), rng, jitter_of(n));
  return split_hexes(h.points, h.hexes);
}

void BM_SeamlessMap(benchmark::State& state) {
  const HexSplit s = field_of(static_cast<int>(state.range(0)));
  const OctField f{s.frames, s.matching};
  const std::vector<EdgeType> types = edge_types(s.mesh, f);
  SeamlessMap last;
  for (auto _ : state) last = seamless_map(s.mesh, f, types);
  state.counters["tets"] = s.mesh.num_tets();
  state.counters["newton"] = last.optimisation.newton_steps;
  state.counters["stages"] = last.optimisation.stages;
  state.counters["refits"] = last.optimisation.refits;
  state.counters["full_steps"] = last.optimisation.full_steps;
  state.counters["factorizations"] = last.optimisation.factorizations;
  state.counters["valid"] = last.validity.valid;
}
BENCHMARK(BM_SeamlessMap)->Arg(3)->Arg(6)->Arg(10)->Arg(16)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
}  // namespace

BENCHMARK_MAIN();
