// The ISO input model: device state, mode rules, the event queue and the PHIGS input functions.
#include <phigs/input.hpp>
#include <phigs/phigs.hpp>

#include <glm/matrix.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace phigs {

namespace {

constexpr int classIndex(InputClass c) noexcept { return static_cast<int>(c) - 1; }
bool validClass(InputClass c) noexcept { return c >= InputClass::Locator && c <= InputClass::String; }

/// The initial measure a device starts with before any INITIALIZE.
Measure defaultMeasure(InputClass c) {
  switch (c) {
    case InputClass::Locator:
      return LocatorMeasure{};
    case InputClass::Stroke:
      return StrokeMeasure{};
    case InputClass::Valuator:
      return 0.0;
    case InputClass::Choice:
      return ChoiceMeasure{};
    case InputClass::Pick:
      return PickMeasure{};
    default:
      return std::string{};
  }
}

}  // namespace

InputDeviceState initialDeviceState(InputClass c) {
  InputDeviceState state;
  state.initial = defaultMeasure(c);
  return state;
}

namespace {
bool volumeInvalid(const Limit3& v) { return !(v.xmin < v.xmax && v.ymin < v.ymax && v.zmin <= v.zmax); }
bool volumeOutsideDevice(const Limit3& v) {
  return v.xmin < 0 || v.xmax > 1 || v.ymin < 0 || v.ymax > 1 || v.zmin < 0 || v.zmax > 1;
}

/// A REQUEST's result, typed.
template <class T>
InputResult<T> typed(const InputResult<Measure>& r) {
  InputResult<T> out;
  out.error = r.error;
  out.status = r.status;
  if (const T* m = std::get_if<T>(&r.measure)) out.measure = *m;
  return out;
}

}  // namespace

InputClass classOf(const Measure& m) noexcept { return static_cast<InputClass>(m.index() + 1); }

// ---------------------------------------------------------------- operator actions

OperatorAction OperatorAction::at(InputClass c, double x, double y, int device) {
  OperatorAction a;
  a.kind = Kind::Position;
  a.inputClass = c;
  a.device = device;
  a.position = {x, y};
  return a;
}
OperatorAction OperatorAction::valuator(double v, int device) {
  OperatorAction a;
  a.kind = Kind::Value;
  a.inputClass = InputClass::Valuator;
  a.device = device;
  a.value = v;
  return a;
}
OperatorAction OperatorAction::choose(int alternative, int device) {
  OperatorAction a;
  a.kind = Kind::Choose;
  a.inputClass = InputClass::Choice;
  a.device = device;
  a.choice = alternative;
  return a;
}
OperatorAction OperatorAction::type(std::string text, int device) {
  OperatorAction a;
  a.kind = Kind::Type;
  a.inputClass = InputClass::String;
  a.device = device;
  a.text = std::move(text);
  return a;
}
OperatorAction OperatorAction::trigger(InputClass c, int device) {
  OperatorAction a;
  a.kind = Kind::Trigger;
  a.inputClass = c;
  a.device = device;
  return a;
}
OperatorAction OperatorAction::breakRequest() {
  OperatorAction a;
  a.kind = Kind::Break;
  return a;
}

// ---------------------------------------------------------------- devices

InputDevices::InputDevices(WorkstationId ws, const std::array<int, 6>& counts) : ws_(ws), counts_(counts) {
  for (int c = 1; c <= 6; ++c) {
    counts_[static_cast<std::size_t>(c - 1)] = std::max(0, counts_[static_cast<std::size_t>(c - 1)]);
    for (int d = 1; d <= counts_[static_cast<std::size_t>(c - 1)]; ++d) {
      Device device;
      device.state = initialDeviceState(static_cast<InputClass>(c));
      device.current = device.state.initial;
      devices_.emplace(std::pair{c, d}, std::move(device));
    }
  }
}

InputDevices::~InputDevices() {
  if (auto queue = queue_.lock()) queue->workstationClosed(ws_);
}

int InputDevices::count(InputClass c) const noexcept {
  return validClass(c) ? counts_[static_cast<std::size_t>(classIndex(c))] : 0;
}

