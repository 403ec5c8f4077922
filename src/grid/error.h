#pragma once

#include <stdexcept>
#include <string>

namespace exsim {

/// A problem with user input (a map, a config, an argument). The message names the file,
/// line or field and what was expected; the CLI prints it and exits with code 2.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace exsim
