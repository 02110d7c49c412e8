#include <phigs/vtk/workstation.hpp>

#include "input_devices.hpp"
#include "render_window.hpp"
#include "scene_builder.hpp"
#include "vector_recorder.hpp"

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkMath.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPlane.h>
#include <vtkPlaneCollection.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>
#include <stdexcept>

namespace phigs::vtk {

using detail::BatchKey;
using detail::BatchKind;
using detail::Chunk;
using detail::RootScene;

bool displayAvailable() { return detail::displayProblem().empty(); }
std::string displayUnavailableReason() { return detail::displayProblem(); }

namespace {

/// "out.png@800x600" → path and size; a suffix that is not WxH belongs to the path.
std::pair<std::string, Options> parseConnection(const std::string& connection, Options options) {
  const auto at = connection.rfind('@');
  if (at == std::string::npos) return {connection, options};
  const std::string size = connection.substr(at + 1);
  const auto x = size.find('x');
  const auto digits = [](const std::string& s) {
    return !s.empty() && s.size() < 6 && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
  };
  if (x == std::string::npos || !digits(size.substr(0, x)) || !digits(size.substr(x + 1))) return {connection, options};
  options.width = std::stoi(size.substr(0, x));
  options.height = std::stoi(size.substr(x + 1));
  return {connection.substr(0, at), options};
}

template <class Array, class T>
vtkSmartPointer<Array> makeArray(const std::vector<T>& values, int components, const char* name) {
  auto array = vtkSmartPointer<Array>::New();
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(static_cast<vtkIdType>(values.size() / static_cast<std::size_t>(components)));
  if (!values.empty()) std::memcpy(array->GetPointer(0), values.data(), values.size() * sizeof(T));
  if (name) array->SetName(name);
  return array;
}

/// A VTK array over a vector's storage, without copying: the vector must outlive the array and
/// not change (VTK only reads it; save = 1 keeps VTK from freeing it).
static_assert(std::is_same_v<vtkIdType, detail::CellIndex>, "VTK built with 64-bit ids is assumed");

template <class Array, class T>
vtkSmartPointer<Array> viewArray(std::vector<T>& values, int components, const char* name) {
  static_assert(std::is_same_v<typename Array::ValueType, T>);
  auto array = vtkSmartPointer<Array>::New();
  array->SetNumberOfComponents(components);
  array->SetArray(values.data(), static_cast<vtkIdType>(values.size()), 1);
  if (name) array->SetName(name);
  return array;
}

/// The polydata of one chunk: points, cells, and the cell arrays that map every cell back to
/// its primitive: colour (the scalars), record (→ pick path), structure, element, pick id. It
/// shares the chunk's arrays (a 10^6-instance picture would otherwise hold its geometry twice).
vtkSmartPointer<vtkPolyData> toPolyData(Chunk& chunk, BatchKind kind, const RootScene& scene) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetData(viewArray<vtkFloatArray>(chunk.points, 3, nullptr));
  poly->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  cells->SetData(viewArray<vtkIdTypeArray>(chunk.offsets, 1, nullptr),
                 viewArray<vtkIdTypeArray>(chunk.connectivity, 1, nullptr));
  if (kind == BatchKind::Lines)
    poly->SetLines(cells);
  else
    poly->SetPolys(cells);
  vtkCellData* data = poly->GetCellData();
  data->SetScalars(viewArray<vtkUnsignedCharArray>(chunk.colours, 3, "colour"));
  data->AddArray(viewArray<vtkIntArray>(chunk.records, 1, "record"));
  std::vector<int> structure(chunk.cells()), element(chunk.cells()), pickId(chunk.cells());
  for (std::size_t i = 0; i < chunk.cells(); ++i) {
    const auto& r = scene.records[static_cast<std::size_t>(chunk.records[i])];
    structure[i] = toInt(r.structure);
    element[i] = r.element;
    pickId[i] = r.pickIdentifier;
  }
  data->AddArray(makeArray<vtkIntArray>(structure, 1, "structure"));
  data->AddArray(makeArray<vtkIntArray>(element, 1, "element"));
  data->AddArray(makeArray<vtkIntArray>(pickId, 1, "pickid"));
  return poly;
}

using Clock = std::chrono::steady_clock;
double seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

struct RootView {
  RootScene scene;
  bool dirty = true;    // to be built again
  bool moved = false;   // only transformation elements were replaced: moving may do
  bool moving = false;  // has been moved once: its scenes keep their record matrices
  vtkSmartPointer<vtkRenderer> renderer;
  std::map<BatchKey, std::vector<vtkSmartPointer<vtkActor>>> actors;
  /// Per actor: the sides of its clip box it has a clipping plane on (bits 2·axis for the
  /// minimum, 2·axis + 1 for the maximum). Changing a mapper's
  /// planes makes VTK upload its buffers again, so they change only when the set does.
  std::map<BatchKey, std::vector<int>> clipSides;
};

}  // namespace

struct VtkWorkstation::Impl {
  VtkWorkstation& self;
  const Phigs& phigs;
  Mode mode;
  std::string path;
  Options options;
  int samples = 1;  // supersampling factor: the render window is samples times the surface
  std::string backend;
  std::string error;
  std::unique_ptr<detail::OnscreenWindow> onscreen;  // vtk-window: the window and its X connection
  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkRenderer> base;     // layer 0: the background; networks draw in layers above
  vtkSmartPointer<vtkRenderer> overlay;  // the top layer, once a MESSAGE came: its text
  vtkSmartPointer<vtkTextActor> message;
  vtkSmartPointer<vtkCamera> camera;
  vtkSmartPointer<vtkRenderWindowInteractor> interactor;
  std::unique_ptr<detail::InputMapping> inputs;  // mouse and keys → logical input devices
  std::map<StructureId, RootView> roots;
  detail::GeometryCache cache;
  UpdateStats stats;
  bool layoutDirty = true;
  bool replaceAll = true;  // representation changed: rebuild and re-upload everything
  bool needsRender = true;
  bool released = false;
  bool stopRequested = false;  // interact() / processEvents() asked to return
  bool closedByUser = false;   // q, e or the window closed: the window is gone
  double builtScreenScale = 1.0;
  std::optional<PickPath> echo;  // the pick echo (drawn highlighted)
  std::function<void(const std::optional<PickPath>&)> onPick;
  std::function<void(char)> onKey;
  std::function<void(int)> onStep;

