#pragma once
/// \file The ISO 9592 input model: logical input devices on each workstation (identified by
/// class and device number), their operating modes (REQUEST, SAMPLE, EVENT), the one PHIGS-wide
/// event queue, and the operator's actions that drive them.
///
/// A device reads its measure from the operator's actions only while it is *active*: in SAMPLE
/// or EVENT mode, or in REQUEST mode while a REQUEST on it waits. A trigger ends the waiting
/// REQUEST or, in EVENT mode, adds an event report to the queue. A workstation delivers its
/// operator's actions with Workstation::performOperatorAction (the VTK window maps mouse and keys
/// to them); tests inject the same actions headless (Phigs::performOperatorAction, or
/// Phigs::scheduleOperatorActions for a REQUEST to consume while it waits).
#include <phigs/matrix.hpp>
#include <phigs/structure_store.hpp>
#include <phigs/types.hpp>
#include <phigs/workstation.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace phigs {

/// Pin_class: the six input classes (PIN_NONE 0 ... PIN_STRING 6).
enum class InputClass : int { None = 0, Locator = 1, Stroke = 2, Valuator = 3, Choice = 4, Pick = 5, String = 6 };
/// Pop_mode.
enum class OperatingMode : int { Request = 0, Sample = 1, Event = 2 };
/// Prel_pri: SET VIEW TRANSFORMATION INPUT PRIORITY's relation.
enum class RelativePriority : int { Higher = 0, Lower = 1 };
/// Pecho_switch.
enum class EchoSwitch : int { NoEcho = 0, Echo = 1 };
/// Pin_status: NONE (nothing picked, no choice), OK, NO_IN (the operator broke the REQUEST).
enum class InputStatus : int { None = 0, Ok = 1, NoInput = 2 };
/// Pmore_simult_events: PSIMULT_NO_MORE, PSIMULT_MORE.
enum class SimultaneousEvents : int { NoMore = 0, More = 1 };

/// Ploc3: a position in world coordinates and the view whose inverse gave it.
struct LocatorMeasure {
  int view = 0;
  Point3 position{0.0};
  bool operator==(const LocatorMeasure&) const = default;
};
/// Pstroke3: points in world coordinates, all through one view.
struct StrokeMeasure {
  int view = 0;
  std::vector<Point3> points;
  bool operator==(const StrokeMeasure&) const = default;
};
/// Pchoice: status OK with the alternative chosen (1 ...), or NONE.
struct ChoiceMeasure {
  InputStatus status = InputStatus::None;
  int choice = 0;
  bool operator==(const ChoiceMeasure&) const = default;
};
/// Ppick: status OK with the pick path (in the device's path order), or NONE.
struct PickMeasure {
  InputStatus status = InputStatus::None;
  PickPath path;
  bool operator==(const PickMeasure&) const = default;
};
/// A measure of any class; the alternative's index is the class number minus one.
using Measure = std::variant<LocatorMeasure, StrokeMeasure, double, ChoiceMeasure, PickMeasure, std::string>;
/// The class a measure belongs to.
InputClass classOf(const Measure& m) noexcept;

/// The data record of INITIALIZE ...: the fields this implementation uses.
struct InputDataRecord {
  double low = 0, high = 1;               ///< valuator range
  int bufferSize = 64;                    ///< stroke: points; string: characters
  PathOrder order = PathOrder::TopFirst;  ///< pick path order
  bool operator==(const InputDataRecord&) const = default;
};

/// A device's state list entry (what INQUIRE ... DEVICE STATE returns).
struct InputDeviceState {
  OperatingMode mode = OperatingMode::Request;
  EchoSwitch echo = EchoSwitch::Echo;
  int promptEchoType = 1;
  Limit3 echoVolume{};  ///< in DC: the display surface is [0, 1] in x and y, [0, 1] in z
  Measure initial;
  InputDataRecord data;
};

/// The one prompt/echo type of every device (INITIALIZE ... with another warns 253).
inline constexpr int availablePromptEchoType = 1;
/// The state a device of class `c` starts in when its workstation opens (INQUIRE DEFAULT ...
/// DEVICE DATA reports it).
InputDeviceState initialDeviceState(InputClass c);

/// The class, workstation and device of an event report (what AWAIT EVENT and INQUIRE INPUT
/// QUEUE OVERFLOW return); class NONE: no event.
struct EventIdentity {
  WorkstationId workstation{};
  InputClass inputClass = InputClass::None;
  int device = 0;
  bool operator==(const EventIdentity&) const = default;
};

/// The result of REQUEST, SAMPLE and GET: the error, the status (REQUEST) and the measure.
template <class T>
struct InputResult {
  ErrorCode error = ErrorCode::None;
  InputStatus status = InputStatus::NoInput;
  T measure{};
  explicit operator bool() const noexcept { return error == ErrorCode::None; }
};

/// One action of the operator on a logical device. Positions are device positions: x and y in
/// [0, 1] of the display surface, origin lower left (as Workstation::pick takes them).
struct OperatorAction {
  enum class Kind {
    Position,  ///< locator: the measure; pick: what is under it; stroke: adds a point
    Value,     ///< valuator (clamped to the device's range)
    Choose,    ///< choice: alternative `choice` (0 or out of range: status NONE)
    Type,      ///< string: the text typed so far
    Trigger,   ///< ends a waiting REQUEST on the device or, in EVENT mode, queues a report
    Break,     ///< breaks the waiting REQUEST (any device): status NO_IN
  };
  Kind kind = Kind::Trigger;
  InputClass inputClass = InputClass::None;
  int device = 1;
  Point2 position{0.0};
  double value = 0;
  int choice = 0;
  std::string text;

