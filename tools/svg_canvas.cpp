#include "tools/svg_canvas.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string_view>

#include <glm/common.hpp>

namespace crowd::tools {

namespace {

constexpr double kTitleBand = 34.0;     // px above the plot area
constexpr double kLegendColumn = 290.0; // px to its right
constexpr double kAxisMargin = 62.0;    // px left of and below it: tick labels, axis label, scale bar
constexpr double kPad = 12.0;           // px between the plot area and the canvas's other edges
constexpr double kCharWidth = 0.6;      // a character's width, in font sizes (a sans-serif's average)

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.2f", value);
  return text;
}

// A tick label: as few decimals as the step needs.
std::string tick_text(double value, double step) {
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", decimals, std::abs(value) < 0.5 * step ? 0.0 : value);
  return text;
}

// The pieces joined. Appending piece by piece sidesteps a GCC 12 -Wrestrict false positive on
// chains of std::string operator+.
std::string joined(std::initializer_list<std::string_view> pieces) {
  std::string out;
  for (const std::string_view piece : pieces) out.append(piece);
  return out;
}

// ` name="value"`.
void attribute(std::string& out, const char* name, const std::string& value) {
  out += ' ';
  out += name;
  out += "=\"";
  out += value;
  out += '"';
}

std::string style_attributes(const SvgStyle& style) {
  std::string out;
  attribute(out, "stroke", style.stroke);
  attribute(out, "fill", style.fill);
  attribute(out, "stroke-width", number(style.stroke_width));
  if (style.opacity < 1.0) attribute(out, "opacity", number(style.opacity));
  if (!style.dash.empty()) attribute(out, "stroke-dasharray", style.dash);
  attribute(out, "stroke-linejoin", "round");
  attribute(out, "stroke-linecap", "round");
  return out;
}

void text_element(std::string& out, double x, double y, double size, const std::string& color, const std::string& text,
                  const char* anchor = nullptr) {
  out += "<text";
  attribute(out, "x", number(x));
  attribute(out, "y", number(y));
  attribute(out, "font-size", number(size));
  attribute(out, "fill", color);
  if (anchor) attribute(out, "text-anchor", anchor);
  out += '>';
  out += svg_escape(text);
  out += "</text>\n";
}

std::string marker_svg(glm::dvec2 px, MarkerShape shape, double r, const SvgStyle& style) {
  std::string out;
  switch (shape) {
    case MarkerShape::Dot:
      out += "<circle";
      attribute(out, "cx", number(px.x));
      attribute(out, "cy", number(px.y));
      attribute(out, "r", number(r));
      break;
    case MarkerShape::Square:
      out += "<rect";
      attribute(out, "x", number(px.x - r));
      attribute(out, "y", number(px.y - r));
      attribute(out, "width", number(2 * r));
      attribute(out, "height", number(2 * r));
      break;
    case MarkerShape::Diamond:
      out += "<polygon";
      attribute(out, "points",
                joined({number(px.x), ",", number(px.y - r), " ", number(px.x + r), ",", number(px.y), " ", number(px.x), ",",
                        number(px.y + r), " ", number(px.x - r), ",", number(px.y)}));
      break;
    case MarkerShape::Cross:
      out += "<path";
      attribute(out, "d",
                joined({"M", number(px.x - r), " ", number(px.y - r), "L", number(px.x + r), " ", number(px.y + r), "M",
                        number(px.x - r), " ", number(px.y + r), "L", number(px.x + r), " ", number(px.y - r)}));
      break;
  }
  return out + style_attributes(style) + "/>\n";
}

// `text` cut to at most `count` characters (UTF-8 code points), with "…" where it was cut.
std::string shortened(const std::string& text, std::size_t count) {
  std::size_t characters = 0, cut = std::string::npos;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) continue;  // inside a character
    if (characters + 1 == count && cut == std::string::npos) cut = i;
    ++characters;
  }
  if (characters <= count || count == 0) return count == 0 ? std::string() : text;
  return joined({std::string_view(text).substr(0, cut), "…"});
}

std::size_t characters_of(const std::string& text) {
  std::size_t count = 0;
  for (const char c : text)
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) ++count;
  return count;
}

}  // namespace

