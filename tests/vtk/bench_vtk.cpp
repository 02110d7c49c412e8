// VTK workstation benchmark (not a test): N instances of an 8-point polyline, each with its own
// SET LOCAL TRANSFORMATION 3 (T·Rz·S) and colour, posted on a 1000×1000 offscreen workstation.
// Reports build (traversal + batches), first frame, steady frame, one REPLACE → frame, and the
// ratios against a bare merged-polydata render of the same geometry in the same window.
//   build-vtk/tests/vtk/bench_vtk --benchmark_counters_tabular=true
#include <phigs/animation/animation.hpp>
#include <phigs/matrix.hpp>
#include <phigs/vtk/workstation.hpp>

#include <benchmark/benchmark.h>

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <random>
#include <string>
#include <vector>

using namespace phigs;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

constexpr WorkstationId W{1};
constexpr StructureId Root{1}, Leaf{2};

Matrix4 instanceMatrix(int i, int side, std::mt19937& random) {
  std::uniform_real_distribution<double> angle(0, 6.283), size(0.3, 1.0);
  const double cell = 1.0 / side;
  const double x = (i % side + 0.5) * cell, y = (i / side + 0.5) * cell;
  return translate3({x, y, 0.5}) * rotateZ(angle(random)) *
         scale3({size(random) * cell * 0.45, size(random) * cell * 0.45, 1});
}

/// The instanced leaf: an 8-point star polyline.
void buildLeaf(Phigs& phigs) {
  phigs.openStructure(Leaf);
  std::vector<Point3> star;
  for (int k = 0; k < 8; ++k)
    star.emplace_back(std::cos(k * 0.785) * (k % 2 ? 0.5 : 1.0), std::sin(k * 0.785) * (k % 2 ? 0.5 : 1.0), 0);
  phigs.polyline3(star);
  phigs.closeStructure();
}

/// N instances of the leaf, each with its own colour (2 to 17) and SET LOCAL TRANSFORMATION 3,
/// in structure Root, posted on W.
void postInstances(Phigs& phigs, int n, int side, std::mt19937& random) {
  for (int c = 2; c < 18; ++c)
    phigs.setColourRepresentation(W, c, {(c * 37 % 17) / 16.0, (c * 11 % 13) / 12.0, (c * 5 % 7) / 6.0});
  buildLeaf(phigs);
  phigs.openStructure(Root);
  for (int i = 0; i < n; ++i) {
    phigs.setPolylineColourIndex(2 + i % 16);
    phigs.setLocalTransformation3(instanceMatrix(i, side, random), ComposeType::Replace);
    phigs.executeStructure(Leaf);
  }
  phigs.closeStructure();
  phigs.postStructure(W, Root, 0.5);
}

/// Opens the offscreen workstation W with `options` and draws one empty frame, so that the
/// OpenGL context exists before any clock starts.
vtk::VtkWorkstation& openOffscreen(Phigs& phigs, const vtk::Options& options) {
  vtk::registerWorkstationTypes(phigs, options);
  phigs.openWorkstation(W, vtk::offscreenType);
  auto& ws = dynamic_cast<vtk::VtkWorkstation&>(*phigs.workstation(W));
  ws.renderFrame();
  return ws;
}

