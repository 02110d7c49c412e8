#pragma once
// Private to phigs::vtk: how a workstation gets an OpenGL render window. Offscreen windows use a
// surfaceless Mesa EGL context (no X server needed) and fall back to GLX under X; onscreen
// windows need an X display, which is checked first because VTK 9.1 aborts without one.
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>

#include <string>

namespace phigs::vtk::detail {

/// Empty when an X display can be opened, else the reason.
std::string displayProblem();

/// An offscreen render window of w×h pixels, MSAA off. `backend` receives "egl" or "glx".
/// Throws std::runtime_error when neither works. PHIGS_VTK_OFFSCREEN=egl|glx forces one.
vtkSmartPointer<vtkRenderWindow> createOffscreenWindow(int width, int height, std::string& backend);
/// An X window of w×h pixels, MSAA off. Throws std::runtime_error without a display.
vtkSmartPointer<vtkRenderWindow> createOnscreenWindow(int width, int height, const std::string& title);

} // namespace phigs::vtk::detail
