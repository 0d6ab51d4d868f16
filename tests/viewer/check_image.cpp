// check_image.cpp — checks a screenshot of `texfilter view` (tests/viewer/viewer.cmake):
//   texfilter_check_image FILE [--size WxH] [--red]
// Fails (exit 1) when the file cannot be read, has another size than --size, is blank (its
// luminance spans less than 0.1 or has no variation), or with --red when it is not mostly red
// where it is not black (the hot-reload test's probe shader paints the scene red).
#include "core/image_io.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s FILE [--size WxH] [--red]\n", argv[0]);
    return 2;
  }
  int wantW = 0, wantH = 0;
  bool red = false;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--size") && i + 1 < argc) std::sscanf(argv[++i], "%dx%d", &wantW, &wantH);
    else if (!std::strcmp(argv[i], "--red")) red = true;
    else { std::fprintf(stderr, "check_image: unknown argument %s\n", argv[i]); return 2; }
  }
  ImageF image;
  std::string error;
  if (!readImage(image, argv[1], error)) {
    std::fprintf(stderr, "check_image: %s\n", error.c_str());
    return 1;
  }
  if (wantW && (image.width != wantW || image.height != wantH)) {
    std::fprintf(stderr, "check_image: %s is %dx%d, expected %dx%d\n", argv[1], image.width, image.height, wantW, wantH);
    return 1;
  }
  double lo = 1e30, hi = -1e30, sum = 0, sum2 = 0, sumR = 0, sumG = 0, sumB = 0;
  size_t lit = 0;
  for (const glm::vec4& p : image.pixels) {
    double y = 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b;
    lo = std::fmin(lo, y), hi = std::fmax(hi, y);
    sum += y, sum2 += y * y;
    if (p.r + p.g + p.b > 0.05f) lit++, sumR += p.r, sumG += p.g, sumB += p.b;
  }
  double n = double(image.pixels.size());
  double mean = sum / n, stddev = std::sqrt(std::fmax(sum2 / n - mean * mean, 0.0));
  std::printf("check_image: %s %dx%d luminance min %.3f max %.3f mean %.3f stddev %.3f, %zu lit pixels\n", argv[1],
              image.width, image.height, lo, hi, mean, stddev, lit);
  if (hi - lo < 0.1 || stddev < 0.01) {
    std::fprintf(stderr, "check_image: %s is blank\n", argv[1]);
    return 1;
  }
  if (red) {
    double r = lit ? sumR / lit : 0, g = lit ? sumG / lit : 0, b = lit ? sumB / lit : 0;
    std::printf("check_image: lit pixels' mean rgb %.3f %.3f %.3f\n", r, g, b);
    if (lit < n / 10 || r < 0.5 || g > 0.1 * r || b > 0.1 * r) {
      std::fprintf(stderr, "check_image: %s is not mostly red: the hot-reloaded shader did not run\n", argv[1]);
      return 1;
    }
  }
  return 0;
}
