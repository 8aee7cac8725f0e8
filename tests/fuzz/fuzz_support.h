// What every fuzz target shares. A parser may refuse an input only with InputError, the error the
// tools report as bad input (exit status 2); anything else that escapes is a bug and reaches
// libFuzzer (or the replay) as an uncaught exception. A broken promise that is not an exception,
// such as a writer refusing what its reader accepted, aborts with a message, which both count as
// a crash.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <string_view>

#include "retarget/scene/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace crowd::fuzz {

// Inputs the parsers accepted and refused since the process started, for the replay's summary.
inline std::size_t accepted = 0;
inline std::size_t refused = 0;

inline std::string_view text_of(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

[[noreturn]] inline void broken(const std::string& what) {
  std::fprintf(stderr, "fuzz: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

// What `parse` returns, or nullopt when it refuses the input with InputError.
template <class Parse>
auto parsed(Parse&& parse) -> std::optional<decltype(parse())> {
  try {
    auto result = parse();
    ++accepted;
    return result;
  } catch (const retarget::InputError&) {
    ++refused;
    return std::nullopt;
  }
}

// What `step` returns for a value the parser accepted; InputError there is a broken promise
// (`what` says which).
template <class Step>
auto must(Step&& step, const char* what) -> decltype(step()) {
  try {
    return step();
  } catch (const retarget::InputError& e) {
    broken(std::string(what) + ": " + e.what());
  }
}

}  // namespace crowd::fuzz
