#version 460
// sat_build.comp — builds one texture's summed-area table (texfilter/sat.glsl) on the device:
// prefix sums over rows (pass 0: one invocation per row of the table), then over columns (pass 1:
// one invocation per column), each a serial scan: simple and exact (integer adds), O(w h) work in
// all. Not a snippet: the host (gpu/summed_area.cpp) runs it once per texture.
// Input: the texture's texels quantised by the host (core/reference_sat.h satQuantized: round(
// clamp(linear, 0, 1) * scale) per channel, the scale of tf_sat_scale), w x h uvec4 in row order.
// Output: the (w + 1) x (h + 1) RGBA32UI table, S(x, y) = sum over x' < x, y' < y; row 0 and
// column 0 zero. The scale keeps every S below 2^32: no add overflows.
// cite: F. Crow, "Summed-Area Tables for Texture Mapping" (SIGGRAPH 1984); the rows-then-columns
// order as in J. Hensley et al., "Fast Summed-Area Table Generation and its Applications"
// (Eurographics 2005), with a serial scan per line instead of their recursive doubling.
layout(local_size_x = 64) in;

layout(set = 0, binding = 0, std430) readonly buffer Texels { uvec4 texels[]; };
layout(set = 0, binding = 1, rgba32ui) uniform uimage2D table;

layout(push_constant) uniform Push {
  ivec2 size; // the texture's w x h
  int pass;   // 0: rows, 1: columns
} push;

void main() {
  int i = int(gl_GlobalInvocationID.x);
  int w = push.size.x, h = push.size.y;
  uvec4 sum = uvec4(0u);
  if (push.pass == 0) { // row i of the table: S(x, i) = sum over x' < x of the texels of row i - 1
    if (i > h) return;
    imageStore(table, ivec2(0, i), sum);
    for (int x = 0; x < w; ++x) {
      if (i > 0) sum += texels[(i - 1) * w + x];
      imageStore(table, ivec2(x + 1, i), sum);
    }
  } else { // column i: the row sums accumulated downwards
    if (i > w) return;
    for (int y = 1; y <= h; ++y) {
      sum += imageLoad(table, ivec2(i, y)).rgba;
      imageStore(table, ivec2(i, y), sum);
    }
  }
}
