// Hex-mesh topology on a pillowed 100^3 grid (about 1.05M hexahedra; docs/performance.md):
// building the connectivity, and the analysis of `hexable hexmesh` (vertex links, their shapes
// and types from data/vertex_types/, singularity graph, eq. 2.3 and eq. 2.4) on one core.
#include <benchmark/benchmark.h>

#include <vector>

#include "core/mesh/generate/grid.h"
#include "core/mesh/generate/pillow.h"
#include "core/mesh/hex_analysis.h"

namespace {

const hexable::HexMesh& pillowed_grid() {
  static const hexable::HexMesh mesh = [] {
    // Pillow the digital ball of radius 30 cells: its valence-3/5 arcs run along a staircase.
    const int n = 100;
    const auto grid = hexable::structured_grid(n, n, n);
    std::vector<int> ball;
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          const double x = i + 0.5 - n / 2.0, y = j + 0.5 - n / 2.0, z = k + 0.5 - n / 2.0;
          if (x * x + y * y + z * z < 30.0 * 30.0) ball.push_back(i + n * (j + n * k));
        }
    return hexable::pillow(grid, ball);
  }();
  return mesh;
}

const hexable::VertexTypeTable& table() {
  static const auto t = hexable::VertexTypeTable::load(HEXABLE_DATA_DIR "/vertex_types");
  return t;
}

void BM_BuildTopology(benchmark::State& state) {
  const auto& mesh = pillowed_grid();
  for (auto _ : state) benchmark::DoNotOptimize(hexable::build_topology(mesh));
  state.counters["hexahedra"] = static_cast<double>(mesh.hexes.size());
}
BENCHMARK(BM_BuildTopology)->Unit(benchmark::kMillisecond);

void BM_AnalyseTopology(benchmark::State& state) {
  const auto& mesh = pillowed_grid();
  const auto topo = hexable::build_topology(mesh);
  hexable::HexAnalysis a;
  for (auto _ : state) {
    hexable::analyze_topology(mesh, topo, &table(), a);
    benchmark::DoNotOptimize(a.hopf_poincare);
  }
  const std::size_t nodes = a.graph.nodes.size();
  state.counters["hexahedra"] = static_cast<double>(mesh.hexes.size());
  state.counters["nodes"] = static_cast<double>(nodes);
}
BENCHMARK(BM_AnalyseTopology)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
