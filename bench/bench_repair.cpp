// Benchmarks of the frame field correction (docs/performance.md, "Frame field repair"): the
// meshability check and the whole driver (core/repair/correction_driver.h) on smooth random
// fields over jittered split hex grids of 6k to 300k tetrahedra, the sizes of thesis Table 7.1.
// One thread is the thesis's setting; run with OMP_NUM_THREADS=1 to compare.
#include <benchmark/benchmark.h>

#include <map>

#include "core/field/random_field.h"
#include "core/mesh/generate/grid.h"
#include "core/mesh/hex_to_tet.h"
#include "core/repair/correction_driver.h"
#include "core/repair/edits/edge_collapse.h"
#include "core/repair/defects/node_decomposition.h"
#include "core/repair/defects/zipper_unzip.h"
#include "core/repair/defects/zipper_zip.h"

namespace {
using namespace hexable;

// n x n x n hexes, 24 tetrahedra each: n = 6, 10, 23 give 5,184, 24,000 and 292,008 tetrahedra.
const HexSplit& grid(int n) {
  static std::map<int, HexSplit> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    const HexMesh h = jittered_grid(n, n, n, 0.2, 5);
    it = cache.emplace(n, split_hexes(h.points, h.hexes)).first;
  }
  return it->second;
}

const SignatureTable& table() {
  static const SignatureTable t = load_signature_tables(HEXABLE_DATA_DIR "/vertex_types/interior.json");
  return t;
}

void BM_MeshabilityCheck(benchmark::State& state) {
  const TetMesh& m = grid(static_cast<int>(state.range(0))).mesh;
  const OctField f = field_from_frames(m, smooth_random_frames(m, 7));
  for (auto _ : state) benchmark::DoNotOptimize(check_meshability(m, f, table()));
  state.counters["tets"] = m.num_tets();
}
BENCHMARK(BM_MeshabilityCheck)->Arg(6)->Arg(10)->Arg(23)->Unit(benchmark::kMillisecond);

// The whole driver on a copy of the grid's mesh and `start`, timed; counts as counters.
void run_driver(benchmark::State& state, const TetMesh& m, const OctField& start, const CorrectionOptions& opt) {
  CorrectionReport r;
  for (auto _ : state) {
    OctField f = start;
    TetMesh mesh = m;
    r = correct_field(mesh, f, table(), opt);
    benchmark::DoNotOptimize(f);
  }
  state.counters["tets"] = m.num_tets();
  state.counters["before_bad_vertices"] = r.before.non_meshable_vertices;
  state.counters["after_bad_vertices"] = r.after.non_meshable_vertices;
  state.counters["after_bad_edges"] = r.after.non_meshable_edges;
}

void BM_CorrectSmoothRandomField(benchmark::State& state) {
  const TetMesh& m = grid(static_cast<int>(state.range(0))).mesh;
  CorrectionOptions opt;
  opt.tighten = false;  // steps (1)-(5) alone; BM_CorrectWithTightening adds step (0)
  run_driver(state, m, field_from_frames(m, smooth_random_frames(m, 7)), opt);
}
BENCHMARK(BM_CorrectSmoothRandomField)->Arg(6)->Arg(10)->Arg(23)->Unit(benchmark::kMillisecond)->Iterations(1);

// Step (0), arc tightening (arc_tightening.h), then steps (1)-(5): range(1) 0 for smooth random
// fields, 1 for uniform random ones (the stress test of Fig. 7.19).
void BM_CorrectWithTightening(benchmark::State& state) {
  const TetMesh& m = grid(static_cast<int>(state.range(0))).mesh;
  run_driver(state, m,
             field_from_frames(m, state.range(1) ? uniform_random_frames(m.num_tets(), 7) : smooth_random_frames(m, 7)),
             CorrectionOptions{});
}
BENCHMARK(BM_CorrectWithTightening)
    ->Args({6, 0})->Args({10, 0})->Args({23, 0})->Args({6, 1})->Args({10, 1})
    ->Unit(benchmark::kMillisecond)->Iterations(1);

// One mesh edit with its field transfer (core/repair/edits/edge_collapse.h): the rebuild of the
// whole mesh dominates, so the time grows with the mesh, not the edit. The driver batches
// disjoint collapses into one rebuild.
void BM_EdgeSplitWithField(benchmark::State& state) {
  const TetMesh& m0 = grid(static_cast<int>(state.range(0))).mesh;
  const OctField f0 = field_from_frames(m0, smooth_random_frames(m0, 7));
  const int e = m0.num_edges() / 2;
  for (auto _ : state) {
    TetMesh m = m0;
    OctField f = f0;
    benchmark::DoNotOptimize(split_mesh_edge(m, f, e));
  }
  state.counters["tets"] = m0.num_tets();
}
BENCHMARK(BM_EdgeSplitWithField)->Arg(6)->Arg(10)->Arg(23)->Unit(benchmark::kMillisecond);

