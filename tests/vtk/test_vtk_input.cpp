// The input devices of the VTK workstations, headless (offscreen, injected operator actions): the
// device counts, the display surface's aspect in the locator, and REQUEST PICK through the real
// CPU pick. The window's mouse and keys are tested in test_vtk_input_window.cpp (Xvfb, xdotool).
#include "vtk_test_support.hpp"

using namespace phigs;
using namespace phigs::vtk;
using namespace phigs::vtk::testing;

namespace {

using A = OperatorAction;

}  // namespace

TEST(VtkInput, OffscreenWorkstationsHaveOneDeviceOfEachClass) {
  Session s;
  s.open();
  for (int c = 1; c <= 6; ++c) {
    EXPECT_EQ(s.phigs.inquireInputDeviceState(W1, static_cast<InputClass>(c), 1).error, ErrorCode::None);
    EXPECT_EQ(s.phigs.inquireInputDeviceState(W1, static_cast<InputClass>(c), 2).error,
              ErrorCode::InputDeviceNotAvailable);
  }
}

TEST(VtkInput, RequestPickReturnsTheCpuPickPathAndNoneBesideThePrimitive) {
  Session s;
  s.open();
  pickableSquare(s);
  s.phigs.updateWorkstation(W1);
  s.phigs.scheduleOperatorActions(W1, {A::at(InputClass::Pick, 0.5, 0.5), A::trigger(InputClass::Pick)});
  const auto hit = s.phigs.requestPick(W1, 1);
  EXPECT_EQ(hit.status, InputStatus::Ok);
  EXPECT_EQ(hit.measure.path, (PickPath{{StructureId{1}, 4, 5}}));
  s.phigs.scheduleOperatorActions(W1, {A::at(InputClass::Pick, 0.1, 0.1), A::trigger(InputClass::Pick)});
  EXPECT_EQ(s.phigs.requestPick(W1, 1).status, InputStatus::None);
  // Offscreen there is no operator beyond the scheduled actions: a REQUEST breaks at once.
  EXPECT_EQ(s.phigs.requestPick(W1, 1).status, InputStatus::NoInput);
  EXPECT_TRUE(s.errors.empty());
}

TEST(VtkInput, TheLocatorKeepsTheSurfacesAspect) {
  Options options;
  options.width = 400;
  options.height = 200;
  Session s(options);
  s.open();
  s.phigs.scheduleOperatorActions(W1, {A::at(InputClass::Locator, 0.75, 0.5), A::trigger(InputClass::Locator)});
  const auto r = s.phigs.requestLocator3(W1, 1);
  // 400 x 200 pixels, unit window and viewport: 200 pixels per NPC unit in x and y.
  EXPECT_EQ(r.status, InputStatus::Ok);
  EXPECT_DOUBLE_EQ(r.measure.position.x, 1.5);
  EXPECT_DOUBLE_EQ(r.measure.position.y, 0.5);
}