void BM_VtkWorkstation(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int side = static_cast<int>(std::ceil(std::sqrt(double(n))));
  std::mt19937 random(42);
  Phigs phigs;
  vtk::Options options;
  options.width = options.height = 1000;
  auto& ws = openOffscreen(phigs, options);  // the context exists before the clock starts
  postInstances(phigs, n, side, random);

  const auto first = Clock::now();
  phigs.updateWorkstation(W);
  const double firstFrame = since(first);
  const vtk::UpdateStats built = ws.lastUpdate();

  // The baseline before and after the measured frames: order effects (warm caches, CPU
  // frequency) then cannot favour either side; the faster of the two is used.
  const double bareBefore = ws.bareMergedFrameSeconds(7);
  for (int k = 0; k < 5; ++k) ws.renderFrame();  // warm up as the baseline does
  std::vector<double> steady, steadyRender;
  for (auto _ : state) {
    const auto start = Clock::now();
    ws.renderFrame();
    const double t = since(start);
    steady.push_back(t);
    steadyRender.push_back(ws.lastUpdate().renderSeconds);
    state.SetIterationTime(t);
  }

  // One REPLACE of the SET LOCAL TRANSFORMATION 3 of an instance in the middle, then update.
  std::vector<double> edit, traversal, upload;
  phigs.openStructure(Root);
  phigs.setEditMode(EditMode::Replace);
  for (int k = 0; k < 5; ++k) {
    phigs.setElementPointer(3 * (n / 2) + 2);
    const auto start = Clock::now();
    phigs.setLocalTransformation3(instanceMatrix(n / 2 + k, side, random), ComposeType::Replace);
    phigs.updateWorkstation(W);
    edit.push_back(since(start));
    traversal.push_back(ws.lastUpdate().traversalSeconds);
    upload.push_back(ws.lastUpdate().uploadSeconds);
  }
  phigs.closeStructure();
  const int uploaded = ws.lastUpdate().uploadedChunks, kept = ws.lastUpdate().keptChunks;
  const double bare = std::min(bareBefore, ws.bareMergedFrameSeconds(7));
  const double steadyMedian = median(steady), editMedian = median(edit);

  state.counters["build_ms"] = built.traversalSeconds * 1e3 + built.uploadSeconds * 1e3;
  state.counters["first_ms"] = firstFrame * 1e3;
  state.counters["steady_ms"] = steadyMedian * 1e3;
  state.counters["render_ms"] = median(steadyRender) * 1e3;  // vtkRenderWindow::Render alone
  state.counters["edit_ms"] = editMedian * 1e3;
  state.counters["edit_trav_ms"] = median(traversal) * 1e3;
  state.counters["bare_ms"] = bare * 1e3;
  state.counters["steady/bare"] = steadyMedian / bare;
  state.counters["edit/steady"] = editMedian / steadyMedian;
  state.counters["chunks_up"] = uploaded;
  state.counters["chunks_kept"] = kept;
}

/// A line of /proc/self/status in bytes ("VmRSS", "VmHWM").
double statusBytes(const std::string& key) {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind(key + ":", 0) == 0) return std::stod(line.substr(key.size() + 1)) * 1024;
  return 0;
}

/// Peak resident memory added by `work`: the peak is reset to the current size first (Linux
/// /proc/self/clear_refs, "5"), and freed heap is returned to the system before.
template <class Work>
double peakBytesOf(Work&& work) {
  malloc_trim(0);
  std::ofstream("/proc/self/clear_refs") << "5";
  const double before = statusBytes("VmRSS");
  work();
  return statusBytes("VmHWM") - before;
}

constexpr int atScaleSize = 1000;  // pixels: the device transformation is NPC x 1000

/// N instances of the leaf as bare polylines in device pixels: what a program without PHIGS
/// computes and hands to VTK for the same picture.
vtk::VtkWorkstation::BareLines bareInstances(int n, int side) {
  std::mt19937 random(42);
  vtk::VtkWorkstation::BareLines lines;
  std::vector<glm::dvec4> star;
  for (int k = 0; k < 8; ++k)
    star.emplace_back(std::cos(k * 0.785) * (k % 2 ? 0.5 : 1.0), std::sin(k * 0.785) * (k % 2 ? 0.5 : 1.0), 0, 1);
  lines.points.reserve(static_cast<std::size_t>(n) * 24);
  lines.connectivity.reserve(static_cast<std::size_t>(n) * 8);
  lines.offsets.reserve(static_cast<std::size_t>(n) + 1);
  lines.colours.reserve(static_cast<std::size_t>(n) * 3);
  for (int i = 0; i < n; ++i) {
    const Matrix4 m = instanceMatrix(i, side, random);
    for (const glm::dvec4& p : star) {
      const glm::dvec4 q = m * p;
      lines.connectivity.push_back(static_cast<long long>(lines.points.size() / 3));
      for (int c = 0; c < 3; ++c) lines.points.push_back(static_cast<float>(q[c] * atScaleSize));
    }
    lines.offsets.push_back(static_cast<long long>(lines.connectivity.size()));
    const int c = 2 + i % 16;
    lines.colours.insert(lines.colours.end(), {static_cast<std::uint8_t>(c * 37 % 17 * 255 / 16),
                                               static_cast<std::uint8_t>(c * 11 % 13 * 255 / 12),
                                               static_cast<std::uint8_t>(c * 5 % 7 * 255 / 6)});
  }
  return lines;
}

