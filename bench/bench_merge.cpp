// Benchmarks of chart merging (docs/performance.md): the matchings of a hex-induced input of
// about 300k tetrahedra, those of tet-split hex meshes (interior nodes), the eigen-relaxed
// frames of about 100k, and the whole `merge` of libSCOF inputs made from field graphs on meshes
// that are no hex splits: Delaunay boxes and repaired aligned fields of HexMe (16k-57k
// tetrahedra); the figures and their targets are in docs/performance.md.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>

#include "core/cgal/delaunay.h"
#include "core/cgal/random_hex_mesh.h"
#include "core/field/sh/aligned_field.h"
#include "core/merge/inputs/field_graph_input.h"
#include "core/merge/inputs/from_field.h"
#include "core/merge/io/libscof.h"
#include "core/merge/merge_pipeline.h"
#include "core/merge/solver/chart_merging.h"
#include "core/merge/frames/frames.h"
#include "core/merge/problem/renumber.h"
#include "core/merge/inputs/from_hex.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/tet_edit.h"
#include "core/mesh/tet_mesh_io.h"
#include "core/repair/correction_driver.h"
#include "bench/support/hexme_dir.h"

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

// A whole `merge` (read, precheck, splits, matchings, frames, graph check) of the libSCOF text of
// a field's graph with the field's own constraints (core/merge/inputs/from_field.h), read each iteration.
// `renumber` > 0 solves it under that numbering (merging.md, "Numbering").
void merge_libscof(benchmark::State& state, const std::string& text, std::uint64_t renumber = 0,
                   const hexable::MergeOptions& options = {}) {
  static const hexable::VertexTypeTable table = hexable::VertexTypeTable::load(HEXABLE_DATA_DIR "/vertex_types");
  hexable::MergeRun r;
  for (auto _ : state) {
    hexable::MergeProblem p = hexable::read_libscof_text(text, "bench.ovm");
    if (renumber) p = hexable::renumber(p, renumber);
    r = hexable::run_merge(p, options, hexable::FrameMethod::eigen, &table);
    if (!r.feasible()) state.SkipWithError("not merged");
  }
  state.counters["tets"] = r.problem.mesh.num_tets();
  state.counters["branches"] = static_cast<double>(r.matchings.branches);
  state.counters["patch_branches"] = static_cast<double>(r.matchings.patch.branches);
  state.counters["by_patches"] = r.matchings.patch.solved;
  state.counters["graph_matches"] = r.graph.matches;
  state.counters["s_matchings"] = r.seconds.matchings;
  state.counters["s_frames"] = r.seconds.frames;
}

// The identity field's graph on the Delaunay mesh of a 1 x 1.3 x 0.8 box with about n points
// (seed 1), as merge_field_graphs makes it.
void BM_MergeFieldGraphLibscof(benchmark::State& state) {
  static std::map<int, std::string> cache;
  const int n = static_cast<int>(state.range(0));
  if (!cache.count(n)) {
    hexable::Rng rng(1);
    const auto points = hexable::box_points(rng, {1.0, 1.3, 0.8}, n);
    const hexable::TetMesh m = hexable::build_tet_mesh(points, hexable::delaunay_tetrahedra(points));
    const hexable::OctField f = hexable::field_from_frames(m, std::vector<hexable::Quat>(m.num_tets(), {1, 0, 0, 0}));
    cache.emplace(n, hexable::write_libscof(hexable::merge_problem_from_field(m, f, "bench").problem));
  }
  merge_libscof(state, cache.at(n));
}
BENCHMARK(BM_MergeFieldGraphLibscof)->Arg(1000)->Arg(4000)->Arg(10000)->Unit(benchmark::kMillisecond);

// The graphs of aligned fields repaired to local meshability (`repair --aligned`) on HexMe meshes
// (from the folder HEXABLE_HEXME_DIR, bench/support/hexme_dir.h): the largest at most 60k
// tetrahedra (s09u), the one with the most branches (s08b), and three of 34k-37k. Skipped, saying
// so, when the folder does not have them.
const char* const kHexMeFields[] = {"s09u_bridge", "s08b_cross_cyls_dr", "s03b_pentagon", "s07b_notch",
                                    "n12u_limit_cycle_genus0"};
// The libSCOF text of HexMe field k's graph (cached), or empty without the HexMe folder.
const std::string& hexme_libscof(benchmark::State& state, int k) {
  static std::map<int, std::string> cache;
  state.SetLabel(kHexMeFields[k]);
  const std::string path = cache.count(k) ? "" : hexable::bench::hexme_mesh(state, kHexMeFields[k] + std::string(".vtk"));
  if (!path.empty()) {
    static const hexable::SignatureTable signatures =
        hexable::load_signature_tables(HEXABLE_DATA_DIR "/vertex_types/interior.json");
    hexable::sh::AlignedField a = hexable::sh::aligned_field(hexable::read_tet_mesh(path).mesh);
    hexable::correct_field(a.mesh, a.field, signatures, hexable::method_options(hexable::RepairMethod::full));
    hexable::compact_unused_vertices(a.mesh);
    cache.emplace(k, hexable::write_libscof(hexable::merge_problem_from_field(a.mesh, a.field, kHexMeFields[k]).problem));
  }
  static const std::string none;
  return cache.count(k) ? cache.at(k) : none;
}
void BM_MergeHexMeFieldGraph(benchmark::State& state) {
  const std::string& text = hexme_libscof(state, static_cast<int>(state.range(0)));
  if (!text.empty()) merge_libscof(state, text);
}
BENCHMARK(BM_MergeHexMeFieldGraph)->DenseRange(0, 4)->Unit(benchmark::kMillisecond)->Iterations(1);

// s08b (the one that branches most) under numberings 1-4, with the search over patches first
// (second argument 1) and with the search over faces alone (0): merging.md, "Patches".
void BM_MergeHexMeRenumbered(benchmark::State& state) {
  const std::string& text = hexme_libscof(state, 1);
  hexable::MergeOptions o;
  o.patch_search = state.range(1) != 0;
  if (!text.empty()) merge_libscof(state, text, static_cast<std::uint64_t>(state.range(0)), o);
}
BENCHMARK(BM_MergeHexMeRenumbered)
    ->ArgsProduct({{1, 2, 3, 4}, {1, 0}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