void BM_EdgeCollapseWithField(benchmark::State& state) {
  const HexSplit& s = grid(static_cast<int>(state.range(0)));
  const TetMesh& m0 = s.mesh;
  const OctField f0 = field_from_frames(m0, s.frames);
  // The first interior hex edge whose collapse is allowed.
  Collapse c;
  for (int e = 0; e < m0.num_edges() && c.edge < 0; ++e)
    if (!m0.edge_boundary[e] && collapse_field_refusal(m0, f0, {e, m0.edges[e][0]}).empty()) c = {e, m0.edges[e][0]};
  for (auto _ : state) {
    TetMesh m = m0;
    OctField f = f0;
    benchmark::DoNotOptimize(collapse_mesh_edge(m, f, c));
  }
  state.counters["tets"] = m0.num_tets();
}
BENCHMARK(BM_EdgeCollapseWithField)->Arg(6)->Arg(10)->Arg(23)->Unit(benchmark::kMillisecond);

void BM_CollapseConditions(benchmark::State& state) {
  const HexSplit& s = grid(static_cast<int>(state.range(0)));
  const OctField f = field_from_frames(s.mesh, s.frames);
  for (auto _ : state) {
    int allowed = 0;
    for (int e = 0; e < s.mesh.num_edges(); ++e) allowed += collapse_field_refusal(s.mesh, f, {e, s.mesh.edges[e][0]}).empty();
    benchmark::DoNotOptimize(allowed);
  }
  state.counters["edges"] = s.mesh.num_edges();
}
BENCHMARK(BM_CollapseConditions)->Arg(6)->Unit(benchmark::kMillisecond);

// Steps (3) and (5) on their own (docs/performance.md, "Repair: nodes and zippers"): every
// non-meshable vertex other than a zipper node of a smooth random field (after step (1)) gets
// arc detachment, then zipper detachment (node_decomposition.h); every zipper node gets S2, then
// S1 (zipper_unzip.h, zipper_zip.h). The counters give the calls and the repairs.
struct AfterStepOne {
  TetMesh m;
  OctField f;
};

const AfterStepOne& after_step_one(int n) {
  static std::map<int, AfterStepOne> cache;
  auto it = cache.find(n);
  if (it == cache.end()) {
    AfterStepOne a{grid(n).mesh, {}};
    a.f = field_from_frames(a.m, smooth_random_frames(a.m, 7));
    CorrectionOptions o;
    o.tighten = false;
    o.max_rounds = 1;
    o.decompose_candidates = 0;
    correct_field(a.m, a.f, table(), o);
    it = cache.emplace(n, std::move(a)).first;
  }
  return it->second;
}

void BM_NodeDecomposition(benchmark::State& state) {
  const AfterStepOne& a = after_step_one(static_cast<int>(state.range(0)));
  const Meshability now = check_meshability(a.m, a.f, table());
  std::vector<char> zipper(a.m.num_vertices(), 0);
  for (const FieldNode& n : now.graph.nodes) zipper[n.vertex] = n.cls == NodeClass::zipper;
  int calls = 0, repaired = 0;
  for (auto _ : state) {
    OctField f = a.f;
    calls = repaired = 0;
    for (int v = 0; v < a.m.num_vertices(); ++v) {
      if (now.vertex_ok[v] || zipper[v]) continue;
      ++calls;
      repaired += detach_singular_arc(a.m, f, v, table()).repaired || detach_zipper_node(a.m, f, v, table()).repaired;
    }
  }
  state.counters["tets"] = a.m.num_tets();
  state.counters["vertices"] = calls;
  state.counters["repaired"] = repaired;
}
BENCHMARK(BM_NodeDecomposition)->Arg(6)->Arg(10)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_ZipperNodeRepair(benchmark::State& state) {
  const AfterStepOne& a = after_step_one(static_cast<int>(state.range(0)));
  const Meshability now = check_meshability(a.m, a.f, table());
  int calls = 0, repaired = 0;
  for (auto _ : state) {
    OctField f = a.f;
    calls = repaired = 0;
    for (const FieldNode& n : now.graph.nodes) {
      if (n.cls != NodeClass::zipper) continue;
      ++calls;
      repaired += unzip_zipper_node(a.m, f, now.graph, n.vertex, table()).repaired ||
                  zip_zipper_node(a.m, f, now.graph, n.vertex).repaired;
    }
  }
  state.counters["tets"] = a.m.num_tets();
  state.counters["zipper_nodes"] = calls;
  state.counters["repaired"] = repaired;
}
BENCHMARK(BM_ZipperNodeRepair)->Arg(6)->Arg(10)->Arg(23)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
