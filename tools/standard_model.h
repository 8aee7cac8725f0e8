// The standard model a curve was captured on (the paper's "size of capture object and this
// movement joints chains"), taken from a builtin skeleton: what `--model SKELETON:CHAIN` means
// for every command that reads or writes a curve.
#pragma once
#include <string>
#include <vector>

#include "retarget/method/curve.h"
#include "retarget/scene/skeleton.h"

namespace crowd::tools {

// The chain's bone lengths from the builtin skeleton; `where` names what asked for it in messages.
// Throws InputError for an unknown skeleton or chain. `skeleton`, when given, receives the skeleton.
retarget::StandardModel builtin_standard_model(const std::string& skeleton_name, const std::string& chain_name,
                                               const std::string& where, retarget::Skeleton* skeleton = nullptr);

// "0.3, 0.25": the lengths (m) as the commands print them.
std::string bone_lengths_text(const std::vector<float>& lengths);

// `--model SKELETON:CHAIN`.
retarget::StandardModel standard_model_option(const std::string& spec, retarget::Skeleton* skeleton = nullptr);

}  // namespace crowd::tools
