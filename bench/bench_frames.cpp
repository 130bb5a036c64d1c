// Frames for fixed matchings (core/field/frames/fixed_matching_frames.h, thesis 5.1.4): the
// matchings of hex-induced fields (hex_to_tet) in a random gauge with frames perturbed by 30
// degrees, so the frames must be found again from the matchings and the geometry: a jittered
// grid (no singular edge; 24 tetrahedra per hexahedron, 98k at range 16, docs/performance.md, "Frames for
// fixed matchings": the target is < 2 s on one core), and a valence-5 edge fan with `range`
// layers (a singular edge through the whole mesh).
#include <benchmark/benchmark.h>

#include <cmath>
#include <map>

#include "core/field/frames/field_frames.h"
#include "core/field/frames/frame_report.h"
#include "core/field/random_field.h"
#include "core/mesh/generate/edge_fan.h"
#include "core/mesh/generate/grid.h"

namespace {

struct Input {
  hexable::TetMesh mesh;
  hexable::OctField field;
};

Input perturbed(const hexable::HexMesh& cells, std::uint64_t seed) {
  hexable::PerturbedHexField p = hexable::perturbed_hex_field(cells, 30 * M_PI / 180, seed);
  return {std::move(p.mesh), std::move(p.field)};
}

void run(benchmark::State& state, const Input& in) {
  hexable::FixedFrameStats stats;
  int disagreeing = 0;
  for (auto _ : state) {
    hexable::OctField f = in.field;
    stats = hexable::recompute_frames(in.mesh, f);
    disagreeing = static_cast<int>(hexable::frame_agreement(in.mesh, f).disagreeing_faces.size());
    benchmark::DoNotOptimize(f.frames.data());
  }
  state.counters["tets"] = in.mesh.num_tets();
  state.counters["disagreeing"] = disagreeing;
  state.counters["lbfgs_iterations"] = stats.lbfgs_iterations;
}

void BM_FramesGrid(benchmark::State& state) {
  static std::map<int, Input> cache;
  const int n = static_cast<int>(state.range(0));
  if (!cache.count(n)) cache.emplace(n, perturbed(hexable::jittered_grid(n, n, n, 0.2, 5), 1));
  run(state, cache.at(n));
}
BENCHMARK(BM_FramesGrid)->Arg(10)->Arg(16)->Unit(benchmark::kMillisecond);

void BM_FramesEdgeFan(benchmark::State& state) {
  static std::map<int, Input> cache;
  const int n = static_cast<int>(state.range(0));
  if (!cache.count(n)) cache.emplace(n, perturbed(hexable::hex_edge_fan(5, n), 1));
  run(state, cache.at(n));
}
BENCHMARK(BM_FramesEdgeFan)->Arg(4)->Arg(12)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
