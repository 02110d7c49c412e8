#pragma once
/// \file Internal: the C binding's PHIGS session, for the tests (which link the binding's objects
/// statically) to register throwing workstation types and read the C++ state behind a C call.
#include <phigs/phigs.hpp>

namespace phigs::c {

/// The session popen_phigs opened, or nullptr while PHIGS is closed.
Phigs* session() noexcept;

/// The workstation type names behind the binding's PHIGS_WS_TYPE_* values ("vtk-window",
/// "vtk-offscreen", "c-trace"); empty for an unknown value.
const char* workstationTypeName(int wsType) noexcept;

} // namespace phigs::c
