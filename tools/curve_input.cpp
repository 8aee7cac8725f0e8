#include "tools/curve_input.h"

#include <algorithm>
#include <vector>

#include <glm/geometric.hpp>

#include "retarget/curve_csv.h"
#include "retarget/input_error.h"
#include "retarget/skeleton.h"

namespace crowd::tools {

void add_curve_input_options(CLI::App& command, CurveInputOptions& options) {
  command.add_option("curve", options.path, "Curve samples: CSV with a header x,y[,z][,t]")->required();
  command.add_option("--closed", options.closed, "auto | closed | open (auto: closed when the ends are one step apart)")
      ->capture_default_str();
  command.add_option("--rate", options.rate, "Sample rate in Hz when the CSV has no t column")->capture_default_str();
  command.add_option("--units", options.units, "Metres per CSV unit (e.g. 0.01 for centimetres)")->capture_default_str();
  command.add_option("--model", options.model,
                     "SKELETON:CHAIN of the standard model the curve was captured on (default: the model the CSV "
                     "names in its comment lines, else arm2:arm)");
}

namespace {

bool ends_meet(const retarget::RawCurve& curve) {
  const auto& p = curve.points;
  std::vector<float> steps;
  for (std::size_t i = 1; i < p.size(); ++i) steps.push_back(glm::distance(p[i - 1], p[i]));
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  const float median_step = steps[steps.size() / 2];
  return glm::distance(p.back(), p.front()) <= 1.5f * median_step;
}

// The builtin skeleton's chain; `where` names what asked for it in messages.
retarget::StandardModel builtin_model(const std::string& skeleton_name, const std::string& chain_name,
                                      const std::string& where) {
  retarget::StandardModel model;
  model.skeleton = skeleton_name;
  model.chain = chain_name;
  const auto skeleton = retarget::builtin_skeleton(model.skeleton);
  if (!skeleton)
    throw retarget::InputError(where + ": no builtin skeleton '" + model.skeleton +
                               "' to take bone lengths from (give them in a \"# bone_lengths:\" line)");
  const auto* chain = skeleton->find_chain(model.chain);
  if (!chain) throw retarget::InputError(where + ": skeleton " + model.skeleton + " has no chain '" + model.chain + "'");
  model.bone_lengths = skeleton->chain_bone_lengths(*chain);
  return model;
}

retarget::StandardModel standard_model(const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos)
    throw retarget::InputError("--model " + spec + ": expected SKELETON:CHAIN, e.g. arm2:arm");
  return builtin_model(spec.substr(0, colon), spec.substr(colon + 1), "--model " + spec);
}

}  // namespace

retarget::RawCurve read_curve_input(const CurveInputOptions& options) {
  if (options.closed != "auto" && options.closed != "closed" && options.closed != "open")
    throw retarget::InputError("--closed " + options.closed + ": expected auto, closed or open");
  if (!(options.units > 0.0f)) throw retarget::InputError("--units: expected a positive number of metres per unit");
  retarget::CurveCsvOptions csv;
  csv.sample_rate = options.rate;
  csv.closed = options.closed == "closed";
  retarget::RawCurve curve = retarget::load_curve_csv(options.path, csv);
  for (auto& p : curve.points) p *= options.units;
  for (float& length : curve.model.bone_lengths) length *= options.units;
  if (options.closed == "auto") curve.closed = ends_meet(curve);
  // Closed contours are often written with their first sample repeated at the end; a closed
  // RawCurve does not repeat it (retarget/curve.h), or the seam would get a zero-length segment.
  if (curve.closed && curve.points.size() > 3 && glm::distance(curve.points.back(), curve.points.front()) <= 1e-6f) {
    curve.points.pop_back();
    curve.times.pop_back();
  }
  if (!options.model.empty())
    curve.model = standard_model(options.model);
  else if (curve.model.skeleton.empty())
    curve.model = standard_model("arm2:arm");
  else if (curve.model.bone_lengths.empty())
    curve.model = builtin_model(curve.model.skeleton, curve.model.chain, options.path + ": model");
  return curve;
}

}  // namespace crowd::tools
