// compare_png A.png B.png: the test helper that compares two pictures pixel by pixel (the C
// examples are C; this helper reads PNGs through phigs::vtk). Prints the differing pixels;
// exits 0 only when the sizes agree and no channel of any pixel differs by more than
// THRESHOLD (third argument, default 0: the same pixels).
#include <phigs/vtk/image.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: compare_png a.png b.png [threshold]\n");
    return 2;
  }
  try {
    const phigs::vtk::Image a = phigs::vtk::readPng(argv[1]), b = phigs::vtk::readPng(argv[2]);
    const int threshold = argc > 3 ? std::atoi(argv[3]) : 0;
    const phigs::vtk::ImageDifference d = phigs::vtk::compare(a, b, threshold);
    std::printf("%dx%d and %dx%d: %zu pixels differ by more than %d (mean channel difference %g)\n", a.width, a.height,
                b.width, b.height, d.differingPixels, threshold, d.meanAbsoluteDifference);
    return d.sameSize && d.differingPixels == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "compare_png: %s\n", e.what());
    return 2;
  }
}
