// accumulate.cpp — the running mean and the exponential moving average of frames.
#include "core/accumulate.h"

Accumulator makeAccumulator(int width, int height, double emaAlpha) {
  Accumulator a;
  a.emaAlpha = emaAlpha;
  a.width = width;
  a.height = height;
  a.value.assign(size_t(width) * height, glm::dvec4(0.0));
  return a;
}

void addFrame(Accumulator& a, const ImageF& frame) {
  ++a.frames;
  // The mean's incremental form keeps the value in range (no sum to divide at the end).
  double weight = a.emaAlpha > 0.0 && a.frames > 1 ? a.emaAlpha : 1.0 / a.frames;
  for (size_t i = 0; i < a.value.size(); ++i) a.value[i] += weight * (glm::dvec4(frame.pixels[i]) - a.value[i]);
}

ImageF accumulatedImage(const Accumulator& a) {
  ImageF image = makeImage(a.width, a.height, glm::vec4(0.0f));
  for (size_t i = 0; i < a.value.size(); ++i) image.pixels[i] = glm::vec4(a.value[i]);
  return image;
}
