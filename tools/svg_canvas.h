// A small SVG figure writer for `crowd curve plot` and `crowd curve map`: world coordinates in
// metres with +Y up are fitted into the plot area of a fixed-size picture, keeping the aspect
// ratio, with axes (ticks and labels in metres) or a scale bar, a title and a legend that have
// their own room, so nothing is drawn over them and nothing falls outside the canvas.
//
// Layout: the title on top (its font shrinks until it fits the width), the legend in a column
// on the right, the plot area in between with a margin for the axes' labels; labels placed
// near data are kept inside the plot area.
#pragma once
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace crowd::tools {

struct SvgStyle {
  std::string stroke = "#333";
  std::string fill = "none";
  double stroke_width = 1.5;   // px
  double opacity = 1.0;
  std::string dash;            // SVG stroke-dasharray, empty: solid
};

enum class MarkerShape { Dot, Square, Diamond, Cross };

// How the plot area says what a metre is: axes along its bottom and left edges, labelled
// (e.g. "x (m)"), or, for a projection whose picture axes are no world axes, a scale bar.
struct SvgAxes {
  bool axes = true;
  std::string x_label = "x (m)";
  std::string y_label = "y (m)";
};

// One plot of a figure: the world rectangle it shows, how it says what a metre is, its caption.
struct SvgPanel {
  glm::dvec2 lo{0.0};
  glm::dvec2 hi{1.0};
  SvgAxes axes;
  std::string caption;  // above the panel; empty: none
};

class SvgCanvas {
 public:
  // One plot: `lo`/`hi` the world rectangle to show (grown by 4% on each side and to the plot's
  // aspect).
  SvgCanvas(int width_px, int height_px, glm::dvec2 lo, glm::dvec2 hi, SvgAxes axes = {});
  // Plots side by side, left to right, at one scale (so sizes compare across them).
  SvgCanvas(int width_px, int height_px, const std::vector<SvgPanel>& panels);

  // Drawing, in world coordinates of panel `panel`.
  void polyline(const std::vector<glm::dvec2>& points, const SvgStyle& style, bool closed = false, int panel = 0);
  void dot(glm::dvec2 at, double radius_px, const SvgStyle& style, int panel = 0);
  void marker(glm::dvec2 at, MarkerShape shape, double radius_px, const SvgStyle& style, int panel = 0);
  void segment(glm::dvec2 a, glm::dvec2 b, const SvgStyle& style, int panel = 0);
  // Text just above and right of `at`, moved inside the panel's plot area when it would leave it.
  void label(glm::dvec2 at, const std::string& text, double size_px = 11.0, const std::string& color = "#333",
             int panel = 0);
  void title(const std::string& text);
  // A legend entry in the legend column: a short line (or marker) in `style` and its text.
  void legend(const std::string& text, const SvgStyle& style, bool as_dot = false);
  void legend(const std::string& text, const SvgStyle& style, MarkerShape shape);

  std::string finish() const;  // the whole SVG document

  // Panel `panel`'s plot area in pixels (x0, y0, x1, y1).
  glm::dvec4 plot_area(int panel = 0) const;

 private:
  struct Plot {
    SvgPanel spec;
    glm::dvec2 lo_px{0.0}, hi_px{0.0};  // top-left and bottom-right of its plot area
    glm::dvec2 origin{0.0};             // world point at the plot area's bottom-left
  };
  glm::dvec2 to_px(glm::dvec2 world, int panel) const;
  std::string axes_svg(const Plot& plot) const;
  void legend_text(const std::string& text, double y);
  const Plot& plot(int panel) const;

  int width_;
  int height_;
  std::vector<Plot> plots_;
  double scale_ = 1.0;  // px per metre, shared by the panels
  std::vector<std::string> panel_bodies_;  // each panel's data, clipped to its plot area
  std::string legend_;  // the legend column
  std::string title_;
  int legend_rows_ = 0;
};

// Escapes &, <, > and quotes for SVG text and attributes.
std::string svg_escape(const std::string& text);

// A "nice" step (1, 2 or 5 times a power of ten) with about `count` of them in `span`.
double nice_step(double span, int count);

}  // namespace crowd::tools
