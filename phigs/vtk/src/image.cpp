#include <phigs/vtk/image.hpp>

#include <phigs/files/output_file.hpp>
#include <phigs/workstation.hpp>

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string_view>

namespace phigs::vtk {

std::string writePng(const Image& image, const std::string& path) {
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  std::memcpy(data->GetScalarPointer(), image.rgb.data(), image.rgb.size());
  // Encoded in memory, then written like every phigs output (atomically, with the OS's reason
  // on failure): vtkPNGWriter itself reports an unwritable file only through VTK's error log.
  vtkNew<vtkPNGWriter> writer;
  writer->WriteToMemoryOn();
  writer->SetInputData(data);
  writer->Write();
  vtkUnsignedCharArray* png = writer->GetResult();
  if (writer->GetErrorCode() != 0 || !png) return "cannot write PNG '" + path + "': the image could not be encoded";
  const std::string_view bytes(reinterpret_cast<const char*>(png->GetPointer(0)),
                               static_cast<std::size_t>(png->GetNumberOfValues()));
  return files::writeFile(path, bytes);
}

Image readPng(const std::string& path) {
  const std::runtime_error failure("cannot read PNG \"" + path + "\"");
  std::ifstream file(path, std::ios::binary);
  char signature[8] = {};
  if (!file.read(signature, 8) || std::memcmp(signature, "\x89PNG\r\n\x1a\n", 8) != 0) throw failure;
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  const int* dims = data->GetDimensions();
  const int components = data->GetNumberOfScalarComponents();
  if (dims[0] < 1 || dims[1] < 1 || components < 3 || data->GetScalarType() != VTK_UNSIGNED_CHAR) throw failure;
  Image image;
  image.width = dims[0];
  image.height = dims[1];
  image.rgb.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3);
  const auto* source = static_cast<const std::uint8_t*>(data->GetScalarPointer());
  for (std::size_t i = 0; i < image.rgb.size() / 3; ++i)
    for (std::size_t c = 0; c < 3; ++c) image.rgb[3 * i + c] = source[static_cast<std::size_t>(components) * i + c];
  return image;
}

namespace {

double encode(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1 / 2.4) - 0.055; }

}  // namespace

Image downsample(const Image& image, int factor) {
  if (factor <= 1) return image;
  static const auto linear = [] {
    std::array<float, 256> t{};
    for (std::size_t i = 0; i < t.size(); ++i)
      t[i] = static_cast<float>(linearFromSrgb(static_cast<double>(i) / 255.0));
    return t;
  }();
  // Linear light back to bytes through a table fine enough for the darkest steps (1/4095 of
  // linear range is below sRGB's first step above zero, 1/3295).
  static const auto srgb = [] {
    std::array<std::uint8_t, 4096> t{};
    for (std::size_t i = 0; i < t.size(); ++i)
      t[i] = static_cast<std::uint8_t>(std::lround(encode(static_cast<double>(i) / 4095.0) * 255.0));
    return t;
  }();
  Image out;
  out.width = image.width / factor;
  out.height = image.height / factor;
  out.rgb.resize(static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height) * 3);
  const auto w = static_cast<std::size_t>(image.width), k = static_cast<std::size_t>(factor);
  const float scale = 4095.0f / static_cast<float>(k * k);
  for (std::size_t y = 0; y < static_cast<std::size_t>(out.height); ++y)
    for (std::size_t x = 0; x < static_cast<std::size_t>(out.width); ++x)
      for (std::size_t c = 0; c < 3; ++c) {
        float sum = 0;
        for (std::size_t dy = 0; dy < k; ++dy) {
          const std::uint8_t* row = &image.rgb[((y * k + dy) * w + x * k) * 3 + c];
          for (std::size_t dx = 0; dx < k; ++dx) sum += linear[row[dx * 3]];
        }
        out.rgb[(y * static_cast<std::size_t>(out.width) + x) * 3 + c] =
            srgb[static_cast<std::size_t>(std::lround(std::min(sum * scale, 4095.0f)))];
      }
  return out;
}

ImageDifference compare(const Image& a, const Image& b, int threshold) {
  ImageDifference d;
  d.sameSize = a.width == b.width && a.height == b.height && a.rgb.size() == b.rgb.size();
  if (!d.sameSize) return d;
  double total = 0;
  for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
    int worst = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      const int diff = std::abs(int(a.rgb[i + c]) - int(b.rgb[i + c]));
      worst = std::max(worst, diff);
      total += diff;
    }
    if (worst > threshold) ++d.differingPixels;
  }
  d.meanAbsoluteDifference = a.rgb.empty() ? 0 : total / static_cast<double>(a.rgb.size());
  return d;
}

}  // namespace phigs::vtk
