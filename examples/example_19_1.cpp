// Textbook example 19.1: structures 4, 6 and 7 set local and global transformations and
// execute each other; the traversal of 4 yields L, G and C = G·L at every step.
//
//   ./example_19_1            prints the symbolic table (as in the textbook)
//   ./example_19_1 --numeric  the same run with concrete matrices
#include <phigs/phigs.hpp>
#include <phigs/trace.hpp>

#include <iostream>
#include <string_view>

int main(int argc, char** argv) {
  using namespace phigs;
  const bool numeric = argc > 1 && std::string_view(argv[1]) == "--numeric";

  Phigs ph;
  registerTraceWorkstation(ph);
  const StructureId s4{4}, s6{6}, s7{7}, s10{10};

  // Concrete matrices for the numeric run; the names make the symbolic table.
  const Matrix4 L41 = translate3({1, 0, 0}), G41 = scale3({2, 2, 2});
  const Matrix4 L42 = rotateZ(0.5), L61 = translate3({0, 1, 0}), G61 = rotateX(0.25);
  const Matrix4 L71 = translate3({0, 0, 1}), L72 = scale3({1, 0.5, 1});

  ph.openStructure(s4);
  ph.setLocalTransformation3(L41, ComposeType::Replace, "L41");
  ph.setGlobalTransformation3(G41, "G41");
  ph.executeStructure(s6);
  ph.setLocalTransformation3(L42, ComposeType::Postconcatenate, "L42");
  ph.executeStructure(s7);
  ph.closeStructure();

  ph.openStructure(s6);
  ph.setLocalTransformation3(L61, ComposeType::Replace, "L61");
  ph.setGlobalTransformation3(G61, "G61");
  ph.closeStructure();

  ph.openStructure(s7);
  ph.setLocalTransformation3(L71, ComposeType::Replace, "L71");
  ph.setLocalTransformation3(L72, ComposeType::Preconcatenate, "L72");
  ph.executeStructure(s10);  // 10 is created empty, as EXECUTE STRUCTURE does
  ph.closeStructure();

  const WorkstationId ws{1};
  ph.openWorkstation(ws, "trace");
  ph.postStructure(ws, s4, 0.5);
  ph.updateWorkstation(ws);
  const auto& trace = static_cast<TraceWorkstation&>(*ph.workstation(ws)).lastTrace();
  writeTable(std::cout, trace, numeric ? MatrixMode::Numeric : MatrixMode::Symbolic);
  return 0;
}
