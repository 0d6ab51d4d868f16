// accumulate.h — temporal accumulation of rendered frames: the plain mean of frames 0..N-1
// (render --accumulate N) or an exponential moving average as a temporal filter (TAA) keeps it
// (--ema A). On linear float pixels, in double precision.
#pragma once

#include "core/textures.h"

#include <glm/glm.hpp>

#include <vector>

struct Accumulator {
  double emaAlpha = 0.0;            // 0: plain mean; in (0, 1]: the newest frame's weight
  int frames = 0;                   // frames added
  int width = 0, height = 0;
  std::vector<glm::dvec4> value;    // the running mean or average
};

/// An accumulator for width x height frames: emaAlpha 0 for the mean, else the EMA's weight.
Accumulator makeAccumulator(int width, int height, double emaAlpha);

/// Adds one frame (its size must be the accumulator's). Mean: value += (frame - value) / n.
/// EMA: the first frame as is, then value = (1 - alpha) value + alpha frame.
void addFrame(Accumulator& accumulator, const ImageF& frame);

/// The accumulated image (float).
ImageF accumulatedImage(const Accumulator& accumulator);
