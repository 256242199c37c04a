#pragma once

#include <memory>
#include <utility>

namespace tgrsim {

// A polymorphic value: owns one object of a class derived from Base and copies it with Base's
// Clone(), so that configs holding "one of several kinds" stay plain copyable values.
template <class Base>
class Cloned {
 public:
  explicit Cloned(std::unique_ptr<Base> object) : object_(std::move(object)) {}
  Cloned(const Cloned& other) : object_(other.object_->Clone()) {}
  Cloned& operator=(const Cloned& other) {
    if (this != &other) object_ = other.object_->Clone();
    return *this;
  }
  Cloned(Cloned&&) noexcept = default;
  Cloned& operator=(Cloned&&) noexcept = default;

  Base& operator*() { return *object_; }
  const Base& operator*() const { return *object_; }
  Base* operator->() { return object_.get(); }
  const Base* operator->() const { return object_.get(); }

 private:
  std::unique_ptr<Base> object_;
};

}  // namespace tgrsim
