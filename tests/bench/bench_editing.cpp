// Editing benchmarks at 10^4, 10^5 and 10^6: each reports its complexity fit (Google
// Benchmark's BigO over the three sizes), so a quadratic cost shows as a bad O(N) fit and a
// time per item that grows tenfold per step. Also reports the memory a structure and an element
// take (glibc heap bytes, counters bytes_per_structure / bytes_per_element).
#include "standard_network.hpp"

#include <phigs/script/archive.hpp>
#include <phigs/script/interpreter.hpp>
#include <phigs/script/parser.hpp>
#include <phigs/trace.hpp>

#include <benchmark/benchmark.h>

#include <malloc.h>

#include <memory>
#include <sstream>

using namespace phigs;
using namespace phigs::bench;

namespace {

constexpr StructureId S(int id) { return StructureId{id}; }

std::unique_ptr<Phigs> session() {
  auto phigs = std::make_unique<Phigs>();
  phigs->setErrorHandler([](ErrorCode, std::string_view) {});
  return phigs;
}

/// A structure of `n` elements: labels 0, 10, 20, ... every tenth element, colour indices else.
void fillStructure(Phigs& phigs, StructureId id, int n) {
  phigs.openStructure(id);
  for (int i = 0; i < n; ++i) {
    if (i % 10 == 0)
      phigs.label(i);
    else
      phigs.setPolylineColourIndex(i % 7);
  }
  phigs.closeStructure();
}

void sized(benchmark::internal::Benchmark* b) {
  b->RangeMultiplier(10)->Range(10'000, 1'000'000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oN);
}

/// A session with workstation 1 open (a plain `Workstation`: postings cost only the core).
std::unique_ptr<Phigs> sessionWithWorkstation() {
  auto phigs = session();
  phigs->registerWorkstationType(
      "bench", [](WorkstationId id, const std::string&) { return std::make_unique<Workstation>(id, "bench"); });
  phigs->openWorkstation(WorkstationId{1}, "bench");
  return phigs;
}

/// A priority for posting number i: 16 distinct values, so most postings tie with others.
double postingPriority(int i) { return static_cast<double>((i * 7) % 16) / 15.0; }

/// N operations of O(log N) each: fitted to N log N.
void sizedLogarithmic(benchmark::internal::Benchmark* b) {
  b->RangeMultiplier(10)->Range(10'000, 1'000'000)->Unit(benchmark::kMillisecond)->Complexity(benchmark::oNLogN);
}

/// Bytes in use on the heap, including large blocks glibc serves with mmap.
std::size_t heapBytes() {
  const struct mallinfo2 info = mallinfo2();
  return info.uordblks + info.hblkhd;
}

}  // namespace

/// Building the standard network with N/2 leaf instances in one level: N elements.
static void BM_BuildFlatNetwork(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const NetworkData data = makeNetworkData({n / 2, 1, 8});
  for (auto _ : state) {
    auto phigs = session();
    buildNetwork(*phigs, data);
    benchmark::DoNotOptimize(phigs->store().structureCount());
  }
  state.SetComplexityN(n);
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_BuildFlatNetwork)->Apply(sized);

/// Building a chain of N structures (each executes the next), top down.
static void BM_BuildChain(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto phigs = session();
    for (int id = 1; id < n; ++id) {
      phigs->openStructure(S(id));
      phigs->executeStructure(S(id + 1));
      phigs->closeStructure();
    }
    benchmark::DoNotOptimize(phigs->store().structureCount());
  }
  state.SetComplexityN(n);
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_BuildChain)->Apply(sized);

/// N inserts at the element pointer in the middle of a 1000-element structure (each insert
/// lands after EP and advances it, as an editing session does).
static void BM_InsertAtElementPointer(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state) {
    state.PauseTiming();
    auto phigs = session();
    fillStructure(*phigs, S(1), 1000);
    phigs->openStructure(S(1));
    phigs->setElementPointer(500);
    state.ResumeTiming();
    for (int i = 0; i < n; ++i) phigs->setPolylineColourIndex(i & 7);
    benchmark::DoNotOptimize(phigs->inquireElementPointer());
    state.PauseTiming();
    phigs.reset();
    state.ResumeTiming();
  }
  state.SetComplexityN(n);
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_InsertAtElementPointer)->Apply(sized);

