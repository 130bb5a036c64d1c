// Benchmarks of the feature-aligned smooth field generator (core/field/sh/, `hexable smooth`;
// figures in docs/performance.md, run with OMP_NUM_THREADS=1 for one core): the whole
// aligned_field() (splits, constraints, least squares, projection, refinement, cells and
// matchings) on Freudenthal grid boxes of about 100k and 1M tetrahedra and on three of the
// largest HexMe meshes (from the folder HEXABLE_HEXME_DIR, bench/support/hexme_dir.h).
#include <benchmark/benchmark.h>

#include "core/field/sh/aligned_field.h"
#include "core/mesh/generate/tet_grid.h"
#include "core/mesh/tet_mesh_io.h"
#include "bench/support/hexme_dir.h"

namespace {
using namespace hexable;

void report(benchmark::State& state, const TetMesh& m, const sh::AlignedField& a) {
  state.counters["tets"] = m.num_tets();
  state.counters["tets_split"] = a.mesh.num_tets();
  state.counters["cg"] = a.smooth.cg_iterations;
  state.counters["lbfgs"] = a.smooth.lbfgs_iterations;
  state.counters["s_solve"] = a.smooth.seconds_solve;
  state.counters["s_project"] = a.smooth.seconds_project;
  state.counters["s_refine"] = a.smooth.seconds_refine;
  state.counters["s_cells"] = a.seconds_cells;
  state.counters["s_split"] = a.seconds_split;
}

void BM_SmoothGrid(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const TetMesh m = tet_grid(n, n, n, 1.0 / n);
  sh::AlignedField a;
  for (auto _ : state) a = sh::aligned_field(m);
  report(state, m, a);
}
BENCHMARK(BM_SmoothGrid)->Arg(26)->Arg(55)->Unit(benchmark::kSecond)->Iterations(1);

void BM_SmoothHexMe(benchmark::State& state, const char* name) {
  const std::string path = bench::hexme_mesh(state, name);
  if (path.empty()) return;
  const TetMesh m = read_tet_mesh(path).mesh;
  sh::AlignedField a;
  for (auto _ : state) a = sh::aligned_field(m);
  report(state, m, a);
}
BENCHMARK_CAPTURE(BM_SmoothHexMe, n07u, "n07u_anti_pyramid.vtk")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_SmoothHexMe, s12b, "s12b_cube_rounded_1.vtk")->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_SmoothHexMe, s05u, "s05u_cube_sphere.vtk")->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
