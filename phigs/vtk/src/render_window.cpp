#include "render_window.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
// vtk_glew.h must precede the other GL users.
#include <vtk_glew.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLRenderWindow.h>

#include <X11/Xlib.h>
#include <poll.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <thread>
#include <stdexcept>

namespace phigs::vtk::detail {

namespace {

/// The process-wide surfaceless EGL display. It is never terminated: eglTerminate would
/// destroy the contexts of every other workstation sharing it.
EGLDisplay surfacelessDisplay() {
  static EGLDisplay display = [] {
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay) return EGL_NO_DISPLAY;
    EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    EGLint major = 0, minor = 0;
    if (d == EGL_NO_DISPLAY || !eglInitialize(d, &major, &minor)) return EGL_NO_DISPLAY;
    return d;
  }();
  return display;
}

/// vtkGenericOpenGLRenderWindow on our own EGL context. Debian's GLEW is GLX-only: glewInit
/// loads every entry point and then reports GLEW_ERROR_NO_GLX_DISPLAY, which stock VTK treats
/// as fatal; this window accepts it (the entry points are loaded, only the GLX check failed).
class EglRenderWindow : public vtkGenericOpenGLRenderWindow {
 public:
  static EglRenderWindow* New();
  vtkTypeMacro(EglRenderWindow, vtkGenericOpenGLRenderWindow)

      /// Creates the context and makes it current; false if EGL is not usable here.
      bool createContext(int width, int height) {
    display_ = surfacelessDisplay();
    if (display_ == EGL_NO_DISPLAY) return false;
    const EGLint configAttributes[] = {EGL_SURFACE_TYPE,
                                       EGL_PBUFFER_BIT,
                                       EGL_RED_SIZE,
                                       8,
                                       EGL_GREEN_SIZE,
                                       8,
                                       EGL_BLUE_SIZE,
                                       8,
                                       EGL_ALPHA_SIZE,
                                       8,
                                       EGL_DEPTH_SIZE,
                                       24,
                                       EGL_RENDERABLE_TYPE,
                                       EGL_OPENGL_BIT,
                                       EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display_, configAttributes, &config, 1, &count) || count < 1) return false;
    const EGLint surfaceAttributes[] = {EGL_WIDTH, width, EGL_HEIGHT, height, EGL_NONE};
    surface_ = eglCreatePbufferSurface(display_, config, surfaceAttributes);
    if (surface_ == EGL_NO_SURFACE) return false;
    if (!eglBindAPI(EGL_OPENGL_API)) return false;
    const EGLint contextAttributes[] = {
        EGL_CONTEXT_MAJOR_VERSION,           3,       EGL_CONTEXT_MINOR_VERSION, 2, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, contextAttributes);
    if (context_ == EGL_NO_CONTEXT) return false;
    if (!eglMakeCurrent(display_, surface_, surface_, context_)) return false;
    SetSize(width, height);
    SetMultiSamples(0);
    SetIsDirect(true);
    SetSupportsOpenGL(true);
    SetReadyForRendering(true);
    SetOwnContext(false);
    SetIsCurrent(true);
    SetFrameBlitModeToNoBlit();  // nothing to show: the image is read back from the FBO
    return InitializeFromCurrentContext();
  }

  void MakeCurrent() override {
    if (context_ != EGL_NO_CONTEXT) eglMakeCurrent(display_, surface_, surface_, context_);
  }
  bool IsCurrent() override { return context_ != EGL_NO_CONTEXT && eglGetCurrentContext() == context_; }

  void OpenGLInitContext() override {
    ContextCreationTime.Modified();
    if (Initialized) return;
    const GLenum result = glewInit();
    if (result != GLEW_OK && result != GLEW_ERROR_NO_GLX_DISPLAY) {
      vtkErrorMacro("glewInit failed: " << result);
      return;
    }
    if (!GLEW_VERSION_3_2) {
      vtkErrorMacro("OpenGL 3.2 is required");
      return;
    }
    GlewInitValid = true;
    Initialized = true;
    GLfloat range[2] = {1, 1};
    glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
    MaximumHardwareLineWidth = glGetError() == GL_NO_ERROR ? range[1] : 1.0f;
  }

