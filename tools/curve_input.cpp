#include "tools/curve_input.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "retarget/scene/curve_csv.h"
#include "retarget/scene/float_text.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/physical_limits.h"
#include "retarget/scene/skeleton.h"
#include "tools/standard_model.h"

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

}  // namespace

retarget::RawCurve read_curve_input(const CurveInputOptions& options) {
  if (options.closed != "auto" && options.closed != "closed" && options.closed != "open")
    throw retarget::InputError("--closed " + options.closed + ": expected auto, closed or open");
  if (!(options.units > 0.0f && options.units <= retarget::kMaxMagnitude))
    throw retarget::InputError("--units " + retarget::float_text(options.units) +
                               ": expected a positive number of metres per unit, at most " +
                               retarget::float_text(retarget::kMaxMagnitude));
  if (!(std::isfinite(options.rate) && options.rate > 0.0f && options.rate <= retarget::kMaxMagnitude))
    throw retarget::InputError("--rate " + retarget::float_text(options.rate) + ": expected samples per second in (0, " +
                               retarget::float_text(retarget::kMaxMagnitude) + "]");
  retarget::CurveCsvOptions csv;
  csv.sample_rate = options.rate;
  csv.closed = options.closed == "closed";
  retarget::RawCurve curve = retarget::load_curve_csv(options.path, csv);
  for (auto& p : curve.points) p *= options.units;
  for (float& length : curve.model.bone_lengths) length *= options.units;
  // In metres, the samples must still lie in the range every input does (retarget/scene/physical_limits.h).
  for (const auto& p : curve.points)
    if (!(glm::all(glm::lessThanEqual(glm::abs(p), glm::vec3(retarget::kMaxMagnitude)))))
      throw retarget::InputError("--units " + retarget::float_text(options.units) + ": the samples of " + options.path +
                                 " reach " + retarget::float_text(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)})) +
                                 " m, more than the " + retarget::float_text(retarget::kMaxMagnitude) + " m an input may");
  if (options.closed == "auto") curve.closed = ends_meet(curve);
  // Closed contours are often written with their first sample repeated at the end; a closed
  // RawCurve does not repeat it (retarget/method/curve.h), or the seam would get a zero-length segment.
  if (curve.closed && curve.points.size() > 3 && glm::distance(curve.points.back(), curve.points.front()) <= 1e-6f) {
    curve.points.pop_back();
    curve.times.pop_back();
  }
  if (!options.model.empty()) {
    curve.model = standard_model_option(options.model);
  } else if (curve.model.skeleton.empty()) {
    curve.model = standard_model_option("arm2:arm");
  } else if (curve.model.bone_lengths.empty()) {
    curve.model = builtin_standard_model(curve.model.skeleton, curve.model.chain, options.path + ": model");
  } else if (const auto builtin = retarget::builtin_skeleton(curve.model.skeleton)) {
    // Lengths given for a builtin chain must be one per bone of it, or the mapping would pair
    // the curve with a model of another shape.
    if (const auto* chain = builtin->find_chain(curve.model.chain)) {
      const std::size_t bones = builtin->chain_bone_lengths(*chain).size();
      if (curve.model.bone_lengths.size() != bones)
        throw retarget::InputError(options.path + ": bone_lengths: expected " + std::to_string(bones) + " lengths, one per bone of " +
                                   curve.model.skeleton + ":" + curve.model.chain + ", got " +
                                   std::to_string(curve.model.bone_lengths.size()));
    }
  }
  return curve;
}

}  // namespace crowd::tools
