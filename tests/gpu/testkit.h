// testkit.h — what the GPU tests and the image-diff runner share: exact per-pixel uv and uv
// derivatives from the scene geometry (ray casting on the CPU), the Vulkan spec's LOD bounds and
// the colour range they allow for trilinear (after VK-GL-CTS tcuTexLookupVerifier), the texel
// quantization of the upload, and small image helpers. Not part of the product.
#pragma once

#include "core/scene.h"
#include "core/textures.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

/// What the camera sees through one pixel centre, computed exactly in double precision.
struct PixelGeometry {
  bool hit = false;       // the pixel centre's ray hits a triangle of the scene
  glm::dvec2 uv{0.0};     // normalized uv at the hit (perspective-correct: from the 3D hit point)
  glm::dvec2 duvDx{0.0};  // the uv Jacobian at the pixel centre: d uv / d x (pixels)
  glm::dvec2 duvDy{0.0};  // d uv / d y (pixels, y down)
};

/// Casts one ray per pixel centre of a width x height image through the scene's camera and
/// returns, per pixel (row-major), the uv of the nearest hit and its exact screen-space Jacobian
/// (central differences of the ray/triangle-plane intersection, h = 1/64 pixel: exact up to
/// rounding for the projective map of a plane).
std::vector<PixelGeometry> scenePixelGeometry(const Scene& scene, int width, int height);

/// Pixels with a NaN or Inf in R, G, B or A.
size_t countNonFinite(const ImageF& image);

// quantizeTexel (a texel as the GPU stores it) lives in core/textures.h.

/// The mip chain as uploaded (every level quantized with quantizeTexel; Float32 unchanged).
std::vector<ImageF> quantizedLevels(const TextureData& texture);

/// LOD range the Vulkan spec allows for one pixel ("Scale Factor Operation"), after VK-GL-CTS
/// computeLodBoundsFromDerivates: with the derivatives in texels, the lower bound of rho is the
/// largest absolute component m = max(|du/dx|, |dv/dx|, |du/dy|, |dv/dy|) and the upper bound
/// sqrt(2) * max(|du/dx| + |dv/dx|, |du/dy| + |dv/dy|) (the spec's f(x, y) <= sqrt(2)(|x| + |y|));
/// also at least CTS's mu + mv. Both ends are widened by 2^-lodBits. Returns (lodMin, lodMax).
glm::dvec2 specLodBounds(glm::dvec2 duvDx, glm::dvec2 duvDy, glm::dvec2 texSize, int lodBits);

/// Per-channel [lo, hi] of every trilinear result the spec allows at uv for a LOD anywhere in
/// [lodMin, lodMax] (magnification, i.e. lod <= 0, is bilinear on level 0; lod past the last
/// level clamps), with the texel-space coordinate anywhere within +-2^-uvwBits texel of the exact
/// one in each level (VK-GL-CTS uvwBits: the sub-texel precision). Bilinear is piecewise
/// bilinear, so its extremes over the coordinate box are at the box corners or where the box
/// crosses texel-centre lines; the blend is linear in the fraction, so its extremes are at the
/// fraction's ends. levels: the mip chain as uploaded. uvError widens the coordinate box by that
/// many uv units per axis (an uncertain uv; 0: exact).
void trilinearColorRange(const std::vector<ImageF>& levels, glm::dvec2 uv, double lodMin, double lodMax,
                         WrapMode wrap, int uvwBits, glm::vec4& lo, glm::vec4& hi, glm::dvec2 uvError = glm::dvec2(0.0));

/// Per-channel range of bilinear on one level over the texel-space box of half-widths err (texels)
/// around uv: its extremes lie at the box corners or where the box crosses texel-centre lines.
void bilinearRange(const ImageF& level, glm::dvec2 uv, glm::dvec2 err, WrapMode wrap, glm::vec4& lo, glm::vec4& hi);

/// The driver part of deviceDescription() that reference images depend on, without the LLVM
/// vector width ("llvmpipe (LLVM 15.0.6, 128 bits) / Mesa 22.3.6" -> "llvmpipe (LLVM 15.0.6) /
/// Mesa 22.3.6"): references are per driver version; the vector width is absorbed by tolerances.
std::string driverIdentity(const std::string& description);