  void releaseContext() {
    if (context_ == EGL_NO_CONTEXT) return;
    MakeCurrent();
    Finalize();
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
    context_ = EGL_NO_CONTEXT;
    surface_ = EGL_NO_SURFACE;
  }

 protected:
  EglRenderWindow() = default;
  ~EglRenderWindow() override { releaseContext(); }

 private:
  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLSurface surface_ = EGL_NO_SURFACE;
  EGLContext context_ = EGL_NO_CONTEXT;
};
vtkStandardNewMacro(EglRenderWindow);

vtkSmartPointer<vtkRenderWindow> createGlx(int width, int height, bool offscreen) {
  auto window = vtkSmartPointer<vtkRenderWindow>::New();
  if (!vtkOpenGLRenderWindow::SafeDownCast(window))
    throw std::runtime_error("VTK has no OpenGL render window (missing autoinit)");
  window->SetOffScreenRendering(offscreen ? 1 : 0);
  window->SetMultiSamples(0);
  window->SetSize(width, height);
  return window;
}

}  // namespace

namespace {

/// XOpenDisplay, tried a few times: a busy server can refuse a connection for a moment.
Display* openDisplay(const char* name, int attempts) {
  Display* display = nullptr;
  for (int attempt = 0; attempt < attempts && !display; ++attempt) {
    if (attempt > 0) std::this_thread::sleep_for(std::chrono::milliseconds(40));
    display = XOpenDisplay(name);
  }
  return display;
}

}  // namespace

std::string displayProblem() {
  const char* name = std::getenv("DISPLAY");
  if (!name || !*name) return "DISPLAY is not set";
  Display* display = openDisplay(name, 5);
  if (!display) return std::string("cannot connect to X display \"") + name + "\"";
  XCloseDisplay(display);
  return {};
}

vtkSmartPointer<vtkRenderWindow> createOffscreenWindow(int width, int height, std::string& backend) {
  const char* forced = std::getenv("PHIGS_VTK_OFFSCREEN");
  const std::string choice = forced ? forced : "";
  if (choice != "glx") {
    auto window = vtkSmartPointer<EglRenderWindow>::New();
    if (window->createContext(width, height)) {
      backend = "egl";
      return window;
    }
    window->releaseContext();
    if (choice == "egl") throw std::runtime_error("cannot create a surfaceless EGL context");
  }
  if (const std::string problem = displayProblem(); !problem.empty())
    throw std::runtime_error("no offscreen OpenGL: EGL failed and " + problem);
  backend = "glx";
  return createGlx(width, height, true);
}

OnscreenWindow::OnscreenWindow(int width, int height, const std::string& title) {
  if (const std::string problem = displayProblem(); !problem.empty()) throw std::runtime_error(problem);
  // Our own connection, opened with retries: VTK opens one once and aborts the process if the
  // server refuses it (seen under Xvfb on a loaded machine).
  Display* display = openDisplay(std::getenv("DISPLAY"), 50);
  if (!display) throw std::runtime_error(std::string("cannot connect to X display \"") + std::getenv("DISPLAY") + "\"");
  connection_ = display;
  window_ = createGlx(width, height, false);
  window_->SetDisplayId(display);
  window_->SetWindowName(title.c_str());
  // Created and mapped now, before an interactor selects its input on it.
  vtkOpenGLRenderWindow::SafeDownCast(window_)->Initialize();
}

void OnscreenWindow::close() {
  if (!connection_) return;
  window_->Finalize();
  window_->SetDisplayId(nullptr);  // the window's destructor finalizes again: not on a closed one
  XCloseDisplay(static_cast<Display*>(connection_));
  connection_ = nullptr;
}

void waitForWindowEvents(vtkRenderWindow* window, double milliseconds) {
  auto* display = window->GetOffScreenRendering() ? nullptr : static_cast<Display*>(window->GetGenericDisplayId());
  const int timeout = static_cast<int>(std::ceil(std::max(0.0, milliseconds)));
  if (!display) {
    std::this_thread::sleep_for(std::chrono::milliseconds(timeout));
    return;
  }
  if (XPending(display) > 0) return;  // already read from the connection
  pollfd connection{ConnectionNumber(display), POLLIN, 0};
  poll(&connection, 1, timeout);
}

}  // namespace phigs::vtk::detail