InputDevices::Device* InputDevices::find(InputClass c, int device) {
  const auto it = devices_.find({static_cast<int>(c), device});
  return it == devices_.end() ? nullptr : &it->second;
}
const InputDevices::Device* InputDevices::find(InputClass c, int device) const {
  const auto it = devices_.find({static_cast<int>(c), device});
  return it == devices_.end() ? nullptr : &it->second;
}

const InputDeviceState* InputDevices::state(InputClass c, int device) const {
  const Device* d = find(c, device);
  return d ? &d->state : nullptr;
}

const Measure* InputDevices::current(InputClass c, int device) const {
  const Device* d = find(c, device);
  return d ? &d->current : nullptr;
}

bool InputDevices::active(InputClass c, int device) const {
  const Device* d = find(c, device);
  if (!d) return false;
  if (d->state.mode != OperatingMode::Request) return true;
  return request_ == Request::Waiting && requested_ == std::pair{c, device};
}

bool InputDevices::active(InputClass c) const {
  for (int d = 1; d <= count(c); ++d)
    if (active(c, d)) return true;
  return false;
}

double InputDevices::rank(int view) const {
  const auto it = viewRank_.find(view);
  return it == viewRank_.end() ? static_cast<double>(view) : it->second;
}

std::vector<int> InputDevices::viewsByInputPriority(std::vector<int> defined) const {
  std::stable_sort(defined.begin(), defined.end(), [this](int a, int b) { return rank(a) < rank(b); });
  return defined;
}

// ---------------------------------------------------------------- queue

void InputQueue::add(Report report) {
  if (blocked_ || reports_.size() >= capacity) {
    if (!overflow_) {
      overflow_ = report.identity;
      overflowClosed_ = false;
    }
    blocked_ = true;
    overflowWarning_ = true;
    return;
  }
  if (group_ != 0) report.group = group_;
  reports_.push_back(std::move(report));
}

bool InputQueue::moreSimultaneous() const noexcept {
  return current_ && current_->group != 0 && !reports_.empty() && reports_.front().group == current_->group;
}

bool InputQueue::next() {
  if (reports_.empty()) {
    current_.reset();
    return false;
  }
  current_ = std::move(reports_.front());
  reports_.pop_front();
  if (reports_.empty()) blocked_ = false;
  return true;
}

void InputQueue::flush(WorkstationId ws, InputClass c, int device) {
  std::erase_if(reports_, [&](const Report& r) {
    return r.identity.workstation == ws && r.identity.inputClass == c && r.identity.device == device;
  });
  if (reports_.empty()) blocked_ = false;
}

void InputQueue::workstationClosed(WorkstationId ws) {
  std::erase_if(reports_, [&](const Report& r) { return r.identity.workstation == ws; });
  if (reports_.empty()) blocked_ = false;
  if (overflow_ && overflow_->workstation == ws) overflowClosed_ = true;
}

// ---------------------------------------------------------------- device positions

Point3 npcAt(const Workstation& ws, double x, double y) {
  // The inverse of the workstation transformation (window → viewport, one scale factor, window
  // at the viewport's lower left), with the display surface's aspect.
  const auto [width, height] = ws.displaySurfaceSize();
  const Limit3& w = ws.window();
  const Limit3& v = ws.viewport();
  const double vx0 = v.xmin * width, vx1 = v.xmax * width;
  const double vy0 = v.ymin * height, vy1 = v.ymax * height;
  const double s = std::min((vx1 - vx0) / (w.xmax - w.xmin), (vy1 - vy0) / (w.ymax - w.ymin));
  return {w.xmin + (x * width - vx0) / s, w.ymin + (y * height - vy0) / s, 0.0};
}

