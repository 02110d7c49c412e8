#include "input_devices.hpp"

#include <vtkCommand.h>
#include <vtkRenderWindowInteractor.h>

#include <algorithm>
#include <string>
#include <variant>

namespace phigs::vtk::detail {

namespace {

/// Forwards interactor events to InputMapping::handle and stops the lower-priority observers
/// (the window's keys, the trackball style) when a device took the event.
class Observer : public vtkCommand {
 public:
  static Observer* New() { return new Observer; }
  InputMapping* mapping = nullptr;
  void Execute(vtkObject*, unsigned long event, void*) override {
    SetAbortFlag(mapping && mapping->handle(event) ? 1 : 0);
  }
};

}  // namespace

InputMapping::InputMapping(Workstation& ws, const Phigs& phigs, vtkRenderWindowInteractor* interactor, int width,
                           int height, std::function<void(const std::optional<PickPath>&)> onPickMeasure)
    : ws_(ws),
      phigs_(phigs),
      interactor_(interactor),
      width_(width),
      height_(height),
      onPickMeasure_(std::move(onPickMeasure)) {
  vtkNew<Observer> observer;
  observer->mapping = this;
  // Above the window's own observers (priority 1) and the interactor style (0).
  for (unsigned long event : {vtkCommand::LeftButtonPressEvent, vtkCommand::MouseMoveEvent,
                              vtkCommand::LeftButtonReleaseEvent, vtkCommand::MouseWheelForwardEvent,
                              vtkCommand::MouseWheelBackwardEvent, vtkCommand::KeyPressEvent, vtkCommand::CharEvent})
    interactor_->AddObserver(event, observer, 2.0f);
}

void InputMapping::act(const OperatorAction& action) { ws_.performOperatorAction(phigs_, action); }

void InputMapping::each(InputClass c, const std::function<OperatorAction(int)>& action) {
  const InputDevices& in = ws_.inputDevices();
  for (int d = 1; d <= in.count(c); ++d)
    if (in.active(c, d)) act(action(d));
}

Point2 InputMapping::position() const {
  const int* at = interactor_->GetEventPosition();
  return {(at[0] + 0.5) / width_, (at[1] + 0.5) / height_};
}

void InputMapping::stepValuator(int direction) {
  const InputDevices& in = ws_.inputDevices();
  each(InputClass::Valuator, [&](int d) {
    const InputDeviceState& st = *in.state(InputClass::Valuator, d);
    const double now = std::get<double>(*in.current(InputClass::Valuator, d));
    return OperatorAction::valuator(now + direction * (st.data.high - st.data.low) / 20, d);
  });
}

bool InputMapping::handle(unsigned long event) {
  const InputDevices& in = ws_.inputDevices();
  const bool pick = in.active(InputClass::Pick), locator = in.active(InputClass::Locator),
             stroke = in.active(InputClass::Stroke);
  switch (event) {
    case vtkCommand::LeftButtonPressEvent: {
      if (!pick && !locator && !stroke) return false;
      const Point2 p = position();
      each(InputClass::Pick, [&](int d) { return OperatorAction::at(InputClass::Pick, p.x, p.y, d); });
      each(InputClass::Locator, [&](int d) { return OperatorAction::at(InputClass::Locator, p.x, p.y, d); });
      each(InputClass::Stroke, [&](int d) { return OperatorAction::at(InputClass::Stroke, p.x, p.y, d); });
      if (pick && onPickMeasure_) {
        for (int d = 1; d <= in.count(InputClass::Pick); ++d) {
          if (!in.active(InputClass::Pick, d) || in.state(InputClass::Pick, d)->echo != EchoSwitch::Echo) continue;
          const auto& measure = std::get<PickMeasure>(*in.current(InputClass::Pick, d));
          onPickMeasure_(measure.status == InputStatus::Ok ? std::optional<PickPath>(measure.path) : std::nullopt);
        }
      }
      pressed_ = true;
      return true;
    }
    case vtkCommand::MouseMoveEvent: {
      const Point2 p = position();
      each(InputClass::Locator, [&](int d) { return OperatorAction::at(InputClass::Locator, p.x, p.y, d); });
      if (pressed_)
        each(InputClass::Stroke, [&](int d) { return OperatorAction::at(InputClass::Stroke, p.x, p.y, d); });
      return pressed_;
    }
    case vtkCommand::LeftButtonReleaseEvent: {
      if (!pressed_) return false;
      pressed_ = false;
      const Point2 p = position();
      each(InputClass::Locator, [&](int d) { return OperatorAction::at(InputClass::Locator, p.x, p.y, d); });
      // One release triggers every active pick, locator and stroke: simultaneous events.
      std::vector<OperatorAction> triggers;
      for (InputClass c : {InputClass::Pick, InputClass::Locator, InputClass::Stroke})
        for (int d = 1; d <= in.count(c); ++d)
          if (in.active(c, d)) triggers.push_back(OperatorAction::trigger(c, d));
      ws_.performSimultaneousOperatorActions(phigs_, triggers);
      return true;
    }
    case vtkCommand::MouseWheelForwardEvent:
    case vtkCommand::MouseWheelBackwardEvent:
      if (!in.active(InputClass::Valuator)) return false;
      stepValuator(event == vtkCommand::MouseWheelForwardEvent ? 1 : -1);
      return true;
    case vtkCommand::KeyPressEvent: {
      const char* symbol = interactor_->GetKeySym();
      const std::string name = symbol ? symbol : "";
      if ((name != "Up" && name != "Down") || !in.active(InputClass::Valuator)) return false;
      stepValuator(name == "Up" ? 1 : -1);
      return true;
    }
    case vtkCommand::CharEvent: {
      const char key = interactor_->GetKeyCode();
      if (key == 27) {  // Escape: break a waiting REQUEST
        act(OperatorAction::breakRequest());
        return true;
      }
      if (in.active(InputClass::String)) {
        each(InputClass::String, [&](int d) {
          if (key == '\r' || key == '\n') return OperatorAction::trigger(InputClass::String, d);
          std::string text = std::get<std::string>(*in.current(InputClass::String, d));
          if (key == 8 || key == 127) {
            if (!text.empty()) text.pop_back();
          } else if (key >= 32 && key < 127) {
            text += key;
          }
          return OperatorAction::type(std::move(text), d);
        });
        return true;
      }
      if (key >= '1' && key <= '9' && in.active(InputClass::Choice)) {
        each(InputClass::Choice, [&](int d) { return OperatorAction::choose(key - '0', d); });
        each(InputClass::Choice, [](int d) { return OperatorAction::trigger(InputClass::Choice, d); });
        return true;
      }
      if ((key == '\r' || key == '\n') && in.active(InputClass::Valuator)) {
        each(InputClass::Valuator, [](int d) { return OperatorAction::trigger(InputClass::Valuator, d); });
        return true;
      }
      return false;
    }
    default:
      return false;
  }
}

}  // namespace phigs::vtk::detail
