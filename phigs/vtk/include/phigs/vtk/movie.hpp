#pragma once
/// \file Movies: frames (Images, as VtkWorkstation::capture returns them) into an Ogg Theora
/// file through VTK's vtkOggTheoraWriter, the movie writer Debian's VTK has (no FFMPEG module).
/// No VTK types appear here.
#include <phigs/vtk/image.hpp>

#include <memory>
#include <string>

namespace phigs::vtk {

class MovieWriter {
 public:
  /// Starts `path` (written to a temporary beside it and renamed at finish(), so a failed or
  /// interrupted movie never replaces an earlier file), `framesPerSecond` from 1 to 120.
  MovieWriter(std::string path, int width, int height, int framesPerSecond);
  ~MovieWriter();
  MovieWriter(const MovieWriter&) = delete;
  MovieWriter& operator=(const MovieWriter&) = delete;
  /// Appends a frame of the size given at the start; returns an error message, empty on success.
  std::string addFrame(const Image& frame);
  /// Ends the stream and moves the file into place; returns an error message, empty on success.
  std::string finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace phigs::vtk
