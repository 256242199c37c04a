#include "sim/offscreen_read.h"

#define GL_GLEXT_PROTOTYPES
#include <cstdio>
#include <string>

#include <GL/gl.h>
#include <GL/glext.h>

#include "sim/mujoco_guard.h"

namespace tgrsim::sim {
namespace {

// Binds the context's off-screen buffer for reading (as mjr_readPixels does), reads, and checks.
void Read(const mjrRect& rect, const mjrContext& context, GLenum format, GLenum type, void* out, const char* what) {
  while (glGetError() != GL_NO_ERROR) {
  }  // an earlier error is not this read's
  glBindFramebuffer(GL_READ_FRAMEBUFFER, context.offFBO);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  // 4-byte pixels: rows are tightly packed under GL's default pack alignment (4), left as it is
  glReadPixels(rect.left, rect.bottom, rect.width, rect.height, format, type, out);
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    char code[16];
    std::snprintf(code, sizeof(code), "0x%04x", error);
    throw MujocoError(std::string("OpenGL error ") + code + " reading the off-screen " + what + " (" +
                      std::to_string(rect.width) + " x " + std::to_string(rect.height) + " at " + std::to_string(rect.left) +
                      ", " + std::to_string(rect.bottom) + ")");
  }
}

}  // namespace

void ReadOffscreenRgba(const mjrRect& rect, const mjrContext& context, unsigned char* rgba) {
  Read(rect, context, GL_RGBA, GL_UNSIGNED_BYTE, rgba, "colour");
}

void ReadOffscreenDepthStencil(const mjrRect& rect, const mjrContext& context, uint32_t* depth_stencil) {
  Read(rect, context, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, depth_stencil, "depth");
}

}  // namespace tgrsim::sim
