// truth_check.h — the `truth` check of tests/render cases: the supersampled reference (filter
// supersample) against the CPU ray-cast truth of the same scene (scene_rays.h cpuTruth: N x N
// rays per pixel, exact intersection, exact coverage at edges, level-0 bilinear), within a
// tolerance set by the difference between two samplings of the CPU truth (docs/testing.md,
// "The truth check"). Holds on any driver: nothing here depends on stored images.
#pragma once

#include "case_file.h"
#include "reference_check.h"
#include "scene_rays.h"

struct TruthCheckResult {
  size_t pixels = 0, edgePixels = 0, compared = 0, failing = 0;
  double maxSampling = 0.0, rmsSampling = 0.0; // CPU: the GPU's spp against truthSpp, over `compared`
  double maxError = 0.0, rmsError = 0.0;       // GPU against the truth (max: after the edge allowance)
  double maxBound = 0.0, rmsBound = 0.0;
  double fixed = 0.0;                          // decode + sampler coordinate snap + arithmetic
  bool pass = false;
  ImageF truth, mask;                          // the CPU truth; the GPU image dimmed, failing pixels white
};

/// spec: the [[check]] (truthSpp, edges, maxFactor, rmsFactor); gpuSpp: the spp the GPU rendered
/// with; gpu: its image.
TruthCheckResult checkTruth(const CheckSpec& spec, const SceneRays& rays, const std::vector<PixelFootprint>& footprints,
                            const ReferenceTexture& texture, const DeviceLimits& limits, int gpuSpp, const ImageF& gpu);
