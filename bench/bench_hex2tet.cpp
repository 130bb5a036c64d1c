// Benchmarks of the hex-induced field (docs/performance.md, "Hex-induced fields"): the 24-tet
// split with exact matchings and aligned frames, and the field singularity graph of the result,
// on a pillowed 34x34x34 grid twisted by 1 rad and jittered (about a million tetrahedra; seed 7).
#include <benchmark/benchmark.h>

#include "core/field/singularity_graph.h"
#include "core/mesh/generate/distort.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/hex_to_tet.h"

namespace {
using namespace hexable;

const HexMesh& hex_mesh() {
  static const HexMesh h = [] {
    Rng rng(7);
    return jittered(twisted(random_pillow(structured_grid(34, 34, 34), rng, 2000), 1.0), rng, 0.15);
  }();
  return h;
}

const HexSplit& split() {
  static const HexSplit s = split_hexes(hex_mesh().points, hex_mesh().hexes);
  return s;
}

void BM_SplitHexes(benchmark::State& state) {
  const HexMesh& h = hex_mesh();
  for (auto _ : state) benchmark::DoNotOptimize(split_hexes(h.points, h.hexes));
  state.counters["hexes"] = static_cast<double>(h.hexes.size());
  state.counters["tets"] = split().mesh.num_tets();
}
BENCHMARK(BM_SplitHexes)->Unit(benchmark::kMillisecond);

void BM_HexInducedGraph(benchmark::State& state) {
  const HexSplit& s = split();
  const OctField f{s.frames, s.matching};
  for (auto _ : state) benchmark::DoNotOptimize(field_singularity_graph(s.mesh, f));
  state.counters["tets"] = s.mesh.num_tets();
}
BENCHMARK(BM_HexInducedGraph)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
