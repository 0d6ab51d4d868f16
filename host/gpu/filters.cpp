// filters.cpp — the filter table.
#include "gpu/filters.h"

#include "shared.h"

#include <sstream>

using namespace tf;

// Samplers other than the default (SamplerConfig{}: trilinear, every level, no anisotropy).
static constexpr SamplerConfig kNearestLevel0 = {.filter = VK_FILTER_NEAREST, .mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST,
                                                 .levelZeroOnly = true};
static constexpr SamplerConfig kBilinearLevel0 = {.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST, .levelZeroOnly = true};
static constexpr SamplerConfig kMipNearest = {.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST};
static constexpr SamplerConfig aniso(float ratio) { return {.anisotropy = ratio}; }

// The table: what each filter is. Fields not named keep FilterInfo's defaults (no twin, default
// sampler, not manual, not debug, costOf -1).
// Stochastic filters' twins are the deterministic filters they average to (their expected value),
// not hardware modes.
static const std::vector<FilterInfo> kFilters = {
    {.name = "hw-nearest", .description = "hardware sampler, nearest texel of level 0",
     .family = FilterFamily::Hardware, .shaderId = kFilterHardware, .sampler = kNearestLevel0},
    {.name = "hw-bilinear", .description = "hardware sampler, bilinear on level 0",
     .family = FilterFamily::Hardware, .shaderId = kFilterHardware, .sampler = kBilinearLevel0},
    {.name = "hw-mip-nearest", .description = "hardware sampler, bilinear in the nearest mip level (mipmapMode NEAREST)",
     .family = FilterFamily::Hardware, .shaderId = kFilterHardware, .sampler = kMipNearest},
    {.name = "hw-trilinear", .description = "hardware sampler, trilinear (mipmapMode LINEAR)",
     .family = FilterFamily::Hardware, .shaderId = kFilterHardware},
    {.name = "hw-aniso2", .description = "hardware trilinear with maxAnisotropy 2",
     .family = FilterFamily::Hardware, .shaderId = kFilterHardware, .sampler = aniso(2)},
    {.name = "hw-aniso4", .description = "hardware trilinear with maxAnisotropy 4",
     .family = FilterFamily::Hardware, .shaderId = kFilterHardware, .sampler = aniso(4)},
    {.name = "hw-aniso8", .description = "hardware trilinear with maxAnisotropy 8",
     .family = FilterFamily::Hardware, .shaderId = kFilterHardware, .sampler = aniso(8)},
    {.name = "hw-aniso16", .description = "hardware trilinear with maxAnisotropy 16",
     .family = FilterFamily::Hardware, .shaderId = kFilterHardware, .sampler = aniso(16)},
    {.name = "hw-trilinear-lod", .description = "hw-trilinear with its own LOD passed back through textureLod: what an explicit, per-pixel LOD costs on this device",
     .family = FilterFamily::Hardware, .shaderId = kFilterHardwareLod, .twin = "hw-trilinear"},
    {.name = "nearest", .description = "manual nearest texel of level 0 (texelFetch)",
     .family = FilterFamily::Classic, .shaderId = kFilterNearest, .twin = "hw-nearest", .manual = true},
    {.name = "bilinear", .description = "manual bilinear on level 0 (4 texelFetch, lerp twice in x, once in y)",
     .family = FilterFamily::Classic, .shaderId = kFilterBilinear, .twin = "hw-bilinear", .manual = true},
    {.name = "mip-nearest", .description = "manual LOD D = log2 L, bilinear in the nearest level (texelFetch)",
     .family = FilterFamily::Classic, .shaderId = kFilterMipNearest, .twin = "hw-mip-nearest", .manual = true},
    {.name = "trilinear", .description = "manual LOD D = log2 L, bilinear on floor(D) and floor(D)+1 blended (texelFetch)",
     .family = FilterFamily::Classic, .shaderId = kFilterTrilinear, .twin = "hw-trilinear", .manual = true},
    {.name = "trilinear-lod", .description = "manual LOD, hardware filtering through textureLod (the fast path)",
     .family = FilterFamily::Classic, .shaderId = kFilterTrilinearLod, .twin = "hw-trilinear", .manual = true},
    {.name = "trilinear-grad", .description = "manual LOD, hardware filtering through textureGrad of an isotropic 2^D footprint",
     .family = FilterFamily::Classic, .shaderId = kFilterTrilinearGrad, .twin = "hw-trilinear", .manual = true},
    {.name = "ripmap", .description = "manual ripmap: separate x/y levels, quadrilinear, axis-aligned anisotropy",
     .family = FilterFamily::Aniso, .shaderId = kFilterRipmap, .twin = "hw-trilinear", .manual = true},
    {.name = "ewa", .description = "manual EWA (Heckbert 1989): Gaussian weights, eccentricity clamp, two-level blend",
     .family = FilterFamily::Aniso, .shaderId = kFilterEwa, .twin = "hw-aniso16", .manual = true},
    {.name = "ewa-approx", .description = "a few trilinear probes along the ellipse's major axis (Feline-style)",
     .family = FilterFamily::Aniso, .shaderId = kFilterEwaApprox, .twin = "hw-aniso16", .manual = true},
    {.name = "bicubic-exact", .description = "manual cubic B-spline on level 0 (16 texelFetch): the reference of bicubic-bspline",
     .family = FilterFamily::Classic, .shaderId = kFilterBicubicExact, .twin = "hw-bilinear", .manual = true},
    {.name = "bicubic-bspline", .description = "cubic B-spline on level 0 from 4 hardware bilinear taps (Sigg and Hadwiger)",
     .family = FilterFamily::Classic, .shaderId = kFilterBicubicBspline, .twin = "hw-bilinear", .sampler = kBilinearLevel0, .manual = true},
    {.name = "bicubic-catmull-rom", .description = "Catmull-Rom (interpolating bicubic) on level 0 from 9 hardware bilinear taps",
     .family = FilterFamily::Classic, .shaderId = kFilterBicubicCatmullRom, .twin = "hw-bilinear", .sampler = kBilinearLevel0, .manual = true},
    {.name = "bicubic-catmull-rom-exact", .description = "Catmull-Rom on level 0 from 16 texelFetch",
     .family = FilterFamily::Classic, .shaderId = kFilterBicubicCatmullRomExact, .twin = "hw-bilinear", .manual = true},
    {.name = "smart-bicubic", .description = "bicubic-bspline when magnifying, blended into trilinear over D in [0, 1], trilinear beyond",
     .family = FilterFamily::Classic, .shaderId = kFilterSmartBicubic, .twin = "hw-trilinear", .manual = true},
    {.name = "sat", .description = "summed-area table (Crow 1984): the box average over the footprint's axis-aligned bounding rectangle, corners bilinear",
     .family = FilterFamily::Classic, .shaderId = kFilterSat, .twin = "hw-trilinear", .manual = true},
    {.name = "stf-bilinear", .description = "stochastic bilinear: one texel of level 0 per pixel, drawn with its bilinear weight (--noise, --frame)",
     .family = FilterFamily::Stochastic, .shaderId = kFilterStfBilinear, .twin = "bilinear", .manual = true},
    {.name = "stf-trilinear", .description = "stochastic trilinear: a level with its blend weight, then stf-bilinear in it; one texel per pixel",
     .family = FilterFamily::Stochastic, .shaderId = kFilterStfTrilinear, .twin = "trilinear", .manual = true},
    {.name = "stf-ewa", .description = "stochastic EWA: a level with its blend weight, a point of the EWA Gaussian, the nearest texel there; one texel per pixel",
     .family = FilterFamily::Stochastic, .shaderId = kFilterStfEwa, .twin = "ewa", .manual = true},
    {.name = "stf-bicubic", .description = "stochastic B-spline bicubic on level 0 (magnification): one of 4 x 4 texels with its B-spline weight",
     .family = FilterFamily::Stochastic, .shaderId = kFilterStfBicubic, .twin = "bicubic-exact", .manual = true},
    {.name = "supersample", .description = "ground truth: N x N passes, each a sub-pixel shifted projection sampling level 0 bilinearly (exact at edges)",
     .family = FilterFamily::Supersample, .shaderId = kFilterSupersample, .sampler = kBilinearLevel0},
    {.name = "supersample-single", .description = "the one-pass truth: N x N samples per pixel on its triangle's plane (wrong at edges)",
     .family = FilterFamily::Supersample, .shaderId = kFilterSupersampleSingle, .sampler = kBilinearLevel0},
    {.name = "debug-lod", .description = "heat map of the LOD D = log2 L",
     .family = FilterFamily::Classic, .shaderId = kFilterDebugLod, .manual = true, .debug = true},
    {.name = "debug-aniso", .description = "heat map of the anisotropy ratio rho_max / rho_min",
     .family = FilterFamily::Classic, .shaderId = kFilterDebugAniso, .manual = true, .debug = true},
    {.name = "debug-cost", .description = "heat map of texels read per pixel (of the filter --cost-of names, default ewa)",
     .family = FilterFamily::Aniso, .shaderId = kFilterDebugCost, .manual = true, .debug = true, .costOf = kFilterEwa},
};

