#include "sim/osmesa_context.h"

#include <stdexcept>

#include <GL/osmesa.h>

namespace tgrsim::sim {
namespace {
constexpr int kDepthBits = 24;
constexpr int kStencilBits = 8;
constexpr int kDummySize = 8;  // MuJoCo renders into its own framebuffer object
}  // namespace

struct OsMesaContext::Impl {
  OSMesaContext context{nullptr};
  std::vector<unsigned char> buffer;
};

OsMesaContext::OsMesaContext() : impl_(std::make_unique<Impl>()) {
  impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, kDepthBits, kStencilBits, 0, nullptr);
  if (impl_->context == nullptr) throw std::runtime_error("OSMesa: cannot create a context");
  impl_->buffer.resize(kDummySize * kDummySize * 4);
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, kDummySize, kDummySize)) {
    OSMesaDestroyContext(impl_->context);
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
}

OsMesaContext::~OsMesaContext() { OSMesaDestroyContext(impl_->context); }

}  // namespace tgrsim::sim
