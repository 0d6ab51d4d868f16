// scene_rays.h — exact ray casting of a scene on the CPU (double precision), for the checks that
// hold on any driver: which triangle a screen position sees, the uv there, the uv of a triangle's
// plane at any screen position (what a helper invocation of that triangle interpolates), the
// finite differences a fragment shader's derivatives are, and the CPU ground truth of the
// supersampled reference. Not part of the product.
#pragma once

#include "core/scene.h"
#include "core/textures.h"

#include <glm/glm.hpp>

#include <vector>

struct SceneTriangle {
  glm::dvec3 p[3];
  glm::dvec2 uv[3];
  int mapping = 0; // triangles with one mapping id are coplanar with one affine uv map
  double uvMagnitude = 0.0; // largest |uv| component of the three vertices
};

/// A scene's triangles and camera for a width x height image, with per-pixel candidate lists
/// (the triangles whose projection, clipped at the near plane, overlaps the pixel's square).
struct SceneRays {
  std::vector<SceneTriangle> triangles;
  glm::dmat4 viewProj{1.0}, invViewProj{1.0};
  int width = 0, height = 0;
  std::vector<std::vector<int>> candidates; // per pixel, row-major
  std::vector<std::vector<glm::dvec2>> screen; // per triangle: clipped at the near plane, in pixels
};

SceneRays buildSceneRays(const Scene& scene, int width, int height);

/// What the ray through screen position (x, y) (pixels, centres at i + 0.5) sees first between
/// the near and the far plane: the triangle (-1 when none), its uv.
struct RayHit {
  int triangle = -1;
  glm::dvec2 uv{0.0};
};

RayHit castRay(const SceneRays& rays, double x, double y);

/// The uv of triangle `triangle`'s (unbounded) plane seen through screen position (x, y), as the
/// perspective-correct interpolation of that triangle gives it anywhere on screen (helper
/// invocations included). False when the ray is parallel to the plane or meets it behind the eye
/// or beyond the far plane (the interpolation is ill-conditioned there).
bool triangleUv(const SceneRays& rays, int triangle, double x, double y, glm::dvec2& uv);

/// What a fragment shader of one triangle sees at one pixel, from the exact geometry.
struct TriangleFootprint {
  int triangle = -1;
  bool quadOutside = false; // a pixel of the 2x2 quad sees the triangle's plane behind the eye or
                            // beyond the far plane (its interpolation is ill-conditioned there)
  glm::dvec2 uv{0.0};       // the triangle's plane's uv at the pixel centre
  glm::dvec2 quad[2][2];    // ... at the quad's pixel centres, [row][column]
  glm::dvec2 uvxx{0.0}, uvxy{0.0}, uvyy{0.0}; // second derivatives of uv (per pixel^2) at the centre
  // How vertex snapping moves the interpolated uv (see snapGain): at the centre, the largest over
  // the quad's pixels, and along the quad's rows ([row]) and columns ([column]) for the derivatives.
  double gainCentre = 1.0, gainQuad = 1.0;
  double gainStepX[2] = {2.0, 2.0}, gainStepY[2] = {2.0, 2.0};
  double uvMagnitude = 0.0; // of the triangle (SceneTriangle::uvMagnitude)
};

/// The footprint of one pixel: the triangle its centre sees and, when the centre lies within the
/// margin of an edge to another mapping or to the background (rasterization may give the pixel
/// to either side), the other sides too.
struct PixelFootprint {
  bool hit = false;        // the pixel centre sees a triangle
  bool nearEdge = false;   // within the margin of an edge to another mapping or the background
  bool background = false; // nearEdge, and the background is one side: the pixel may stay undrawn
  std::vector<TriangleFootprint> candidates; // the centre's triangle first, then one per other mapping
};

/// Per pixel (row-major) of the rays' image; edgeMargin in pixels (rays at that distance around
/// the centre find the other sides).
std::vector<PixelFootprint> scenePixelFootprints(const SceneRays& rays, double edgeMargin);

/// The uv derivatives a fragment shader computes at pixel (x, y) from its quad: fine (dFdxFine /
/// dFdyFine: the difference along the pixel's own row / column of the quad, as the Vulkan spec's
/// "Derivative Operations" defines them) or quad-coarse (the quad's top-left pixel's fine
/// derivatives, the harness's --derivs coarse).
void quadDerivatives(const TriangleFootprint& f, int x, int y, bool coarse, glm::dvec2& duvDx, glm::dvec2& duvDy);

/// Bilinear of level at texel-space (s, t) (texel centres at i + 0.5) in double precision.
glm::dvec4 bilinearTexelExact(const ImageF& level, double s, double t, WrapMode wrap);

/// The CPU ground truth of the supersampled reference: per pixel, n x n stratified rays (jittered
/// within their strata by a hash of pixel, stratum and seed), each through its exact nearest hit
/// (castRay), bilinear on level 0 there (bilinearTexelExact), the background (0, 0, 0) where a ray
/// sees nothing: exact coverage at every edge. Box pixel filter (the pixel's square).
/// With `extendCentre`, instead what a renderer that shades the whole pixel from the triangle
/// its centre sees computes: every ray evaluates that triangle's plane (rays that meet the plane
/// behind the eye are dropped), and a pixel whose centre sees nothing is the background.
ImageF cpuTruth(const SceneRays& rays, const ImageF& level0, WrapMode wrap, int n, uint32_t seed,
                bool extendCentre = false);