const std::vector<FilterInfo>& allFilters() { return kFilters; }

const FilterInfo* findFilter(const std::string& name) {
  for (const FilterInfo& filter : kFilters)
    if (name == filter.name) return &filter;
  return nullptr;
}

static std::string knownNames() {
  std::string names;
  for (const FilterInfo& filter : kFilters) names += (names.empty() ? "" : ", ") + std::string(filter.name);
  return names;
}

const FilterInfo* findFilter(const std::string& name, std::string& error) {
  const FilterInfo* filter = findFilter(name);
  if (!filter) error = "unknown filter '" + name + "' (known: " + knownNames() + ", or all)";
  return filter;
}

bool parseFilterList(std::vector<const FilterInfo*>& filters, const std::string& list, std::string& error) {
  filters.clear();
  std::stringstream stream(list);
  std::string name;
  while (std::getline(stream, name, ',')) {
    if (name == "all") {
      for (const FilterInfo& filter : kFilters)
        if (!filter.debug && filter.family != FilterFamily::Supersample) filters.push_back(&filter);
      continue;
    }
    const FilterInfo* filter = findFilter(name, error);
    if (!filter) return false;
    filters.push_back(filter);
  }
  if (filters.empty()) {
    error = "no filters given (known: " + knownNames() + ", or all)";
    return false;
  }
  return true;
}

bool readsRipmap(const FilterInfo& filter) { return filter.family == FilterFamily::Aniso; }

bool readsSat(const FilterInfo& filter) { return filter.shaderId == kFilterSat; }

VkSamplerAddressMode addressMode(int wrapMode) {
  switch (wrapMode) {
  case kWrapClamp: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  case kWrapMirror: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
  default: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
  }
}
