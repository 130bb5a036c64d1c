// Benchmarks of the vertex-type enumeration and classification (thesis 2.1.3;
// docs/performance.md): the full default enumeration of both tables, and classify() on the
// links a hex mesh produces (mostly regular vertices).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include "core/topology/vertex_type_table.h"
#include "core/util/random.h"
#include "enumerate/vertex_types.h"

namespace {

void BM_EnumerateDefaultTables(benchmark::State& state) {
  for (auto _ : state) {
    auto interior = hexable::enumerate::interior_types({});
    auto boundary = hexable::enumerate::boundary_types({});
    benchmark::DoNotOptimize(interior.types.data());
    benchmark::DoNotOptimize(boundary.types.data());
  }
}
BENCHMARK(BM_EnumerateDefaultTables)->Unit(benchmark::kMillisecond);

void BM_EnumerateInterior(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(hexable::enumerate::interior_types({}).types.data());
}
BENCHMARK(BM_EnumerateInterior)->Unit(benchmark::kMillisecond);

void BM_EnumerateBoundary(benchmark::State& state) {
  hexable::enumerate::EnumerationBounds b;
  b.max_hexahedra = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(hexable::enumerate::boundary_types(b).types.data());
}
BENCHMARK(BM_EnumerateBoundary)->Arg(8)->Arg(10)->Unit(benchmark::kMillisecond);

// Links as a mesh would hand them over: renamed vertices, shuffled triangles.
std::vector<hexable::VertexLink> scrambled_links(const std::vector<const hexable::VertexTypeEntry*>& from, int count) {
  hexable::Rng rng(11);
  std::vector<hexable::VertexLink> out;
  for (int i = 0; i < count; ++i) {
    const hexable::VertexLink l = from[rng.below(static_cast<int>(from.size()))]->link();
    std::vector<int> perm(l.num_vertices);
    std::iota(perm.begin(), perm.end(), 0);
    for (int k = l.num_vertices - 1; k > 0; --k) std::swap(perm[k], perm[rng.below(k + 1)]);
    hexable::VertexLink s{l.num_vertices, {}};
    for (const auto& t : l.triangles) s.triangles.push_back({perm[t[0]], perm[t[1]], perm[t[2]]});
    out.push_back(std::move(s));
  }
  return out;
}

const hexable::VertexTypeTable& table() {
  static const auto t = hexable::VertexTypeTable::load(HEXABLE_DATA_DIR "/vertex_types");
  return t;
}

void run_classify(benchmark::State& state, const std::vector<hexable::VertexLink>& links) {
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(table().classify_entry(links[i++ % links.size()]));
  }
  state.SetItemsProcessed(state.iterations());
}

// Regular interior (octahedron) and regular boundary (4-wheel) vertices only.
void BM_ClassifyRegular(benchmark::State& state) {
  std::vector<const hexable::VertexTypeEntry*> regular;
  for (const auto& e : table().interior().types)
    if (e.signature == std::vector<int>{0, 6, 0}) regular.push_back(&e);
  for (const auto& e : table().boundary().types)
    if (e.num_hexahedra == 4 && e.valence.size() == 5) regular.push_back(&e);  // one inner valence-4 edge
  run_classify(state, scrambled_links(regular, 4096));
}
BENCHMARK(BM_ClassifyRegular);

// Every table type equally often: the worst case, most need the canonical code.
void BM_ClassifyAllTypes(benchmark::State& state) {
  std::vector<const hexable::VertexTypeEntry*> all;
  for (const auto* list : {&table().interior(), &table().boundary()})
    for (const auto& e : list->types) all.push_back(&e);
  run_classify(state, scrambled_links(all, 4096));
}
BENCHMARK(BM_ClassifyAllTypes);

}  // namespace

BENCHMARK_MAIN();