  Impl(VtkWorkstation& ws, const Phigs& p, Mode m, std::string output, Options o)
      : self(ws), phigs(p), mode(m), path(std::move(output)), options(o) {
    if (options.width < 1 || options.height < 1 || options.width > 8192 || options.height > 8192)
      throw std::runtime_error("workstation size out of range");
    if (mode == Mode::Offscreen) {
      samples = std::clamp(std::min(options.supersampling, 8192 / std::max(options.width, options.height)), 1, 16);
      window = detail::createOffscreenWindow(options.width * samples, options.height * samples, backend);
    } else {
      onscreen = std::make_unique<detail::OnscreenWindow>(options.width, options.height,
                                                          "PHIGS workstation " + std::to_string(toInt(ws.id())));
      window = onscreen->window();
      backend = "glx";
    }
    camera = vtkSmartPointer<vtkCamera>::New();
    base = vtkSmartPointer<vtkRenderer>::New();
    base->SetActiveCamera(camera);
    base->SetLayer(0);
    window->AddRenderer(base);
    resetCamera();
    // The window opens now, with its input selected: a key pressed while the program computes
    // waits in the queue for the next SLEEP or UPDATE instead of being lost.
    if (mode == Mode::Window) createInteractor();  // the window is created already (see there)
  }

  ~Impl() { release(); }

  /// Destroys the window and its context. Never from inside a VTK event callback: the event
  /// loop would go on with the closed display (VTK 9.1 reads the closed X connection in
  /// XPending). The interactor goes after the window: the other order was seen to crash.
  void release() {
    if (released) return;
    released = true;
    if (interactor) interactor->RemoveAllObservers();
    window->Finalize();
    interactor = nullptr;
    if (onscreen) onscreen->close();  // the X connection last
  }

  // ---- The window's events (vtk-window only). No VTK event loop runs: VTK 9.1's X loop can
  // be entered once only, and its TerminateApp() destroys the window inside the loop. Our loop
  // calls ProcessEvents() (re-entrant), and a quit only sets flags: the window is closed by
  // handleEvents() after ProcessEvents() has returned.

  bool windowOpen() const { return mode == Mode::Window && !released && !closedByUser; }

  void quitByUser() {
    closedByUser = true;
    stopRequested = true;
    interactor->SetDone(true);  // ProcessEvents() stops dispatching
  }