LocatorMeasure locatorAt(const Workstation& ws, double x, double y) {
  const Point3 npc = npcAt(ws, x, y);
  int chosen = 0;
  std::vector<int> defined;
  for (const auto& entry : ws.viewTable()) defined.push_back(entry.first);
  for (int index : ws.inputDevices().viewsByInputPriority(std::move(defined))) {
    const Limit3& c = ws.view(index).clipLimits;
    if (npc.x >= c.xmin && npc.x <= c.xmax && npc.y >= c.ymin && npc.y <= c.ymax && npc.z >= c.zmin &&
        npc.z <= c.zmax) {
      chosen = index;
      break;
    }
  }
  const ViewRepresentation3& view = ws.view(chosen);
  const glm::dvec4 wc = glm::inverse(view.mapping * view.orientation) * glm::dvec4(npc, 1.0);
  const double h = wc.w != 0 ? wc.w : 1.0;
  return {chosen, Point3(wc.x / h, wc.y / h, wc.z / h)};
}

// ---------------------------------------------------------------- Workstation's part

InputDevices& Workstation::inputDevices() {
  if (!inputs_) inputs_ = std::make_unique<InputDevices>(id_, inputDeviceCounts());
  return *inputs_;
}
const InputDevices& Workstation::inputDevices() const {
  if (!inputs_) inputs_ = std::make_unique<InputDevices>(id_, inputDeviceCounts());
  return *inputs_;
}

bool Workstation::performOperatorAction(const Phigs& phigs, const OperatorAction& a) {
  InputDevices& in = inputDevices();
  if (a.kind == OperatorAction::Kind::Break) {
    if (in.request_ != InputDevices::Request::Waiting) return false;
    in.request_ = InputDevices::Request::Broken;
    return true;
  }
  if (!in.active(a.inputClass, a.device)) return false;
  InputDevices::Device& d = *in.find(a.inputClass, a.device);
  Measure& m = d.current;
  using Kind = OperatorAction::Kind;
  switch (a.kind) {
    case Kind::Position:
      if (a.inputClass == InputClass::Locator) {
        m = locatorAt(*this, a.position.x, a.position.y);
      } else if (a.inputClass == InputClass::Stroke) {
        auto& stroke = std::get<StrokeMeasure>(m);
        const LocatorMeasure at = locatorAt(*this, a.position.x, a.position.y);
        if (stroke.points.empty()) stroke.view = at.view;
        if (static_cast<int>(stroke.points.size()) < d.state.data.bufferSize) stroke.points.push_back(at.position);
      } else if (a.inputClass == InputClass::Pick) {
        PickMeasure picked;
        if (auto path = pick(phigs, a.position.x, a.position.y)) {
          picked.status = InputStatus::Ok;
          picked.path = std::move(*path);
          if (d.state.data.order == PathOrder::BottomFirst) std::reverse(picked.path.begin(), picked.path.end());
        }
        m = std::move(picked);
      } else {
        return false;
      }
      return true;
    case Kind::Value:
      if (a.inputClass != InputClass::Valuator || !std::isfinite(a.value)) return false;
      m = std::clamp(a.value, d.state.data.low, d.state.data.high);
      return true;
    case Kind::Choose:
      if (a.inputClass != InputClass::Choice) return false;
      m = a.choice >= 1 && a.choice <= Phigs::choiceAlternatives ? ChoiceMeasure{InputStatus::Ok, a.choice}
                                                                 : ChoiceMeasure{};
      return true;
    case Kind::Type:
      if (a.inputClass != InputClass::String) return false;
      m = a.text.substr(0, static_cast<std::size_t>(d.state.data.bufferSize));
      return true;
    case Kind::Trigger: {
      if (d.state.mode == OperatingMode::Sample) return false;  // SAMPLE mode has no trigger
      if (in.request_ == InputDevices::Request::Waiting && in.requested_ == std::pair{a.inputClass, a.device}) {
        in.requestResult_ = m;
        in.request_ = InputDevices::Request::Triggered;
      } else if (auto queue = in.queue_.lock()) {
        queue->add({{id_, a.inputClass, a.device}, m});
      }
      // A stroke or string ends with its trigger: the next one starts from the initial value.
      if (a.inputClass == InputClass::Stroke || a.inputClass == InputClass::String) m = d.state.initial;
      return true;
    }
    case Kind::Break:
      break;
  }
  return false;
}

