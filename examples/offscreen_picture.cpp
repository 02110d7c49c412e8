// Draws a small network on a vtk-offscreen workstation — a hardcopy workstation: UPDATE
// WORKSTATION writes the PNG named by the connection — and reads a pixel back.
//
//   ./offscreen_picture [out.png]
#include <phigs/phigs.hpp>
#include <phigs/vtk/image.hpp>
#include <phigs/vtk/workstation.hpp>

#include <iostream>
#include <string>

int main(int argc, char** argv) {
  using namespace phigs;
  const std::string png = argc > 1 ? argv[1] : "offscreen_picture.png";

  Phigs ph;
  vtk::registerWorkstationTypes(ph, {.width = 200, .height = 200});

  // One red square, instanced twice by a parent with two local transformations.
  const StructureId square{2}, scene{1};
  ph.openStructure(square);
  ph.setInteriorStyle(InteriorStyle::Solid);
  ph.setInteriorColourIndex(2);
  ph.fillArea3({{0, 0, 0}, {0.3, 0, 0}, {0.3, 0.3, 0}, {0, 0.3, 0}});
  ph.closeStructure();
  ph.openStructure(scene);
  ph.setLocalTransformation3(translate3({0.1, 0.1, 0}), ComposeType::Replace);
  ph.executeStructure(square);
  ph.setLocalTransformation3(translate3({0.6, 0.6, 0}), ComposeType::Replace);
  ph.executeStructure(square);
  ph.closeStructure();

  const WorkstationId ws{1};
  if (ph.openWorkstation(ws, "vtk-offscreen", png) != ErrorCode::None) return 1;
  ph.setColourRepresentation(ws, 2, {1, 0, 0});
  ph.postStructure(ws, scene, 0.5);
  ph.updateWorkstation(ws);

  // NPC (0.25, 0.25) is inside the first instance: 200 px × 0.25 = pixel (50, 50).
  const vtk::Image image = vtk::readPng(png);
  const auto rgb = image.at(50, 50);
  std::cout << "wrote " << png << " (" << image.width << "x" << image.height << "), pixel (50,50) = " << int(rgb[0])
            << "," << int(rgb[1]) << "," << int(rgb[2]) << '\n';
  return 0;
}
