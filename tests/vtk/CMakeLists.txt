# VTK workstation tests: pixel tests, picking, retained mode, golden images. They render
# offscreen through a surfaceless EGL context, so they need no X server.
if(NOT TARGET phigs::vtk)
  return()
endif()
# Under the sanitizers, LeakSanitizer's exit-time tracer crashes (signal 11) in processes that
# used Mesa's EGL driver, after the test passed; ASan and UBSan stay on, only leak checking is
# off for the VTK tests.
set(vtk_env "")
if(PHIGS_SANITIZE)
  set(vtk_env ENVIRONMENT_MODIFICATION "ASAN_OPTIONS=string_append::detect_leaks=0")
endif()
phigs_add_test(test_vtk
  SOURCES test_vtk_render.cpp test_vtk_pick.cpp test_vtk_incremental.cpp test_vtk_scene_builder.cpp test_vtk_font.cpp
    test_vtk_interiors.cpp test_vtk_input.cpp test_vtk_cells.cpp test_vtk_gdp.cpp test_vtk_facilities.cpp
  LIBS phigs::vtk ${vtk_env})
# test_vtk_scene_builder.cpp checks the builder's arrays through its private header;
# test_vtk_font tests the private font module (phigs/vtk/src/font.hpp) of the static library.
target_include_directories(test_vtk PRIVATE ${PROJECT_SOURCE_DIR}/phigs/vtk/src)
# Vector output: the files are checked with xmllint, pdftotext, pdffonts, rsvg-convert, pdftoppm
# and ghostscript (.ci/setup installs them: libxml2-utils, poppler-utils, librsvg2-bin, ghostscript).
phigs_add_test(test_vtk_vector SOURCES test_vtk_vector.cpp LIBS phigs::vtk ${vtk_env})
if(TARGET phigs::script)
  phigs_add_test(test_vtk_golden SOURCES test_vtk_golden.cpp LIBS phigs::vtk phigs::script ${vtk_env})
  target_compile_definitions(test_vtk_golden PRIVATE PHIGS_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
if(TARGET phigs::cli OR TARGET phigs_cli)
  phigs_add_test(test_vtk_cli SOURCES test_vtk_cli.cpp LIBS phigs_cli phigs::vtk ${vtk_env})
  target_compile_definitions(test_vtk_cli PRIVATE PHIGS_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

# The benchmark is a separate executable, not a test (no timed assertions anywhere).
if(PHIGS_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(bench_vtk bench_vtk.cpp)
    target_link_libraries(bench_vtk PRIVATE phigs::vtk phigs::animation benchmark::benchmark phigs_warnings)
  endif()
endif()

# The interactive window needs X: run it under a private Xvfb (xvfb-run -a picks a free display).
find_program(PHIGS_XVFB_RUN xvfb-run)
if(PHIGS_XVFB_RUN)
  add_executable(test_vtk_window test_vtk_window.cpp)
  target_link_libraries(test_vtk_window PRIVATE phigs::vtk GTest::gtest GTest::gtest_main phigs_warnings)
  # -noreset: by default Xvfb resets when its last client disconnects, and a connection opened
  # during the reset is refused ("bad X server connection" in the first GLX offscreen test after
  # the window tests closed theirs: 4 of about 40 runs; with -noreset 0 of 32). PhigsView.UnderXvfb
  # keeps the default: with -noreset it failed 6 runs of 6 (not investigated).
  add_test(NAME VtkWindow.UnderXvfb
    COMMAND ${PHIGS_XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset" $<TARGET_FILE:test_vtk_window>)
  # Alone: X connections to a private Xvfb were refused while other tests loaded both CPUs.
  # Under PHIGS_SANITIZE, Mesa's GLX driver (dlopen'ed, unloaded at exit, so LSan cannot name
  # or suppress it) leaks 112 bytes; the EGL tests keep leak detection on.
  set_tests_properties(VtkWindow.UnderXvfb PROPERTIES RUN_SERIAL TRUE
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()

# The logical input devices on the window, with real X input: xdotool clicks and keys reach the
# window while a REQUEST waits in its event loop (the path a user takes).
find_program(PHIGS_XDOTOOL xdotool)
if(PHIGS_XVFB_RUN AND PHIGS_XDOTOOL)
  add_executable(test_vtk_input_window test_vtk_input_window.cpp)
  target_link_libraries(test_vtk_input_window PRIVATE phigs::vtk GTest::gtest GTest::gtest_main phigs_warnings)
  add_test(NAME VtkInputWindow.UnderXvfb
    COMMAND ${PHIGS_XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset" $<TARGET_FILE:test_vtk_input_window>)
  set_tests_properties(VtkInputWindow.UnderXvfb PROPERTIES RUN_SERIAL TRUE TIMEOUT 300
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()

# `phigs view` driven as a user drives it: the real binary as a child process on a private Xvfb,
# keys and mouse through xdotool, window closing through a WM_DELETE_WINDOW message (Xlib).
find_program(PHIGS_XDOTOOL xdotool)
if(PHIGS_XVFB_RUN AND PHIGS_XDOTOOL AND TARGET phigs)
  find_package(X11 REQUIRED)
  add_executable(test_vtk_view test_vtk_view.cpp)
  target_link_libraries(test_vtk_view PRIVATE phigs::vtk X11::X11 GTest::gtest GTest::gtest_main phigs_warnings)
  target_compile_definitions(test_vtk_view PRIVATE PHIGS_EXECUTABLE="$<TARGET_FILE:phigs>"
    PHIGS_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_dependencies(test_vtk_view phigs)
  add_test(NAME PhigsView.UnderXvfb
    COMMAND ${PHIGS_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:test_vtk_view>)
  # Alone, as VtkWindow.UnderXvfb; the phigs child inherits the leak-detection setting (GLX).
  set_tests_properties(PhigsView.UnderXvfb PROPERTIES RUN_SERIAL TRUE
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