bool Workstation::performSimultaneousOperatorActions(const Phigs& phigs, const std::vector<OperatorAction>& actions) {
  const std::shared_ptr<InputQueue> queue = inputDevices().queue_.lock();
  if (queue) queue->beginSimultaneous();
  bool any = false;
  for (const OperatorAction& a : actions) any = performOperatorAction(phigs, a) || any;
  if (queue) queue->endSimultaneous();
  return any;
}

// ---------------------------------------------------------------- Phigs: the input functions

InputDevices* Phigs::inputDevicesFor(WorkstationId wsId, InputClass c, int device, ErrorCode& error) const {
  Workstation* ws = openWorkstationOrNull(wsId);
  if (!ws) {
    error = ErrorCode::WorkstationNotOpen;
    return nullptr;
  }
  InputDevices& in = ws->inputDevices();
  if (!in.any()) {
    error = ErrorCode::WorkstationNotInput;
    return nullptr;
  }
  if (!validClass(c)) {
    error = ErrorCode::EnumerationOutOfRange;
    return nullptr;
  }
  if (!in.find(c, device)) {
    error = ErrorCode::InputDeviceNotAvailable;
    return nullptr;
  }
  in.queue_ = inputQueue_;  // the workstation's EVENT reports go to this session's queue
  error = ErrorCode::None;
  return &in;
}

ErrorCode Phigs::initialize(WorkstationId wsId, InputClass c, int device, Measure initial, int promptEchoType,
                            const Limit3& echoVolume, const InputDataRecord& data, std::string_view fn) {
  ErrorCode error{};
  InputDevices* in = inputDevicesFor(wsId, c, device, error);
  if (!in) return report(error, fn);
  InputDevices::Device& d = *in->find(c, device);
  if (d.state.mode != OperatingMode::Request) return report(ErrorCode::InputDeviceNotInRequestMode, fn);
  if (volumeInvalid(echoVolume)) return report(ErrorCode::EchoVolumeInvalid, fn);
  if (volumeOutsideDevice(echoVolume)) return report(ErrorCode::EchoVolumeOutsideDevice, fn);
  switch (c) {
    case InputClass::Locator:
      if (std::get<LocatorMeasure>(initial).view < 0) return report(ErrorCode::ViewIndexInvalid, fn);
      break;
    case InputClass::Stroke: {
      const auto& s = std::get<StrokeMeasure>(initial);
      if (s.view < 0) return report(ErrorCode::ViewIndexInvalid, fn);
      if (data.bufferSize < 1) return report(ErrorCode::InputDataRecordInvalid, fn);
      if (static_cast<int>(s.points.size()) > data.bufferSize) return report(ErrorCode::StrokeBufferTooSmall, fn);
      break;
    }
    case InputClass::Valuator: {
      if (!(data.low < data.high)) return report(ErrorCode::InputDataRecordInvalid, fn);
      const double v = std::get<double>(initial);
      if (!(v >= data.low && v <= data.high)) return report(ErrorCode::InitialValueInvalid, fn);
      break;
    }
    case InputClass::Choice: {
      const auto& ch = std::get<ChoiceMeasure>(initial);
      if (ch.status == InputStatus::Ok && (ch.choice < 1 || ch.choice > choiceAlternatives))
        return report(ErrorCode::InitialValueInvalid, fn);
      if (ch.status == InputStatus::NoInput) return report(ErrorCode::InitialValueInvalid, fn);
      break;
    }
    case InputClass::Pick: {
      const auto& p = std::get<PickMeasure>(initial);
      if ((p.status == InputStatus::Ok && p.path.empty()) || p.status == InputStatus::NoInput)
        return report(ErrorCode::InitialValueInvalid, fn);
      break;
    }
    case InputClass::String:
      if (data.bufferSize < 1) return report(ErrorCode::InputDataRecordInvalid, fn);
      if (static_cast<int>(std::get<std::string>(initial).size()) > data.bufferSize)
        return report(ErrorCode::StringBufferTooSmall, fn);
      break;
    default:
      break;
  }
  // Executed from here on; a prompt/echo type other than 1 is only a warning.
  const bool petAvailable = promptEchoType == availablePromptEchoType;
  d.state.promptEchoType = availablePromptEchoType;
  d.state.echoVolume = echoVolume;
  d.state.initial = std::move(initial);
  d.state.data = data;
  d.current = d.state.initial;
  return petAvailable ? ErrorCode::None : report(ErrorCode::PromptEchoTypeNotAvailable, fn);
}

