// exsim_bench's main: Google Benchmark's, after the same heap policy as the exsim CLI, so
// that the world benchmarks measure what a run pays and do not depend on what earlier
// benchmarks of the process allocated (grid/large_vector.h, keepLargeArraysOnHeap).
#include <benchmark/benchmark.h>

#include "grid/large_vector.h"

int main(int argc, char** argv) {
  exsim::keepLargeArraysOnHeap();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
