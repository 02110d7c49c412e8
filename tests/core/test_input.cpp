// The ISO input model (phigs/core input.cpp), driven headless by injected operator actions:
// modes, REQUEST / SAMPLE / EVENT, the queue, and every error with its number and nothing changed.
#include <phigs/input.hpp>
#include <phigs/phigs.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <thread>
#include <utility>
#include <vector>

using namespace phigs;

namespace {

constexpr WorkstationId WS{1};
constexpr WorkstationId OUTPUT_ONLY{2};
using A = OperatorAction;

/// A workstation with two locators and one device of every other class, a 200 x 100 display
/// surface, and a pick that finds a fixed path left of x = 0.5.
class InputWorkstation : public Workstation {
 public:
  explicit InputWorkstation(WorkstationId id) : Workstation(id, "input") {}
  std::array<double, 2> displaySurfaceSize() const override { return {200, 100}; }
  bool hasPickDevice() const override { return true; }
  std::optional<PickPath> pick(const Phigs&, double x, double) override {
    if (x >= 0.5) return std::nullopt;
    return PickPath{{StructureId{1}, 7, 2}, {StructureId{2}, 8, 3}};
  }
  /// An operator who is there but does nothing (for the request timeout).
  bool patientOperator = false;
  bool waitForOperator(const std::function<bool()>& done, double seconds) override {
    if (!patientOperator) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return !done() && seconds > 0;
  }
};

struct Session {
  Phigs ph;
  std::vector<std::pair<ErrorCode, std::string>> errors;
  InputWorkstation* ws = nullptr;
  Session() {
    ph.setErrorHandler([this](ErrorCode c, std::string_view f) { errors.emplace_back(c, std::string(f)); });
    WorkstationDescription input;
    input.category = WorkstationCategory::Outin;
    input.inputDevices = {2, 1, 1, 1, 1, 1};
    ph.registerWorkstationType(
        "input",
        [this](WorkstationId id, const std::string&) {
          auto w = std::make_unique<InputWorkstation>(id);
          if (id == WS) ws = w.get();
          return w;
        },
        input);
    ph.registerWorkstationType(
        "output", [](WorkstationId id, const std::string&) { return std::make_unique<Workstation>(id, "output"); });
    EXPECT_EQ(ph.openWorkstation(WS, "input"), ErrorCode::None);
    EXPECT_EQ(ph.openWorkstation(OUTPUT_ONLY, "output"), ErrorCode::None);
  }
  ErrorCode lastError() const { return errors.empty() ? ErrorCode::None : errors.back().first; }
  InputDeviceState state(InputClass c, int device = 1) const { return ph.inquireInputDeviceState(WS, c, device).value; }
  void click(double x, double y) {
    ph.performOperatorAction(WS, A::at(InputClass::Pick, x, y));
    ph.performOperatorAction(WS, A::at(InputClass::Locator, x, y));
    ph.performOperatorAction(WS, A::trigger(InputClass::Pick));
    ph.performOperatorAction(WS, A::trigger(InputClass::Locator));
  }
};

bool sameState(const InputDeviceState& a, const InputDeviceState& b) {
  return a.mode == b.mode && a.echo == b.echo && a.promptEchoType == b.promptEchoType && a.echoVolume == b.echoVolume &&
         a.initial == b.initial && a.data == b.data;
}

}  // namespace

TEST(InputRequest, LocatorReturnsTheTriggeredPositionThroughTheWorkstationTransformation) {
  Session s;
  // 200 x 100 surface, unit window and viewport: one scale factor (100), the window at the lower left.
  s.ph.scheduleOperatorActions(WS, {A::at(InputClass::Locator, 0.25, 0.5), A::trigger(InputClass::Locator)});
  const auto r = s.ph.requestLocator3(WS, 1);
  ASSERT_TRUE(r);
  EXPECT_EQ(r.status, InputStatus::Ok);
  EXPECT_EQ(r.measure.view, 0);
  EXPECT_DOUBLE_EQ(r.measure.position.x, 0.5);
  EXPECT_DOUBLE_EQ(r.measure.position.y, 0.5);
  EXPECT_DOUBLE_EQ(r.measure.position.z, 0.0);
  EXPECT_TRUE(s.errors.empty());
}

