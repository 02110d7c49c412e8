// The logical input devices of a vtk-window driven by real X input: xdotool moves the pointer
// and clicks (XTEST) and types keys into the window while a REQUEST (or AWAIT EVENT) waits in
// the window's event loop. CTest runs this under `xvfb-run -a`. The request timeout (60 s) only
// turns a lost click into a failure instead of a hang; no assertion depends on time.
#include "vtk_test_support.hpp"

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

using namespace phigs;
using namespace phigs::vtk;
using namespace phigs::vtk::testing;

namespace {

/// Opens the window with a red square in the middle (name 1, pick id 4, pickable) and returns
/// its X window id ("" if xdotool does not find it within a minute).
std::string openWindow(Session& s) {
  EXPECT_TRUE(displayAvailable()) << displayUnavailableReason();
  EXPECT_EQ(s.phigs.openWorkstation(W1, windowType), ErrorCode::None);
  pickableSquare(s);
  s.phigs.updateWorkstation(W1);
  s.phigs.setRequestTimeout(60);
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < until) {
    std::string id = shell("xdotool search --onlyvisible --name 'PHIGS workstation 1'");
    if (const auto end = id.find('\n'); end != std::string::npos) id.resize(end);
    if (!id.empty()) return id;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return "";
}

/// Runs xdotool in the background: it acts while the REQUEST below waits.
void operatorDoes(const std::string& window, const std::string& commands) {
  ASSERT_FALSE(window.empty());
  std::string line = commands;
  for (auto at = line.find("%W"); at != std::string::npos; at = line.find("%W")) line.replace(at, 2, window);
  ASSERT_EQ(std::system(("(sleep 0.2; xdotool " + line + ") >/dev/null 2>&1 &").c_str()), 0);
}

}  // namespace

TEST(VtkInputWindow, RequestPickWaitsForARealClickOnThePrimitive) {
  Session s;
  const std::string window = openWindow(s);
  operatorDoes(window, "mousemove --window %W 300 300 click 1");
  const auto r = s.phigs.requestPick(W1, 1);
  EXPECT_EQ(r.status, InputStatus::Ok);
  EXPECT_EQ(r.measure.path, (PickPath{{StructureId{1}, 4, 5}}));
  EXPECT_EQ(s.ws().pickEcho(), std::optional<PickPath>(r.measure.path));  // echo on: highlighted
  EXPECT_TRUE(s.errors.empty());
}

TEST(VtkInputWindow, RequestLocatorChoiceAndStringTakeClicksAndKeys) {
  Session s;
  const std::string window = openWindow(s);
  operatorDoes(window, "mousemove --window %W 150 450 click 1");
  const auto locator = s.phigs.requestLocator3(W1, 1);
  ASSERT_EQ(locator.status, InputStatus::Ok);
  // X's y runs down: pixel (150, 450) is device position (0.25, 0.25), NPC too (view 0).
  EXPECT_NEAR(locator.measure.position.x, 0.25, 0.01);
  EXPECT_NEAR(locator.measure.position.y, 0.25, 0.01);

  operatorDoes(window, "key --window %W 3");
  const auto choice = s.phigs.requestChoice(W1, 1);
  EXPECT_EQ(choice.status, InputStatus::Ok);
  EXPECT_EQ(choice.measure.choice, 3);

  // q and p are text while a string device listens, not the window's quit and pick keys.
  operatorDoes(window, "key --window %W q p BackSpace h i Return");
  const auto text = s.phigs.requestString(W1, 1);
  EXPECT_EQ(text.status, InputStatus::Ok);
  EXPECT_EQ(text.measure, "qhi");
  EXPECT_FALSE(s.ws().closedByUser());
}

TEST(VtkInputWindow, EscapeBreaksAndQuittingDuringARequestBreaksItAndClosesTheWindow) {
  Session s;
  const std::string window = openWindow(s);
  operatorDoes(window, "key --window %W Escape");
  EXPECT_EQ(s.phigs.requestValuator(W1, 1).status, InputStatus::NoInput);
  EXPECT_FALSE(s.ws().closedByUser());
  operatorDoes(window, "key --window %W q");
  EXPECT_EQ(s.phigs.requestLocator3(W1, 1).status, InputStatus::NoInput);
  EXPECT_TRUE(s.ws().closedByUser());
  // The window is gone: nobody can act, a REQUEST breaks at once.
  EXPECT_EQ(s.phigs.requestPick(W1, 1).status, InputStatus::NoInput);
  EXPECT_EQ(s.phigs.closeWorkstation(W1), ErrorCode::None);
}

TEST(VtkInputWindow, InEventModeAClickQueuesAPickAndALocatorReport) {
  Session s;
  const std::string window = openWindow(s);
  ASSERT_EQ(s.phigs.setPickMode(W1, 1, OperatingMode::Event, EchoSwitch::NoEcho), ErrorCode::None);
  ASSERT_EQ(s.phigs.setLocatorMode(W1, 1, OperatingMode::Event, EchoSwitch::NoEcho), ErrorCode::None);
  operatorDoes(window, "mousemove --window %W 300 300 click 1");
  const auto first = s.phigs.awaitEvent(60);
  EXPECT_EQ(first.value, (EventIdentity{W1, InputClass::Pick, 1}));
  EXPECT_EQ(s.phigs.getPick().measure.path, (PickPath{{StructureId{1}, 4, 5}}));
  // One click: the two reports are simultaneous events.
  EXPECT_EQ(s.phigs.inquireMoreSimultaneousEvents().value, SimultaneousEvents::More);
  EXPECT_EQ(s.phigs.awaitEvent(0).value, (EventIdentity{W1, InputClass::Locator, 1}));
  EXPECT_NEAR(s.phigs.getLocator3().measure.position.x, 0.5, 0.01);
  EXPECT_EQ(s.phigs.inquireMoreSimultaneousEvents().value, SimultaneousEvents::NoMore);
  EXPECT_EQ(s.phigs.awaitEvent(0).value.inputClass, InputClass::None);
}

TEST(VtkInputWindow, AwaitEventWithTimeoutZeroStillSeesTheClicksThatArrived) {
  Session s;
  const std::string window = openWindow(s);
  ASSERT_EQ(s.phigs.setChoiceMode(W1, 1, OperatingMode::Event, EchoSwitch::NoEcho), ErrorCode::None);
  operatorDoes(window, "key --window %W 4");
  // A program polling with timeout 0: each call handles the window's pending events.
  EventIdentity event;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (event.inputClass == InputClass::None && std::chrono::steady_clock::now() < until) {
    event = s.phigs.awaitEvent(0).value;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  EXPECT_EQ(event.inputClass, InputClass::Choice);
  EXPECT_EQ(s.phigs.getChoice().measure.choice, 4);
}
