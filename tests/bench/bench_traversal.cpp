// Traversal benchmarks T1 and T2 on the standard network, each against the naive baseline in
// the same process. After Google Benchmark's own output, prints per shape the checksums and
// the ratio phigs / baseline (targets: T1 ≤ 1.3, T2 ≤ 1.5).
//
// The ratio is measured paired: rounds that time one baseline traversal and then one phigs
// traversal, back to back, each round at another stack offset, and the median of the
// per-round ratios. On a shared machine the speed drifts by tens of percent within seconds;
// Google Benchmark runs all repetitions of one benchmark before the next, so a drift lands on
// one side only, while a pair sees it on both sides. Its own lines above are one process's
// placement only (see timeRoundAtOffset).
#include "standard_network.hpp"

#include <benchmark/benchmark.h>

#include <alloca.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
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

std::string shapeName(const NetworkShape& s) { return std::to_string(s.branching) + "x" + std::to_string(s.depth); }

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

/// CPU time of this thread in ms: what the traversal itself used, not what others took.
double threadMilliseconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

constexpr int pairedRounds = 128;

struct Paired {
  double baselineMs, phigsMs, ratio;
};

/// One round: each side runs once untimed (so both are timed with their own data in the
/// caches, as Google Benchmark's repeated iterations are), then once timed.
void timeRound(const Fixture& f, bool points, double& baseMs, double& phigsMs) {
  benchmark::DoNotOptimize(baselineTraversal(f.data, points));
  const double t0 = threadMilliseconds();
  benchmark::DoNotOptimize(baselineTraversal(f.data, points));
  const double t1 = threadMilliseconds();
  benchmark::DoNotOptimize(phigsTraversal(f.phigs->store(), rootStructure, points));
  const double t2 = threadMilliseconds();
  benchmark::DoNotOptimize(phigsTraversal(f.phigs->store(), rootStructure, points));
  const double t3 = threadMilliseconds();
  baseMs = t1 - t0;
  phigsMs = t3 - t2;
}

/// Round r runs with the stack moved down by 64·(r mod 64) bytes. Where the stack lies
/// relative to the heap decides which loads falsely wait for unrelated stores (addresses equal
/// modulo 4 KiB), and that alone moves either side by up to 2x from one process to the next;
/// 64 offsets cover the 4 KiB, so the median is over placements, not one placement's luck.
[[gnu::noinline]] void timeRoundAtOffset(const Fixture& f, bool points, int round, double& baseMs, double& phigsMs) {
  volatile char* shift = static_cast<volatile char*>(alloca(64 * static_cast<std::size_t>(round % 64) + 64));
  shift[0] = 0;
  timeRound(f, points, baseMs, phigsMs);
}

/// `rounds` pairs of (baseline, phigs) traversals; medians of each side and of the ratios.
Paired pairedRatio(const Fixture& f, bool points, int rounds) {
  std::vector<double> base, real, ratio;
  for (int r = 0; r < rounds; ++r) {
    double b = 0, p = 0;
    timeRoundAtOffset(f, points, r, b, p);
    base.push_back(b);
    real.push_back(p);
    ratio.push_back(p / b);
  }
  return {median(base), median(real), median(ratio)};
}

}  // namespace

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
      benchmark::RegisterBenchmark((workload + "/baseline/" + shapeText).c_str(), [fx,
                                                                                   points](benchmark::State& state) {
        for (auto _ : state) benchmark::DoNotOptimize(baselineTraversal(fx->data, points));
      })->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark((workload + "/phigs/" + shapeText).c_str(), [fx, points](benchmark::State& state) {
        const StructureStore& store = fx->phigs->store();
        for (auto _ : state) benchmark::DoNotOptimize(phigsTraversal(store, rootStructure, points));
      })->Unit(benchmark::kMillisecond);
    }
    fixtures.push_back(std::move(f));
  }

  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  std::printf("\n%-8s %-4s %10s %12s %12s %8s %26s %26s %s\n", "shape", "load", "instances", "baseline_ms", "phigs_ms",
              "ratio", "checksum_composite", "checksum_points", "match");
  std::printf(
      "(%d paired rounds at 64 stack offsets, thread CPU time: ms are medians of each side, "
      "ratio is the median of the per-round ratios)\n",
      pairedRounds);
  for (const auto& f : fixtures) {
    const std::string shapeText = shapeName(f->data.shape);
    for (const bool points : {false, true}) {
      const std::string workload = points ? "T2" : "T1";
      if (reporter.time(workload + "/baseline/" + shapeText) <= 0.0 ||
          reporter.time(workload + "/phigs/" + shapeText) <= 0.0)
        continue;  // filtered out on the command line
      const auto [base, real, ratio] = pairedRatio(*f, points, pairedRounds);
      const Checksums expected = baselineTraversal(f->data, points);
      const Checksums actual = phigsTraversal(f->phigs->store(), rootStructure, points);
      const bool match = expected.instances == actual.instances && expected.composite == actual.composite &&
                         expected.points == actual.points;
      std::printf("%-8s %-4s %10lld %12.3f %12.3f %8.3f %26.17g %26.17g %s\n", shapeText.c_str(), workload.c_str(),
                  actual.instances, base, real, ratio, actual.composite, actual.points, match ? "yes" : "NO");
    }
  }
  return 0;
}