  void createInteractor() {
    interactor = vtkSmartPointer<vtkRenderWindowInteractor>::New();
    interactor->SetRenderWindow(window);
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    interactor->SetInteractorStyle(style);
    interactor->Initialize();

    vtkNew<vtkCallbackCommand> exit;  // closing the window (WM_DELETE_WINDOW) comes here
    exit->SetClientData(this);
    exit->SetCallback([](vtkObject*, unsigned long, void* client, void*) { static_cast<Impl*>(client)->quitByUser(); });
    interactor->AddObserver(vtkCommand::ExitEvent, exit);

    vtkNew<vtkCallbackCommand> keys;
    keys->SetClientData(this);
    keys->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
      auto& impl = *static_cast<Impl*>(client);
      const char key = impl.interactor->GetKeyCode();
      if (key == 'q' || key == 'e') return impl.quitByUser();
      if (key == 'a') {
        impl.fitAll();
      } else if (key == 'h') {
        impl.resetCamera();
      } else if (key == 'p') {
        const int* at = impl.interactor->GetEventPosition();
        const auto picked = impl.pick((at[0] + 0.5) / impl.options.width, (at[1] + 0.5) / impl.options.height);
        impl.setEcho(picked);
        if (impl.onPick) impl.onPick(picked);
      } else if (impl.onKey) {
        impl.onKey(key);
      }
      if (impl.needsRender) impl.render();
    });
    // Before the trackball style, which would otherwise act on the same keys; its other key
    // bindings (wireframe, stereo, fly-to) do not apply to a PHIGS picture, so all are consumed.
    keys->SetAbortFlagOnExecute(1);
    interactor->AddObserver(vtkCommand::CharEvent, keys, 1.0f);
    // The arrow keys send no CharEvent: their key press, by key symbol.
    vtkNew<vtkCallbackCommand> arrows;
    arrows->SetClientData(this);
    arrows->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
      auto& impl = *static_cast<Impl*>(client);
      const char* symbol = impl.interactor->GetKeySym();
      const std::string name = symbol ? symbol : "";
      if (impl.onStep && (name == "Left" || name == "Right")) impl.onStep(name == "Left" ? -1 : 1);
      if (impl.needsRender) impl.render();
    });
    interactor->AddObserver(vtkCommand::KeyPressEvent, arrows, 1.0f);

    vtkNew<vtkCallbackCommand> cameraMoved;
    cameraMoved->SetClientData(this);
    cameraMoved->SetCallback([](vtkObject*, unsigned long, void* client, void*) {
      auto& impl = *static_cast<Impl*>(client);
      // Zooming changes the screen scale: markers and dashes are rebuilt to keep their size.
      if (impl.pending() || std::abs(impl.screenScale() / impl.builtScreenScale - 1) > 1e-3) impl.render();
    });
    style->AddObserver(vtkCommand::EndInteractionEvent, cameraMoved);
    interactor->AddObserver(vtkCommand::MouseWheelForwardEvent, cameraMoved, -1.0f);
    interactor->AddObserver(vtkCommand::MouseWheelBackwardEvent, cameraMoved, -1.0f);

    inputs = std::make_unique<detail::InputMapping>(self, phigs, interactor, options.width, options.height,
                                                    [this](const std::optional<PickPath>& picked) {
                                                      setEcho(picked);
                                                      if (needsRender) render();
                                                    });
  }

  /// Dispatches the pending window events, then closes the window if the user quit, else
  /// shows pending changes.
  void handleEvents() {
    if (!windowOpen()) return;
    interactor->ProcessEvents();
    if (closedByUser) return release();
    if (needsRender || pending()) render();
  }

  /// Handles events until `until`, or until the user quits or stopInteraction() is called.
  /// `tick` (if any) runs every `tickMilliseconds`; a false return ends the loop.
  void eventLoop(Clock::time_point until, const std::function<bool()>& tick, int tickMilliseconds) {
    stopRequested = false;
    const auto period = std::chrono::milliseconds(std::max(1, tickMilliseconds));
    auto nextTick = Clock::now() + period;
    handleEvents();
    while (windowOpen() && !stopRequested) {
      auto now = Clock::now();
      if (now >= until) break;
      if (tick && now >= nextTick) {
        if (!tick()) break;
        nextTick = Clock::now() + period;
        handleEvents();  // shows what the tick changed
        continue;
      }
      auto wake = std::min(until, now + std::chrono::milliseconds(20));
      if (tick) wake = std::min(wake, nextTick);
      detail::waitForWindowEvents(window, std::chrono::duration<double, std::milli>(wake - now).count());
      handleEvents();
    }
    stopRequested = false;
  }

  double deviceScale() const { return entry(detail::deviceTransform(self, options.width, options.height), 0, 0); }
  double defaultParallelScale() const { return options.height / 2.0; }

  void resetCamera() {
    // Looking down −z at the display surface: x right, y up, one world unit = one pixel.
    const Matrix4 d = detail::deviceTransform(self, options.width, options.height);
    const double zc = entry(d, 2, 2) * 0.5 + entry(d, 2, 3);
    const double w = options.width, h = options.height;
    camera->SetParallelProjection(1);
    camera->SetFocalPoint(w / 2, h / 2, zc);
    camera->SetPosition(w / 2, h / 2, zc + 4 * (w + h));
    camera->SetViewUp(0, 1, 0);
    camera->SetParallelScale(defaultParallelScale());
    needsRender = true;
  }

  bool drawnBounds(double bounds[6]) {
    vtkMath::UninitializeBounds(bounds);
    bool any = false;
    for (auto& [id, view] : roots) {
      double b[6];
      view.renderer->ComputeVisiblePropBounds(b);
      if (!vtkMath::AreBoundsInitialized(b)) continue;
      for (int i = 0; i < 3; ++i) {
        bounds[2 * i] = any ? std::min(bounds[2 * i], b[2 * i]) : b[2 * i];
        bounds[2 * i + 1] = any ? std::max(bounds[2 * i + 1], b[2 * i + 1]) : b[2 * i + 1];
      }
      any = true;
    }
    return any;
  }

  void fitAll() {
    sync();
    double b[6];
    if (!drawnBounds(b)) return resetCamera();
    double focal[3] = {(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2};
    double position[3], direction[3];
    camera->GetPosition(position);
    camera->GetDirectionOfProjection(direction);
    const double radius = std::max(
        1.0,
        std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4])) / 2);
    const double distance = 4 * (options.width + options.height) + radius;
    camera->SetFocalPoint(focal);
    camera->SetPosition(focal[0] - direction[0] * distance, focal[1] - direction[1] * distance,
                        focal[2] - direction[2] * distance);
    const double aspect = double(options.width) / options.height;
    camera->SetParallelScale(radius * std::max(1.0, 1.0 / aspect) * 1.05);
    needsRender = true;
  }

  /// Near and far planes that hold everything drawn and the NPC cube, whatever the camera.
  void updateClippingRange() {
    double b[6];
    const Matrix4 d = detail::deviceTransform(self, options.width, options.height);
    double cube[6] = {entry(d, 0, 3), entry(d, 0, 0) + entry(d, 0, 3), entry(d, 1, 3), entry(d, 1, 1) + entry(d, 1, 3),
                      entry(d, 2, 3), entry(d, 2, 2) + entry(d, 2, 3)};
    if (drawnBounds(b))
      for (int i = 0; i < 3; ++i) {
        cube[2 * i] = std::min(cube[2 * i], b[2 * i]);
        cube[2 * i + 1] = std::max(cube[2 * i + 1], b[2 * i + 1]);
      }
    double centre[3] = {(cube[0] + cube[1]) / 2, (cube[2] + cube[3]) / 2, (cube[4] + cube[5]) / 2};
    const double radius =
        std::sqrt((cube[1] - cube[0]) * (cube[1] - cube[0]) + (cube[3] - cube[2]) * (cube[3] - cube[2]) +
                  (cube[5] - cube[4]) * (cube[5] - cube[4])) /
            2 +
        1;
    double position[3], direction[3];
    camera->GetPosition(position);
    camera->GetDirectionOfProjection(direction);
    double along = 0;
    for (int i = 0; i < 3; ++i) along += (centre[i] - position[i]) * direction[i];
    if (along - radius < 1) {  // keep the eye outside the scene
      const double shift = radius + 1 - along;
      camera->SetPosition(position[0] - direction[0] * shift, position[1] - direction[1] * shift,
                          position[2] - direction[2] * shift);
      along += shift;
    }
    // Only when it changed: a modified camera makes every mapper refresh its uniforms.
    double range[2];
    camera->GetClippingRange(range);
    if (std::abs(range[0] - (along - radius)) > 1e-6 || std::abs(range[1] - (along + radius)) > 1e-6)
      camera->SetClippingRange(along - radius, along + radius);
  }

  double screenScale() const { return camera->GetParallelScale() / defaultParallelScale(); }

  /// A chunk's actor matrix (its placement) and its clipping to the view's clip limits and the
  /// workstation window: a plane only on the sides where the placed chunk reaches beyond them.
  void place(vtkActor& actor, int& sides, const Chunk& chunk, int view, std::map<int, detail::ClipBox>& boxes) {
    if (chunk.placement != Matrix4(1.0)) {
      vtkNew<vtkMatrix4x4> m;
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m->SetElement(r, c, chunk.placement[c][r]);
      actor.SetUserMatrix(m);
    }
    auto box = boxes.find(view);
    if (box == boxes.end()) box = boxes.emplace(view, detail::clipBox(self, view, options.width, options.height)).first;
    double b[6];
    placedBounds(chunk, b);
    int wanted = 0;
    for (int axis = 0; axis < 3; ++axis) {
      if (b[2 * axis] < box->second.min[axis]) wanted |= 1 << (2 * axis);
      if (b[2 * axis + 1] > box->second.max[axis]) wanted |= 1 << (2 * axis + 1);
    }
    if (wanted == sides) return;
    sides = wanted;
    auto* mapper = vtkPolyDataMapper::SafeDownCast(actor.GetMapper());
    mapper->RemoveAllClippingPlanes();
    for (int axis = 0; axis < 3; ++axis) {
      if (wanted & (1 << (2 * axis))) {
        vtkNew<vtkPlane> plane;
        double origin[3] = {0, 0, 0}, normal[3] = {0, 0, 0};
        origin[axis] = box->second.min[axis];
        normal[axis] = 1;
        plane->SetOrigin(origin);
        plane->SetNormal(normal);
        mapper->AddClippingPlane(plane);
      }
      if (wanted & (1 << (2 * axis + 1))) {
        vtkNew<vtkPlane> plane;
        double origin[3] = {0, 0, 0}, normal[3] = {0, 0, 0};
        origin[axis] = box->second.max[axis];
        normal[axis] = -1;
        plane->SetOrigin(origin);
        plane->SetNormal(normal);
        mapper->AddClippingPlane(plane);
      }
    }
  }

  /// The bounds of a chunk where it is drawn: its points' box through its placement (affine).
  static void placedBounds(const Chunk& chunk, double b[6]) {
    for (int axis = 0; axis < 3; ++axis) {
      b[2 * axis] = std::numeric_limits<double>::infinity();
      b[2 * axis + 1] = -std::numeric_limits<double>::infinity();
    }
    for (int corner = 0; corner < 8; ++corner) {
      const glm::dvec4 p =
          chunk.placement * glm::dvec4(chunk.bounds[corner & 1 ? 1 : 0], chunk.bounds[corner & 2 ? 3 : 2],
                                       chunk.bounds[corner & 4 ? 5 : 4], 1.0);
      for (int axis = 0; axis < 3; ++axis) {
        b[2 * axis] = std::min(b[2 * axis], p[axis]);
        b[2 * axis + 1] = std::max(b[2 * axis + 1], p[axis]);
      }
    }
  }

  /// Gives the moved chunks of a view their new placements (the GPU keeps their points).
  void applyMotion(RootView& view, const std::vector<detail::MovedChunk>& moved) {
    std::map<int, detail::ClipBox> boxes;
    for (const detail::MovedChunk& c : moved)
      place(*view.actors.at(c.key).at(c.index), view.clipSides.at(c.key).at(c.index),
            view.scene.batches.at(c.key)[c.index], c.key.view, boxes);
    stats.movedChunks += static_cast<int>(moved.size());
    std::size_t chunks = 0;
    for (const auto& [key, list] : view.scene.batches) chunks += list.size();
    stats.keptChunks += static_cast<int>(chunks - moved.size());
  }

  void applyScene(RootView& view, RootScene scene, bool uploadAll) {
    std::map<int, detail::ClipBox> boxes;
    for (auto& [key, chunks] : scene.batches) {
      auto& actors = view.actors[key];
      auto& sides = view.clipSides[key];
      const auto old = view.scene.batches.find(key);
      for (std::size_t i = 0; i < chunks.size(); ++i) {
        if (!uploadAll && i < actors.size() && old != view.scene.batches.end() && i < old->second.size() &&
            old->second[i] == chunks[i]) {
          // The kept actor's polydata shares the old chunk's arrays: keep those (equal) ones.
          std::swap(chunks[i], old->second[i]);
          ++stats.keptChunks;
          continue;
        }
        if (i >= actors.size()) {
          auto actor = vtkSmartPointer<vtkActor>::New();
          vtkNew<vtkPolyDataMapper> mapper;
          mapper->SetScalarModeToUseCellData();
          mapper->SetColorModeToDirectScalars();
          mapper->ScalarVisibilityOn();
          actor->SetMapper(mapper);
          actor->GetProperty()->LightingOff();
          actor->GetProperty()->SetLineWidth(key.width * static_cast<float>(samples));
          actor->PickableOff();
          view.renderer->AddActor(actor);
          actors.push_back(actor);
          sides.push_back(0);  // a new mapper has no clipping planes
        }
        auto poly = toPolyData(chunks[i], key.kind, scene);
        auto* mapper = vtkPolyDataMapper::SafeDownCast(actors[i]->GetMapper());
        mapper->SetInputData(poly);
        actors[i]->SetUserMatrix(nullptr);  // built where it is drawn
        place(*actors[i], sides[i], chunks[i], key.view, boxes);
        ++stats.uploadedChunks;
      }
      for (std::size_t i = chunks.size(); i < actors.size(); ++i) view.renderer->RemoveActor(actors[i]);
      actors.resize(std::min(actors.size(), chunks.size()));
      sides.resize(actors.size());
    }
    for (auto it = view.actors.begin(); it != view.actors.end();) {
      if (scene.batches.contains(it->first)) {
        ++it;
        continue;
      }
      for (auto& actor : it->second) view.renderer->RemoveActor(actor);
      view.clipSides.erase(it->first);
      it = view.actors.erase(it);
    }
    view.scene = std::move(scene);
  }

  /// Brings the VTK scene up to date with the posted networks (no rendering).
  void sync() {
    const auto& posted = self.postedStructures();
    if (layoutDirty) {
      for (auto it = roots.begin(); it != roots.end();) {
        if (self.isPosted(it->first)) {
          ++it;
          continue;
        }
        window->RemoveRenderer(it->second.renderer);
        it = roots.erase(it);
      }
      for (const PostedStructure& p : posted) {
        if (roots.contains(p.structure)) continue;
        RootView view;
        view.renderer = vtkSmartPointer<vtkRenderer>::New();
        view.renderer->SetActiveCamera(camera);
        view.renderer->InteractiveOff();
        view.renderer->SetLayer(1);
        window->AddRenderer(view.renderer);
        roots.emplace(p.structure, std::move(view));
      }
      // Priority decides overlap: each posted network is a layer (its own depth buffer),
      // drawn in ascending priority, ties in posting order. The lowest one clears to the
      // background; the base renderer only does so when nothing is posted.
      window->RemoveRenderer(base);
      int layer = 0;
      for (const PostedStructure& p : posted) {
        auto& renderer = roots.at(p.structure).renderer;
        renderer->SetLayer(layer);
        renderer->SetPreserveColorBuffer(layer > 0 ? 1 : 0);
        renderer->SetPreserveDepthBuffer(0);
        renderer->SetInteractive(layer == 0 ? 1 : 0);  // the trackball acts on the bottom layer
        ++layer;
      }
      if (posted.empty()) window->AddRenderer(base);
      layer = std::max(1, layer);
      if (overlay) overlay->SetLayer(layer++);
      window->SetNumberOfLayers(layer);
      layoutDirty = false;
      needsRender = true;
    }
    const double scale = screenScale();
    if (std::abs(scale / builtScreenScale - 1) > 1e-3) {
      for (auto& [id, view] : roots)
        if (view.scene.screenSized) view.dirty = true;
      builtScreenScale = scale;
    }
    const Colour background = self.realizedColour(0);
    base->SetBackground(background.red, background.green, background.blue);
    for (auto& [id, view] : roots) view.renderer->SetBackground(background.red, background.green, background.blue);
    stats = UpdateStats{};
    detail::DeviceSetup setup;
    setup.workstation = &self;
    setup.width = options.width;
    setup.height = options.height;
    setup.screenScale = builtScreenScale;
    setup.echo = echo ? &*echo : nullptr;
    for (auto& [id, view] : roots) {
      // Everything is re-uploaded (applyScene compares with nothing); the old chunks stay until
      // then, since the actors' polydata share their arrays.
      if (replaceAll) view.dirty = true;
      if (!view.dirty && view.moved) {
        const auto start = Clock::now();
        std::vector<detail::MovedChunk> moved;
        if (detail::moveScene(view.scene, phigs.store(), id, setup, moved)) {
          applyMotion(view, moved);
          stats.traversalSeconds += seconds(Clock::now() - start);
          ++stats.retraversedRoots;
          needsRender = true;
        } else {
          view.dirty = true;  // built again: what moved cannot be moved by matrices
        }
        view.moved = false;
      }
      if (view.dirty) {
        const auto start = Clock::now();
        setup.recordMatrices = view.moving;
        detail::SceneBuilder builder(setup, cache);
        RootScene scene = builder.build(phigs.store(), id);
        const auto built = Clock::now();
        applyScene(view, std::move(scene), replaceAll);
        stats.traversalSeconds += seconds(built - start);
        stats.uploadSeconds += seconds(Clock::now() - built);
        view.dirty = view.moved = false;
        ++stats.retraversedRoots;
        needsRender = true;
      }
      stats.primitives += view.scene.records.size();
    }
    replaceAll = false;
    self.pictureUpToDate();
  }

  /// MESSAGE: one line in the foreground colour over everything, 4 pixels from the lower left.
  void showMessage(const std::string& text) {
    if (released) return;
    if (!overlay) {
      overlay = vtkSmartPointer<vtkRenderer>::New();
      overlay->InteractiveOff();
      overlay->SetPreserveColorBuffer(1);
      overlay->SetPreserveDepthBuffer(0);
      message = vtkSmartPointer<vtkTextActor>::New();
      message->SetDisplayPosition(4 * samples, 4 * samples);
      message->GetTextProperty()->SetFontSize(14 * samples);
      overlay->AddActor2D(message);
      window->AddRenderer(overlay);
      layoutDirty = true;
    }
    const Colour c = self.realizedColour(1);
    message->GetTextProperty()->SetColor(c.red, c.green, c.blue);
    message->SetInput(text.c_str());
    needsRender = true;
    if (mode == Mode::Window) render();
  }

  void render() {
    if (released) return;  // a closed window would be re-created by Render()
    sync();
    updateClippingRange();
    const auto start = Clock::now();
    window->Render();
    stats.renderSeconds = seconds(Clock::now() - start);
    needsRender = false;
  }

  /// Vector output: every posted network traversed again by the scene builder with a recorder,
  /// in ascending priority (as the layers), at zoom 1 (the display surface, not the camera).
  std::string writeVector(const std::string& file, VectorStats* counts) {
    const std::optional<VectorFormat> format = vectorFormatOf(file);
    if (!format) return "cannot write '" + file + "': a vector file must end in .svg, .pdf or .eps";
    if (released) return "cannot write '" + file + "': the workstation is closed";
    detail::VectorRecorder recorder;
    detail::DeviceSetup setup;
    setup.workstation = &self;
    setup.width = options.width;
    setup.height = options.height;
    setup.echo = echo ? &*echo : nullptr;
    setup.recorder = &recorder;
    for (const PostedStructure& p : self.postedStructures()) {
      recorder.beginNetwork();
      detail::SceneBuilder(setup, cache).build(phigs.store(), p.structure);
    }
    return detail::writeVectorFile(recorder, self, options.width, options.height, *format, file, counts);
  }

  double bareMergedFrameSeconds(int frames) {
    render();
    // Every chunk of every network appended into one polydata: lines and triangles.
    std::vector<float> points;
    std::vector<std::int64_t> lineOffsets{0}, lineConnectivity, polyOffsets{0}, polyConnectivity;
    std::vector<std::uint8_t> colours;  // lines' colours first, then the triangles'
    std::vector<std::uint8_t> polyColours;
    for (auto& [id, view] : roots)
      for (const auto& [key, chunks] : view.scene.batches)
        for (const Chunk& c : chunks) {
          const auto first = static_cast<std::int64_t>(points.size() / 3);
          points.insert(points.end(), c.points.begin(), c.points.end());
          auto& offsets = key.kind == BatchKind::Lines ? lineOffsets : polyOffsets;
          auto& connectivity = key.kind == BatchKind::Lines ? lineConnectivity : polyConnectivity;
          auto& rgb = key.kind == BatchKind::Lines ? colours : polyColours;
          for (std::size_t i = 1; i < c.offsets.size(); ++i)
            offsets.push_back(c.offsets[i] + offsets.back() - c.offsets[i - 1]);
          for (std::int64_t v : c.connectivity) connectivity.push_back(v + first);
          rgb.insert(rgb.end(), c.colours.begin(), c.colours.end());
        }
    colours.insert(colours.end(), polyColours.begin(), polyColours.end());
    vtkNew<vtkPolyData> poly;
    vtkNew<vtkPoints> pts;
    pts->SetData(makeArray<vtkFloatArray>(points, 3, nullptr));
    poly->SetPoints(pts);
    vtkNew<vtkCellArray> lines, polys;
    lines->SetData(makeArray<vtkIdTypeArray>(lineOffsets, 1, nullptr),
                   makeArray<vtkIdTypeArray>(lineConnectivity, 1, nullptr));
    polys->SetData(makeArray<vtkIdTypeArray>(polyOffsets, 1, nullptr),
                   makeArray<vtkIdTypeArray>(polyConnectivity, 1, nullptr));
    poly->SetLines(lines);
    poly->SetPolys(polys);
    poly->GetCellData()->SetScalars(makeArray<vtkUnsignedCharArray>(colours, 3, "colour"));
    return renderAlone(poly, frames).steadyFrameSeconds;
  }

  /// Benchmark baselines: `poly` as one actor in this window with the networks hidden; the
  /// first frame (compile, upload) and the median of `frames` more.
  BareFloor renderAlone(vtkPolyData* poly, int frames) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(poly);
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->LightingOff();
    for (auto& [id, view] : roots) view.renderer->DrawOff();
    if (!roots.empty()) window->AddRenderer(base);
    base->AddActor(actor);
    BareFloor floor;
    const auto first = Clock::now();
    window->Render();
    floor.firstFrameSeconds = seconds(Clock::now() - first);
    std::vector<double> times;
    for (int i = 0; i < std::max(1, frames); ++i) {
      const auto start = Clock::now();
      window->Render();
      times.push_back(seconds(Clock::now() - start));
    }
    base->RemoveActor(actor);
    if (!roots.empty()) window->RemoveRenderer(base);
    for (auto& [id, view] : roots) view.renderer->DrawOn();
    needsRender = true;
    std::sort(times.begin(), times.end());
    floor.steadyFrameSeconds = times[times.size() / 2];
    floor.polydataBytes = static_cast<std::size_t>(poly->GetActualMemorySize()) * 1024;
    return floor;
  }

  BareFloor bareFloor(BareLines lines, int frames) {
    render();
    const auto start = Clock::now();
    vtkNew<vtkPolyData> poly;  // over the vectors' storage, as the chunks' polydata are
    vtkNew<vtkPoints> pts;
    pts->SetData(viewArray<vtkFloatArray>(lines.points, 3, nullptr));
    poly->SetPoints(pts);
    vtkNew<vtkCellArray> cells;
    cells->SetData(viewArray<vtkIdTypeArray>(lines.offsets, 1, nullptr),
                   viewArray<vtkIdTypeArray>(lines.connectivity, 1, nullptr));
    poly->SetLines(cells);
    poly->GetCellData()->SetScalars(viewArray<vtkUnsignedCharArray>(lines.colours, 3, "colour"));
    const double build = seconds(Clock::now() - start);  // the mapper and actor: renderAlone's
    BareFloor floor = renderAlone(poly, frames);
    floor.buildSeconds = build;
    return floor;
  }

  Image capture() {
    if (released) return {};
    // An X window's back buffer is undefined after a swap (event loop, expose): draw again.
    if (needsRender || pending() || mode == Mode::Window) render();
    Image image;
    image.width = options.width * samples;
    image.height = options.height * samples;
    vtkNew<vtkUnsignedCharArray> pixels;
    window->GetPixelData(0, 0, image.width - 1, image.height - 1, 0, pixels, 0);
    image.rgb.assign(pixels->GetPointer(0), pixels->GetPointer(0) + pixels->GetNumberOfValues());
    return downsample(image, samples);
  }

  void setEcho(const std::optional<PickPath>& picked) {
    if (picked == echo) return;
    // Only the networks of the old and the new echo are drawn again.
    const auto redraw = [this](const std::optional<PickPath>& p) {
      if (p && !p->empty())
        if (auto it = roots.find(p->front().structure); it != roots.end()) it->second.dirty = true;
    };
    redraw(echo);
    redraw(picked);
    echo = picked;
    needsRender = true;
  }

  bool pending() const {
    if (layoutDirty || replaceAll) return true;
    return std::any_of(roots.begin(), roots.end(), [](const auto& r) { return r.second.dirty || r.second.moved; });
  }

  /// The connection's file: vectors when it ends in .svg, .pdf or .eps, else a PNG.
  void writeOutput() { error = vectorFormatOf(path) ? writeVector(path, nullptr) : vtk::writePng(capture(), path); }

  std::optional<PickPath> pick(double x, double y) {
    const Filter& filter = self.pickFilter();
    if (filter.inclusion.empty()) return std::nullopt;  // ISO: nothing is pickable yet
    sync();
    updateClippingRange();
    const double w = options.width, h = options.height;
    const double px = x * w, py = y * h;
    vtkMatrix4x4* p = camera->GetCompositeProjectionTransformMatrix(w / h, -1, 1);
    double m[4][4];
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) m[i][j] = p->GetElement(i, j);
    struct Screen {
      double x, y, depth;
    };
    std::vector<Screen> screen;
    const auto& posted = self.postedStructures();
    for (auto root = posted.rbegin(); root != posted.rend(); ++root) {
      const RootView& view = roots.at(root->structure);
      const RootScene& scene = view.scene;
      std::vector<char> eligible(scene.nameSets.size());
      for (std::size_t i = 0; i < eligible.size(); ++i) eligible[i] = filter.eligible(scene.nameSets[i]);
      double bestDepth = std::numeric_limits<double>::infinity();
      std::int32_t best = -1;
      const auto consider = [&](double depth, std::int32_t record) {
        if (depth < bestDepth - 1e-9 || (depth <= bestDepth + 1e-9 && record > best)) {
          bestDepth = depth;
          best = record;
        }
      };
      for (const auto& [key, chunks] : scene.batches) {
        const double tolerance = key.kind == BatchKind::Lines ? std::max(3.0, key.width / 2.0 + 1.5) : 1.0;
        for (const Chunk& chunk : chunks) {
          double pm[4][4];  // the camera after the chunk's placement
          for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) {
              pm[i][j] = 0;
              for (int k = 0; k < 4; ++k) pm[i][j] += m[i][k] * chunk.placement[j][k];
            }
          screen.resize(chunk.points.size() / 3);
          for (std::size_t i = 0; i < screen.size(); ++i) {
            const double v[3] = {chunk.points[3 * i], chunk.points[3 * i + 1], chunk.points[3 * i + 2]};
            double r[4];
            for (int k = 0; k < 4; ++k) r[k] = pm[k][0] * v[0] + pm[k][1] * v[1] + pm[k][2] * v[2] + pm[k][3];
            screen[i] = {(r[0] / r[3] + 1) / 2 * w, (r[1] / r[3] + 1) / 2 * h, r[2] / r[3]};
          }
          for (std::size_t c = 0; c < chunk.cells(); ++c) {
            const std::int32_t record = chunk.records[c];
            if (!eligible[scene.records[static_cast<std::size_t>(record)].nameSet]) continue;
            const auto first = static_cast<std::size_t>(chunk.offsets[c]);
            const auto last = static_cast<std::size_t>(chunk.offsets[c + 1]);
            if (key.kind == BatchKind::Lines) {
              for (std::size_t k = first; k + 1 < last; ++k) {
                const Screen& a = screen[static_cast<std::size_t>(chunk.connectivity[k])];
                const Screen& b = screen[static_cast<std::size_t>(chunk.connectivity[k + 1])];
                const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
                const double t = len2 > 0 ? std::clamp(((px - a.x) * dx + (py - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
                const double ex = a.x + t * dx - px, ey = a.y + t * dy - py;
                if (ex * ex + ey * ey <= tolerance * tolerance) consider(a.depth + t * (b.depth - a.depth), record);
              }
            } else if (last - first == 3) {
              const Screen& a = screen[static_cast<std::size_t>(chunk.connectivity[first])];
              const Screen& b = screen[static_cast<std::size_t>(chunk.connectivity[first + 1])];
              const Screen& d = screen[static_cast<std::size_t>(chunk.connectivity[first + 2])];
              const double area = (b.x - a.x) * (d.y - a.y) - (d.x - a.x) * (b.y - a.y);
              if (std::abs(area) < 1e-12) continue;
              const double l1 = ((b.x - px) * (d.y - py) - (d.x - px) * (b.y - py)) / area;
              const double l2 = ((d.x - px) * (a.y - py) - (a.x - px) * (d.y - py)) / area;
              const double l3 = 1 - l1 - l2;
              // Inside, or within the tolerance of an edge (thin glyph strokes stay pickable).
              const double slack = tolerance / std::sqrt(std::abs(area));
              if (l1 >= -slack && l2 >= -slack && l3 >= -slack)
                consider(l1 * a.depth + l2 * b.depth + l3 * d.depth, record);
            }
          }
        }
      }
      if (best >= 0) {
        const auto& r = scene.records[static_cast<std::size_t>(best)];
        return PickPath(scene.paths.begin() + r.pathBegin, scene.paths.begin() + r.pathBegin + r.pathSize);
      }
    }
    return std::nullopt;
  }
};

