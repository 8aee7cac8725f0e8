#include "tools/figure_support.h"

#include <cmath>
#include <cstdio>

namespace crowd::tools::figures {

Projector::Projector(bool flat) : flat_(flat) {
  const double azimuth = 35.0 * M_PI / 180.0, elevation = 20.0 * M_PI / 180.0;
  right_ = glm::dvec3(std::cos(azimuth), 0.0, -std::sin(azimuth));
  up_ = glm::dvec3(-std::sin(elevation) * std::sin(azimuth), std::cos(elevation), -std::sin(elevation) * std::cos(azimuth));
}

glm::dvec2 Projector::operator()(glm::vec3 p) const {
  if (flat_) return {p.x, p.y};
  return {glm::dot(glm::dvec3(p), right_), glm::dot(glm::dvec3(p), up_)};
}

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof(text), pattern, value);
  return text;
}

std::vector<glm::dvec2> chart_line(const retarget::MotionSurface& surface, glm::vec2 from, glm::vec2 to,
                                   const Projector& project) {
  std::vector<glm::dvec2> line;
  for (int s = 0; s <= 24; ++s)
    line.push_back(project(surface.point(from + (to - from) * (static_cast<float>(s) / 24.0f))));
  return line;
}

void draw_grid(SvgCanvas& svg, const retarget::MotionSurface& surface, const retarget::SourceGrid& grid,
               const Projector& project, int panel) {
  for (int c = 0; c <= grid.columns; ++c) {
    const float u = grid.u0 + (grid.u1 - grid.u0) * static_cast<float>(c) / static_cast<float>(grid.columns);
    svg.polyline(chart_line(surface, {u, grid.v0}, {u, grid.v1}, project), kGrid, false, panel);
  }
  for (int r = 0; r <= grid.rows; ++r) {
    const float v = grid.v0 + (grid.v1 - grid.v0) * static_cast<float>(r) / static_cast<float>(grid.rows);
    svg.polyline(chart_line(surface, {grid.u0, v}, {grid.u1, v}, project), kGrid, false, panel);
  }
}

}  // namespace crowd::tools::figures
