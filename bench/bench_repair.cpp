// Benchmarks of the frame field correction (docs/performance.md, "Frame field repair"): the
// meshability check and the whole driver (core/operations/correction_driver.h) on smooth random
// fields over jittered split hex grids of 6k to 300k tetrahedra, the sizes of thesis Table 7.1.
// One thread is the thesis's setting; run with OMP_NUM_THREADS=1 to compare.
#include <benchmark/benchmark.h>

#include <map>

#include "core/field/random_field.h"
#include "core/mesh/hex_fixtures.h"
#include "core/mesh/hex_to_tet.h"
#include "core/operations/correction_driver.h"

namespace {
using namespace hexable;

// n x n x n hexes, 24 tetrahedra each: n = 6, 10, 23 give 5,184, 24,000 and 292,008 tetrahedra.
const HexSplit& grid(int n) {
  static std::map<int, HexSplit> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    const HexCells h = hex_grid(n, n, n, 0.2, 5);
    it = cache.emplace(n, split_hexes(h.points, h.hexes)).first;
  }
  return it->second;
}

const SignatureTable& table() {
  static const SignatureTable t = load_interior_signatures(HEXABLE_DATA_DIR "/vertex_types/interior.json");
  return t;
}

void BM_MeshabilityCheck(benchmark::State& state) {
  const TetMesh& m = grid(static_cast<int>(state.range(0))).mesh;
  const OctField f = field_from_frames(m, smooth_random_frames(m, 7));
  for (auto _ : state) benchmark::DoNotOptimize(check_meshability(m, f, table()));
  state.counters["tets"] = m.num_tets();
}
BENCHMARK(BM_MeshabilityCheck)->Arg(6)->Arg(10)->Arg(23)->Unit(benchmark::kMillisecond);

void BM_CorrectSmoothRandomField(benchmark::State& state) {
  const TetMesh& m = grid(static_cast<int>(state.range(0))).mesh;
  const OctField start = field_from_frames(m, smooth_random_frames(m, 7));
  CorrectionReport r;
  for (auto _ : state) {
    OctField f = start;
    TetMesh mesh = m;
    r = correct_field(mesh, f, table());
    benchmark::DoNotOptimize(f);
  }
  state.counters["tets"] = m.num_tets();
  state.counters["before_bad_vertices"] = r.before.non_meshable_vertices;
  state.counters["after_bad_vertices"] = r.after.non_meshable_vertices;
}
BENCHMARK(BM_CorrectSmoothRandomField)->Arg(6)->Arg(10)->Arg(23)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
