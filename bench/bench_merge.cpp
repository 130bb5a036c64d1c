// Benchmarks of chart merging (docs/performance.md): the matchings of a hex-induced input of
// about 300k tetrahedra, those of tet-split hex meshes (interior nodes), and the eigen-relaxed
// frames of about 100k; the figures and their targets are in docs/performance.md.
#include <benchmark/benchmark.h>

#include <map>

#include "core/cgal/random_hex_mesh.h"
#include "core/merge/chart_merging.h"
#include "core/merge/frames.h"
#include "core/merge/from_hex.h"
#include "core/mesh/generate/grid.h"

namespace {

const hexable::HexMergeInput& input(int n) {
  static std::map<int, hexable::HexMergeInput> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    const hexable::HexMesh c = hexable::jittered_grid(n, n, n, 0.2, 5);
    it = cache.emplace(n, hexable::merge_problem_from_hex({c.points, c.hexes})).first;
  }
  return it->second;
}

void BM_Matchings(benchmark::State& state) {
  const auto& in = input(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const hexable::MergeResult r = hexable::determine_matchings(in.problem);
    if (r.status != hexable::MergeStatus::feasible) state.SkipWithError("infeasible");
    benchmark::DoNotOptimize(r.matching.data());
  }
  state.counters["tets"] = in.problem.mesh.num_tets();
}
BENCHMARK(BM_Matchings)->Arg(10)->Arg(23)->Unit(benchmark::kMillisecond);

// Hex meshes with interior nodes everywhere: the 4-hexahedra split of the Delaunay mesh of n
// random points (seed 1), where the search needs decidable patches (probing) and a few branches.
void BM_MatchingsTetSplit(benchmark::State& state) {
  static std::map<int, hexable::HexMergeInput> cache;
  const int n = static_cast<int>(state.range(0));
  if (!cache.count(n)) {
    hexable::Rng rng(1);
    cache.emplace(n, hexable::merge_problem_from_hex(hexable::random_tet_split(rng, n)));
  }
  const auto& in = cache.at(n);
  long branches = 0;
  for (auto _ : state) {
    const hexable::MergeResult r = hexable::determine_matchings(in.problem);
    if (r.status != hexable::MergeStatus::feasible) state.SkipWithError("infeasible");
    branches = r.branches;
    benchmark::DoNotOptimize(r.matching.data());
  }
  state.counters["tets"] = in.problem.mesh.num_tets();
  state.counters["branches"] = static_cast<double>(branches);
}
BENCHMARK(BM_MatchingsTetSplit)->Arg(12)->Unit(benchmark::kMillisecond);

void BM_EigenFrames(benchmark::State& state) {
  const auto& in = input(static_cast<int>(state.range(0)));
  const hexable::MergeResult r = hexable::determine_matchings(in.problem);
  for (auto _ : state) {
    const auto q = hexable::eigen_frames(in.problem, r.matching);
    benchmark::DoNotOptimize(q.data());
  }
  state.counters["tets"] = in.problem.mesh.num_tets();
}
BENCHMARK(BM_EigenFrames)->Arg(10)->Arg(16)->Unit(benchmark::kMillisecond);

void BM_AveragingFrames(benchmark::State& state) {
  const auto& in = input(static_cast<int>(state.range(0)));
  const hexable::MergeResult r = hexable::determine_matchings(in.problem);
  for (auto _ : state) {
    const auto q = hexable::smooth_frames(in.problem, r.matching, 30);
    benchmark::DoNotOptimize(q.data());
  }
  state.counters["tets"] = in.problem.mesh.num_tets();
}
BENCHMARK(BM_AveragingFrames)->Arg(16)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
