// filters.h — the filter table: stable names (docs/filters.md), which shader family and
// specialization id renders each, the sampler it needs and its hardware twin.
#pragma once

#include <vulkan/vulkan.h>

#include <compare>
#include <string>
#include <vector>

enum class FilterFamily { Hardware, Classic, Aniso, Supersample, Stochastic };

struct SamplerConfig {
  VkFilter filter = VK_FILTER_LINEAR;                          // mag and min
  VkSamplerMipmapMode mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  bool levelZeroOnly = false;                                  // maxLod = 0: level 0 only
  float anisotropy = 0.0f;                                     // 0: anisotropy off
  auto operator<=>(const SamplerConfig&) const = default;
};

/// One filter. The table (filters.cpp) names only what differs from these defaults.
struct FilterInfo {
  const char* name = "";
  const char* description = "";
  FilterFamily family = FilterFamily::Classic;
  int shaderId = 0;              // kFilter* of shared.h (the family shader's specialization constant)
  const char* twin = "";         // the hardware mode it should match or beat; "" for none
  SamplerConfig sampler = {};    // the sampler bound as sceneTexture (default: trilinear)
  bool manual = false;           // filtering done in the shader (honours --derivs)
  bool debug = false;            // a heat map, not an image of the scene
  int costOf = -1;               // debug-cost: the kFilter* whose cost it shows (-1 otherwise)
};

/// Every filter, in the order `texfilter filters` lists them and `compare --filters all` renders them.
const std::vector<FilterInfo>& allFilters();

/// The filter with this name, or nullptr.
const FilterInfo* findFilter(const std::string& name);

/// The filter with this name; nullptr with an error listing the known names if there is none.
const FilterInfo* findFilter(const std::string& name, std::string& error);

/// Parses "a,b,c" or "all" into filters; on an unknown name returns false with a message listing
/// the known names. "all" excludes the debug views and the reference itself.
bool parseFilterList(std::vector<const FilterInfo*>& filters, const std::string& list, std::string& error);

/// Whether the filter reads the ripmap atlas (the aniso family) / the summed-area tables (sat),
/// which createRenderer builds only when asked (withRipmap, withSat).
bool readsRipmap(const FilterInfo& filter);
bool readsSat(const FilterInfo& filter);

/// Vulkan address mode of a scene wrap mode (kWrap* value).
VkSamplerAddressMode addressMode(int wrapMode);