/// Speed at scale, side by side with the bare floor in the same process: the first picture
/// (build + first frame), a steady frame, and the peak memory each adds.
void BM_AtScale(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const int side = static_cast<int>(std::ceil(std::sqrt(double(n))));
  vtk::Options options;
  options.width = options.height = atScaleSize;
  // Each iteration measures both sides afresh; the counters are medians over the iterations
  // (this machine's load moves single frames by tens of percent).
  std::vector<double> firsts, bareFirsts, steadies, bareSteadies, peaks, barePeaks, firstRatios, steadyRatios;
  double polyBytes = 0;
  for (auto _ : state) {
    // The floor first, in a workstation of its own with nothing posted.
    vtk::VtkWorkstation::BareFloor floor;
    double floorBuild = 0, floorPeak = 0;
    {
      Phigs phigs;
      auto& ws = openOffscreen(phigs, options);
      floorPeak = peakBytesOf([&] {
        const auto start = Clock::now();
        auto lines = bareInstances(n, side);
        floorBuild = since(start);
        floor = ws.bareFloor(std::move(lines), 5);
      });
    }
    double first = 0, peak = 0;
    std::vector<double> steady;
    {
      std::mt19937 random(42);
      Phigs phigs;
      auto& ws = openOffscreen(phigs, options);
      postInstances(phigs, n, side, random);
      peak = peakBytesOf([&] {
        const auto start = Clock::now();
        phigs.updateWorkstation(W);
        first = since(start);
      });
      for (int k = 0; k < 5; ++k) {
        const auto start = Clock::now();
        ws.renderFrame();
        steady.push_back(since(start));
      }
    }
    const double floorFirst = floorBuild + floor.buildSeconds + floor.firstFrameSeconds;
    state.SetIterationTime(first);
    firsts.push_back(first);
    bareFirsts.push_back(floorFirst);
    firstRatios.push_back(first / floorFirst);
    steadies.push_back(median(steady));
    bareSteadies.push_back(floor.steadyFrameSeconds);
    steadyRatios.push_back(median(steady) / floor.steadyFrameSeconds);
    peaks.push_back(peak);
    barePeaks.push_back(floorPeak);
    polyBytes = static_cast<double>(floor.polydataBytes);
  }
  state.counters["first_ms"] = median(firsts) * 1e3;
  state.counters["bare_first_ms"] = median(bareFirsts) * 1e3;
  state.counters["first/bare"] = median(firstRatios);
  state.counters["steady_ms"] = median(steadies) * 1e3;
  state.counters["bare_steady_ms"] = median(bareSteadies) * 1e3;
  state.counters["steady/bare"] = median(steadyRatios);
  state.counters["peak_MB"] = median(peaks) / 1e6;
  state.counters["bare_peak_MB"] = median(barePeaks) / 1e6;
  state.counters["bare_poly_MB"] = polyBytes / 1e6;
  state.counters["peak/poly"] = median(peaks) / polyBytes;
  state.counters["peak/bare_peak"] = median(peaks) / median(barePeaks);
}

