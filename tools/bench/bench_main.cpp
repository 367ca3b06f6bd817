// corridor-bench: every speed benchmark of the project in one Google Benchmark binary.
#include <benchmark/benchmark.h>

#include "nav/perception.h"

int main(int argc, char** argv) {
  // As in corridor-sim: PCL's routine RANSAC retries would interleave with the results table.
  corridor::nav::silencePclConsole();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
