#pragma once
// Input errors: every message names the key path (or argument), the value received and what is
// allowed. Python sees these as ValueError (see python/bindings/module.cpp).
#include <sstream>
#include <stdexcept>
#include <string>

namespace rotorcraft {

class InputError : public std::invalid_argument {
 public:
  InputError(const std::string& key, const std::string& value, const std::string& allowed)
      : std::invalid_argument(key + ": got " + value + "; " + allowed), key_(key) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

template <class T>
std::string to_text(const T& value) {
  std::ostringstream s;
  s.precision(10);
  s << value;
  return s.str();
}

// Throws InputError unless `ok`.
template <class T>
void require(bool ok, const std::string& key, const T& value, const std::string& allowed) {
  if (!ok) throw InputError(key, to_text(value), allowed);
}

}  // namespace rotorcraft