ErrorCode Phigs::initializeLocator3(WorkstationId ws, int device, const LocatorMeasure& initial, int pet,
                                    const Limit3& echoVolume) {
  return initialize(ws, InputClass::Locator, device, initial, pet, echoVolume, {}, "INITIALIZE LOCATOR 3");
}
ErrorCode Phigs::initializeStroke3(WorkstationId ws, int device, const StrokeMeasure& initial, int pet,
                                   const Limit3& echoVolume, int bufferSize) {
  InputDataRecord data;
  data.bufferSize = bufferSize;
  return initialize(ws, InputClass::Stroke, device, initial, pet, echoVolume, data, "INITIALIZE STROKE 3");
}
ErrorCode Phigs::initializeValuator3(WorkstationId ws, int device, double initial, int pet, const Limit3& echoVolume,
                                     double low, double high) {
  InputDataRecord data;
  data.low = low;
  data.high = high;
  return initialize(ws, InputClass::Valuator, device, initial, pet, echoVolume, data, "INITIALIZE VALUATOR 3");
}
ErrorCode Phigs::initializeChoice3(WorkstationId ws, int device, const ChoiceMeasure& initial, int pet,
                                   const Limit3& echoVolume) {
  return initialize(ws, InputClass::Choice, device, initial, pet, echoVolume, {}, "INITIALIZE CHOICE 3");
}
ErrorCode Phigs::initializePick3(WorkstationId ws, int device, const PickMeasure& initial, int pet,
                                 const Limit3& echoVolume, PathOrder order) {
  InputDataRecord data;
  data.order = order;
  return initialize(ws, InputClass::Pick, device, initial, pet, echoVolume, data, "INITIALIZE PICK 3");
}
ErrorCode Phigs::initializeString3(WorkstationId ws, int device, const std::string& initial, int pet,
                                   const Limit3& echoVolume, int bufferSize) {
  InputDataRecord data;
  data.bufferSize = bufferSize;
  return initialize(ws, InputClass::String, device, initial, pet, echoVolume, data, "INITIALIZE STRING 3");
}

namespace {
std::string_view modeFunction(InputClass c) {
  switch (c) {
    case InputClass::Locator:
      return "SET LOCATOR MODE";
    case InputClass::Stroke:
      return "SET STROKE MODE";
    case InputClass::Valuator:
      return "SET VALUATOR MODE";
    case InputClass::Choice:
      return "SET CHOICE MODE";
    case InputClass::Pick:
      return "SET PICK MODE";
    case InputClass::String:
      return "SET STRING MODE";
    default:
      return "SET INPUT MODE";
  }
}
}  // namespace

ErrorCode Phigs::setInputMode(WorkstationId wsId, InputClass c, int device, OperatingMode mode, EchoSwitch echo) {
  const std::string_view fn = modeFunction(c);
  ErrorCode error{};
  InputDevices* in = inputDevicesFor(wsId, c, device, error);
  if (!in) return report(error, fn);
  if (mode < OperatingMode::Request || mode > OperatingMode::Event || echo < EchoSwitch::NoEcho ||
      echo > EchoSwitch::Echo)
    return report(ErrorCode::EnumerationOutOfRange, fn);
  InputDevices::Device& d = *in->find(c, device);
  d.state.mode = mode;
  d.state.echo = echo;
  d.current = d.state.initial;  // the measure process (re)starts from the initial value
  return ErrorCode::None;
}

