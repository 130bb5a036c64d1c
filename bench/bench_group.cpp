// Benchmarks of the octahedral group: product, inverse, closest element (docs/performance.md).
#include <benchmark/benchmark.h>

#include <vector>

#include "core/group/octahedral.h"
#include "core/util/random.h"

namespace {
std::vector<hexable::Oct> random_elements(std::size_t n) {
  hexable::Rng rng(7);
  std::vector<hexable::Oct> g(n);
  for (auto& x : g) x = hexable::Oct::from_id(rng.below(24));
  return g;
}

void BM_Product(benchmark::State& state) {
  const auto g = random_elements(1024);
  hexable::Oct acc;
  std::size_t i = 0;
  for (auto _ : state) {
    acc = acc * g[i++ & 1023];
    benchmark::DoNotOptimize(acc);
  }
}
BENCHMARK(BM_Product);

void BM_Inverse(benchmark::State& state) {
  const auto g = random_elements(1024);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(g[i++ & 1023].inverse());
}
BENCHMARK(BM_Inverse);

void BM_ClosestQuaternion(benchmark::State& state) {
  hexable::Rng rng(11);
  std::vector<hexable::Quat> q(1024);
  for (auto& x : q) x = hexable::random_unit_quaternion(rng);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(hexable::closest(q[i++ & 1023]));
}
BENCHMARK(BM_ClosestQuaternion);

void BM_ClosestMatrix(benchmark::State& state) {
  hexable::Rng rng(13);
  std::vector<hexable::Mat3d> m(1024);
  for (auto& x : m) x = hexable::quat_to_matrix(hexable::random_unit_quaternion(rng));
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(hexable::closest(m[i++ & 1023]));
}
BENCHMARK(BM_ClosestMatrix);
}  // namespace

BENCHMARK_MAIN();
