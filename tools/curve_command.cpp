// `crowd curve ...`: the offline half of the method, one step at a time, with numbers and pictures.
//   vectorize  RawCurve (CSV) -> cusps -> vectorized polyline -> VectorCurve JSON, with metrics
//   metrics    the quality of any chosen set of dominant points
//   plot       samples, cusps and the vectorized polyline (the paper's Figs. 2, 3, 6)
//   map        the source grid, a target's surface grid and the mapped curve (Figs. 7, 8)
#include <cmath>
#include <cstdio>
#include <optional>
#include <filesystem>
#include <memory>
#include <sstream>
#include <limits>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <nlohmann/json.hpp>

#include "engine/atomic_file.h"
#include "retarget/scene/curve_csv.h"
#include "retarget/method/dominant_point_metrics.h"
#include "retarget/scene/float_text.h"
#include "retarget/scene/input_error.h"
#include "retarget/scene/text_file.h"
#include "retarget/method/vector_curve_builder.h"
#include "tools/commands.h"
#include "tools/curve_figures.h"
#include "tools/curve_from_bvh.h"
#include "tools/curve_input.h"
#include "tools/exit_codes.h"
#include "tools/cli_values.h"
#include "tools/output_paths.h"

namespace crowd::tools {

namespace {

struct VectorizeCli {
  CurveInputOptions input;
  std::string method = "paper";
  std::string measure = "k-cosine";
  int k = 3;
  float threshold = 0.25f;
  std::optional<float> distance;  // none: 2% of the curve's bounding-box diagonal
  std::string fit = "tangent";
  std::string start = "smallest-x";
  std::string surface = "auto";
  std::string grid = "8x8";
  std::string output;
  std::string error_to = "line";
  bool json = false;
};

// The ISE and maximum error are distances to the infinite lines through consecutive dominant
// points by default (as the literature reports them), or to the segments between them.
void add_error_measure_option(CLI::App& command, std::string& error_to) {
  command.add_option("--error-to", error_to,
                     "Measure each sample's error to the line through its two dominant points (line, as the "
                     "literature does) or to the segment between them (segment, the polyline that is played)")
      ->capture_default_str();
}

void add_vectorize_options(CLI::App& command, VectorizeCli& cli) {
  add_curve_input_options(command, cli.input);
  command.add_option("--method", cli.method, "Cusp detection: paper (chord-length ratio) | teh-chin")->capture_default_str();
  command.add_option("--k", cli.k, "paper: neighbours on each side for the chord")->capture_default_str();
  command.add_option("--threshold", cli.threshold, "paper: minimum chord-length-ratio curvature of a cusp")
      ->capture_default_str();
  command.add_option("--measure", cli.measure, "teh-chin: k-cosine | k-curvature | 1-curvature")->capture_default_str();
  command.add_option("--D", cli.distance, "Line-fitting distance threshold D in metres (default: 2% of the curve's bounding-box diagonal)");
  command.add_option("--fit", cli.fit, "tangent (paper III.B) | least-squares (paper IV.A)")->capture_default_str();
  command.add_option("--start", cli.start, "Where a closed curve starts: smallest-x (paper III.B) | curve-order; an open curve always starts at its first sample")->capture_default_str();
  command.add_option("--surface", cli.surface, "Motion surface: auto | plane | sphere")->capture_default_str();
  command.add_option("--grid", cli.grid, "Source grid cells MxN (rows x columns)")->capture_default_str();
}

float curve_diagonal(const retarget::RawCurve& curve) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const auto& p : curve.points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  return glm::length(hi - lo);
}

// The method names its parameters as the library does ("k", "threshold", "distance", "dominant[1]");
// here they are options, and the message says the option the user typed.
retarget::InputError as_option_error(const retarget::InputError& error) {
  static const std::pair<std::string_view, std::string_view> kOptions[] = {
      {"k", "--k"}, {"threshold", "--threshold"}, {"distance", "--D"}, {"dominant", "--dominant"}};
  const std::string_view message = error.what();
  for (const auto& [field, option] : kOptions)
    if (message.starts_with(field) && message.size() > field.size() &&
        (message[field.size()] == ':' || message[field.size()] == '['))
      return retarget::InputError(std::string(option) + std::string(message.substr(field.size())));
  return error;
}

retarget::BuiltVectorCurve build_curve(const retarget::RawCurve& raw, const retarget::VectorCurveOptions& options) {
  try {
    return retarget::build_vector_curve(raw, options);
  } catch (const retarget::InputError& error) {
    throw as_option_error(error);
  }
}

retarget::VectorCurveOptions vector_curve_options(const VectorizeCli& cli, const retarget::RawCurve& raw) {
  retarget::VectorCurveOptions options;
  auto& v = options.vectorize;
  v.cusp_method = retarget::parse_cusp_method(cli.method, "--method");
  v.chord_ratio.k = cli.k;
  v.chord_ratio.threshold = cli.threshold;
  v.measure = retarget::parse_significance_measure(cli.measure, "--measure");
  v.fit = retarget::parse_fit_method(cli.fit, "--fit");
  v.start = retarget::parse_start_rule(cli.start, "--start");
  // 2% of the diagonal: about one sample step of a digital contour like Teh and Chin's, so the
  // fit ignores pixel noise and keeps every real turn.
  if (cli.distance && !(std::isfinite(*cli.distance) && *cli.distance > 0.0f))
    throw retarget::InputError("--D " + retarget::float_text(*cli.distance) + ": expected a positive number of metres");
  if (!(std::isfinite(cli.threshold) && cli.threshold >= 0.0f))
    throw retarget::InputError("--threshold " + retarget::float_text(cli.threshold) + ": expected a finite number >= 0");
  v.distance = cli.distance ? *cli.distance : 0.02f * curve_diagonal(raw);
  if (!(v.distance > 0.0f))
    throw retarget::InputError(cli.input.path + ": the samples never move (their bounding box is a point), so there "
                               "is no curve to vectorize");
  if (cli.surface == "plane") {
    options.surface.force = retarget::SurfaceKind::Plane;
  } else if (cli.surface == "sphere") {
    options.surface.force = retarget::SurfaceKind::Sphere;
  } else if (cli.surface != "auto") {
    throw retarget::InputError("--surface " + cli.surface + ": expected auto, plane or sphere");
  }
  std::tie(options.grid_rows, options.grid_columns) = parse_pair(cli.grid, "--grid", "ROWSxCOLUMNS, e.g. 8x8");
  return options;
}

nlohmann::json metrics_json(const retarget::DominantPointMetrics& m, retarget::ErrorMeasure measure) {
  nlohmann::json out = {{"points", m.points},
                        {"error_to", retarget::to_string(measure)},
                        {"dominant", m.dominant},
                        {"cr", m.compression_ratio},
                        {"ise", m.integral_square_error},
                        {"max_error", m.max_error}};
  out["fom"] = m.figure_of_merit ? nlohmann::json(*m.figure_of_merit) : nlohmann::json(nullptr);
  return out;
}

void print_metrics(const retarget::DominantPointMetrics& m, retarget::ErrorMeasure measure) {
  std::printf("points:     %d\n", m.points);
  std::printf("errors to:  %s\n", measure == retarget::ErrorMeasure::Line ? "the lines through the dominant points"
                                                                           : "the segments between the dominant points");
  std::printf("dominant:   %d\n", m.dominant);
  std::printf("CR:         %.4f\n", m.compression_ratio);
  std::printf("ISE:        %.4f\n", m.integral_square_error);
  std::printf("max error:  %.4f\n", m.max_error);
  if (m.figure_of_merit) {
    std::printf("FOM:        %.4f\n", *m.figure_of_merit);
  } else {
    std::printf("FOM:        infinite (ISE is 0)\n");
  }
}

int run_vectorize(const VectorizeCli& cli) {
  if (!cli.output.empty()) {
    check_output_file(cli.output, "-o");
    check_not_input(cli.output, "-o", cli.input.path, "the curve it reads");
  }
  const auto raw = read_curve_input(cli.input);
  if (!cli.output.empty()) check_not_an_input(cli.output, "-o");
  const auto options = vector_curve_options(cli, raw);
  const auto built = build_curve(raw, options);
  const auto& vertices = built.vectorization.vertices;
  const auto measure = retarget::parse_error_measure(cli.error_to, "--error-to");
  const auto metrics = retarget::dominant_point_metrics(raw.points, raw.closed, sorted_indices(vertices), measure);
  const auto& cusp_indices = built.vectorization.cusps.cusps;
  // A closed curve needs two dominant points for a chord (a circle has no cusps at all).
  std::optional<retarget::DominantPointMetrics> cusp_metrics;
  if (!raw.closed || cusp_indices.size() >= 2)
    cusp_metrics = retarget::dominant_point_metrics(raw.points, raw.closed, cusp_indices, measure);
  if (!cli.output.empty()) engine::write_file_atomically(cli.output, retarget::write_vector_curve_json(built.curve));
  const auto cusps = static_cast<int>(cusp_indices.size());
  if (cli.json) {
    auto out = metrics_json(metrics, measure);
    out["cusp_metrics"] = cusp_metrics ? metrics_json(*cusp_metrics, measure) : nlohmann::json(nullptr);
    out["cusps"] = cusps;
    out["vertices"] = vertices.size();
    out["closed"] = raw.closed;
    out["D"] = options.vectorize.distance;
    out["surface"] = retarget::to_string(built.curve.surface.kind);
    std::printf("%s\n", out.dump().c_str());
  } else {
    std::printf("curve:      %s (%s, %zu samples)\n", cli.input.path.c_str(), raw.closed ? "closed" : "open",
                raw.points.size());
    std::printf("method:     %s, %s fit, D = %g m\n", cli.method.c_str(), cli.fit.c_str(), options.vectorize.distance);
    std::printf("cusps:      %d\n", cusps);
    std::printf("vertices:   %zu\n", vertices.size());
    std::printf("-- the vectorized polyline (its vertices as dominant points):\n");
    print_metrics(metrics, measure);
    if (cusp_metrics) {
      std::printf("-- the cusps alone as dominant points:\n");
      print_metrics(*cusp_metrics, measure);
    } else {
      std::printf("-- the cusps alone: fewer than two on a closed curve, no metrics\n");
    }
    std::printf("surface:    %s (fit residual %.3g m)\n", retarget::to_string(built.curve.surface.kind).c_str(),
                built.curve.surface.fit_residual);
    if (!cli.output.empty()) std::printf("wrote:      %s\n", cli.output.c_str());
  }
  return kExitSuccess;
}

struct MetricsCli {
  CurveInputOptions input;
  std::string dominant;
  std::string error_to = "line";
  bool json = false;
};

int run_metrics(const MetricsCli& cli) {
  const auto raw = read_curve_input(cli.input);
  const auto measure = retarget::parse_error_measure(cli.error_to, "--error-to");
  const auto metrics = [&] {
    try {
      return retarget::dominant_point_metrics(raw.points, raw.closed, parse_integer_list(cli.dominant, "--dominant", 0, std::numeric_limits<int>::max(), "0-based sample indices i,j,k,..."), measure);
    } catch (const retarget::InputError& error) {
      throw as_option_error(error);
    }
  }();
  if (cli.json) {
    std::printf("%s\n", metrics_json(metrics, measure).dump().c_str());
  } else {
    std::printf("curve:      %s (%s, %zu samples)\n", cli.input.path.c_str(), raw.closed ? "closed" : "open",
                raw.points.size());
    print_metrics(metrics, measure);
  }
  return kExitSuccess;
}

struct PlotCli {
  VectorizeCli vectorize;
  std::string output;
  std::string reference;
};

// A stored VectorCurve's polyline, or a CSV's samples (in metres, as they are).
ReferenceCurve read_reference(const std::string& path) {
  ReferenceCurve reference;
  reference.name = std::filesystem::path(path).filename().string();
  if (path.ends_with(".json")) {
    const auto curve = retarget::parse_vector_curve_json(retarget::read_text_file(path, "reference curve"), path);
    for (const auto& v : curve.vertices) reference.points.push_back(v.position);
    reference.closed = curve.closed;
  } else if (path.ends_with(".csv")) {
    reference.points = retarget::load_curve_csv(path).points;
  } else {
    throw retarget::InputError("--reference " + path + ": expected a VectorCurve (.json) or curve samples (.csv)");
  }
  return reference;
}

int run_plot(const PlotCli& cli) {
  check_output_file(cli.output, "-o");
  const auto raw = read_curve_input(cli.vectorize.input);
  const auto built = build_curve(raw, vector_curve_options(cli.vectorize, raw));
  const std::string name = std::filesystem::path(cli.vectorize.input.path).filename().string();
  const ReferenceCurve reference = cli.reference.empty() ? ReferenceCurve{} : read_reference(cli.reference);
  check_not_an_input(cli.output, "-o");
  engine::write_file_atomically(cli.output, curve_figure(raw, built, name, reference));
  std::printf("wrote %s\n", cli.output.c_str());
  return kExitSuccess;
}

struct MapCli {
  VectorizeCli vectorize;
  MapFigureOptions map;
  std::string output;
  bool json = false;
};

// The stored curve to map: a VectorCurve file as written by `vectorize -o`, or samples to
// vectorize first.
retarget::VectorCurve stored_curve(const VectorizeCli& cli) {
  if (cli.input.path.ends_with(".json")) return retarget::load_vector_curve(cli.input.path);
  const auto raw = read_curve_input(cli.input);
  return build_curve(raw, vector_curve_options(cli, raw)).curve;
}

nlohmann::json map_json(const MapFigure& figure) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : figure.points)
    points.push_back({{"t", p.time},
                      {"source", {p.source.x, p.source.y, p.source.z}},
                      {"mapped", {p.mapped.x, p.mapped.y, p.mapped.z}},
                      {"target", {p.target.x, p.target.y, p.target.z}},
                      {"case", retarget::to_string(p.mapping_case)},
                      {"reach", retarget::to_string(p.reach)}});
  return {{"ratio", figure.ratio},
          {"target_length_m", figure.target_length},
          {"standard_length_m", figure.standard_length},
          {"target", figure.target_kind},
          {"reach", figure.reach_mode},
          {"marked", {{"points", figure.marked}, {"node", figure.cases[0]}, {"line", figure.cases[1]}, {"cell", figure.cases[2]}}},
          {"clamped", figure.clamped},
          {"dropped", figure.dropped},
          {"fit",
           {{"changed", figure.fit.changed},
            {"scale", figure.fit.scale},
            {"moved_m", figure.fit.moved},
            {"curve_points", figure.fit.samples},
            {"outside_before", figure.fit.outside_before},
            {"outside_after", figure.fit.outside_after}}},
          {"frame", "target chain-root frame (m); source: the standard model's chain-root frame"},
          {"points", points}};
}

