// The error type for input that is the user's to fix: a scene, skeleton or curve file, or a
// command-line value. Tools catch it at main, print what() on one line and exit with status 2.
// The message always says where (file and line, or field) and what was expected.
#pragma once
#include <stdexcept>
#include <string>

namespace crowd::retarget {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace crowd::retarget
