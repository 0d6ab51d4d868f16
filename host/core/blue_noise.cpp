// blue_noise.cpp — void-and-cluster ranks (Ulichney 1993) and the noise tile (see blue_noise.h).
#include "core/blue_noise.h"

#include <cmath>
#include <cstddef>

namespace {

/// The Gaussian energy a point adds at each toroidal offset (dx, dy), dx, dy in [0, size).
std::vector<double> energyKernel(int size, double sigma) {
  std::vector<double> kernel(size_t(size) * size);
  for (int dy = 0; dy < size; ++dy)
    for (int dx = 0; dx < size; ++dx) {
      int x = std::min(dx, size - dx), y = std::min(dy, size - dy); // toroidal distance
      kernel[size_t(dy) * size + dx] = std::exp(-double(x * x + y * y) / (2.0 * sigma * sigma));
    }
  return kernel;
}

struct Field {
  int size;
  std::vector<double> kernel, energy;
  std::vector<char> point;

  /// Adds (sign +1) or removes (-1) the point at index i and its energy everywhere.
  void toggle(int i, int sign) {
    point[i] = sign > 0;
    int px = i % size, py = i / size;
    for (int y = 0; y < size; ++y) {
      int dy = (y - py + size) % size;
      for (int x = 0; x < size; ++x) energy[size_t(y) * size + x] += sign * kernel[size_t(dy) * size + (x - px + size) % size];
    }
  }
  /// The point with the highest energy (tightest cluster) or the empty pixel with the lowest
  /// (largest void); ties go to the lowest index, which keeps the result deterministic.
  int extreme(bool cluster) const {
    int best = -1;
    for (int i = 0; i < int(point.size()); ++i) {
      if (bool(point[i]) != cluster) continue;
      if (best < 0 || (cluster ? energy[i] > energy[best] : energy[i] < energy[best])) best = i;
    }
    return best;
  }
};

/// pcg3d (Jarzynski and Olano, JCGT 2020), as texfilter/noise.glsl has it: the fixed-seed hash
/// of the initial pattern.
uint32_t pcg3dX(uint32_t x, uint32_t y, uint32_t z) {
  x = x * 1664525u + 1013904223u;
  y = y * 1664525u + 1013904223u;
  z = z * 1664525u + 1013904223u;
  x += y * z; y += z * x; z += x * y;
  x ^= x >> 16; y ^= y >> 16; z ^= z >> 16;
  x += y * z;
  return x;
}

} // namespace

std::vector<int> voidAndClusterRanks(int size) {
  if (size < 2) return std::vector<int>(size == 1 ? 1 : 0, 0);
  int n = size * size;
  Field field{size, energyKernel(size, 1.5), std::vector<double>(size_t(n), 0.0), std::vector<char>(size_t(n), 0)};
  // Phase 0: size^2 / 10 points at hashed positions, then made even.
  int initial = std::max(1, n / 10);
  for (uint32_t k = 0, placed = 0; placed < uint32_t(initial); ++k) {
    int i = int(pcg3dX(k, 0u, 0u) % uint32_t(n));
    if (!field.point[i]) { field.toggle(i, +1); ++placed; }
  }
  for (int guard = 0; guard < 4 * n; ++guard) {
    int cluster = field.extreme(true);
    field.toggle(cluster, -1);
    int voidIndex = field.extreme(false);
    field.toggle(voidIndex, +1);
    if (voidIndex == cluster) break;
  }
  std::vector<int> ranks(size_t(n), -1);
  // Phase 1: the initial points ranked from initial - 1 down, tightest cluster first.
  Field phase1 = field;
  for (int rank = initial - 1; rank >= 0; --rank) {
    int cluster = phase1.extreme(true);
    phase1.toggle(cluster, -1);
    ranks[cluster] = rank;
  }
  // Phases 2 and 3: from the initial pattern, fill the largest void with each next rank. (Phase 3
  // of the paper removes the tightest cluster of the empty pixels instead; their energy is the
  // kernel's total minus the points' energy, so that is the same pixel.)
  for (int rank = initial; rank < n; ++rank) {
    int voidIndex = field.extreme(false);
    field.toggle(voidIndex, +1);
    ranks[voidIndex] = rank;
  }
  return ranks;
}

// Shifts of the four channels (x, y): far apart on the torus and not multiples of each other.
static constexpr int kShifts[4][2] = {{0, 0}, {32, 17}, {13, 41}, {47, 53}};

const ImageF& blueNoiseTile() {
  static const ImageF tile = [] {
    const int size = kBlueNoiseSize;
    std::vector<int> ranks = voidAndClusterRanks(size);
    ImageF image = makeImage(size, size, glm::vec4(0.0f));
    double scale = 1.0 / double(size * size);
    for (int y = 0; y < size; ++y)
      for (int x = 0; x < size; ++x)
        for (int c = 0; c < 4; ++c) {
          int sx = (x + kShifts[c][0]) % size, sy = (y + kShifts[c][1]) % size;
          image.at(x, y)[c] = float((ranks[size_t(sy) * size + sx] + 0.5) * scale);
        }
    return image;
  }();
  return tile;
}
