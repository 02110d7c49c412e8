#include <phigs/vtk/movie.hpp>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOggTheoraWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <phigs/files/output_file.hpp>

#include <cstring>
#include <optional>

namespace phigs::vtk {

struct MovieWriter::Impl {
  std::string path;
  std::string error;  // the file cannot be written (found before the first frame)
  std::optional<files::Replacement> file;
  int width = 0, height = 0;
  vtkNew<vtkImageData> image;
  vtkNew<vtkOggTheoraWriter> writer;
  bool started = false, finished = false;
};

MovieWriter::MovieWriter(std::string path, int width, int height, int framesPerSecond)
    : impl_(std::make_unique<Impl>()) {
  impl_->path = std::move(path);
  // Written as every phigs output is (files::writeFile's rules): into a temporary beside it,
  // renamed over it at the end, so a failed or interrupted movie leaves the old file.
  impl_->file.emplace(files::Replacement::begin(impl_->path, impl_->error));
  impl_->width = width;
  impl_->height = height;
  impl_->image->SetDimensions(width, height, 1);
  impl_->image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  impl_->writer->SetInputData(impl_->image);
  if (impl_->file->open()) impl_->writer->SetFileName(impl_->file->temporary().c_str());
  impl_->writer->SetRate(framesPerSecond);
  impl_->writer->SetQuality(2);      // the best of 0..2 (measured: ~10 Mbit/s at 640x480)
  impl_->writer->SetSubsampling(0);  // 4:4:4: thin coloured lines keep their colour
}

MovieWriter::~MovieWriter() {
  if (impl_->started && !impl_->finished) impl_->writer->End();
  // An unfinished movie's temporary goes with the replacement.
}

std::string MovieWriter::addFrame(const Image& frame) {
  if (!impl_->error.empty()) return impl_->error;
  if (frame.width != impl_->width || frame.height != impl_->height)
    return "movie frame of " + std::to_string(frame.width) + "x" + std::to_string(frame.height) + " pixels, not " +
           std::to_string(impl_->width) + "x" + std::to_string(impl_->height);
  auto* pixels = static_cast<unsigned char*>(impl_->image->GetScalarPointer());
  std::memcpy(pixels, frame.rgb.data(), frame.rgb.size());  // both bottom-up
  impl_->image->Modified();
  if (!impl_->started) {
    impl_->writer->Start();
    impl_->started = true;
  }
  impl_->writer->Write();
  if (impl_->writer->GetError()) return "cannot write the movie \"" + impl_->path + "\" (vtkOggTheoraWriter failed)";
  return {};
}

std::string MovieWriter::finish() {
  if (!impl_->error.empty()) return impl_->error;
  if (!impl_->started) return "a movie needs at least one frame";
  impl_->writer->End();
  impl_->finished = true;
  if (impl_->writer->GetError()) {
    impl_->file->discard();
    return "cannot write the movie \"" + impl_->path + "\" (vtkOggTheoraWriter failed)";
  }
  return impl_->file->commit();
}

}  // namespace phigs::vtk