int run_map(const MapCli& cli) {
  check_output_file(cli.output, "-o");
  const auto curve = stored_curve(cli.vectorize);
  check_not_an_input(cli.output, "-o");
  const auto figure = map_figure(curve, cli.map, std::filesystem::path(cli.vectorize.input.path).filename().string());
  engine::write_file_atomically(cli.output, figure.svg);
  if (cli.json) {
    std::printf("%s\n", map_json(figure).dump().c_str());
    return kExitSuccess;
  }
  std::printf("ratio:      %.4f (target chain %.3f m, standard %.3f m)\n", figure.ratio, figure.target_length,
              figure.standard_length);
  std::printf("target:     %s, reach %s\n", figure.target_kind.c_str(), figure.reach_mode.c_str());
  std::printf("cases:      %d marked points (vertices and grid-line crossings): %d on a node, %d on a grid line, %d "
              "inside a cell\n",
              figure.marked, figure.cases[0], figure.cases[1], figure.cases[2]);
  const auto samples = static_cast<double>(figure.points.size());
  std::printf("reach:      %.1f%% of the mapped curve clamped, %.1f%% dropped\n", 100.0 * figure.clamped / samples,
              100.0 * figure.dropped / samples);
  if (figure.fit.changed)
    std::printf("fit:        the target scaled by %.3f and moved %.3f m; %d of %d curve points were out of reach, %d "
                "are now\n",
                figure.fit.scale, figure.fit.moved, figure.fit.outside_before, figure.fit.samples,
                figure.fit.outside_after);
  std::printf("wrote %s\n", cli.output.c_str());
  return kExitSuccess;
}

}  // namespace

