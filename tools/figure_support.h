// What the curve figures share (tools/curve_figures.h): the projection of 3D points onto the
// picture, a bounding box, the palette, and surface grids drawn as curves.
#pragma once
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "retarget/method/motion_surface.h"
#include "retarget/method/vector_curve.h"
#include "tools/svg_canvas.h"

namespace crowd::tools::figures {

// World → picture: flat (x right, y up) or an oblique view from 35° to the right and 20° above,
// so depth stays readable.
class Projector {
 public:
  explicit Projector(bool flat);
  glm::dvec2 operator()(glm::vec3 p) const;
  bool flat() const { return flat_; }

 private:
  bool flat_;
  glm::dvec3 right_{1, 0, 0};
  glm::dvec3 up_{0, 1, 0};
};

struct Bounds {
  glm::dvec2 lo{1e300}, hi{-1e300};
  void add(glm::dvec2 p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
};

inline const SvgStyle kSamples{"#9a9a9a", "none", 1.0, 1.0, ""};
inline const SvgStyle kReference{"#212121", "none", 1.4, 0.8, "6,4"};
inline const SvgStyle kSampleDots{"none", "#9a9a9a", 0.0, 1.0, ""};
inline const SvgStyle kPolyline{"#1f5fbf", "none", 2.2, 1.0, ""};
inline const SvgStyle kTangents{"#2e9d8f", "none", 1.0, 0.9, "5,3"};
inline const SvgStyle kCusps{"#c62828", "none", 2.0, 1.0, ""};
inline const SvgStyle kTurns{"#c62828", "#c62828", 1.0, 1.0, ""};
inline const SvgStyle kStart{"#2e7d32", "#2e7d32", 1.0, 1.0, ""};
inline const SvgStyle kGrid{"#b0bec5", "none", 0.8, 1.0, ""};
inline const SvgStyle kCell{"#546e7a", "none", 1.6, 1.0, ""};
inline const SvgStyle kChain{"#455a64", "none", 5.0, 0.55, ""};
inline const SvgStyle kMapped{"#6a1b9a", "none", 2.2, 1.0, ""};
inline const SvgStyle kClamped{"#ef6c00", "#ef6c00", 1.0, 1.0, ""};
inline const SvgStyle kDropped{"#8d6e63", "#8d6e63", 1.0, 1.0, ""};
inline const SvgStyle kNode{"#0d47a1", "#0d47a1", 1.0, 1.0, ""};
inline const SvgStyle kLine{"#e65100", "#ffb74d", 1.2, 1.0, ""};
inline const SvgStyle kInside{"#4a148c", "#ce93d8", 1.0, 1.0, ""};
inline const SvgStyle kConstruction{"#c62828", "none", 1.2, 1.0, "3,2"};

std::string format(const char* pattern, double value);

// A chart segment of a surface from `from` to `to`, as picture points.
std::vector<glm::dvec2> chart_line(const retarget::MotionSurface& surface, glm::vec2 from, glm::vec2 to,
                                   const Projector& project);

// Every grid line of `grid` on `surface`, into panel `panel`.
void draw_grid(SvgCanvas& svg, const retarget::MotionSurface& surface, const retarget::SourceGrid& grid,
               const Projector& project, int panel = 0);

}  // namespace crowd::tools::figures
