// `phigs animate FILE... -o DIR/ | -o movie.ogv [--fps F] [--duration S] [--start T]`: run
// structure programs, then draw the network at each frame's time (the programs' animation
// applied, as `--time` does) into numbered PNG frames or an Ogg Theora movie. Needs no X server.
#include "command_options.hpp"
#include "draw_options.hpp"

#include <phigs/files/file_name.hpp>
#include <phigs/vtk/movie.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <ostream>
#include <unistd.h>

namespace phigs::cli {

namespace {

bool isMovie(const std::string& path) { return files::extensionOf(path) == ".ogv"; }

/// frame_00042.png
std::string frameName(std::size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%05zu.png", k);
  return name;
}

/// "\r[=========           ] 45/101" on a terminal's standard error.
void progress(std::ostream& err, std::size_t done, std::size_t total) {
  constexpr std::size_t width = 30;
  const std::size_t filled = total ? done * width / total : width;
  err << "\r[" << std::string(filled, '=') << std::string(width - filled, ' ') << "] " << done << '/' << total
      << (done == total ? "\n" : "") << std::flush;
}

}  // namespace

void registerAnimateCommand(CommandRegistry& registry) {
  struct Options : DrawOptions {
    std::string output;
    double fps = 25;
    std::optional<double> duration;
    double start = 0;
    bool antialias = true;
  };
  auto o = std::make_shared<Options>();
  Streams& io = registry.io();
  CLI::App& sub = registry.add(
      "animate",
      "Run structure programs and draw their animation frame by frame: PNG frames in a directory or an .ogv movie",
      [o, &io] {
        const bool movie = isMovie(o->output);
        const bool directory = !movie && (o->output.ends_with('/') || std::filesystem::is_directory(o->output));
        if (!movie && !directory)
          throw CommandError(exitUsage,
                             "-o must be a directory for PNG frames (written as DIR/frame_00000.png, …; end "
                             "a new one with /) or a movie file ending in .ogv, not '" +
                                 o->output + "'");
        vtk::Options device = o->deviceOptions();
        device.supersampling = o->antialias ? vtk::defaultSupersampling : 1;
        ScriptSession session(io, o->scriptOptions(vtk::offscreenType));
        vtk::registerWorkstationTypes(session.phigs(), device);
        for (const std::string& file : o->files) session.runFile(file);
        const animation::Animation& animation = session.interpreter().animation();
        if (animation.empty())
          throw CommandError(exitScriptError,
                             "the program defines no animation (TIME SENSOR, … INTERPOLATOR, ROUTE): "
                             "nothing to animate (phigs render draws a still picture)");
        if (!o->duration && !(animation.naturalDuration() > o->start))
          throw CommandError(exitUsage,
                             "the animation has no end of its own after --start (its time sensors loop, or "
                             "have stopped by then): give --duration in seconds");
        const double duration = o->duration ? *o->duration : animation.naturalDuration() - o->start;
        const auto frames = static_cast<std::size_t>(std::floor(duration * o->fps + 1e-9)) + 1;
        if (frames > 100'000)
          throw CommandError(exitUsage, std::to_string(frames) +
                                            " frames are more than the 100000 phigs animate writes; "
                                            "lower --fps or --duration");
        vtk::VtkWorkstation& ws = vtkWorkstation(session.phigs(), o->workstation);
        std::unique_ptr<vtk::MovieWriter> writer;
        const std::filesystem::path dir(o->output);
        if (movie) {
          writer = std::make_unique<vtk::MovieWriter>(o->output, ws.width(), ws.height(), static_cast<int>(o->fps));
        } else {
          std::error_code ec;
          std::filesystem::create_directories(dir, ec);
          if (ec) throw CommandError(exitIoError, "cannot create the directory \"" + o->output + "\": " + ec.message());
        }
        const bool terminal = &io.err == &std::cerr && ::isatty(STDERR_FILENO);
        for (std::size_t k = 0; k < frames; ++k) {
          session.applyAnimation(o->start + static_cast<double>(k) / o->fps);
          session.phigs().updateWorkstation(WorkstationId{o->workstation});
          const vtk::Image frame = ws.capture();
          const std::string error =
              movie ? writer->addFrame(frame) : vtk::writePng(frame, (dir / frameName(k)).string());
          if (!error.empty()) throw CommandError(exitIoError, error);
          if (terminal) progress(io.err, k + 1, frames);
        }
        if (movie)
          if (const std::string error = writer->finish(); !error.empty()) throw CommandError(exitIoError, error);
        io.out << "phigs animate: " << frames << " frames, " << o->start << " to "
               << o->start + static_cast<double>(frames - 1) / o->fps << " s at " << o->fps << " frames a second, "
               << (movie ? "in " + o->output : "as " + (dir / frameName(0)).string() + " … " + frameName(frames - 1))
               << '\n';
        return static_cast<int>(exitSuccess);
      });
  addDrawOptions(sub, *o, "Frame", "draw", false);
  sub.add_option("-o,--output", o->output, "A directory for the PNG frames (DIR/), or a movie file ending in .ogv")
      ->required();
  sub.add_option("--fps", o->fps, "Frames a second (default 25)")->check(numberIn(1, 120));
  sub.add_option("--duration", o->duration, "Seconds to draw (default: until the last non-looping time sensor stops)")
      ->check(numberIn(0, 1e5, false));
  sub.add_option("--start", o->start, "The time of the first frame in seconds (default 0)")
      ->check(numberIn(-1e9, 1e9, false));
  sub.add_flag("--antialias,!--no-antialias", o->antialias,
               "Antialiased frames (the default, as phigs render), or exact aliased pixels (--no-antialias)");
}

}  // namespace phigs::cli