double nice_step(double span, int count) {
  const double raw = std::max(span, 1e-12) / std::max(count, 1);
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * power >= raw) return m * power;
  return 10.0 * power;
}

std::string svg_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

SvgCanvas::SvgCanvas(int width_px, int height_px, glm::dvec2 lo, glm::dvec2 hi, SvgAxes axes)
    : SvgCanvas(width_px, height_px, std::vector<SvgPanel>{SvgPanel{lo, hi, std::move(axes), ""}}) {}

SvgCanvas::SvgCanvas(int width_px, int height_px, const std::vector<SvgPanel>& panels)
    : width_(width_px), height_(height_px) {
  const std::size_t count = std::max<std::size_t>(panels.size(), 1);
  const bool captions = std::any_of(panels.begin(), panels.end(), [](const SvgPanel& p) { return !p.caption.empty(); });
  const double top = kTitleBand + (captions ? 18.0 : 0.0);
  const double total = std::max(width_px - kLegendColumn - kPad, 16.0 * static_cast<double>(count));
  const double each = total / static_cast<double>(count);  // a panel's share, margins included
  const double height = std::max(height_px - kAxisMargin - top, 16.0);
  // One scale for every panel: the largest at which each panel's rectangle fits its area.
  std::vector<glm::dvec2> los, sizes;
  scale_ = 1e30;
  for (const SvgPanel& panel : panels) {
    glm::dvec2 size = glm::max(panel.hi - panel.lo, glm::dvec2(1e-9));
    los.push_back(panel.lo - size * 0.04);
    sizes.push_back(size * 1.08);
    const glm::dvec2 area(each - kAxisMargin - kPad, height);
    scale_ = std::min(scale_, std::min(std::max(area.x, 16.0) / sizes.back().x, area.y / sizes.back().y));
  }
  for (std::size_t i = 0; i < panels.size(); ++i) {
    Plot plot;
    plot.spec = panels[i];
    plot.lo_px = {static_cast<double>(i) * each + kAxisMargin + kPad, top};
    plot.hi_px = {static_cast<double>(i + 1) * each, top + height};
    const glm::dvec2 shown = (plot.hi_px - plot.lo_px) / scale_;
    plot.origin = los[i] - (shown - sizes[i]) * 0.5;
    plots_.push_back(plot);
  }
  panel_bodies_.resize(plots_.size());
}

const SvgCanvas::Plot& SvgCanvas::plot(int panel) const {
  return plots_.at(static_cast<std::size_t>(std::clamp(panel, 0, static_cast<int>(plots_.size()) - 1)));
}

glm::dvec4 SvgCanvas::plot_area(int panel) const {
  const Plot& p = plot(panel);
  return {p.lo_px.x, p.lo_px.y, p.hi_px.x, p.hi_px.y};
}

glm::dvec2 SvgCanvas::to_px(glm::dvec2 world, int panel) const {
  const Plot& p = plot(panel);
  const glm::dvec2 offset = (world - p.origin) * scale_;
  return {p.lo_px.x + offset.x, p.hi_px.y - offset.y};
}

void SvgCanvas::polyline(const std::vector<glm::dvec2>& points, const SvgStyle& style, bool closed, int panel) {
  if (points.empty()) return;
  std::string& out = panel_bodies_.at(static_cast<std::size_t>(std::clamp(panel, 0, static_cast<int>(plots_.size()) - 1)));
  out += closed ? "<polygon points=\"" : "<polyline points=\"";
  for (const auto& p : points) {
    const auto px = to_px(p, panel);
    out += number(px.x);
    out += ',';
    out += number(px.y);
    out += ' ';
  }
  out += '"';
  out += style_attributes(style);
  out += "/>\n";
}

void SvgCanvas::dot(glm::dvec2 at, double radius_px, const SvgStyle& style, int panel) {
  marker(at, MarkerShape::Dot, radius_px, style, panel);
}

void SvgCanvas::marker(glm::dvec2 at, MarkerShape shape, double radius_px, const SvgStyle& style, int panel) {
  panel_bodies_.at(static_cast<std::size_t>(std::clamp(panel, 0, static_cast<int>(plots_.size()) - 1))) +=
      marker_svg(to_px(at, panel), shape, radius_px, style);
}

