// png_probe: checks a region of a PNG for GUI tests.
//   png_probe FILE X0 Y0 X1 Y1 [--not-blank] [--colour R G B TOLERANCE MIN_FRACTION]
//                                [--absent R G B TOLERANCE]  (no pixel of that colour)
// Prints the region's mean colour, spread and the fraction of matching pixels; exits 1
// (saying why) when a check fails, 2 on bad arguments or an unreadable file.

#include <stb_image.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  if (argc < 6) {
    std::fprintf(stderr, "usage: png_probe FILE X0 Y0 X1 Y1 [--not-blank] [--colour R G B TOL MIN_FRACTION] [--absent R G B TOL]\n");
    return 2;
  }
  int width = 0, height = 0, channels = 0;
  unsigned char* pixels = stbi_load(argv[1], &width, &height, &channels, 3);
  if (!pixels) {
    std::fprintf(stderr, "png_probe: cannot read %s\n", argv[1]);
    return 2;
  }
  int x0 = std::atoi(argv[2]), y0 = std::atoi(argv[3]), x1 = std::atoi(argv[4]), y1 = std::atoi(argv[5]);
  if (x0 < 0 || y0 < 0 || x1 > width || y1 > height || x0 >= x1 || y0 >= y1) {
    std::fprintf(stderr, "png_probe: region %d,%d-%d,%d is outside the %dx%d image\n", x0, y0, x1, y1, width, height);
    stbi_image_free(pixels);
    return 2;
  }
  bool not_blank = false;
  bool check_colour = false, check_absent = false;
  double want[3] = {0, 0, 0}, tolerance = 0, min_fraction = 0;
  for (int i = 6; i < argc; ++i) {
    std::string flag = argv[i];
    if (flag == "--not-blank") {
      not_blank = true;
    } else if (flag == "--colour" && i + 5 < argc) {
      check_colour = true;
      for (int c = 0; c < 3; ++c) want[c] = std::atof(argv[i + 1 + c]);
      tolerance = std::atof(argv[i + 4]);
      min_fraction = std::atof(argv[i + 5]);
      i += 5;
    } else if (flag == "--absent" && i + 4 < argc) {
      check_absent = true;
      for (int c = 0; c < 3; ++c) want[c] = std::atof(argv[i + 1 + c]);
      tolerance = std::atof(argv[i + 4]);
      i += 4;
    } else {
      std::fprintf(stderr, "png_probe: unknown argument %s\n", argv[i]);
      stbi_image_free(pixels);
      return 2;
    }
  }
  double sum[3] = {0, 0, 0}, sum_squares[3] = {0, 0, 0};
  long matching = 0, count = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const unsigned char* p = pixels + (static_cast<long>(y) * width + x) * 3;
      bool match = true;
      for (int c = 0; c < 3; ++c) {
        sum[c] += p[c];
        sum_squares[c] += double(p[c]) * p[c];
        if (std::abs(p[c] - want[c]) > tolerance) match = false;
      }
      matching += match;
      ++count;
    }
  stbi_image_free(pixels);
  double spread = 0;
  for (int c = 0; c < 3; ++c) {
    double mean = sum[c] / count;
    spread = std::max(spread, std::sqrt(std::max(0.0, sum_squares[c] / count - mean * mean)));
  }
  double fraction = double(matching) / count;
  std::printf("mean %.1f %.1f %.1f spread %.1f match %.4f\n", sum[0] / count, sum[1] / count, sum[2] / count, spread,
              fraction);
  if (not_blank && spread < 4.0) {
    std::fprintf(stderr, "png_probe: region %d,%d-%d,%d of %s is blank (spread %.1f)\n", x0, y0, x1, y1, argv[1], spread);
    return 1;
  }
  if (check_absent && matching > 0) {
    std::fprintf(stderr, "png_probe: %ld pixels of region %d,%d-%d,%d of %s are within %.0f of (%.0f, %.0f, %.0f)\n",
                 matching, x0, y0, x1, y1, argv[1], tolerance, want[0], want[1], want[2]);
    return 1;
  }
  if (check_colour && fraction < min_fraction) {
    std::fprintf(stderr, "png_probe: only %.4f of region %d,%d-%d,%d of %s is within %.0f of (%.0f, %.0f, %.0f); want %.4f\n",
                 fraction, x0, y0, x1, y1, argv[1], tolerance, want[0], want[1], want[2], min_fraction);
    return 1;
  }
  return 0;
}
