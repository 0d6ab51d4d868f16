// filters.cpp — the filter table.
#include "gpu/filters.h"

#include "shared.h"

#include <sstream>

using namespace tf;

static constexpr SamplerConfig kNearestLevel0 = {VK_FILTER_NEAREST, VK_SAMPLER_MIPMAP_MODE_NEAREST, true, 0.0f};
static constexpr SamplerConfig kBilinearLevel0 = {VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST, true, 0.0f};
static constexpr SamplerConfig kMipNearest = {VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_NEAREST, false, 0.0f};
static constexpr SamplerConfig kTrilinear = {VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR, false, 0.0f};

static constexpr SamplerConfig aniso(float ratio) {
  return {VK_FILTER_LINEAR, VK_SAMPLER_MIPMAP_MODE_LINEAR, false, ratio};
}

static const std::vector<FilterInfo> kFilters = {
    // name, description, family, shader id, twin, sampler, manual, debug, costOf
    {"hw-nearest", "hardware sampler, nearest texel of level 0", FilterFamily::Hardware, kFilterHardware, "", kNearestLevel0, false, false, -1},
    {"hw-bilinear", "hardware sampler, bilinear on level 0", FilterFamily::Hardware, kFilterHardware, "", kBilinearLevel0, false, false, -1},
    {"hw-mip-nearest", "hardware sampler, bilinear in the nearest mip level (mipmapMode NEAREST)", FilterFamily::Hardware, kFilterHardware, "", kMipNearest, false, false, -1},
    {"hw-trilinear", "hardware sampler, trilinear (mipmapMode LINEAR)", FilterFamily::Hardware, kFilterHardware, "", kTrilinear, false, false, -1},
    {"hw-aniso2", "hardware trilinear with maxAnisotropy 2", FilterFamily::Hardware, kFilterHardware, "", aniso(2), false, false, -1},
    {"hw-aniso4", "hardware trilinear with maxAnisotropy 4", FilterFamily::Hardware, kFilterHardware, "", aniso(4), false, false, -1},
    {"hw-aniso8", "hardware trilinear with maxAnisotropy 8", FilterFamily::Hardware, kFilterHardware, "", aniso(8), false, false, -1},
    {"hw-aniso16", "hardware trilinear with maxAnisotropy 16", FilterFamily::Hardware, kFilterHardware, "", aniso(16), false, false, -1},
    {"hw-trilinear-lod", "hw-trilinear with its own LOD passed back through textureLod: what an explicit, per-pixel LOD costs on this device", FilterFamily::Hardware, kFilterHardwareLod, "hw-trilinear", kTrilinear, false, false, -1},
    {"nearest", "manual nearest texel of level 0 (texelFetch)", FilterFamily::Classic, kFilterNearest, "hw-nearest", kTrilinear, true, false, -1},
    {"bilinear", "manual bilinear on level 0 (4 texelFetch, lerp twice in x, once in y)", FilterFamily::Classic, kFilterBilinear, "hw-bilinear", kTrilinear, true, false, -1},
    {"mip-nearest", "manual LOD D = log2 L, bilinear in the nearest level (texelFetch)", FilterFamily::Classic, kFilterMipNearest, "hw-mip-nearest", kTrilinear, true, false, -1},
    {"trilinear", "manual LOD D = log2 L, bilinear on floor(D) and floor(D)+1 blended (texelFetch)", FilterFamily::Classic, kFilterTrilinear, "hw-trilinear", kTrilinear, true, false, -1},
    {"trilinear-lod", "manual LOD, hardware filtering through textureLod (the fast path)", FilterFamily::Classic, kFilterTrilinearLod, "hw-trilinear", kTrilinear, true, false, -1},
    {"trilinear-grad", "manual LOD, hardware filtering through textureGrad of an isotropic 2^D footprint", FilterFamily::Classic, kFilterTrilinearGrad, "hw-trilinear", kTrilinear, true, false, -1},
    {"ripmap", "manual ripmap: separate x/y levels, quadrilinear, axis-aligned anisotropy", FilterFamily::Aniso, kFilterRipmap, "hw-trilinear", kTrilinear, true, false, -1},
    {"ewa", "manual EWA (Heckbert 1989): Gaussian weights, eccentricity clamp, two-level blend", FilterFamily::Aniso, kFilterEwa, "hw-aniso16", kTrilinear, true, false, -1},
    {"ewa-approx", "a few trilinear probes along the ellipse's major axis (Feline-style)", FilterFamily::Aniso, kFilterEwaApprox, "hw-aniso16", kTrilinear, true, false, -1},
    {"supersample", "ground truth: N x N stratified bilinear samples of level 0 per pixel", FilterFamily::Supersample, kFilterSupersample, "", kBilinearLevel0, false, false, -1},
    {"debug-lod", "heat map of the LOD D = log2 L", FilterFamily::Classic, kFilterDebugLod, "", kTrilinear, true, true, -1},
    {"debug-aniso", "heat map of the anisotropy ratio rho_max / rho_min", FilterFamily::Classic, kFilterDebugAniso, "", kTrilinear, true, true, -1},
    {"debug-cost", "heat map of texels read per pixel (of the filter --cost-of names, default ewa)", FilterFamily::Aniso, kFilterDebugCost, "", kTrilinear, true, true, kFilterEwa},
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

VkSamplerAddressMode addressMode(int wrapMode) {
  switch (wrapMode) {
  case kWrapClamp: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  case kWrapMirror: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
  default: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
  }
}