void SvgCanvas::segment(glm::dvec2 a, glm::dvec2 b, const SvgStyle& style, int panel) {
  const auto pa = to_px(a, panel), pb = to_px(b, panel);
  std::string& out = panel_bodies_.at(static_cast<std::size_t>(std::clamp(panel, 0, static_cast<int>(plots_.size()) - 1)));
  out += "<line";
  attribute(out, "x1", number(pa.x));
  attribute(out, "y1", number(pa.y));
  attribute(out, "x2", number(pb.x));
  attribute(out, "y2", number(pb.y));
  out += style_attributes(style) + "/>\n";
}

void SvgCanvas::label(glm::dvec2 at, const std::string& text, double size_px, const std::string& color, int panel) {
  const Plot& p = plot(panel);
  const auto px = to_px(at, panel);
  const double width = kCharWidth * size_px * static_cast<double>(characters_of(text));
  const double x = std::clamp(px.x + 4.0, p.lo_px.x, std::max(p.lo_px.x, p.hi_px.x - width));
  const double y = std::clamp(px.y - 4.0, p.lo_px.y + size_px, p.hi_px.y);
  text_element(panel_bodies_.at(static_cast<std::size_t>(std::clamp(panel, 0, static_cast<int>(plots_.size()) - 1))), x,
               y, size_px, color, text);
}

void SvgCanvas::title(const std::string& text) { title_ = text; }

void SvgCanvas::legend_text(const std::string& text, double y) {
  // Long entries are cut to the column; the figure's title and its command say the rest.
  const double x = width_ - kLegendColumn + 40.0;
  const auto fits = static_cast<std::size_t>((width_ - x - kPad) / (kCharWidth * 12.0));
  text_element(legend_, x, y, 12.0, "#333", shortened(text, fits));
}

void SvgCanvas::legend(const std::string& text, const SvgStyle& style, bool as_dot) {
  if (as_dot) {
    legend(text, style, MarkerShape::Dot);
    return;
  }
  const double y = kTitleBand + 14.0 + 18.0 * legend_rows_++;
  const double x = width_ - kLegendColumn + 8.0;
  legend_ += "<line";
  attribute(legend_, "x1", number(x));
  attribute(legend_, "x2", number(x + 24.0));
  attribute(legend_, "y1", number(y - 4));
  attribute(legend_, "y2", number(y - 4));
  legend_ += style_attributes(style) + "/>\n";
  legend_text(text, y);
}

void SvgCanvas::legend(const std::string& text, const SvgStyle& style, MarkerShape shape) {
  const double y = kTitleBand + 14.0 + 18.0 * legend_rows_++;
  legend_ += marker_svg({width_ - kLegendColumn + 20.0, y - 4}, shape, 4.0, style);
  legend_text(text, y);
}

