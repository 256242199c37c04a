#pragma once

// The keys of a config, visited once by whoever reads or writes them (the YAML reader and writer in
// scenarios/, the flag overrides in apps/), so that a config declares its keys in one place and a
// module that defines a config needs no YAML library.

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/input_error.h"
#include "common/name_table.h"

namespace tgrsim {

// Visits the keys of a config: each call names one key and the member that holds its value.
// A reader assigns the member when the key is given; a writer prints it.
class FieldVisitor {
 public:
  virtual ~FieldVisitor() = default;
  virtual void Value(const char* key, double& value) = 0;
  virtual void Value(const char* key, int& value) = 0;
  virtual void Value(const char* key, uint64_t& value) = 0;
  virtual void Value(const char* key, bool& value) = 0;
  virtual void Value(const char* key, std::string& value) = 0;
  // A key whose value is one of `names`.
  virtual void Choice(const char* key, std::string& name, const std::vector<std::string>& names) = 0;
  // A nested map of keys.
  virtual void Section(const char* key, const std::function<void()>& body) = 0;
};

// Visits an enum member through its name table.
template <class E>
void VisitChoice(FieldVisitor& v, const char* key, E& value, const NameTable<E>& table) {
  std::string name = table.Name(value);
  v.Choice(key, name, table.Names());
  value = *table.Find(name);
}

// Sets one key of a config to a value (a command-line flag that overrides a config key). Visit the
// config with it, then ask Found(): false means the config has no such key.
template <class T>
class FieldSetter final : public FieldVisitor {
 public:
  FieldSetter(std::string key, T value) : key_(std::move(key)), value_(std::move(value)) {}
  bool Found() const { return found_; }

  void Value(const char* key, double& value) override { Set(key, value); }
  void Value(const char* key, int& value) override { Set(key, value); }
  void Value(const char* key, uint64_t& value) override { Set(key, value); }
  void Value(const char* key, bool& value) override { Set(key, value); }
  void Value(const char* key, std::string& value) override { Set(key, value); }
  void Choice(const char* key, std::string& name, const std::vector<std::string>& names) override {
    if constexpr (std::is_same_v<T, std::string>) {
      if (key_ != key) return;
      bool known = false;
      for (const std::string& n : names) known = known || n == value_;
      if (!known) throw InputError(key_ + " must be " + JoinChoices(names) + ", got '" + value_ + "'");
      name = value_;
      found_ = true;
    }
  }
  void Section(const char*, const std::function<void()>& body) override { body(); }

 private:
  template <class U>
  void Set(const char* key, U& member) {
    if (key_ != key) return;
    if constexpr (std::is_same_v<T, U>) {
      member = value_;
    } else if constexpr (std::is_arithmetic_v<T> && std::is_arithmetic_v<U>) {
      member = static_cast<U>(value_);
    } else {
      throw std::logic_error("FieldSetter: key " + key_ + " holds another type");
    }
    found_ = true;
  }

  std::string key_;
  T value_;
  bool found_{false};
};

}  // namespace tgrsim