InputResult<Measure> Phigs::request(WorkstationId wsId, InputClass c, int device, std::string_view fn) {
  InputResult<Measure> result;
  InputDevices* in = inputDevicesFor(wsId, c, device, result.error);
  if (!in) {
    report(result.error, fn);
    return result;
  }
  InputDevices::Device& d = *in->find(c, device);
  if (d.state.mode != OperatingMode::Request) {
    result.error = report(ErrorCode::InputDeviceNotInRequestMode, fn);
    return result;
  }
  Workstation& ws = *openWorkstationOrNull(wsId);
  d.current = d.state.initial;
  in->requested_ = std::pair{c, device};
  in->request_ = InputDevices::Request::Waiting;
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto remaining = [&]() -> double {
    if (!requestTimeout_) return std::numeric_limits<double>::infinity();
    return *requestTimeout_ - std::chrono::duration<double>(Clock::now() - start).count();
  };
  auto done = [in] { return in->request_ != InputDevices::Request::Waiting; };
  while (!done()) {
    if (!in->scheduled_.empty()) {
      const OperatorAction action = std::move(in->scheduled_.front());
      in->scheduled_.pop_front();
      ws.performOperatorAction(*this, action);
      continue;
    }
    const double left = remaining();
    if (left <= 0 || !ws.waitForOperator(done, left)) break;
  }
  if (in->request_ == InputDevices::Request::Triggered) {
    result.measure = std::move(in->requestResult_);
    result.status = InputStatus::Ok;
    if (const auto* p = std::get_if<PickMeasure>(&result.measure)) result.status = p->status;
    if (const auto* ch = std::get_if<ChoiceMeasure>(&result.measure)) result.status = ch->status;
  } else {
    result.measure = d.state.initial;  // broken (or no operator, or timed out): NO_IN
    result.status = InputStatus::NoInput;
  }
  in->requested_.reset();
  in->request_ = InputDevices::Request::None;
  d.current = d.state.initial;
  return result;
}

InputResult<LocatorMeasure> Phigs::requestLocator3(WorkstationId ws, int device) {
  return typed<LocatorMeasure>(request(ws, InputClass::Locator, device, "REQUEST LOCATOR 3"));
}
InputResult<StrokeMeasure> Phigs::requestStroke3(WorkstationId ws, int device) {
  return typed<StrokeMeasure>(request(ws, InputClass::Stroke, device, "REQUEST STROKE 3"));
}
InputResult<double> Phigs::requestValuator(WorkstationId ws, int device) {
  return typed<double>(request(ws, InputClass::Valuator, device, "REQUEST VALUATOR"));
}
InputResult<ChoiceMeasure> Phigs::requestChoice(WorkstationId ws, int device) {
  return typed<ChoiceMeasure>(request(ws, InputClass::Choice, device, "REQUEST CHOICE"));
}
InputResult<PickMeasure> Phigs::requestPick(WorkstationId ws, int device) {
  return typed<PickMeasure>(request(ws, InputClass::Pick, device, "REQUEST PICK"));
}
InputResult<std::string> Phigs::requestString(WorkstationId ws, int device) {
  return typed<std::string>(request(ws, InputClass::String, device, "REQUEST STRING"));
}

InputResult<Measure> Phigs::sample(WorkstationId wsId, InputClass c, int device, std::string_view fn) {
  InputResult<Measure> result;
  InputDevices* in = inputDevicesFor(wsId, c, device, result.error);
  if (!in) {
    report(result.error, fn);
    return result;
  }
  if (in->find(c, device)->state.mode != OperatingMode::Sample) {
    result.error = report(ErrorCode::InputDeviceNotInSampleMode, fn);
    return result;
  }
  openWorkstationOrNull(wsId)->pollOperator();  // what the operator did up to now
  result.measure = in->find(c, device)->current;
  result.status = InputStatus::Ok;
  return result;
}

InputResult<LocatorMeasure> Phigs::sampleLocator3(WorkstationId ws, int device) {
  return typed<LocatorMeasure>(sample(ws, InputClass::Locator, device, "SAMPLE LOCATOR 3"));
}
InputResult<StrokeMeasure> Phigs::sampleStroke3(WorkstationId ws, int device) {
  return typed<StrokeMeasure>(sample(ws, InputClass::Stroke, device, "SAMPLE STROKE 3"));
}
InputResult<double> Phigs::sampleValuator(WorkstationId ws, int device) {
  return typed<double>(sample(ws, InputClass::Valuator, device, "SAMPLE VALUATOR"));
}
InputResult<ChoiceMeasure> Phigs::sampleChoice(WorkstationId ws, int device) {
  return typed<ChoiceMeasure>(sample(ws, InputClass::Choice, device, "SAMPLE CHOICE"));
}
InputResult<PickMeasure> Phigs::samplePick(WorkstationId ws, int device) {
  return typed<PickMeasure>(sample(ws, InputClass::Pick, device, "SAMPLE PICK"));
}
InputResult<std::string> Phigs::sampleString(WorkstationId ws, int device) {
  return typed<std::string>(sample(ws, InputClass::String, device, "SAMPLE STRING"));
}

