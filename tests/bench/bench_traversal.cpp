// Traversal benchmarks T1 and T2 on the standard network, each against the naive baseline in
// the same process. After Google Benchmark's own output, prints per shape the checksums and
// the ratio phigs / baseline (targets: T1 ≤ 1.3, T2 ≤ 1.5).
#include "standard_network.hpp"

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <memory>
#include <string>

using namespace phigs;
using namespace phigs::bench;

namespace {

/// A built network, kept alive for all benchmarks of its shape.
struct Fixture {
  NetworkData data;
  std::unique_ptr<Phigs> phigs = std::make_unique<Phigs>();
};

std::string shapeName(const NetworkShape& s) {
  return std::to_string(s.branching) + "x" + std::to_string(s.depth);
}

/// Collects CPU time per benchmark name: the median aggregate when repetitions ran, else the
/// fastest iteration run (the least disturbed one on a shared machine).
class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      const std::string name = run.run_name.function_name;
      const double ms = run.GetAdjustedCPUTime();  // CPU time: robust to a shared machine
      if (run.run_type == Run::RT_Aggregate) {
        if (run.aggregate_name == "median") medians_[name] = ms;
      } else if (!best_.contains(name) || ms < best_[name]) {
        best_[name] = ms;
      }
    }
  }
  double time(const std::string& name) const {
    if (const auto it = medians_.find(name); it != medians_.end()) return it->second;
    const auto it = best_.find(name);
    return it == best_.end() ? 0.0 : it->second;
  }

 private:
  std::map<std::string, double> medians_, best_;
};

} // namespace

int main(int argc, char** argv) {
  const NetworkShape shapes[] = {{10, 5, 8}, {4, 8, 8}, {100000, 1, 8}};
  std::vector<std::unique_ptr<Fixture>> fixtures;
  for (const NetworkShape& shape : shapes) {
    auto f = std::make_unique<Fixture>();
    f->data = makeNetworkData(shape);
    f->phigs->setErrorHandler([](ErrorCode, std::string_view) {});
    buildNetwork(*f->phigs, f->data);
    const Fixture* fx = f.get();
    const std::string shapeText = shapeName(shape);
    for (const bool points : {false, true}) {
      const std::string workload = points ? "T2" : "T1";
      benchmark::RegisterBenchmark((workload + "/baseline/" + shapeText).c_str(),
                                   [fx, points](benchmark::State& state) {
                                     for (auto _ : state)
                                       benchmark::DoNotOptimize(baselineTraversal(fx->data, points));
                                   })->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark((workload + "/phigs/" + shapeText).c_str(),
                                   [fx, points](benchmark::State& state) {
                                     const StructureStore& store = fx->phigs->store();
                                     for (auto _ : state)
                                       benchmark::DoNotOptimize(
                                           phigsTraversal(store, rootStructure, points));
                                   })->Unit(benchmark::kMillisecond);
    }
    fixtures.push_back(std::move(f));
  }

  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  std::printf("\n%-8s %-4s %10s %12s %12s %8s %26s %26s %s\n", "shape", "load", "instances",
              "baseline_ms", "phigs_ms", "ratio", "checksum_composite", "checksum_points", "match");
  for (const auto& f : fixtures) {
    const std::string shapeText = shapeName(f->data.shape);
    for (const bool points : {false, true}) {
      const std::string workload = points ? "T2" : "T1";
      const double base = reporter.time(workload + "/baseline/" + shapeText);
      const double real = reporter.time(workload + "/phigs/" + shapeText);
      if (base <= 0.0 || real <= 0.0) continue;  // filtered out on the command line
      const Checksums expected = baselineTraversal(f->data, points);
      const Checksums actual = phigsTraversal(f->phigs->store(), rootStructure, points);
      const bool match = expected.instances == actual.instances &&
                         expected.composite == actual.composite && expected.points == actual.points;
      std::printf("%-8s %-4s %10lld %12.3f %12.3f %8.3f %26.17g %26.17g %s\n", shapeText.c_str(),
                  workload.c_str(), actual.instances, base, real, real / base, actual.composite,
                  actual.points, match ? "yes" : "NO");
    }
  }
  return 0;
}