/// An animation frame at 10^5 instances (docs/animation.md): the network of BM_VtkWorkstation under
/// a root transform, animated (arg 0) in one instance's SET LOCAL TRANSFORMATION 3 or (arg 1)
/// in the root's, a time sensor and an angle interpolator driving it. A frame = apply the
/// animation at the frame's time (routes + REPLACE edit) + UPDATE WORKSTATION (re-traversal,
/// changed chunks or new actor matrices, render); against a steady frame of the same scene.
void BM_AnimationFrame(benchmark::State& state) {
  const bool root = state.range(0) == 1;
  const int n = 100'000;
  const int side = static_cast<int>(std::ceil(std::sqrt(double(n))));
  std::mt19937 random(42);
  Phigs phigs;
  vtk::Options options;
  options.width = options.height = 1000;
  auto& ws = openOffscreen(phigs, options);
  buildLeaf(phigs);
  constexpr StructureId Instances{3};
  phigs.openStructure(Instances);
  for (int i = 0; i < n; ++i) {
    if (i == n / 2) phigs.label(7);
    phigs.setLocalTransformation3(instanceMatrix(i, side, random), ComposeType::Replace);
    phigs.executeStructure(Leaf);
  }
  phigs.closeStructure();
  phigs.openStructure(Root);
  phigs.label(1);
  phigs.setLocalTransformation3(Matrix4(1.0), ComposeType::Replace);
  phigs.executeStructure(Instances);
  phigs.closeStructure();
  phigs.postStructure(W, Root, 0.5);
  phigs.updateWorkstation(W);

  animation::Animation a;
  a.addTimeSensor("clock", animation::TimeSensor{1.0, 0.0, 0.0, true, true});
  a.addInterpolator("angle", animation::ScalarInterpolator{{0, 1}, {0, 0.2}});
  animation::TransformationTarget target{root ? Root : Instances, root ? 1 : 7, {}, {0, 0, 1}};
  if (!root) target.fields.translation = Vector3(0.5, 0.5, 0.5);  // the instance turns in place
  a.addTransformationTarget(phigs, "joint", target);
  a.route("clock", "angle");
  a.route("angle", "joint", animation::TransformField::RotationAngle);
  a.apply(phigs, 0.0);
  phigs.updateWorkstation(W);

  // Each animation frame right after a steady one, so that both see the same load of a shared
  // machine; the first two frames draw everything (the second keeps the matrices for moving).
  for (int frame = 1; frame <= 2; ++frame) {
    a.apply(phigs, frame / 25.0);
    phigs.updateWorkstation(W);
  }
  std::vector<double> steady, frames, traversal;
  int frame = 3;
  for (auto _ : state) {
    auto start = Clock::now();
    ws.renderFrame();
    steady.push_back(since(start));
    start = Clock::now();
    a.apply(phigs, frame++ / 25.0);
    phigs.updateWorkstation(W);
    const double t = since(start);
    frames.push_back(t);
    traversal.push_back(ws.lastUpdate().traversalSeconds);
    state.SetIterationTime(t);
  }
  state.counters["frame_ms"] = median(frames) * 1e3;
  state.counters["steady_ms"] = median(steady) * 1e3;
  state.counters["frame/steady"] = median(frames) / median(steady);
  state.counters["fps"] = 1.0 / median(frames);
  state.counters["traversal_ms"] = median(traversal) * 1e3;
  state.counters["chunks_up"] = ws.lastUpdate().uploadedChunks;
  state.counters["chunks_kept"] = ws.lastUpdate().keptChunks;
  state.counters["chunks_moved"] = ws.lastUpdate().movedChunks;
}

/// The cost of a picture (render + read back + filter down: what `phigs render` pays) with k x k
/// supersampling, 600 x 600, 1000 polyline instances; the counter k1_ratio divides by the
/// aliased picture measured in the same process, right before.
double pictureSeconds(int samples, int frames) {
  std::mt19937 random(42);
  Phigs phigs;
  vtk::Options options;
  options.supersampling = samples;  // 600 x 600
  vtk::registerWorkstationTypes(phigs, options);
  phigs.openWorkstation(W, vtk::offscreenType);
  auto& ws = dynamic_cast<vtk::VtkWorkstation&>(*phigs.workstation(W));
  buildLeaf(phigs);
  phigs.openStructure(Root);
  for (int i = 0; i < 1000; ++i) {
    phigs.setLocalTransformation3(instanceMatrix(i, 32, random), ComposeType::Replace);
    phigs.executeStructure(Leaf);
  }
  phigs.closeStructure();
  phigs.postStructure(W, Root, 0.5);
  phigs.updateWorkstation(W);
  std::vector<double> times;
  for (int f = 0; f < frames; ++f) {
    const auto start = Clock::now();
    ws.renderFrame();
    benchmark::DoNotOptimize(ws.capture());
    times.push_back(since(start));
  }
  return median(times);
}

void BM_SupersampledPicture(benchmark::State& state) {
  const int samples = static_cast<int>(state.range(0));
  const double aliased = pictureSeconds(1, 7);
  std::vector<double> times;
  for (auto _ : state) {
    const double t = pictureSeconds(samples, 7);
    times.push_back(t);
    state.SetIterationTime(t);
  }
  state.counters["picture_ms"] = median(times) * 1e3;
  state.counters["aliased_ms"] = aliased * 1e3;
  state.counters["k1_ratio"] = median(times) / aliased;
}

}  // namespace

BENCHMARK(BM_SupersampledPicture)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Arg(4)
    ->Iterations(3)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VtkWorkstation)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Iterations(7)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AtScale)->Arg(100000)->Arg(1000000)->Iterations(5)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AnimationFrame)->Arg(0)->Arg(1)->Iterations(9)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