VtkWorkstation::VtkWorkstation(WorkstationId id, const Phigs& phigs, Mode mode, const std::string& connection,
                               Options options)
    : Workstation(id, mode == Mode::Offscreen ? offscreenType : windowType) {
  auto [path, size] = parseConnection(connection, options);
  impl_ = std::make_unique<Impl>(*this, phigs, mode, path, size);
}

VtkWorkstation::~VtkWorkstation() = default;

void VtkWorkstation::structureChanged(StructureId id) {
  impl_->cache.clearTessellations();
  for (auto& [root, view] : impl_->roots)
    if (std::binary_search(view.scene.visited.begin(), view.scene.visited.end(), id)) view.dirty = true;
}

void VtkWorkstation::transformationReplaced(StructureId id) {
  // The tessellations stay valid: no other element changed, and replacing keeps the addresses.
  for (auto& [root, view] : impl_->roots)
    if (std::binary_search(view.scene.visited.begin(), view.scene.visited.end(), id)) view.moved = view.moving = true;
}

void VtkWorkstation::postingsChanged() { impl_->layoutDirty = true; }

void VtkWorkstation::representationChanged() {
  impl_->replaceAll = true;
  impl_->resetCamera();  // the workstation transformation may have changed
}

void VtkWorkstation::update(const Phigs&) {
  if (impl_->released) return;
  impl_->render();
  if (impl_->mode == Mode::Offscreen && !impl_->path.empty()) impl_->writeOutput();
}