TEST(InputRequest, LocatorHonoursTheWorkstationWindowAndViewZeroHasTheHighestInputPriority) {
  Session s;
  ASSERT_EQ(s.ph.setWorkstationWindow3(WS, Limit3{0, 0.5, 0, 0.5, 0, 1}), ErrorCode::None);
  ViewRepresentation3 shifted;
  shifted.orientation = translate3({10, 0, 0});
  ASSERT_EQ(s.ph.setViewRepresentation3(WS, 1, shifted), ErrorCode::None);
  s.ph.scheduleOperatorActions(WS, {A::at(InputClass::Locator, 0.25, 0.5), A::trigger(InputClass::Locator)});
  const auto r = s.ph.requestLocator3(WS, 1);
  // Scale min(200 / 0.5, 100 / 0.5) = 200: x = 50 / 200, y = 50 / 200. View 1 also contains
  // the point, but ISO's initial priority puts view 0 first.
  EXPECT_EQ(r.measure.view, 0);
  EXPECT_DOUBLE_EQ(r.measure.position.x, 0.25);
  EXPECT_DOUBLE_EQ(r.measure.position.y, 0.25);
}

TEST(InputRequest, LocatorGoesThroughTheInverseOfTheViewOfHighestInputPriority) {
  Session s;
  ViewRepresentation3 v;
  v.orientation = translate3({10, 0, 0});
  ASSERT_EQ(s.ph.setViewRepresentation3(WS, 1, v), ErrorCode::None);
  ASSERT_EQ(s.ph.setViewRepresentation3(WS, 2, v), ErrorCode::None);
  ASSERT_EQ(s.ph.setViewTransformationInputPriority(WS, 1, 0, RelativePriority::Higher), ErrorCode::None);
  EXPECT_EQ(s.ws->inputDevices().viewsByInputPriority({0, 1, 2}), (std::vector<int>{1, 0, 2}));
  ASSERT_EQ(s.ph.setViewTransformationInputPriority(WS, 2, 1, RelativePriority::Lower), ErrorCode::None);
  EXPECT_EQ(s.ws->inputDevices().viewsByInputPriority({0, 1, 2}), (std::vector<int>{1, 2, 0}));
  s.ph.scheduleOperatorActions(WS, {A::at(InputClass::Locator, 0.25, 0.5), A::trigger(InputClass::Locator)});
  const auto r = s.ph.requestLocator3(WS, 1);
  // NPC (0.5, 0.5, 0) through the inverse of view 1's orientation (a shift by +10 in x).
  EXPECT_EQ(r.measure.view, 1);
  EXPECT_DOUBLE_EQ(r.measure.position.x, -9.5);
  EXPECT_DOUBLE_EQ(r.measure.position.y, 0.5);
  // Errors: 114, 2202, 54; the order is unchanged.
  EXPECT_EQ(s.ph.setViewTransformationInputPriority(WS, -1, 0, RelativePriority::Higher), ErrorCode::ViewIndexInvalid);
  EXPECT_EQ(s.ph.setViewTransformationInputPriority(WS, 0, 1, static_cast<RelativePriority>(5)),
            ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(s.ph.setViewTransformationInputPriority(WorkstationId{9}, 0, 1, RelativePriority::Higher),
            ErrorCode::WorkstationNotOpen);
  EXPECT_EQ(s.errors.size(), 3u);
  EXPECT_EQ(s.ws->inputDevices().viewsByInputPriority({0, 1, 2}), (std::vector<int>{1, 2, 0}));
}

TEST(InputRequest, BreakGivesNoInputAndAWorkstationWithoutOperatorBreaksAtOnce) {
  Session s;
  s.ph.scheduleOperatorActions(WS, {A::at(InputClass::Locator, 0.1, 0.1), A::breakRequest()});
  auto r = s.ph.requestLocator3(WS, 1);
  EXPECT_TRUE(r);
  EXPECT_EQ(r.status, InputStatus::NoInput);
  r = s.ph.requestLocator3(WS, 1);  // nothing scheduled, no operator
  EXPECT_EQ(r.status, InputStatus::NoInput);
  EXPECT_TRUE(s.errors.empty());
}

TEST(InputRequest, TheRequestTimeoutBreaksAWaitForAnOperatorWhoDoesNothing) {
  Session s;
  s.ws->patientOperator = true;
  s.ph.setRequestTimeout(0.05);
  const auto r = s.ph.requestChoice(WS, 1);
  EXPECT_EQ(r.status, InputStatus::NoInput);
}

TEST(InputRequest, PickChoiceStrokeValuatorAndStringReturnTheirMeasures) {
  Session s;
  s.ph.scheduleOperatorActions(WS, {A::at(InputClass::Pick, 0.2, 0.5), A::trigger(InputClass::Pick)});
  auto pick = s.ph.requestPick(WS, 1);
  EXPECT_EQ(pick.status, InputStatus::Ok);
  EXPECT_EQ(pick.measure.path, (PickPath{{StructureId{1}, 7, 2}, {StructureId{2}, 8, 3}}));
  s.ph.scheduleOperatorActions(WS, {A::at(InputClass::Pick, 0.8, 0.5), A::trigger(InputClass::Pick)});
  pick = s.ph.requestPick(WS, 1);
  EXPECT_EQ(pick.status, InputStatus::None);  // triggered over nothing: NONE, not NO_IN
  EXPECT_TRUE(pick.measure.path.empty());

  s.ph.scheduleOperatorActions(WS, {A::choose(3), A::trigger(InputClass::Choice)});
  auto choice = s.ph.requestChoice(WS, 1);
  EXPECT_EQ(choice.status, InputStatus::Ok);
  EXPECT_EQ(choice.measure.choice, 3);
  s.ph.scheduleOperatorActions(WS, {A::choose(12), A::trigger(InputClass::Choice)});
  EXPECT_EQ(s.ph.requestChoice(WS, 1).status, InputStatus::None);

  s.ph.scheduleOperatorActions(
      WS, {A::at(InputClass::Stroke, 0.1, 0.2), A::at(InputClass::Stroke, 0.2, 0.4), A::trigger(InputClass::Stroke)});
  const auto stroke = s.ph.requestStroke3(WS, 1);
  EXPECT_EQ(stroke.status, InputStatus::Ok);
  ASSERT_EQ(stroke.measure.points.size(), 2u);
  EXPECT_DOUBLE_EQ(stroke.measure.points[1].x, 0.4);
  EXPECT_DOUBLE_EQ(stroke.measure.points[1].y, 0.4);

  ASSERT_EQ(s.ph.initializeValuator3(WS, 1, 5, 1, {}, 0, 10), ErrorCode::None);
  s.ph.scheduleOperatorActions(WS, {A::valuator(42), A::trigger(InputClass::Valuator)});
  const auto value = s.ph.requestValuator(WS, 1);
  EXPECT_EQ(value.status, InputStatus::Ok);
  EXPECT_EQ(value.measure, 10.0);  // the operator cannot leave [low, high]

  ASSERT_EQ(s.ph.initializeString3(WS, 1, "", 1, {}, 4), ErrorCode::None);
  s.ph.scheduleOperatorActions(WS, {A::type("hello"), A::trigger(InputClass::String)});
  const auto text = s.ph.requestString(WS, 1);
  EXPECT_EQ(text.status, InputStatus::Ok);
  EXPECT_EQ(text.measure, "hell");  // the buffer holds 4 characters
  EXPECT_TRUE(s.errors.empty());
}

TEST(InputRequest, StrokeKeepsAtMostTheBufferSizeAndPickHonoursTheBottomFirstOrder) {
  Session s;
  ASSERT_EQ(s.ph.initializeStroke3(WS, 1, {}, 1, {}, 2), ErrorCode::None);
  s.ph.scheduleOperatorActions(WS, {A::at(InputClass::Stroke, 0.1, 0.1), A::at(InputClass::Stroke, 0.2, 0.2),
                                    A::at(InputClass::Stroke, 0.3, 0.3), A::trigger(InputClass::Stroke)});
  EXPECT_EQ(s.ph.requestStroke3(WS, 1).measure.points.size(), 2u);
  ASSERT_EQ(s.ph.initializePick3(WS, 1, {}, 1, {}, PathOrder::BottomFirst), ErrorCode::None);
  s.ph.scheduleOperatorActions(WS, {A::at(InputClass::Pick, 0.2, 0.5), A::trigger(InputClass::Pick)});
  EXPECT_EQ(s.ph.requestPick(WS, 1).measure.path.front().structure, StructureId{2});
}

TEST(InputRequest, ActionsOnDevicesNotBeingRequestedAreIgnored) {
  Session s;
  // Locator 2 and the pick device are in REQUEST mode but not requested: their triggers do nothing.
  s.ph.scheduleOperatorActions(
      WS, {A::at(InputClass::Locator, 0.9, 0.9, 2), A::trigger(InputClass::Locator, 2), A::trigger(InputClass::Pick),
           A::at(InputClass::Locator, 0.25, 0.5), A::trigger(InputClass::Locator)});
  const auto r = s.ph.requestLocator3(WS, 1);
  EXPECT_DOUBLE_EQ(r.measure.position.x, 0.5);
  EXPECT_FALSE(s.ph.awaitEvent(0).value.inputClass != InputClass::None);
}

TEST(InputSample, SampleReturnsTheCurrentMeasureWithoutATrigger) {
  Session s;
  ASSERT_EQ(s.ph.initializeLocator3(WS, 1, LocatorMeasure{0, {0.3, 0.3, 0}}), ErrorCode::None);
  ASSERT_EQ(s.ph.setLocatorMode(WS, 1, OperatingMode::Sample, EchoSwitch::Echo), ErrorCode::None);
  auto r = s.ph.sampleLocator3(WS, 1);
  EXPECT_TRUE(r);
  EXPECT_DOUBLE_EQ(r.measure.position.x, 0.3);  // the initial value until the operator moves
  s.ph.performOperatorAction(WS, A::at(InputClass::Locator, 0.25, 0.5));
  r = s.ph.sampleLocator3(WS, 1);
  EXPECT_DOUBLE_EQ(r.measure.position.x, 0.5);
  s.ph.performOperatorAction(WS, A::trigger(InputClass::Locator));  // SAMPLE mode: no event
  EXPECT_EQ(s.ph.awaitEvent(0).value.inputClass, InputClass::None);
  ASSERT_EQ(s.ph.setValuatorMode(WS, 1, OperatingMode::Sample, EchoSwitch::NoEcho), ErrorCode::None);
  s.ph.performOperatorAction(WS, A::valuator(0.75));
  EXPECT_EQ(s.ph.sampleValuator(WS, 1).measure, 0.75);
  EXPECT_TRUE(s.errors.empty());
}

TEST(InputEvent, AClickQueuesPickAndLocatorReportsThatGetReads) {
  Session s;
  ASSERT_EQ(s.ph.setPickMode(WS, 1, OperatingMode::Event, EchoSwitch::Echo), ErrorCode::None);
  ASSERT_EQ(s.ph.setLocatorMode(WS, 1, OperatingMode::Event, EchoSwitch::Echo), ErrorCode::None);
  s.click(0.25, 0.5);
  auto e = s.ph.awaitEvent(0);
  EXPECT_EQ(e.value, (EventIdentity{WS, InputClass::Pick, 1}));
  const auto pick = s.ph.getPick();
  EXPECT_EQ(pick.measure.status, InputStatus::Ok);
  EXPECT_EQ(pick.measure.path.size(), 2u);
  // GET of another class: 259, and the current report stays.
  EXPECT_EQ(s.ph.getLocator3().error, ErrorCode::InputClassMismatch);
  EXPECT_EQ(s.lastError(), ErrorCode::InputClassMismatch);
  EXPECT_EQ(s.ph.getPick().measure, pick.measure);
  e = s.ph.awaitEvent(0);
  EXPECT_EQ(e.value, (EventIdentity{WS, InputClass::Locator, 1}));
  EXPECT_DOUBLE_EQ(s.ph.getLocator3().measure.position.x, 0.5);
  // Empty queue: class NONE and no current report any more.
  e = s.ph.awaitEvent(0);
  EXPECT_EQ(e.value.inputClass, InputClass::None);
  EXPECT_EQ(s.ph.getLocator3().error, ErrorCode::InputClassMismatch);
}

TEST(InputEvent, OneClicksReportsAreSimultaneousUntilTheLastIsTaken) {
  Session s;
  ASSERT_EQ(s.ph.setPickMode(WS, 1, OperatingMode::Event, EchoSwitch::Echo), ErrorCode::None);
  ASSERT_EQ(s.ph.setLocatorMode(WS, 1, OperatingMode::Event, EchoSwitch::Echo), ErrorCode::None);
  ASSERT_EQ(s.ph.setChoiceMode(WS, 1, OperatingMode::Event, EchoSwitch::Echo), ErrorCode::None);
  const auto click = [&](double x) {
    s.ph.performSimultaneousOperatorActions(WS, {A::at(InputClass::Pick, x, 0.5), A::at(InputClass::Locator, x, 0.5),
                                                 A::trigger(InputClass::Pick), A::trigger(InputClass::Locator)});
  };
  const auto more = [&] { return s.ph.inquireMoreSimultaneousEvents().value; };
  click(0.25);
  click(0.3);
  s.ph.performOperatorAction(WS, A::choose(2));
  s.ph.performOperatorAction(WS, A::trigger(InputClass::Choice));
  EXPECT_EQ(more(), SimultaneousEvents::NoMore);  // no current event report yet
  EXPECT_EQ(s.ph.awaitEvent(0).value.inputClass, InputClass::Pick);
  EXPECT_EQ(more(), SimultaneousEvents::More);  // the first click's locator is next
  EXPECT_EQ(s.ph.awaitEvent(0).value.inputClass, InputClass::Locator);
  EXPECT_DOUBLE_EQ(s.ph.getLocator3().measure.position.x, 0.5);
  EXPECT_EQ(more(), SimultaneousEvents::NoMore);  // the next pick is the second click's
  EXPECT_EQ(s.ph.awaitEvent(0).value.inputClass, InputClass::Pick);
  EXPECT_EQ(more(), SimultaneousEvents::More);
  // FLUSH DEVICE EVENTS of the locator removes the rest of the group.
  ASSERT_EQ(s.ph.flushDeviceEvents(WS, InputClass::Locator, 1), ErrorCode::None);
  EXPECT_EQ(more(), SimultaneousEvents::NoMore);
  EXPECT_EQ(s.ph.awaitEvent(0).value.inputClass, InputClass::Choice);  // a single action is alone
  EXPECT_EQ(more(), SimultaneousEvents::NoMore);
  EXPECT_TRUE(s.errors.empty());
  // No workstation open: 3.
  s.ph.closeWorkstation(WS);
  s.ph.closeWorkstation(OUTPUT_ONLY);
  EXPECT_EQ(s.ph.inquireMoreSimultaneousEvents().error, ErrorCode::RequiresWorkstationOpen);
}

TEST(InputEvent, ActionsOneByOneAreNotSimultaneous) {
  Session s;
  ASSERT_EQ(s.ph.setPickMode(WS, 1, OperatingMode::Event, EchoSwitch::Echo), ErrorCode::None);
  ASSERT_EQ(s.ph.setLocatorMode(WS, 1, OperatingMode::Event, EchoSwitch::Echo), ErrorCode::None);
  s.click(0.25, 0.5);
  EXPECT_EQ(s.ph.awaitEvent(0).value.inputClass, InputClass::Pick);
  EXPECT_EQ(s.ph.inquireMoreSimultaneousEvents().value, SimultaneousEvents::NoMore);
  EXPECT_EQ(s.ph.awaitEvent(0).value.inputClass, InputClass::Locator);
}

TEST(InputEvent, AwaitEventTakesScheduledActionsUntilOneQueuesAReport) {
  Session s;
  ASSERT_EQ(s.ph.setChoiceMode(WS, 1, OperatingMode::Event, EchoSwitch::Echo), ErrorCode::None);
  s.ph.scheduleOperatorActions(
      WS, {A::choose(2), A::trigger(InputClass::Choice), A::choose(5), A::trigger(InputClass::Choice)});
  EXPECT_EQ(s.ph.awaitEvent(1).value.inputClass, InputClass::Choice);
  EXPECT_EQ(s.ph.getChoice().measure.choice, 2);
  EXPECT_EQ(s.ph.awaitEvent(1).value.inputClass, InputClass::Choice);
  EXPECT_EQ(s.ph.getChoice().measure.choice, 5);
  // Nothing left, and no operator: a negative or NaN timeout polls once, like 0.
  EXPECT_EQ(s.ph.awaitEvent(-1).value.inputClass, InputClass::None);
  EXPECT_EQ(s.ph.awaitEvent(std::nan("")).value.inputClass, InputClass::None);
  EXPECT_TRUE(s.errors.empty());
}

TEST(InputEvent, FlushDeviceEventsRemovesOnlyThatDevicesReports) {
  Session s;
  ASSERT_EQ(s.ph.setPickMode(WS, 1, OperatingMode::Event, EchoSwitch::Echo), ErrorCode::None);
  ASSERT_EQ(s.ph.setLocatorMode(WS, 1, OperatingMode::Event, EchoSwitch::Echo), ErrorCode::None);
  s.click(0.25, 0.5);
  s.click(0.3, 0.5);
  ASSERT_EQ(s.ph.flushDeviceEvents(WS, InputClass::Pick, 1), ErrorCode::None);
  EXPECT_EQ(s.ph.awaitEvent(0).value.inputClass, InputClass::Locator);
  EXPECT_EQ(s.ph.awaitEvent(0).value.inputClass, InputClass::Locator);
  EXPECT_EQ(s.ph.awaitEvent(0).value.inputClass, InputClass::None);
}

TEST(InputEvent, OverflowWarns256KeepsTheQueueAndIsInquiredOnce) {
  Session s;
  ASSERT_EQ(s.ph.setChoiceMode(WS, 1, OperatingMode::Event, EchoSwitch::Echo), ErrorCode::None);
  EXPECT_EQ(s.ph.inquireInputQueueOverflow().error, ErrorCode::InputQueueNotOverflowed);
  for (std::size_t i = 0; i < InputQueue::capacity + 5; ++i) {
    s.ph.performOperatorAction(WS, A::choose(static_cast<int>(i % 9) + 1));
    s.ph.performOperatorAction(WS, A::trigger(InputClass::Choice));
  }
  const auto e = s.ph.awaitEvent(0);
  EXPECT_EQ(e.error, ErrorCode::InputQueueOverflow);  // a warning: the event is still returned
  EXPECT_EQ(e.value.inputClass, InputClass::Choice);
  EXPECT_EQ(s.ph.getChoice().measure.choice, 1);
  EXPECT_EQ(s.ph.awaitEvent(0).error, ErrorCode::None);  // warned once
  const auto overflow = s.ph.inquireInputQueueOverflow();
  EXPECT_EQ(overflow.error, ErrorCode::None);
  EXPECT_EQ(overflow.value, (EventIdentity{WS, InputClass::Choice, 1}));
  EXPECT_EQ(s.ph.inquireInputQueueOverflow().error, ErrorCode::InputQueueNotOverflowed);
  // The queue kept its first 100 reports, minus the two taken.
  int left = 0;
  while (s.ph.awaitEvent(0).value.inputClass != InputClass::None) ++left;
  EXPECT_EQ(left, static_cast<int>(InputQueue::capacity) - 2);
}

TEST(InputEvent, ClosingTheWorkstationRemovesItsReportsAndMarksItsOverflow258) {
  Session s;
  ASSERT_EQ(s.ph.setChoiceMode(WS, 1, OperatingMode::Event, EchoSwitch::Echo), ErrorCode::None);
  for (std::size_t i = 0; i <= InputQueue::capacity; ++i)
    s.ph.performOperatorAction(WS, A::trigger(InputClass::Choice));
  ASSERT_EQ(s.ph.closeWorkstation(WS), ErrorCode::None);
  EXPECT_EQ(s.ph.awaitEvent(0).value.inputClass, InputClass::None);
  EXPECT_EQ(s.ph.inquireInputQueueOverflow().error, ErrorCode::InputQueueOverflowWorkstationClosed);
}

TEST(InputErrors, EveryWorkstationErrorHasItsNumberAndChangesNothing) {
  Session s;
  const InputDeviceState before = s.state(InputClass::Locator);
  EXPECT_EQ(s.ph.setLocatorMode(WorkstationId{9}, 1, OperatingMode::Sample, EchoSwitch::Echo),
            ErrorCode::WorkstationNotOpen);
  EXPECT_EQ(s.ph.setLocatorMode(OUTPUT_ONLY, 1, OperatingMode::Sample, EchoSwitch::Echo),
            ErrorCode::WorkstationNotInput);
  EXPECT_EQ(s.ph.setLocatorMode(WS, 3, OperatingMode::Sample, EchoSwitch::Echo), ErrorCode::InputDeviceNotAvailable);
  EXPECT_EQ(s.ph.setLocatorMode(WS, 1, static_cast<OperatingMode>(7), EchoSwitch::Echo),
            ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(s.ph.setInputMode(WS, static_cast<InputClass>(9), 1, OperatingMode::Sample, EchoSwitch::Echo),
            ErrorCode::EnumerationOutOfRange);
  EXPECT_EQ(s.ph.requestPick(OUTPUT_ONLY, 1).error, ErrorCode::WorkstationNotInput);
  EXPECT_EQ(s.ph.sampleString(WS, 2).error, ErrorCode::InputDeviceNotAvailable);
  EXPECT_EQ(s.ph.flushDeviceEvents(WS, InputClass::Stroke, 0), ErrorCode::InputDeviceNotAvailable);
  EXPECT_EQ(s.ph.inquireInputDeviceState(OUTPUT_ONLY, InputClass::Pick, 1).error, ErrorCode::WorkstationNotInput);
  EXPECT_EQ(s.errors.size(), 8u);  // the inquiry does not call the handler
  EXPECT_EQ(s.errors.front().second, "SET LOCATOR MODE");
  EXPECT_TRUE(sameState(s.state(InputClass::Locator), before));
}

TEST(InputErrors, ModeErrorsHaveTheirNumbersAndChangeNothing) {
  Session s;
  ASSERT_EQ(s.ph.setLocatorMode(WS, 1, OperatingMode::Event, EchoSwitch::Echo), ErrorCode::None);
  const InputDeviceState before = s.state(InputClass::Locator);
  EXPECT_EQ(s.ph.initializeLocator3(WS, 1, LocatorMeasure{0, {1, 2, 3}}), ErrorCode::InputDeviceNotInRequestMode);
  EXPECT_EQ(s.ph.requestLocator3(WS, 1).error, ErrorCode::InputDeviceNotInRequestMode);
  EXPECT_EQ(s.ph.sampleLocator3(WS, 1).error, ErrorCode::InputDeviceNotInSampleMode);
  EXPECT_EQ(s.ph.sampleValuator(WS, 1).error, ErrorCode::InputDeviceNotInSampleMode);  // REQUEST mode
  EXPECT_EQ(s.errors.size(), 4u);
  EXPECT_EQ(s.errors[1].second, "REQUEST LOCATOR 3");
  EXPECT_TRUE(sameState(s.state(InputClass::Locator), before));
  EXPECT_EQ(s.ph.awaitEvent(0).value.inputClass, InputClass::None);  // the failed REQUEST queued nothing
}

TEST(InputErrors, InitializeErrorsHaveTheirNumbersAndChangeNothing) {
  Session s;
  const InputDeviceState locator = s.state(InputClass::Locator), stroke = s.state(InputClass::Stroke),
                         valuator = s.state(InputClass::Valuator), choice = s.state(InputClass::Choice),
                         pick = s.state(InputClass::Pick), string = s.state(InputClass::String);
  EXPECT_EQ(s.ph.initializeLocator3(WS, 1, LocatorMeasure{-1, {}}), ErrorCode::ViewIndexInvalid);
  EXPECT_EQ(s.ph.initializeLocator3(WS, 1, {}, 1, Limit3{0.5, 0.5, 0, 1, 0, 1}), ErrorCode::EchoVolumeInvalid);
  EXPECT_EQ(s.ph.initializeLocator3(WS, 1, {}, 1, Limit3{0, 1, 0, 1.5, 0, 1}), ErrorCode::EchoVolumeOutsideDevice);
  EXPECT_EQ(s.ph.initializeStroke3(WS, 1, {}, 1, {}, 0), ErrorCode::InputDataRecordInvalid);
  EXPECT_EQ(s.ph.initializeStroke3(WS, 1, StrokeMeasure{0, {{0, 0, 0}, {1, 1, 0}}}, 1, {}, 1),
            ErrorCode::StrokeBufferTooSmall);
  EXPECT_EQ(s.ph.initializeValuator3(WS, 1, 0.5, 1, {}, 1, 1), ErrorCode::InputDataRecordInvalid);
  EXPECT_EQ(s.ph.initializeValuator3(WS, 1, 2, 1, {}, 0, 1), ErrorCode::InitialValueInvalid);
  EXPECT_EQ(s.ph.initializeChoice3(WS, 1, ChoiceMeasure{InputStatus::Ok, 10}), ErrorCode::InitialValueInvalid);
  EXPECT_EQ(s.ph.initializeChoice3(WS, 1, ChoiceMeasure{InputStatus::NoInput, 1}), ErrorCode::InitialValueInvalid);
  EXPECT_EQ(s.ph.initializePick3(WS, 1, PickMeasure{InputStatus::Ok, {}}), ErrorCode::InitialValueInvalid);
  EXPECT_EQ(s.ph.initializeString3(WS, 1, "", 1, {}, 0), ErrorCode::InputDataRecordInvalid);
  EXPECT_EQ(s.ph.initializeString3(WS, 1, "abc", 1, {}, 2), ErrorCode::StringBufferTooSmall);
  EXPECT_EQ(s.ph.initializeChoice3(WorkstationId{9}, 1, {}), ErrorCode::WorkstationNotOpen);
  EXPECT_EQ(s.errors.size(), 13u);
  EXPECT_EQ(s.errors.front().second, "INITIALIZE LOCATOR 3");
  EXPECT_TRUE(sameState(s.state(InputClass::Locator), locator));
  EXPECT_TRUE(sameState(s.state(InputClass::Stroke), stroke));
  EXPECT_TRUE(sameState(s.state(InputClass::Valuator), valuator));
  EXPECT_TRUE(sameState(s.state(InputClass::Choice), choice));
  EXPECT_TRUE(sameState(s.state(InputClass::Pick), pick));
  EXPECT_TRUE(sameState(s.state(InputClass::String), string));
}

TEST(InputErrors, AnUnavailablePromptEchoTypeWarns253AndIsExecutedWithTypeOne) {
  Session s;
  EXPECT_EQ(s.ph.initializeLocator3(WS, 1, LocatorMeasure{0, {0.1, 0.2, 0.3}}, 4, Limit3{0, 0.5, 0, 0.5, 0, 1}),
            ErrorCode::PromptEchoTypeNotAvailable);
  EXPECT_TRUE(isWarning(ErrorCode::PromptEchoTypeNotAvailable));
  const InputDeviceState st = s.state(InputClass::Locator);
  EXPECT_EQ(st.promptEchoType, 1);
  EXPECT_EQ(st.echoVolume, (Limit3{0, 0.5, 0, 0.5, 0, 1}));
  EXPECT_EQ(st.initial, Measure(LocatorMeasure{0, {0.1, 0.2, 0.3}}));
}

TEST(InputErrors, AwaitEventGetAndTheOverflowInquiryRequireAnOpenWorkstation3) {
  Phigs ph;
  std::vector<ErrorCode> errors;
  ph.setErrorHandler([&](ErrorCode c, std::string_view) { errors.push_back(c); });
  EXPECT_EQ(ph.awaitEvent(0).error, ErrorCode::RequiresWorkstationOpen);
  EXPECT_EQ(ph.getString().error, ErrorCode::RequiresWorkstationOpen);
  EXPECT_EQ(ph.inquireInputQueueOverflow().error, ErrorCode::RequiresWorkstationOpen);
  EXPECT_EQ(errors.size(), 2u);
  EXPECT_EQ(ph.performOperatorAction(WS, A::breakRequest()), ErrorCode::WorkstationNotOpen);
}

TEST(InputModes, SettingAModeRestartsTheMeasureFromTheInitialValue) {
  Session s;
  ASSERT_EQ(s.ph.initializeValuator3(WS, 1, 0.25, 1, {}, 0, 1), ErrorCode::None);
  ASSERT_EQ(s.ph.setValuatorMode(WS, 1, OperatingMode::Sample, EchoSwitch::Echo), ErrorCode::None);
  s.ph.performOperatorAction(WS, A::valuator(0.9));
  ASSERT_EQ(s.ph.setValuatorMode(WS, 1, OperatingMode::Sample, EchoSwitch::NoEcho), ErrorCode::None);
  EXPECT_EQ(s.ph.sampleValuator(WS, 1).measure, 0.25);
  const InputDeviceState st = s.state(InputClass::Valuator);
  EXPECT_EQ(st.mode, OperatingMode::Sample);
  EXPECT_EQ(st.echo, EchoSwitch::NoEcho);
  EXPECT_EQ(st.data.high, 1.0);
}
