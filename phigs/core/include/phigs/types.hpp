#pragma once
/// \file Strong identifiers used throughout phigs (EnTT-style opaque integer handles).
#include <cstdint>
#include <functional>

namespace phigs {

/// A structure identifier, as given to OPEN STRUCTURE or EXECUTE STRUCTURE.
enum class StructureId : std::int32_t {};
/// A workstation identifier, as given to OPEN WORKSTATION.
enum class WorkstationId : std::int32_t {};

/// The integer value of an identifier (for printing and arithmetic).
constexpr std::int32_t toInt(StructureId id) noexcept { return static_cast<std::int32_t>(id); }
constexpr std::int32_t toInt(WorkstationId id) noexcept { return static_cast<std::int32_t>(id); }

}  // namespace phigs