void VtkWorkstation::redraw(const Phigs& phigs) {
  impl_->replaceAll = true;
  update(phigs);
}

void VtkWorkstation::close(const Phigs& phigs) {
  // The implicit update shows the final picture; an offscreen workstation without a PNG path
  // shows it to nobody, and at 10^6 instances that frame is seconds of software rendering.
  if (impl_->mode == Mode::Window || !impl_->path.empty()) update(phigs);
  impl_->release();
}

std::optional<PickPath> VtkWorkstation::pick(const Phigs&, double x, double y) {
  if (impl_->released) return std::nullopt;
  return impl_->pick(x, y);
}

bool VtkWorkstation::displaySurfaceEmpty() const { return impl_->stats.primitives == 0; }

std::array<double, 2> VtkWorkstation::displaySurfaceSize() const {
  return {static_cast<double>(impl_->options.width), static_cast<double>(impl_->options.height)};
}

bool VtkWorkstation::waitForOperator(const std::function<bool()>& done, double seconds) {
  if (!impl_->windowOpen()) return false;
  const auto until =
      seconds < 1e6 ? Clock::now() + std::chrono::microseconds(static_cast<long long>(std::max(0.0, seconds) * 1e6))
                    : Clock::time_point::max();
  impl_->eventLoop(
      until, [&done] { return !done(); }, 10);
  return impl_->windowOpen();
}