/// DELETE ELEMENT RANGE of the middle half of an N-element structure.
static void BM_DeleteElementRange(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state) {
    state.PauseTiming();
    auto phigs = session();
    fillStructure(*phigs, S(1), n);
    phigs->openStructure(S(1));
    state.ResumeTiming();
    phigs->deleteElementRange(n / 4, 3 * n / 4);
    state.PauseTiming();
    phigs.reset();
    state.ResumeTiming();
  }
  state.SetComplexityN(n);
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_DeleteElementRange)->Apply(sized);

/// SET ELEMENT POINTER AT LABEL stepping through every label of an N-element structure
/// (N/10 searches, each starting after the previous hit).
static void BM_SetElementPointerAtLabel(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  auto phigs = session();
  phigs->openStructure(S(1));
  for (int i = 0; i < n; ++i) {
    if (i % 10 == 0)
      phigs->label(7);
    else
      phigs->setPolylineColourIndex(i % 7);
  }
  for (auto _ : state) {
    phigs->setElementPointer(0);
    int found = 0;
    while (phigs->setElementPointerAtLabel(7) == ErrorCode::None) ++found;
    benchmark::DoNotOptimize(found);
  }
  state.SetComplexityN(n);
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_SetElementPointerAtLabel)->Apply(sized);

/// DELETE STRUCTURE of a structure that N/10 structures of 10 elements execute.
static void BM_DeleteStructureWithManyParents(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int parents = n / 10;
  for (auto _ : state) {
    state.PauseTiming();
    auto phigs = session();
    for (int p = 2; p < parents + 2; ++p) {
      phigs->openStructure(S(p));
      for (int k = 0; k < 9; ++k) phigs->label(k);
      phigs->executeStructure(S(1));
      phigs->closeStructure();
    }
    state.ResumeTiming();
    phigs->deleteStructure(S(1));
    state.PauseTiming();
    phigs.reset();
    state.ResumeTiming();
  }
  state.SetComplexityN(n);
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_DeleteStructureWithManyParents)->Apply(sized);

namespace {

/// Times `timed(phigs, n)` in a session with workstation 1 open and structures 1..N created,
/// and posted (priorities from postingPriority) if `posted`.
template <class Timed>
void timePostings(benchmark::State& state, bool posted, Timed timed) {
  const int n = static_cast<int>(state.range(0));
  for (auto _ : state) {
    state.PauseTiming();
    auto phigs = sessionWithWorkstation();
    for (int id = 1; id <= n; ++id) {
      if (posted)
        phigs->postStructure(WorkstationId{1}, S(id), postingPriority(id));
      else
        phigs->emptyStructure(S(id));
    }
    state.ResumeTiming();
    timed(*phigs, n);
    benchmark::DoNotOptimize(phigs->workstation(WorkstationId{1})->postedStructures().size());
    state.PauseTiming();
    phigs.reset();
    state.ResumeTiming();
  }
  state.SetComplexityN(n);
  state.SetItemsProcessed(state.iterations() * n);
}

/// Structure k (0 ≤ k < N) of 1..N in an order unrelated to the posting order: 7919 is prime
/// and divides no N here, so every structure comes once.
StructureId scattered(int k, int n) { return S(static_cast<int>((static_cast<std::int64_t>(k) * 7919) % n) + 1); }

}  // namespace

/// POST STRUCTURE of N structures (16 priorities, so ties are decided by posting order).
static void BM_PostStructures(benchmark::State& state) {
  timePostings(state, false, [](Phigs& phigs, int n) {
    for (int id = 1; id <= n; ++id) phigs.postStructure(WorkstationId{1}, S(id), postingPriority(id));
  });
}
BENCHMARK(BM_PostStructures)->Apply(sizedLogarithmic);

