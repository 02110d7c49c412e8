#pragma once
/// \file The VTK workstations: `vtk-offscreen` (a hardcopy workstation: UPDATE WORKSTATION and
/// CLOSE WORKSTATION write the PNG named by the connection string) and `vtk-window` (an X window
/// with a trackball camera). Both draw posted networks as batched, pre-transformed polydata and
/// pick on the CPU. This header includes no VTK header: VTK is a private dependency.
#include <phigs/phigs.hpp>
#include <phigs/vtk/image.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace phigs::vtk {

/// Workstation type names as OPEN WORKSTATION takes them.
inline constexpr const char* offscreenType = "vtk-offscreen";
inline constexpr const char* windowType = "vtk-window";

/// Supersampling factor `phigs render` uses by default (measured in docs/vtk.md: 3 x 3 samples
/// give lines and glyph edges 10 coverage levels for about 6x the cost of an aliased picture,
/// some 0.1 s at 600 x 600).
inline constexpr int defaultSupersampling = 3;

/// How a VTK workstation is set up when it opens.
struct Options {
  int width = 600;   ///< display surface size in pixels (the workstation viewport is normalised to it)
  int height = 600;  ///< pixels
  /// Offscreen only: draws k times larger (line widths too) and averages k x k samples per pixel
  /// in linear light, so lines, edges and text are antialiased. 1 draws the exact, aliased
  /// picture the pixel tests use. Lowered where k times the size would pass 8192 pixels.
  int supersampling = 1;
  /// The predefined background (colour index 0; index 1 becomes the contrasting black or
  /// white); unset: black. A program's SET COLOUR REPRESENTATION of index 0 or 1 still decides.
  std::optional<Colour> background;
};

/// A posted structure whose traversal visits more elements than this is not drawn (with a
/// warning): a few lines of program can build 2^60 instances. Sized first, by traversalSize.
inline constexpr std::uint64_t maxDrawnElementVisits = 20'000'000;

struct VectorStats;

/// How a workstation reaches OpenGL.
enum class Mode { Offscreen, Window };

/// True when an X display can be opened (DISPLAY set and the server answers). VTK 9.1 aborts
/// the process when it tries to open a window without one, so this is checked first.
bool displayAvailable();
/// Why no window can be opened ("DISPLAY is not set", ...); empty when a display is available.
std::string displayUnavailableReason();

/// Registers `vtk-offscreen` and `vtk-window` with `phigs`. The connection string of an
/// offscreen workstation is the PNG path, optionally followed by `@WxH` ("out.png@800x600");
/// a path ending in .svg, .pdf or .eps is written as vectors (writeVector); an empty path
/// renders without writing. OPEN WORKSTATION of `vtk-window` fails with error 55
/// when there is no display.
void registerWorkstationTypes(Phigs& phigs, Options options = {});
/// The description table both types are registered with: category OUTIN (one logical input
/// device of every class, device number 1: the window's mouse and keys drive them, docs/vtk.md;
/// offscreen they take injected actions only), RASTER, options.width x options.height pixels,
/// the predefined background of `options`.
WorkstationDescription describeWorkstationTypes(const Options& options);

/// What the last UPDATE did (retained mode made visible; the tests and the benchmark read it).
struct UpdateStats {
  int retraversedRoots = 0;     ///< posted networks traversed again
  int uploadedChunks = 0;       ///< polydata chunks replaced (re-uploaded to the GPU)
  int keptChunks = 0;           ///< chunks whose data did not change
  int movedChunks = 0;          ///< chunks that kept their data and got a new actor matrix
  std::size_t primitives = 0;   ///< primitive instances drawn (all posted networks)
  double traversalSeconds = 0;  ///< re-traversal and batch building (CPU)
  double uploadSeconds = 0;     ///< polydata creation for replaced chunks
  double renderSeconds = 0;     ///< vtkRenderWindow::Render (GPU upload of changed chunks + draw)
};

/// A VTK workstation. Geometry lives in device pixels: every primitive is transformed on the
/// CPU by DC ← workstation transformation · view mapping · view orientation · C, so the VTK
/// camera only shows the display surface (or rotates it, in the window). A chunk that moved
/// with a replaced transformation keeps its points and gets an actor matrix (docs/vtk.md).
class VtkWorkstation : public Workstation {
 public:
  /// Opens the device; throws std::runtime_error if no OpenGL context can be created.
  VtkWorkstation(WorkstationId id, const Phigs& phigs, Mode mode, const std::string& connection, Options options);
  ~VtkWorkstation() override;

  /// Marks the posted networks that contain `id` for re-traversal at the next update.
  void structureChanged(StructureId id) override;
  /// Marks the posted networks that contain `id` for moving at the next update: what lies under
  /// a replaced transformation keeps its buffers and gets a new actor matrix where one matrix
  /// moves all of a chunk (else it is drawn again).
  void transformationReplaced(StructureId id) override;
  /// Re-layers the networks (priority order) at the next update.
  void postingsChanged() override;
  /// Tables, window, viewport or filters changed: everything is rebuilt at the next update.
  void representationChanged() override;
  /// Brings the picture up to date (re-traversing only changed networks), renders, and for an
  /// offscreen workstation with a path writes the PNG.
  void update(const Phigs& phigs) override;
  /// Re-traverses everything, then as update.
  void redraw(const Phigs& phigs) override;
  /// The implicit update (PNG written), then the OpenGL resources are released. Offscreen
  /// without a PNG path there is nobody to show it to: only the release.
  void close(const Phigs& phigs) override;
  /// True when the last update drew no primitive instance (UpdateStats::primitives).
  bool displaySurfaceEmpty() const override;
  /// Both VTK types are OUTIN: they have a pick device.
  bool hasPickDevice() const override { return true; }
  /// CPU pick through the current camera: the frontmost eligible primitive within a few
  /// pixels of (x, y); higher priority networks first, then nearest depth, then latest drawn.
  std::optional<PickPath> pick(const Phigs& phigs, double x, double y) override;
  /// width x height pixels.
  std::array<double, 2> displaySurfaceSize() const override;
  /// A window runs its event loop (the user's clicks and keys become operator actions) for up
  /// to `seconds` or until `done()`; false offscreen or once the user closed the window.
  bool waitForOperator(const std::function<bool()>& done, double seconds) override;
  /// A window handles the events pending now.
  void pollOperator() override;
  /// MESSAGE: the text is drawn over the picture, in its lower left corner, until the next
  /// message (in the window at once; offscreen in the next capture and PNG).
  void showMessage(const std::string& text) override;