Inquiry<EventIdentity> Phigs::awaitEvent(double timeoutSeconds) {
  constexpr std::string_view fn = "AWAIT EVENT";
  Inquiry<EventIdentity> result;
  if (workstations_.empty()) {
    result.error = report(ErrorCode::RequiresWorkstationOpen, fn);
    return result;
  }
  InputQueue& queue = *inputQueue_;
  auto arrived = [&queue] { return !queue.empty(); };
  // Scheduled operator actions first, one at a time, until one of them queues a report.
  for (auto& [id, ws] : workstations_) {
    if (!ws->inputs_) continue;
    auto& scheduled = ws->inputs_->scheduled_;
    while (queue.empty() && !scheduled.empty()) {
      const OperatorAction action = std::move(scheduled.front());
      scheduled.pop_front();
      ws->performOperatorAction(*this, action);
    }
  }
  // What the operators did up to now (AWAIT EVENT with timeout 0 polls), then their turns of
  // 20 ms until the timeout. Without any
  // operator nothing can arrive: return at once rather than sleep.
  using Clock = std::chrono::steady_clock;
  const double seconds = timeoutSeconds > 0 ? std::min(timeoutSeconds, 1e9) : 0.0;  // NaN and < 0: poll once
  const auto until = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  if (queue.empty())
    for (auto& [id, ws] : workstations_) ws->pollOperator();
  while (queue.empty() && Clock::now() < until) {
    bool anyOperator = false;
    for (auto& [id, ws] : workstations_) {
      const double left = std::chrono::duration<double>(until - Clock::now()).count();
      if (left <= 0 || !queue.empty()) break;
      anyOperator = ws->waitForOperator(arrived, std::min(left, 0.02)) || anyOperator;
    }
    if (!anyOperator) break;
  }
  if (queue.next()) {
    result.value = queue.current()->identity;
  } else {
    result.value = {};
  }
  if (queue.takeOverflowWarning()) result.error = report(ErrorCode::InputQueueOverflow, fn);
  return result;
}

InputResult<Measure> Phigs::get(InputClass c, std::string_view fn) {
  InputResult<Measure> result;
  if (workstations_.empty()) {
    result.error = report(ErrorCode::RequiresWorkstationOpen, fn);
    return result;
  }
  const auto& current = inputQueue_->current();
  if (!current || current->identity.inputClass != c) {
    result.error = report(ErrorCode::InputClassMismatch, fn);
    return result;
  }
  result.measure = current->measure;
  result.status = InputStatus::Ok;
  return result;
}

InputResult<LocatorMeasure> Phigs::getLocator3() {
  return typed<LocatorMeasure>(get(InputClass::Locator, "GET LOCATOR 3"));
}
InputResult<StrokeMeasure> Phigs::getStroke3() { return typed<StrokeMeasure>(get(InputClass::Stroke, "GET STROKE 3")); }
InputResult<double> Phigs::getValuator() { return typed<double>(get(InputClass::Valuator, "GET VALUATOR")); }
InputResult<ChoiceMeasure> Phigs::getChoice() { return typed<ChoiceMeasure>(get(InputClass::Choice, "GET CHOICE")); }
InputResult<PickMeasure> Phigs::getPick() { return typed<PickMeasure>(get(InputClass::Pick, "GET PICK")); }
InputResult<std::string> Phigs::getString() { return typed<std::string>(get(InputClass::String, "GET STRING")); }

ErrorCode Phigs::flushDeviceEvents(WorkstationId wsId, InputClass c, int device) {
  ErrorCode error{};
  if (!inputDevicesFor(wsId, c, device, error)) return report(error, "FLUSH DEVICE EVENTS");
  inputQueue_->flush(wsId, c, device);
  return ErrorCode::None;
}