/// UNPOST STRUCTURE of N posted structures, in an order unrelated to the posting order.
static void BM_UnpostStructures(benchmark::State& state) {
  timePostings(state, true, [&state](Phigs& phigs, int n) {
    for (int k = 0; k < n; ++k) phigs.unpostStructure(WorkstationId{1}, scattered(k, n));
    if (!phigs.workstation(WorkstationId{1})->postedStructures().empty()) state.SkipWithError("not all unposted");
  });
}
BENCHMARK(BM_UnpostStructures)->Apply(sizedLogarithmic);

/// Re-POST of each of N posted structures with another priority (a priority change).
static void BM_RepostWithAnotherPriority(benchmark::State& state) {
  timePostings(state, true, [](Phigs& phigs, int n) {
    for (int k = 0; k < n; ++k) {
      const StructureId id = scattered(k, n);
      phigs.postStructure(WorkstationId{1}, id, postingPriority(toInt(id) + 5));
    }
  });
}
BENCHMARK(BM_RepostWithAnotherPriority)->Apply(sizedLogarithmic);

/// ARCHIVE: writing an N-element store (the standard flat network) as a structure program.
static void BM_ArchiveWrite(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  auto phigs = session();
  buildNetwork(*phigs, makeNetworkData({n / 2, 1, 8}));
  std::size_t bytes = 0;
  for (auto _ : state) {
    std::ostringstream out;
    script::writeArchive(out, *phigs);
    bytes = out.str().size();
  }
  state.counters["archive_bytes"] = static_cast<double>(bytes);
  state.SetComplexityN(n);
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_ArchiveWrite)->Apply(sized);

/// RETRIEVE: parsing and running the archive of an N-element store of labels and colour
/// indices. Only up to 10^5, to keep the run short (programs are capped by maxSourceBytes).
static void BM_ArchiveRead(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  auto original = session();
  fillStructure(*original, S(1), n);
  std::ostringstream text;
  script::writeArchive(text, *original);
  const script::SourceFile source{"archive.phs", text.str()};
  for (auto _ : state) {
    auto phigs = session();
    registerTraceWorkstation(*phigs);
    std::ostringstream out, diagnostics;
    script::Interpreter interpreter(*phigs, {}, {}, out, diagnostics);
    interpreter.run(script::parse(source));
    if (phigs->store().find(S(1))->size() != static_cast<std::size_t>(n)) state.SkipWithError("retrieve lost elements");
  }
  state.counters["archive_bytes"] = static_cast<double>(source.text.size());
  state.SetComplexityN(n);
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_ArchiveRead)
    ->RangeMultiplier(10)
    ->Range(10'000, 100'000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);

/// Heap bytes per element (a colour index element, in one long structure) and per empty
/// structure, measured with mallinfo2 around building N of them.
static void BM_Memory(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  double perElement = 0, perStructure = 0, perExecute = 0;
  for (auto _ : state) {
    {
      const std::size_t before = heapBytes();
      auto phigs = session();
      fillStructure(*phigs, S(1), n);
      perElement = static_cast<double>(heapBytes() - before) / n;
    }
    {
      const std::size_t before = heapBytes();
      auto phigs = session();
      for (int id = 1; id <= n; ++id) phigs->emptyStructure(S(id));
      perStructure = static_cast<double>(heapBytes() - before) / n;
    }
    {
      const std::size_t before = heapBytes();
      auto phigs = session();
      for (int id = 1; id < n; ++id) {  // a chain: one EXECUTE per structure, with bookkeeping
        phigs->openStructure(S(id));
        phigs->executeStructure(S(id + 1));
        phigs->closeStructure();
      }
      perExecute = static_cast<double>(heapBytes() - before) / n;
    }
  }
  state.counters["bytes_per_element"] = perElement;
  state.counters["bytes_per_structure"] = perStructure;
  state.counters["bytes_per_chained_structure"] = perExecute;
  state.counters["sizeof_Element"] = static_cast<double>(sizeof(Element));
}
BENCHMARK(BM_Memory)->Arg(1'000'000)->Iterations(1)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
