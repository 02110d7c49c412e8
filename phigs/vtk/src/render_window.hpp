#pragma once
// Private to phigs::vtk: how a workstation gets an OpenGL render window. Offscreen windows use a
// surfaceless Mesa EGL context (no X server needed) and fall back to GLX under X; onscreen
// windows need an X display, which is checked first because VTK 9.1 aborts without one.
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <string>

namespace phigs::vtk::detail {

/// Empty when an X display can be opened, else the reason.
std::string displayProblem();

/// An offscreen render window of w×h pixels, MSAA off. `backend` receives "egl" or "glx".
/// Throws std::runtime_error when neither works. PHIGS_VTK_OFFSCREEN=egl|glx forces one.
vtkSmartPointer<vtkRenderWindow> createOffscreenWindow(int width, int height, std::string& backend);
/// An X window of w×h pixels, MSAA off, created and mapped, on an X connection of its own that
/// close() (not VTK) closes, after finalizing the window.
class OnscreenWindow {
 public:
  /// Throws std::runtime_error without a display.
  OnscreenWindow(int width, int height, const std::string& title);
  OnscreenWindow(const OnscreenWindow&) = delete;
  OnscreenWindow& operator=(const OnscreenWindow&) = delete;
  ~OnscreenWindow() { close(); }
  vtkRenderWindow* window() const { return window_; }
  /// Destroys the window and its context, then closes the connection (idempotent).
  void close();

 private:
  vtkSmartPointer<vtkRenderWindow> window_;
  void* connection_ = nullptr;  ///< the Display*
};

/// Waits until the X window has an event to read or `milliseconds` have passed (an offscreen
/// window just sleeps).
void waitForWindowEvents(vtkRenderWindow* window, double milliseconds);

}  // namespace phigs::vtk::detail
