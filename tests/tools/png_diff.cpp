// png_diff: counts the pixels of a region that differ between two PNGs, for GUI tests
// that check something moved.
//   png_diff A.png B.png X0 Y0 X1 Y1 [TOLERANCE]
// Prints the number of pixels with any channel more than TOLERANCE (default 8) apart;
// exits 2 on bad arguments, unreadable files or images of different sizes.

#include <stb_image.h>

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
  if (argc != 7 && argc != 8) {
    std::fprintf(stderr, "usage: png_diff A.png B.png X0 Y0 X1 Y1 [TOLERANCE]\n");
    return 2;
  }
  int width[2] = {0, 0}, height[2] = {0, 0}, channels = 0;
  unsigned char* pixels[2] = {nullptr, nullptr};
  for (int i = 0; i < 2; ++i) {
    pixels[i] = stbi_load(argv[1 + i], &width[i], &height[i], &channels, 3);
    if (!pixels[i]) {
      std::fprintf(stderr, "png_diff: cannot read %s\n", argv[1 + i]);
      return 2;
    }
  }
  int x0 = std::atoi(argv[3]), y0 = std::atoi(argv[4]), x1 = std::atoi(argv[5]), y1 = std::atoi(argv[6]);
  int tolerance = argc == 8 ? std::atoi(argv[7]) : 8;
  int status = 0;
  if (width[0] != width[1] || height[0] != height[1]) {
    std::fprintf(stderr, "png_diff: the images differ in size\n");
    status = 2;
  } else if (x0 < 0 || y0 < 0 || x1 > width[0] || y1 > height[0] || x0 >= x1 || y0 >= y1) {
    std::fprintf(stderr, "png_diff: region %d,%d-%d,%d is outside the %dx%d image\n", x0, y0, x1, y1, width[0], height[0]);
    status = 2;
  } else {
    long differing = 0;
    for (int y = y0; y < y1; ++y)
      for (int x = x0; x < x1; ++x) {
        const long at = (static_cast<long>(y) * width[0] + x) * 3;
        for (int c = 0; c < 3; ++c)
          if (std::abs(pixels[0][at + c] - pixels[1][at + c]) > tolerance) {
            ++differing;
            break;
          }
      }
    std::printf("%ld\n", differing);
  }
  stbi_image_free(pixels[0]);
  stbi_image_free(pixels[1]);
  return status;
}
