#include <benchmark/benchmark.h>
static void bm_noop(benchmark::State& s) { for (auto _ : s) benchmark::DoNotOptimize(1); }
BENCHMARK(bm_noop);
