#pragma once

#include <cstdint>

#include <mujoco/mujoco.h>

namespace tgrsim::sim {

// Reads of a MuJoCo context's off-screen buffer (no multisampling) in the layouts Mesa copies
// without converting each pixel: colour as RGBA bytes, depth as GL_UNSIGNED_INT_24_8 (depth in the
// high 24 bits, stencil in the low 8). mjr_readPixels asks for RGB bytes and float depth, which
// Mesa's software path converts pixel by pixel (a 1024 x 768 read: 1.05 against 0.15 ms for colour,
// 1.09 against 0.49 ms for depth; docs/benchmarks.md). `rect` is in the buffer's bottom-up pixels;
// rows are written bottom-up and tightly packed. The GL context that made `context` must be
// current. Throws MujocoError if OpenGL reports an error.
void ReadOffscreenRgba(const mjrRect& rect, const mjrContext& context, unsigned char* rgba);
void ReadOffscreenDepthStencil(const mjrRect& rect, const mjrContext& context, uint32_t* depth_stencil);

// The depth in [0, 1] a float read (GL_DEPTH_COMPONENT, GL_FLOAT) gives for a packed value: Mesa's
// conversion of a 24-bit depth, z / (2^24 - 1) in double rounded to float.
inline float DepthOfPacked(uint32_t depth_stencil) {
  return static_cast<float>(static_cast<double>(depth_stencil >> 8) * (1.0 / 16777215.0));
}

}  // namespace tgrsim::sim