Inquiry<EventIdentity> Phigs::inquireInputQueueOverflow() {
  if (workstations_.empty()) return {ErrorCode::RequiresWorkstationOpen, {}};
  InputQueue& queue = *inputQueue_;
  if (!queue.overflow()) return {ErrorCode::InputQueueNotOverflowed, {}};
  const EventIdentity lost = *queue.overflow();
  const bool closed = queue.overflowWorkstationClosed();
  queue.clearOverflow();
  return {closed ? ErrorCode::InputQueueOverflowWorkstationClosed : ErrorCode::None, lost};
}

Inquiry<InputDeviceState> Phigs::inquireInputDeviceState(WorkstationId wsId, InputClass c, int device) const {
  ErrorCode error{};
  const InputDevices* in = inputDevicesFor(wsId, c, device, error);
  if (!in) return {error, {}};
  return {ErrorCode::None, *in->state(c, device)};
}

ErrorCode Phigs::setViewTransformationInputPriority(WorkstationId wsId, int view, int reference,
                                                    RelativePriority priority) {
  constexpr std::string_view fn = "SET VIEW TRANSFORMATION INPUT PRIORITY";
  Workstation* ws = openWorkstationOrNull(wsId);
  if (!ws) return report(ErrorCode::WorkstationNotOpen, fn);
  if (view < 0 || reference < 0) return report(ErrorCode::ViewIndexInvalid, fn);
  if (priority != RelativePriority::Higher && priority != RelativePriority::Lower)
    return report(ErrorCode::EnumerationOutOfRange, fn);
  if (view == reference) return ErrorCode::None;
  InputDevices& in = ws->inputDevices();
  // Between the reference and its neighbour on that side, among every index ranked so far.
  std::vector<int> known{view, reference};
  for (const auto& entry : ws->viewTable()) known.push_back(entry.first);
  for (const auto& entry : in.viewRank_) known.push_back(entry.first);
  const double at = in.rank(reference);
  double neighbour = priority == RelativePriority::Higher ? at - 1 : at + 1;
  for (int k : known) {
    if (k == view || k == reference) continue;
    const double r = in.rank(k);
    if (priority == RelativePriority::Higher && r < at) neighbour = std::max(neighbour, r);
    if (priority == RelativePriority::Lower && r > at) neighbour = std::min(neighbour, r);
  }
  in.viewRank_[view] = (at + neighbour) / 2;
  return ErrorCode::None;
}

ErrorCode Phigs::performOperatorAction(WorkstationId wsId, const OperatorAction& action) {
  Workstation* ws = openWorkstationOrNull(wsId);
  if (!ws) return ErrorCode::WorkstationNotOpen;
  ws->inputDevices().queue_ = inputQueue_;
  ws->performOperatorAction(*this, action);
  return ErrorCode::None;
}

ErrorCode Phigs::performSimultaneousOperatorActions(WorkstationId wsId, const std::vector<OperatorAction>& actions) {
  Workstation* ws = openWorkstationOrNull(wsId);
  if (!ws) return ErrorCode::WorkstationNotOpen;
  ws->inputDevices().queue_ = inputQueue_;
  ws->performSimultaneousOperatorActions(*this, actions);
  return ErrorCode::None;
}

Inquiry<SimultaneousEvents> Phigs::inquireMoreSimultaneousEvents() const {
  if (workstations_.empty()) return {ErrorCode::RequiresWorkstationOpen, {}};
  return {ErrorCode::None, inputQueue_->moreSimultaneous() ? SimultaneousEvents::More : SimultaneousEvents::NoMore};
}

ErrorCode Phigs::scheduleOperatorActions(WorkstationId wsId, std::vector<OperatorAction> actions) {
  Workstation* ws = openWorkstationOrNull(wsId);
  if (!ws) return ErrorCode::WorkstationNotOpen;
  auto& scheduled = ws->inputDevices().scheduled_;
  for (auto& a : actions) scheduled.push_back(std::move(a));
  return ErrorCode::None;
}

}  // namespace phigs