std::string SvgCanvas::axes_svg(const Plot& plot) const {
  std::string out;
  const SvgStyle frame{"#666", "none", 1.0, 1.0, ""};
  const glm::dvec2 world_lo = plot.origin;
  const glm::dvec2 world_hi = plot.origin + (plot.hi_px - plot.lo_px) / scale_;
  if (!plot.spec.caption.empty())
    text_element(out, plot.lo_px.x, plot.lo_px.y - 6, 12.0, "#222",
                 shortened(plot.spec.caption, static_cast<std::size_t>((plot.hi_px.x - plot.lo_px.x) / (kCharWidth * 12.0))));
  if (plot.spec.axes.axes) {
    out += "<rect";
    attribute(out, "x", number(plot.lo_px.x));
    attribute(out, "y", number(plot.lo_px.y));
    attribute(out, "width", number(plot.hi_px.x - plot.lo_px.x));
    attribute(out, "height", number(plot.hi_px.y - plot.lo_px.y));
    out += style_attributes(frame) + "/>\n";
    for (int axis = 0; axis < 2; ++axis) {
      const double span = world_hi[axis] - world_lo[axis];
      const double step = nice_step(span, axis == 0 ? std::max(2, static_cast<int>((plot.hi_px.x - plot.lo_px.x) / 70)) : 6);
      for (double value = std::ceil(world_lo[axis] / step) * step; value <= world_hi[axis] + 1e-9 * step; value += step) {
        const double px = axis == 0 ? plot.lo_px.x + (value - plot.origin.x) * scale_
                                    : plot.hi_px.y - (value - plot.origin.y) * scale_;
        out += "<line";
        attribute(out, "x1", number(axis == 0 ? px : plot.lo_px.x - 5));
        attribute(out, "x2", number(axis == 0 ? px : plot.lo_px.x));
        attribute(out, "y1", number(axis == 0 ? plot.hi_px.y : px));
        attribute(out, "y2", number(axis == 0 ? plot.hi_px.y + 5 : px));
        out += style_attributes(frame) + "/>\n";
        if (axis == 0)
          text_element(out, px, plot.hi_px.y + 18, 11.0, "#444", tick_text(value, step), "middle");
        else
          text_element(out, plot.lo_px.x - 8, px + 4, 11.0, "#444", tick_text(value, step), "end");
      }
    }
    text_element(out, plot.lo_px.x + 0.4 * (plot.hi_px.x - plot.lo_px.x), plot.hi_px.y + 38, 12.0, "#222",
                 plot.spec.axes.x_label, "middle");
    const double x = plot.lo_px.x - kAxisMargin + 4, y = 0.5 * (plot.lo_px.y + plot.hi_px.y);
    out += "<text";
    attribute(out, "x", number(x));
    attribute(out, "y", number(y));
    attribute(out, "font-size", "12");
    attribute(out, "fill", "#222");
    attribute(out, "text-anchor", "middle");
    attribute(out, "transform", joined({"rotate(-90 ", number(x), " ", number(y), ")"}));
    out += '>';
    out += svg_escape(plot.spec.axes.y_label);
    out += "</text>\n";
  }
  // The scale bar: about a fifth of the plot's width, under its bottom right corner, clear of
  // the data and of the tick labels.
  const double length = nice_step(world_hi.x - world_lo.x, 5);
  const double bar = length * scale_;
  const double x1 = plot.hi_px.x, x0 = x1 - bar, y = plot.hi_px.y + 50;
  out += "<path";
  attribute(out, "d", joined({"M", number(x0), " ", number(y - 4), "V", number(y), "H", number(x1), "V", number(y - 4)}));
  out += style_attributes({"#222", "none", 1.5, 1.0, ""}) + "/>\n";
  char text[48];
  std::snprintf(text, sizeof(text), "%g m", length);
  text_element(out, x0 - 6, y, 11.0, "#222", text, "end");
  return out;
}

std::string SvgCanvas::finish() const {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                    std::to_string(width_) + "\" height=\"" + std::to_string(height_) + "\" viewBox=\"0 0 " +
                    std::to_string(width_) + " " + std::to_string(height_) +
                    "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n<rect width=\"100%\" "
                    "height=\"100%\" fill=\"white\"/>\n";
  if (!title_.empty()) {
    // As large as 15 px, as small as the width needs (bold glyphs are a little wider), and cut
    // when even 9 px is too wide.
    constexpr double kBoldWidth = 0.66;
    const double usable = width_ - 2 * kPad;
    const double size = std::clamp(usable / (kBoldWidth * static_cast<double>(characters_of(title_))), 9.0, 15.0);
    out += "<text x=\"12\" y=\"22\" font-weight=\"bold\" fill=\"#222\"";
    attribute(out, "font-size", number(size));
    out += '>';
    out += svg_escape(shortened(title_, static_cast<std::size_t>(usable / (kBoldWidth * size))));
    out += "</text>\n";
  }
  // Each panel's data is clipped to its plot area, so a far point cannot draw over the legend,
  // another panel or out of the picture.
  for (std::size_t i = 0; i < plots_.size(); ++i) {
    const Plot& p = plots_[i];
    const std::string id = "plot" + std::to_string(i);
    out += "<clipPath";
    attribute(out, "id", id);
    out += "><rect";
    attribute(out, "x", number(p.lo_px.x));
    attribute(out, "y", number(p.lo_px.y));
    attribute(out, "width", number(p.hi_px.x - p.lo_px.x));
    attribute(out, "height", number(p.hi_px.y - p.lo_px.y));
    out += "/></clipPath>\n<g";
    attribute(out, "clip-path", joined({"url(#", id, ")"}));
    out += ">\n";
    out += panel_bodies_[i];
    out += "</g>\n";
    out += axes_svg(p);
  }
  out += legend_;
  return out + "</svg>\n";
}

}  // namespace crowd::tools
