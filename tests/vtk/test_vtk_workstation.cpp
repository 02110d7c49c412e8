#include <phigs/vtk/workstation.hpp>
#include <gtest/gtest.h>
using namespace phigs;
TEST(VtkWorkstation, Smoke) {
  Phigs ph;
  vtk::registerWorkstationTypes(ph);
  ASSERT_EQ(ph.openWorkstation(WorkstationId{1}, "vtk-offscreen", "/tmp/smoke.png"), ErrorCode::None);
  ph.openStructure(StructureId{1});
  ph.setInteriorStyle(InteriorStyle::Solid);
  ph.fillArea({{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}, {0.25, 0.75}});
  ph.polyline({{0.1, 0.1}, {0.9, 0.9}});
  ph.closeStructure();
  ph.postStructure(WorkstationId{1}, StructureId{1}, 0.5);
  ph.updateWorkstation(WorkstationId{1});
}
