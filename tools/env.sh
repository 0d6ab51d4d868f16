# Sourced by the tool scripts: selects lavapipe unless TEXFILTER_DEVICE names another device
# (then the loader sees every installed driver and the tools pass --device "$TEXFILTER_DEVICE").
# lavapipe is picked by pointing the Vulkan loader at its ICD only.
if [[ -z "${TEXFILTER_DEVICE:-}" && -z "${VK_DRIVER_FILES:-}" ]]; then
  for icd in /usr/share/vulkan/icd.d/lvp_icd.*.json; do
    if [[ -f "$icd" ]]; then export VK_DRIVER_FILES="$icd"; fi
  done
fi
# Same images on AVX and SSE machines (docs/testing.md: LP_NATIVE_VECTOR_WIDTH).
export LP_NATIVE_VECTOR_WIDTH="${LP_NATIVE_VECTOR_WIDTH:-128}"