void VtkWorkstation::pollOperator() { impl_->handleEvents(); }

void VtkWorkstation::echoPick(const std::optional<PickPath>& path) { impl_->setEcho(path); }
const std::optional<PickPath>& VtkWorkstation::pickEcho() const noexcept { return impl_->echo; }

Mode VtkWorkstation::mode() const noexcept { return impl_->mode; }
const std::string& VtkWorkstation::backend() const noexcept { return impl_->backend; }
int VtkWorkstation::width() const noexcept { return impl_->options.width; }
int VtkWorkstation::height() const noexcept { return impl_->options.height; }
const std::string& VtkWorkstation::outputPath() const noexcept { return impl_->path; }
const std::string& VtkWorkstation::lastError() const noexcept { return impl_->error; }
const UpdateStats& VtkWorkstation::lastUpdate() const noexcept { return impl_->stats; }
double VtkWorkstation::bareMergedFrameSeconds(int frames) { return impl_->bareMergedFrameSeconds(frames); }
VtkWorkstation::BareFloor VtkWorkstation::bareFloor(BareLines lines, int frames) {
  return impl_->bareFloor(std::move(lines), frames);
}
Image VtkWorkstation::capture() { return impl_->capture(); }
std::string VtkWorkstation::writePng(const std::string& path) { return vtk::writePng(impl_->capture(), path); }
std::string VtkWorkstation::writeVector(const std::string& path, VectorStats* stats) {
  return impl_->writeVector(path, stats);
}
bool VtkWorkstation::closedByUser() const noexcept { return impl_->closedByUser; }
void VtkWorkstation::renderFrame() { impl_->render(); }
void VtkWorkstation::resetCamera() { impl_->resetCamera(); }
void VtkWorkstation::fitAll() { impl_->fitAll(); }
void VtkWorkstation::zoomCamera(double factor) {
  if (factor > 0) impl_->camera->Zoom(factor);
  impl_->needsRender = true;
}
void VtkWorkstation::rotateCamera(double azimuthDegrees, double elevationDegrees) {
  impl_->camera->Azimuth(azimuthDegrees);
  impl_->camera->Elevation(elevationDegrees);
  impl_->camera->OrthogonalizeViewUp();
  impl_->needsRender = true;
}

