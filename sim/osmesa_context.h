#pragma once

#include <memory>
#include <vector>

namespace tgrsim::sim {

// An off-screen OpenGL context (Mesa's OSMesa, software rasteriser: no display, no GPU), made
// current on the calling thread for its lifetime. MuJoCo then renders into its own off-screen
// framebuffer; the context's own buffer is a tiny dummy.
class OsMesaContext {
 public:
  // Creates the context (RGBA, 24-bit depth, 8-bit stencil) and makes it current; throws
  // std::runtime_error when OSMesa cannot.
  OsMesaContext();
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tgrsim::sim
