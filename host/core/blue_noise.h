// blue_noise.h — the blue-noise tile of the stochastic filters' "blue" noise (texfilter/noise.glsl),
// generated here deterministically by void-and-cluster (Ulichney 1993): nothing is downloaded.
#pragma once

#include "core/textures.h"

#include <cstdint>
#include <vector>

/// The void-and-cluster rank of every pixel of a size x size tile (toroidal): a permutation of
/// 0 .. size^2 - 1 in row order. Thresholding the ranks at any k gives k points spread as evenly as
/// the method finds (blue noise). Deterministic: the initial pattern comes from a fixed-seed hash.
/// R. Ulichney, "The void-and-cluster method for dither array generation", SPIE 1913, 1993:
/// energy = sum of Gaussians exp(-r^2 / (2 sigma^2)), sigma = 1.5, of the toroidal distance r to
/// each point; phase 0: an initial pattern of size^2 / 10 points made even by moving the tightest
/// cluster (highest energy point) into the largest void (lowest energy empty pixel) until they
/// coincide; phase 1: ranks below the initial count, removing the tightest cluster each time;
/// phases 2 and 3: ranks above it, filling the largest void each time.
std::vector<int> voidAndClusterRanks(int size);

/// The RGBA tile bound as the noise texture: channel k is the rank tile shifted toroidally by
/// kBlueNoiseShift[k] (so the four numbers a pixel draws are not one number four times), as
/// (rank + 0.5) / size^2 in (0, 1). Built once per process (the 64 x 64 tile takes ~0.1 s).
const ImageF& blueNoiseTile();

/// The tile's side in pixels.
constexpr int kBlueNoiseSize = 64;