Command add_curve_command(CLI::App& app) {
  auto* curve = app.add_subcommand("curve", "The stored curve, step by step: vectorize, metrics, plot, map");
  curve->require_subcommand(1);

  auto vectorize_cli = std::make_shared<VectorizeCli>();
  auto* vectorize = curve->add_subcommand("vectorize", "Find cusps, vectorize, print metrics, write a VectorCurve");
  add_vectorize_options(*vectorize, *vectorize_cli);
  vectorize->add_option("-o,--output", vectorize_cli->output, "Write the VectorCurve JSON here");
  add_error_measure_option(*vectorize, vectorize_cli->error_to);
  vectorize->add_flag("--json", vectorize_cli->json, "Print the metrics as one JSON object");

  auto metrics_cli = std::make_shared<MetricsCli>();
  auto* metrics = curve->add_subcommand("metrics", "Metrics of a given set of dominant points (0-based indices)");
  add_curve_input_options(*metrics, metrics_cli->input);
  metrics->add_option("--dominant", metrics_cli->dominant, "Dominant point indices i,j,k,...")->required();
  add_error_measure_option(*metrics, metrics_cli->error_to);
  metrics->add_flag("--json", metrics_cli->json, "Print the metrics as one JSON object");

  auto plot_cli = std::make_shared<PlotCli>();
  auto* plot = curve->add_subcommand("plot", "SVG of the samples, cusps and vectorized polyline");
  add_vectorize_options(*plot, plot_cli->vectorize);
  plot->add_option("-o,--output", plot_cli->output, "SVG file to write")->required();
  plot->add_option("--reference", plot_cli->reference,
                   "Also draw this curve (a VectorCurve .json or samples .csv), e.g. the one that drove a captured "
                   "motion, and give the samples' RMS distance to it");

  auto map_cli = std::make_shared<MapCli>();
  auto* map = curve->add_subcommand(
      "map", "SVG of the source grid beside a target's surface grid with the mapped curve, each point marked by "
             "its mapping case (CURVE: CSV samples, or a VectorCurve .json written by vectorize -o)");
  add_vectorize_options(*map, map_cli->vectorize);
  add_map_figure_options(*map, map_cli->map);
  map->add_option("-o,--output", map_cli->output, "SVG file to write")->required();
  map->add_flag("--json", map_cli->json,
                "Print the mapping as one JSON object: every resampled point with its case and reach outcome");

  const Command from_bvh = add_curve_from_bvh_command(*curve);

  return {curve, [=] {
            if (from_bvh.app->parsed()) return from_bvh.run();
            if (vectorize->parsed()) return run_vectorize(*vectorize_cli);
            if (metrics->parsed()) return run_metrics(*metrics_cli);
            if (plot->parsed()) return run_plot(*plot_cli);
            return run_map(*map_cli);
          }};
}

}  // namespace crowd::tools