void VtkWorkstation::interact(const std::function<bool()>& tick, int tickMilliseconds,
                              const std::function<void(const std::optional<PickPath>&)>& onPick) {
  if (onPick) impl_->onPick = onPick;
  impl_->eventLoop(Clock::time_point::max(), tick, tickMilliseconds);
}

void VtkWorkstation::stopInteraction() { impl_->stopRequested = true; }

void VtkWorkstation::processEvents(double milliseconds) {
  const auto duration = std::chrono::microseconds(static_cast<long long>(std::clamp(milliseconds, 0.0, 1e12) * 1000));
  impl_->eventLoop(Clock::now() + duration, {}, 0);
}

void VtkWorkstation::pollEvents() { impl_->handleEvents(); }

void VtkWorkstation::showMessage(const std::string& text) {
  Workstation::showMessage(text);
  impl_->showMessage(text);
}

void VtkWorkstation::setPickHandler(std::function<void(const std::optional<PickPath>&)> onPick) {
  impl_->onPick = std::move(onPick);
}

void VtkWorkstation::setKeyHandler(std::function<void(char)> onKey) { impl_->onKey = std::move(onKey); }
void VtkWorkstation::setStepHandler(std::function<void(int)> onStep) { impl_->onStep = std::move(onStep); }

WorkstationDescription describeWorkstationTypes(const Options& options) {
  WorkstationDescription d;
  d.category = WorkstationCategory::Outin;
  d.classification = WorkstationClassification::Raster;
  // Device coordinates are the display surface normalised to [0, 1]^3 (SET WORKSTATION
  // VIEWPORT takes nothing beyond it); the raster is the surface's pixels.
  d.displaySpace = {DeviceCoordinateUnits::Other, {1.0, 1.0, 1.0}, {options.width, options.height, 0}};
  if (options.background) predefineBackground(d, *options.background);
  d.annotation = {{1, 2}, 0, 0.0, 1.0};
  // NONE draws in traversal order, ZBUFF sorts the primitives with identifier ON by depth
  // (docs/vtk.md, "Visibility"); a new mode is drawn at the next UPDATE or REDRAW (IRG).
  d.hlhsr = {{hlhsrIdentifierOff, hlhsrIdentifierOn}, {hlhsrModeNone, hlhsrModeZbuffer}};
  // Widths and sizes in DC: a pixel is 1 / width of the normalised surface.
  const double pixel = 1.0 / options.width;
  for (LineFacilities* f : {&d.polylineFacilities, &d.edgeFacilities}) {
    f->nominalWidth = detail::nominalLinewidth * pixel;
    f->minWidth = detail::minLinewidth * pixel;
    f->maxWidth = detail::maxLinewidth * pixel;
  }
  d.polymarkerFacilities.nominalSize = detail::nominalMarkerSize * pixel;
  d.polymarkerFacilities.minSize = detail::minMarkerSize * pixel;
  d.polymarkerFacilities.maxSize = detail::maxMarkerSize * pixel;
  // Text is measured with the fonts it is drawn with, laid out as the scene builder lays it out.
  auto fonts = std::make_shared<detail::FontLibrary>();
  d.textExtent = [fonts](const TextExtentRequest& r) {
    return detail::layoutText(*fonts, fonts->resolve(r.font), detail::decodeUtf8(r.text), std::abs(r.expansionFactor),
                              r.spacing, r.path, r.alignment)
        .extent(std::abs(r.height));
  };
  d.inputDevices = {1, 1, 1, 1, 1, 1};
  for (const RegisteredGdp& g : registeredGdps()) d.generalizedDrawingPrimitives.push_back(g.identifier);  // all drawn
  return d;
}

