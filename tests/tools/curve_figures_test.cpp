// The curve figures: every mapping case marked, and pictures that keep to their canvas (axes in
// metres, a scale, titles and legends with room of their own, data clipped to its plot).
#include "tools/curve_figures.h"

#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "retarget/scene/scene.h"
#include "tools/svg_canvas.h"

namespace {

using crowd::tools::MapFigureOptions;
using crowd::tools::SvgCanvas;

const crowd::retarget::VectorCurve& hand_wave() {
  static const auto curve = crowd::retarget::builtin_scene("default").motion.curve;
  return curve;
}

// The shipped 2D house stroke (scenes/curves/house_stroke.json).
crowd::retarget::VectorCurve house_stroke() {
  return crowd::retarget::load_vector_curve(std::string(CROWD_SOURCE_DIR) + "/scenes/curves/house_stroke.json");
}

// Every x, y, x1 … coordinate of the SVG's text, legend and axis elements (those outside the
// clipped plot groups) lies inside the canvas.
void expect_inside_canvas(const std::string& svg, int width, int height) {
  const std::size_t unclipped = svg.rfind("</g>");
  ASSERT_NE(unclipped, std::string::npos);
  const std::string tail = svg.substr(unclipped);
  const std::regex coordinate(R"re(\b(x|x1|x2|cx|y|y1|y2|cy)="(-?[0-9.]+)")re");
  int checked = 0;
  for (auto it = std::sregex_iterator(tail.begin(), tail.end(), coordinate); it != std::sregex_iterator(); ++it) {
    const std::string name = (*it)[1];
    const double value = std::stod((*it)[2]);
    const double limit = name.find('x') != std::string::npos ? width : height;
    EXPECT_GE(value, 0.0) << name;
    EXPECT_LE(value, limit) << name;
    ++checked;
  }
  EXPECT_GT(checked, 10);
  // Text in the clipped data groups is kept inside the plot areas as well.
  EXPECT_NE(svg.find("<clipPath"), std::string::npos);
}

TEST(CurveFigures, TheMapMarksEveryCaseOnANonSimilarPatch) {
  MapFigureOptions options;
  options.skeleton = "humanoid";
  options.chain = "left_arm";
  options.proportions = "1";
  options.target = R"({"kind": "plane", "center": [0.25, 1.25, 0.3], "size": [0.5, 0.25], "cells": [4, 9]})";
  const auto figure = crowd::tools::map_figure(house_stroke(), options, "house");
  EXPECT_EQ(figure.target_kind, "plane");
  EXPECT_GE(figure.cases[0], 1);  // the node shown
  EXPECT_GT(figure.cases[1], 10); // every crossing of a grid line
  EXPECT_GT(figure.cases[2], 5);  // vertices inside cells
  EXPECT_EQ(figure.marked, figure.cases[0] + figure.cases[1] + figure.cases[2]);
  // On the wall: 0.3 m in front of the character, whose left shoulder is at z = −0.01.
  for (const auto& p : figure.points) EXPECT_NEAR(p.mapped.z, 0.31f, 1e-6f);
  expect_inside_canvas(figure.svg, 1280, 680);
  EXPECT_NE(figure.svg.find(">x (m)<"), std::string::npos);  // a flat figure has axes in metres
  EXPECT_NE(figure.svg.find(" m</text>"), std::string::npos);  // and a scale bar
}

TEST(CurveFigures, FitAndDropAreReportedByTheMap) {
  MapFigureOptions options;
  options.proportions = "elbow=0.4,effector=0.4";  // arm2's joints: a short arm
  options.placement = "rest-effector";
  options.reach = "drop";
  const auto dropped = crowd::tools::map_figure(hand_wave(), options, "wave");
  options.reach = "fit";
  const auto fitted = crowd::tools::map_figure(hand_wave(), options, "wave");
  EXPECT_EQ(fitted.clamped, 0);
  EXPECT_EQ(fitted.dropped, 0);
  EXPECT_EQ(fitted.reach_mode, "fit");
  EXPECT_EQ(dropped.reach_mode, "drop");
  expect_inside_canvas(fitted.svg, 1280, 680);
}

TEST(SvgCanvas, LongTitlesShrinkAndLegendsAndLabelsStayInside) {
  SvgCanvas svg(600, 400, {0.0, 0.0}, {1.0, 1.0});
  svg.title(std::string(300, 'w'));
  svg.legend(std::string(200, 'l'), {});
  svg.label({5.0, -5.0}, "far away label");  // outside the data: kept in the plot area
  svg.polyline({{-100.0, -100.0}, {100.0, 100.0}}, {});
  const std::string out = svg.finish();
  expect_inside_canvas(out, 600, 400);
  const std::smatch title = [&] {
    std::smatch m;
    std::regex_search(out, m, std::regex(R"re(font-weight="bold" fill="#222" font-size="([0-9.]+)">(w*)…?<)re"));
    return m;
  }();
  ASSERT_EQ(title.size(), 3u);
  EXPECT_LE(std::stod(title[1]) * 0.66 * static_cast<double>(title[2].length() + 1), 600.0);
  const auto area = svg.plot_area();
  EXPECT_GT(area.z, area.x);
  EXPECT_LE(area.z, 600.0);
  EXPECT_LE(area.w, 400.0);
}

TEST(SvgCanvas, NiceStepsAreOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(crowd::tools::nice_step(1.0, 5), 0.2);
  EXPECT_DOUBLE_EQ(crowd::tools::nice_step(0.37, 8), 0.05);
  EXPECT_DOUBLE_EQ(crowd::tools::nice_step(2400.0, 6), 500.0);
}

}  // namespace