  /// Offscreen (EGL or GLX) or an X window.
  Mode mode() const noexcept;
  /// The OpenGL path it draws through: "egl" (offscreen, no X) or "glx".
  const std::string& backend() const noexcept;
  /// Display surface width in pixels.
  int width() const noexcept;
  /// Display surface height in pixels.
  int height() const noexcept;
  /// The PNG path from the connection string (empty: do not write).
  const std::string& outputPath() const noexcept;
  /// The last device error (a PNG that could not be written); empty when none.
  const std::string& lastError() const noexcept;
  /// Reads back the current frame (renders first if anything is pending); an empty image once
  /// the workstation is closed.
  Image capture();
  /// Writes the current frame as a PNG (as UPDATE does for the connection's path); returns
  /// an error message, empty on success.
  std::string writePng(const std::string& path);
  /// Writes what the workstation shows as an SVG, PDF or EPS file, chosen by `path`'s extension
  /// (see <phigs/vtk/vector_output.hpp>): its posted networks traversed by the same scene
  /// builder, in the default view; returns an error message, empty on success.
  std::string writeVector(const std::string& path, VectorStats* stats = nullptr);
  /// Renders once without re-traversal (for benchmarks: a steady frame).
  void renderFrame();
  /// What the last update (or frame) did.
  const UpdateStats& lastUpdate() const noexcept;
  /// Benchmark baseline: renders the same geometry as one bare merged polydata (one actor,
  /// no layers, no chunks) in this window `frames` times; returns the median frame seconds.
  double bareMergedFrameSeconds(int frames);
  /// Benchmark floor for a whole picture: polylines in device pixels (points x, y, z; VTK cell
  /// offsets and connectivity; RGB per cell), as a program that skips PHIGS would hand them to
  /// VTK: one polydata over the vectors' storage (no copy), one actor, in this window with its
  /// own networks hidden.
  struct BareLines {
    std::vector<float> points;
    std::vector<long long> offsets{0}, connectivity;  // vtkIdType
    std::vector<std::uint8_t> colours;
  };
  struct BareFloor {
    double buildSeconds = 0;        ///< polydata over the vectors
    double firstFrameSeconds = 0;   ///< the first Render (shader compile, upload, draw)
    double steadyFrameSeconds = 0;  ///< median of `frames` further frames
    std::size_t polydataBytes = 0;  ///< vtkPolyData::GetActualMemorySize
  };
  BareFloor bareFloor(BareLines lines, int frames);

  /// The camera showing the display surface exactly (the default view: the unit NPC cube).
  void resetCamera();
  /// "Fit all": a camera framing everything drawn.
  void fitAll();
  /// Zooms the camera by `factor` (> 1 magnifies); markers keep their size on screen.
  void zoomCamera(double factor);
  /// Rotates the camera about the view up vector (azimuth) and the right vector (elevation).
  void rotateCamera(double azimuthDegrees, double elevationDegrees);

  /// The interactive loop of a `vtk-window`: handles window events until the user quits (`q`,
  /// `e`, closing the window), `tick` returns false or stopInteraction() is called. `tick` is
  /// called every `tickMilliseconds` (a program may edit and update in it); pending changes
  /// are shown after each tick. Keys: `a` fit all, `h` home (default view), `p` pick under the
  /// mouse (reported to `onPick`, if given, else to the pick handler), `q` or `e` quit; other
  /// keys go to the key handler. Once the user has quit, the window is closed (closedByUser()).
  void interact(const std::function<bool()>& tick, int tickMilliseconds,
                const std::function<void(const std::optional<PickPath>&)>& onPick);
  /// Ends a running interact() or processEvents() early (from a tick or a handler).
  void stopInteraction();
  /// Shows pending changes and handles window events for `milliseconds` (SLEEP in an
  /// animating program); returns early if the user quits or stopInteraction() is called.
  void processEvents(double milliseconds);
  /// Handles the window events pending now and shows pending changes, without waiting (UPDATE
  /// WORKSTATION in an animating program).
  void pollEvents();
  /// The pick echo: the primitive a pick path ends at is drawn highlighted (as the highlighting
  /// filter draws), until the next echo; nullopt removes it. `p` in the window echoes its pick.
  void echoPick(const std::optional<PickPath>& path);
  /// The path echoed now, if any.
  const std::optional<PickPath>& pickEcho() const noexcept;
  /// Where `p` reports picks when interact() was given no handler (also during processEvents).
  void setPickHandler(std::function<void(const std::optional<PickPath>&)> onPick);
  /// Receives the keys the window does not handle itself (all but a, h, p, q, e).
  void setKeyHandler(std::function<void(char key)> onKey);
  /// Receives the left and right arrow keys as a step of −1 or +1 (an animation's frames).
  void setStepHandler(std::function<void(int step)> onStep);
  /// True once the user quit (`q`, `e` or closing the window). The window is closed then:
  /// updates, frames and picks do nothing, capture() returns an empty image.
  bool closedByUser() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace phigs::vtk
