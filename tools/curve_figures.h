// The figures of `crowd curve plot` and `crowd curve map`, as SVG text.
#pragma once
#include <array>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <glm/vec3.hpp>

#include "retarget/method/character_retarget.h"
#include "retarget/method/curve.h"
#include "retarget/method/reach_fit.h"
#include "retarget/method/vector_curve.h"
#include "retarget/method/vector_curve_builder.h"

namespace crowd::tools {

// The paper's Figs. 2, 3 and 6: raw samples, cusps (turning points marked apart), the tangent
// lines the fit drew (Fig. 3), the vectorized polyline, start and end. 3D curves are drawn in
// their motion surface's chart (u, v); axes in metres.
// `reference`, when it has points, is drawn under them (dashed): the curve the samples were
// meant to follow, such as the curve that drove a captured motion; the title then gives the
// samples' RMS distance to it.
struct ReferenceCurve {
  std::string name;
  std::vector<glm::vec3> points;  // same frame as the samples
  bool closed = false;
};

std::string curve_figure(const retarget::RawCurve& raw, const retarget::BuiltVectorCurve& built,
                         const std::string& title, const ReferenceCurve& reference = {});

struct MapFigureOptions {
  std::string skeleton = "arm2";      // builtin name or a skeleton .json file
  std::string chain = "arm";
  std::string proportions = "0.7";    // one scale for every bone, or joint=scale,joint=scale
  std::string ratio = "total";        // bone-length ratio: total | mean-bone
  std::string target = "scaled";      // a kind's "target" (scenes/README.md): a name or JSON
  std::string reach;                  // clamp | drop | fit; empty: the target's (clamp, or fit
                                      // for fit-reach)
  std::string placement = "curve-start";  // step 5: curve-start | rest-effector
  std::string cells;                  // ROWSxCOLUMNS of the target grid; empty: the target's
};

void add_map_figure_options(CLI::App& command, MapFigureOptions& options);

// One point of the curve as mapped for the figure.
struct MapPoint {
  float time = 0.0f;          // s of curve time
  glm::vec3 source{0.0f};     // stored curve, standard chain-root frame
  glm::vec3 mapped{0.0f};     // target chain-root frame, before the reach
  glm::vec3 target{0.0f};     // after it
  retarget::MappingCase mapping_case = retarget::MappingCase::Cell;
  retarget::ReachOutcome reach = retarget::ReachOutcome::Inside;
};

struct MapFigure {
  std::string svg;
  float ratio = 1.0f;
  float target_length = 0.0f;    // m, the target chain's total length
  float standard_length = 0.0f;  // m
  std::string target_kind;       // "scaled", "plane", "sphere"
  std::string reach_mode;        // "clamp", "drop", "fit"
  std::vector<MapPoint> points;  // the curve resampled densely in time
  std::array<int, 3> cases{};    // of the marked points (vertices and grid-line crossings): node, line, cell
  int marked = 0;                // how many points were marked
  int clamped = 0;               // of `points`
  int dropped = 0;               // of `points`
  retarget::FitReport fit;       // what fitting the target did (reach fit)
};

// The paper's Figs. 4, 5, 7, 8 and 10, side by side: on the left the stored curve on the source
// grid of the standard model, on the right the target's surface grid with the mapped,
// reach-limited curve and the target chain at rest. On both, every vertex and every crossing of
// a grid line is marked by the mapping case it took (a: node, b: grid line, c: cell), and for one
// vertex inside a cell the case (c) construction is drawn (A, C, D, F, B, E, O and their images
// B1, E1, O1). Flat (axes x, y in metres) when both surfaces are planes facing ±Z, else an
// oblique view with a scale bar.
MapFigure map_figure(const retarget::VectorCurve& curve, const MapFigureOptions& options, const std::string& title);

// Sorted, unique copy of sample indices (vertex lists are in playback order).
std::vector<int> sorted_indices(std::vector<int> indices);

}  // namespace crowd::tools
