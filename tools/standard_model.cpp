#include "tools/standard_model.h"

#include "retarget/scene/float_text.h"
#include "retarget/scene/input_error.h"

namespace crowd::tools {

retarget::StandardModel builtin_standard_model(const std::string& skeleton_name, const std::string& chain_name,
                                               const std::string& where, retarget::Skeleton* skeleton) {
  retarget::StandardModel model;
  model.skeleton = skeleton_name;
  model.chain = chain_name;
  const auto found = retarget::builtin_skeleton(model.skeleton);
  if (!found)
    throw retarget::InputError(where + ": no builtin skeleton '" + model.skeleton +
                               "' to take bone lengths from (give them in a \"# bone_lengths:\" line)");
  const auto* chain = found->find_chain(model.chain);
  if (!chain) throw retarget::InputError(where + ": skeleton " + model.skeleton + " has no chain '" + model.chain + "'");
  model.bone_lengths = found->chain_bone_lengths(*chain);
  if (skeleton) *skeleton = *found;
  return model;
}

std::string bone_lengths_text(const std::vector<float>& lengths) {
  std::string text;
  for (const float l : lengths) {
    if (!text.empty()) text += ", ";
    text += retarget::float_text(l);
  }
  return text;
}

retarget::StandardModel standard_model_option(const std::string& spec, retarget::Skeleton* skeleton) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos)
    throw retarget::InputError("--model " + spec + ": expected SKELETON:CHAIN, e.g. arm2:arm");
  return builtin_standard_model(spec.substr(0, colon), spec.substr(colon + 1), "--model " + spec, skeleton);
}

}  // namespace crowd::tools