  static OperatorAction at(InputClass c, double x, double y, int device = 1);
  static OperatorAction valuator(double v, int device = 1);
  static OperatorAction choose(int alternative, int device = 1);
  static OperatorAction type(std::string text, int device = 1);
  static OperatorAction trigger(InputClass c, int device = 1);
  static OperatorAction breakRequest();
};

class InputQueue;

/// A workstation's logical input devices and its one waiting REQUEST. Workstation owns one;
/// Phigs drives it (the PHIGS functions) and Workstation::performOperatorAction feeds it.
class InputDevices {
 public:
  /// counts[c - 1]: the number of devices of class c (numbered 1 ... count).
  explicit InputDevices(WorkstationId ws, const std::array<int, 6>& counts);
  ~InputDevices();
  InputDevices(const InputDevices&) = delete;
  InputDevices& operator=(const InputDevices&) = delete;

  bool any() const noexcept { return !devices_.empty(); }
  int count(InputClass c) const noexcept;
  /// The device's state, or nullptr if the workstation has no such device.
  const InputDeviceState* state(InputClass c, int device) const;
  /// True when the device takes the operator's actions now (SAMPLE, EVENT, or being requested).
  bool active(InputClass c, int device) const;
  /// True when any device of the class is active.
  bool active(InputClass c) const;
  /// The device's current measure (nullptr: no such device).
  const Measure* current(InputClass c, int device) const;
  /// The view indices `defined` in order of decreasing view transformation input priority:
  /// ISO's initial order (view 0 highest, then ascending index) as changed by SET VIEW
  /// TRANSFORMATION INPUT PRIORITY.
  std::vector<int> viewsByInputPriority(std::vector<int> defined) const;

 private:
  friend class Phigs;
  friend class Workstation;
  struct Device {
    InputDeviceState state;
    Measure current;
  };
  enum class Request { None, Waiting, Triggered, Broken };
  Device* find(InputClass c, int device);
  const Device* find(InputClass c, int device) const;

  WorkstationId ws_;
  std::map<std::pair<int, int>, Device> devices_;
  std::array<int, 6> counts_{};
  std::optional<std::pair<InputClass, int>> requested_;
  Request request_ = Request::None;
  Measure requestResult_;
  std::deque<OperatorAction> scheduled_;
  std::map<int, double> viewRank_;  ///< moved views' ranks (lower = higher priority); others: their index
  double rank(int view) const;
  std::weak_ptr<InputQueue> queue_;  ///< where EVENT mode reports go (Phigs's)
};

/// The PHIGS-wide input queue: event reports in arrival order, the current event report, and the
/// overflow record.
class InputQueue {
 public:
  /// The queue holds this many reports; one more overflows it (warning 256).
  static constexpr std::size_t capacity = 100;
  struct Report {
    EventIdentity identity;
    Measure measure;
    std::uint64_t group = 0;  ///< reports of one operator action share it; 0: alone
  };
  std::size_t size() const noexcept { return reports_.size(); }
  bool empty() const noexcept { return reports_.empty(); }
  /// Adds a report; when the queue is full it is dropped and the overflow recorded. After an
  /// overflow nothing is added until the queue has been emptied (ISO).
  void add(Report report);
  /// Reports added between these two are simultaneous (one operator action queued them).
  void beginSimultaneous() noexcept { group_ = ++groups_; }
  void endSimultaneous() noexcept { group_ = 0; }
  /// True while the next report is simultaneous with the current event report.
  bool moreSimultaneous() const noexcept;
  /// Removes the first report into the current event report; false if the queue is empty.
  bool next();
  void clearCurrent() { current_.reset(); }
  const std::optional<Report>& current() const noexcept { return current_; }
  /// FLUSH DEVICE EVENTS: removes the device's reports.
  void flush(WorkstationId ws, InputClass c, int device);
  /// CLOSE WORKSTATION: removes the workstation's reports; a recorded overflow of it is kept,
  /// marked closed (INQUIRE INPUT QUEUE OVERFLOW then warns 258).
  void workstationClosed(WorkstationId ws);
  /// True once after each overflow (AWAIT EVENT reports warning 256 then).
  bool takeOverflowWarning() noexcept { return std::exchange(overflowWarning_, false); }
  /// The first report lost since the last INQUIRE INPUT QUEUE OVERFLOW, and whether its
  /// workstation has closed since.
  const std::optional<EventIdentity>& overflow() const noexcept { return overflow_; }
  bool overflowWorkstationClosed() const noexcept { return overflowClosed_; }
  void clearOverflow() noexcept {
    overflow_.reset();
    overflowClosed_ = false;
  }

 private:
  std::deque<Report> reports_;
  std::optional<Report> current_;
  std::optional<EventIdentity> overflow_;
  bool overflowClosed_ = false;
  bool blocked_ = false;  ///< overflowed and not yet emptied
  bool overflowWarning_ = false;
  std::uint64_t group_ = 0, groups_ = 0;
};

/// The NPC point a device position shows on `ws` (the inverse of its workstation
/// transformation, at NPC depth 0), and the locator measure there: the view of highest input
/// priority whose clip limits contain the point (viewsByInputPriority), through the inverse of
/// its mapping · orientation.
Point3 npcAt(const Workstation& ws, double x, double y);
LocatorMeasure locatorAt(const Workstation& ws, double x, double y);

}  // namespace phigs
