#pragma once
// Private to phigs::vtk: the vtk-window's mouse and keys as the operator's actions on the
// workstation's logical input devices (<phigs/input.hpp>). Only active devices take them, so
// the window keeps its own bindings (trackball drag, zoom, a, h, p, q) whenever no device
// listens: left button press = pick and locator position (and a stroke's first point), drag =
// stroke points, release = trigger of pick, locator and stroke; keys 1-9 = choice (with its
// trigger); typed text, BackSpace and Return = string; wheel or Up/Down = valuator ± 1/20 of its
// range (Return triggers it); Escape = break.
#include <phigs/input.hpp>

#include <vtkSmartPointer.h>

#include <functional>
#include <optional>

class vtkRenderWindowInteractor;
class vtkCommand;

namespace phigs::vtk::detail {

class InputMapping {
 public:
  /// Observes `interactor` ahead of the window's own bindings. `onPickMeasure` receives the
  /// pick measure after a press on an active pick device with echo on (the pick echo).
  InputMapping(Workstation& ws, const Phigs& phigs, vtkRenderWindowInteractor* interactor, int width, int height,
               std::function<void(const std::optional<PickPath>&)> onPickMeasure);
  InputMapping(const InputMapping&) = delete;
  InputMapping& operator=(const InputMapping&) = delete;

  /// One interactor event; true if a device took it (the window's bindings then do not see it).
  bool handle(unsigned long event);

 private:
  void act(const OperatorAction& action);
  /// `kind` on every active device of class `c`.
  void each(InputClass c, const std::function<OperatorAction(int device)>& action);
  Point2 position() const;
  void stepValuator(int direction);

  Workstation& ws_;
  const Phigs& phigs_;
  vtkRenderWindowInteractor* interactor_;
  int width_, height_;
  std::function<void(const std::optional<PickPath>&)> onPickMeasure_;
  bool pressed_ = false;  ///< a press that the devices took: its drag and release are theirs
};

}  // namespace phigs::vtk::detail
