#pragma once
/// \file What `phigs render` and `phigs view` share (defined in command_render.cpp).
#include <phigs/cli/script_session.hpp>
#include <phigs/vtk/workstation.hpp>

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace phigs::cli {

/// The options of both drawing commands.
struct DrawOptions {
  std::vector<std::string> files;
  std::string size = "600x600";
  std::string background;  ///< empty: the workstation's predefined black
  int workstation = 1;
  bool strict = false;
  bool symbolic = false;
  bool noFiles = false;
  std::optional<double> time;  ///< --time: the network at this animation time
  /// The interpreter options, with `defaultType` opened implicitly by POST STRUCTURE.
  script::ScriptOptions scriptOptions(const std::string& defaultType) const;
  /// The workstation options: --size and --background (CommandError exit 2 when malformed).
  vtk::Options deviceOptions() const;
};

/// Adds files, --size, --background, --workstation, --strict, --symbolic, --no-files and --time; `surface` names what is sized
/// ("Picture", "Window") and `workstationUse` what the workstation is for ("draw", "show").
void addDrawOptions(CLI::App& sub, DrawOptions& options, const std::string& surface, const std::string& workstationUse,
                    bool withTime = true);

/// Parses "WxH" (1..8192 each); throws CommandError(exitUsage) otherwise.
vtk::Options parseSize(const std::string& text);

/// Parses a --background value: black, white, R,G,B with components from 0 to 1 (as SET COLOUR
/// REPRESENTATION takes them) or #RRGGBB; throws CommandError(exitUsage) otherwise.
Colour parseBackground(const std::string& text);

/// The VTK workstation `id` of the session, or a CommandError saying why there is none.
vtk::VtkWorkstation& vtkWorkstation(Phigs& phigs, int id);

}  // namespace phigs::cli