void registerWorkstationTypes(Phigs& phigs, Options options) {
  const Phigs* session = &phigs;
  const WorkstationDescription description = describeWorkstationTypes(options);
  phigs.registerWorkstationType(
      offscreenType,
      [session, options](WorkstationId id, const std::string& connection) -> std::unique_ptr<Workstation> {
        try {
          return std::make_unique<VtkWorkstation>(id, *session, Mode::Offscreen, connection, options);
        } catch (const std::exception& e) {  // OPEN WORKSTATION reports 55; say why on stderr
          std::cerr << "vtk-offscreen: cannot open workstation " << toInt(id) << ": " << e.what() << '\n';
          return nullptr;
        }
      },
      description);
  phigs.registerWorkstationType(
      windowType,
      [session, options](WorkstationId id, const std::string& connection) -> std::unique_ptr<Workstation> {
        if (!displayAvailable()) return nullptr;  // OPEN WORKSTATION reports 55; VTK would abort
        try {
          return std::make_unique<VtkWorkstation>(id, *session, Mode::Window, connection, options);
        } catch (const std::exception& e) {
          std::cerr << "vtk-window: cannot open workstation " << toInt(id) << ": " << e.what() << '\n';
          return nullptr;
        }
      },
      description);
}

}  // namespace phigs::vtk
