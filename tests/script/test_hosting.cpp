// The embedding shown in docs/script.md ("Hosting the interpreter"), as a test.
#include <phigs/script/interpreter.hpp>
#include <phigs/script/parser.hpp>
#include <phigs/trace.hpp>

#include <gtest/gtest.h>

#include <sstream>

TEST(Hosting, TheDocumentedEmbeddingRunsAProgramWithHooks) {
  std::ostringstream out, err;
  int frames = 0;
  double slept = 0;
  const std::string text =
      "OPEN STRUCTURE (1)\nLABEL (1)\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n"
      "FOR i = 1 TO 3\nUPDATE WORKSTATION (1)\nSLEEP (20)\nEND FOR\n";

  phigs::Phigs session;
  phigs::registerTraceWorkstation(session);  // and any other workstation types
  phigs::script::ScriptOptions options;
  options.defaultWorkstationType = "trace";  // what POST STRUCTURE (id) opens
  phigs::script::ScriptHooks hooks;
  hooks.sleep = [&](double ms) { slept += ms; };
  hooks.workstationUpdated = [&](phigs::WorkstationId) { ++frames; };
  phigs::script::Interpreter interpreter(session, options, hooks, out, err);
  const phigs::script::SourceFile file{"car.phs", text};  // must outlive the program
  interpreter.run(phigs::script::parse(file));            // throws phigs::script::ScriptError

  EXPECT_EQ(frames, 3);
  EXPECT_EQ(slept, 60.0);
  auto* ws = dynamic_cast<phigs::TraceWorkstation*>(session.workstation(phigs::WorkstationId{1}));
  ASSERT_NE(ws, nullptr);
  EXPECT_EQ(ws->updates(), 3);
  EXPECT_EQ(ws->lastTrace().size(), 2u);
  EXPECT_EQ(err.str(), "");
}
