#pragma once
// The one error policy of modescope: a user mistake or a bad input file throws
// UserError with a message that names the file, line or option at fault and
// says what was expected and what was found. `main` prints it on one line and
// exits non-zero. Internal invariants use assert instead.
#include <stdexcept>
#include <string>

namespace modescope {

class UserError : public std::runtime_error {
 public:
  explicit UserError(const std::string& message) : std::runtime_error(message) {}
};

// Throws UserError(message) when `ok` is false.
inline void CheckUser(bool ok, const std::string& message) {
  if (!ok) throw UserError(message);
}

}  // namespace modescope
