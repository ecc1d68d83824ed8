// The figures as SVG, parsed back with libxml2: well-formed, one panel per
// timestep with its label, one point per particle drawn, the same y scale
// in every panel; and a deck draws the same figure as its printout.
#include <gtest/gtest.h>

#include <libxml/parser.h>
#include <libxml/xpath.h>
#include <libxml/xpathInternals.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "analysis/figures.hpp"
#include "analysis/plot_request.hpp"
#include "analysis/svg_plot.hpp"
#include "helpers.hpp"

namespace solwave::analysis::test {
namespace {

struct Polyline {
  std::string css_class;
  std::vector<std::pair<double, double>> points;
};
struct ParsedPanel {
  std::string label;
  std::vector<Polyline> lines;
  double top = 0, height = 0;
};

std::string attribute(xmlNode* node, const char* name) {
  xmlChar* value = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
  std::string text = value ? reinterpret_cast<const char*>(value) : "";
  xmlFree(value);
  return text;
}

// Every node the XPath expression selects under `context`.
std::vector<xmlNode*> select(xmlXPathContext* xpath, xmlNode* context, const char* expression) {
  xpath->node = context;
  std::unique_ptr<xmlXPathObject, void (*)(xmlXPathObject*)> result(
      xmlXPathEvalExpression(reinterpret_cast<const xmlChar*>(expression), xpath),
      xmlXPathFreeObject);
  std::vector<xmlNode*> nodes;
  if (result && result->nodesetval)
    for (int i = 0; i < result->nodesetval->nodeNr; ++i)
      nodes.push_back(result->nodesetval->nodeTab[i]);
  return nodes;
}

// Parses the SVG strictly (any error fails the test) into its panels.
std::vector<ParsedPanel> parse_svg(const std::string& svg) {
  std::unique_ptr<xmlDoc, void (*)(xmlDoc*)> doc(
      xmlReadMemory(svg.data(), static_cast<int>(svg.size()), "figure.svg", nullptr,
                    XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING),
      xmlFreeDoc);
  EXPECT_TRUE(doc) << "not well-formed XML";
  if (!doc) return {};
  xmlNode* root = xmlDocGetRootElement(doc.get());
  EXPECT_STREQ(reinterpret_cast<const char*>(root->name), "svg");
  std::unique_ptr<xmlXPathContext, void (*)(xmlXPathContext*)> xpath(xmlXPathNewContext(doc.get()),
                                                                     xmlXPathFreeContext);
  xmlXPathRegisterNs(xpath.get(), reinterpret_cast<const xmlChar*>("s"),
                     reinterpret_cast<const xmlChar*>("http://www.w3.org/2000/svg"));
  std::vector<ParsedPanel> panels;
  for (xmlNode* g : select(xpath.get(), root, "//s:g[@class='panel']")) {
    ParsedPanel panel;
    for (xmlNode* text : select(xpath.get(), g, "s:text[@class='label']")) {
      xmlChar* content = xmlNodeGetContent(text);
      panel.label = reinterpret_cast<const char*>(content);
      xmlFree(content);
    }
    for (xmlNode* rect : select(xpath.get(), g, "s:rect")) {
      panel.top = std::stod(attribute(rect, "y"));
      panel.height = std::stod(attribute(rect, "height"));
    }
    for (xmlNode* line : select(xpath.get(), g, "s:polyline")) {
      Polyline polyline;
      polyline.css_class = attribute(line, "class");
      std::istringstream points(attribute(line, "points"));
      double x, y;
      char comma;
      while (points >> x >> comma >> y) polyline.points.emplace_back(x, y);
      panel.lines.push_back(polyline);
    }
    panels.push_back(panel);
  }
  return panels;
}

std::string figure_svg(const Series& series, int figure) {
  PlotRequest request;
  request.figure = figure;
  std::vector<std::string> warnings;
  const std::string svg = render_svg(make_plot(series, request, warnings));
  // A printout's DX (F5.3) may be coarse; a deck's is exact: nothing to say.
  if (series.kind == InputKind::deck) {
    EXPECT_TRUE(warnings.empty()) << warnings.front();
  }
  return svg;
}

TEST(Svg, EachFigureHasAPanelPerTimestepAndAPointPerParticle) {
  for (const Figure& figure : figures()) {
    SCOPED_TRACE(figure.number);
    const Series series = deck_series(std::string(figure.deck, 0, 5));
    const auto panels = parse_svg(figure_svg(series, figure.number));
    ASSERT_EQ(panels.size(), figure.timesteps.size());
    const std::size_t points =
        static_cast<std::size_t>(figure.last_particle - figure.first_particle + 1);
    for (std::size_t p = 0; p < panels.size(); ++p) {
      EXPECT_EQ(panels[p].label, "t" + std::to_string(figure.timesteps[p]));
      ASSERT_EQ(panels[p].lines.size(), static_cast<std::size_t>(figure.runs));
      EXPECT_EQ(panels[p].lines[0].css_class, "curve solid");
      for (const Polyline& line : panels[p].lines) EXPECT_EQ(line.points.size(), points);
      if (figure.runs == 2) {
        EXPECT_EQ(panels[p].lines[1].css_class, "curve dotted");
      }
    }
  }
}

TEST(Svg, EveryPanelHasTheSameYScaleAndXRange) {
  const Series series = deck_series("fig06");
  const auto panels = parse_svg(figure_svg(series, 6));
  ASSERT_EQ(panels.size(), 8u);
  const RunSeries& run = series.runs[0];
  // The page distance between two particles' y is the same in every panel:
  // (px of P50 - px of P25) / (y of P50 - y of P25) is one number.
  double scale = 0, first_y = 1;
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const Snapshot& s = *run.find(std::vector<int>{195, 215, 220, 225, 230, 245, 255, 300}[p]);
    const auto& points = panels[p].lines[0].points;
    EXPECT_DOUBLE_EQ(panels[p].height, panels[0].height);
    EXPECT_NEAR(points.front().first, 64, 1e-9);  // x = 0.5 at the left edge
    EXPECT_NEAR(points.back().first, 836, 1e-9);  // x = 1.5 at the right
    const double page = points[25].second - points[0].second;
    const double y = s.y[50] - s.y[25];
    if (p == 0) scale = page / y, first_y = y;
    // Each point is rounded to 0.01 px: page is within 0.01 px, in this
    // panel and in the first.
    EXPECT_NEAR(page / y, scale, 0.01 / std::abs(y) + 0.01 / std::abs(first_y) * 1.0001)
        << "panel " << p;
  }
  EXPECT_LT(scale, 0);  // up on the page is up in y
}

TEST(Svg, WithoutAFigureEveryPrintedTimestepAndParticle) {
  const Series series = deck_series("fig04");
  PlotRequest request;
  std::vector<std::string> warnings;
  auto panels = parse_svg(render_svg(make_plot(series, request, warnings)));
  ASSERT_EQ(panels.size(), 16u);  // two runs, t0 .. t350 by 50
  EXPECT_EQ(panels[0].label, "run 1, t0");
  EXPECT_EQ(panels[15].label, "run 2, t350");
  EXPECT_EQ(panels[0].lines[0].points.size(), 101u);

  request.timesteps = {100, 350};
  request.first_particle = 25;
  request.last_particle = 75;
  request.run = 2;
  panels = parse_svg(render_svg(make_plot(series, request, warnings)));
  ASSERT_EQ(panels.size(), 2u);
  EXPECT_EQ(panels[1].label, "t350");
  EXPECT_EQ(panels[1].lines[0].points.size(), 51u);

  request = PlotRequest{};
  request.overlay = true;
  request.timesteps = {350};
  panels = parse_svg(render_svg(make_plot(series, request, warnings)));
  ASSERT_EQ(panels.size(), 1u);
  EXPECT_EQ(panels[0].lines.size(), 2u);
}

TEST(Svg, AsterisksBreakTheLine) {
  Plot plot;
  plot.x_min = 0;
  plot.x_max = 1;
  Curve curve;
  curve.x = {0, 0.25, 0.5, 0.75, 1};
  curve.y = {0, 0.1, std::nan(""), 0.2, 0};
  plot.panels.push_back(Panel{"t5", {curve}});
  const auto panels = parse_svg(render_svg(plot));
  ASSERT_EQ(panels.size(), 1u);
  ASSERT_EQ(panels[0].lines.size(), 2u);
  EXPECT_EQ(panels[0].lines[0].points.size(), 2u);
  EXPECT_EQ(panels[0].lines[1].points.size(), 2u);
}

TEST(Svg, TheYRangeIsWholeTicksAroundTheDataAndTheAxis) {
  Plot plot;
  Curve curve;
  curve.x = {0, 1, 2};
  curve.y = {0, 0.712, -0.107};
  plot.panels.push_back(Panel{"t215", {curve}});
  const YRange range = y_range(plot);
  EXPECT_DOUBLE_EQ(range.step, 0.2);
  EXPECT_NEAR(range.low, -0.2, 1e-12);
  EXPECT_NEAR(range.high, 0.8, 1e-12);
}

// A deck is drawn from the values the program computes, its printout from
// the same values printed to five decimals: the same panels and points, each
// within a hundredth of a pixel and the printing's rounding.
TEST(Svg, ADeckAndItsPrintoutsDrawTheSameFigure) {
  for (const Figure& figure : figures()) {
    SCOPED_TRACE(figure.number);
    const std::string name(figure.deck, 0, 5);
    const auto from_deck = parse_svg(figure_svg(deck_series(name), figure.number));
    ASSERT_EQ(from_deck.size(), figure.timesteps.size());
    for (const char* dialect : {"gfortran", "f2c"}) {
      const auto printed = parse_svg(figure_svg(golden_series(dialect, name), figure.number));
      ASSERT_EQ(printed.size(), from_deck.size());
      for (std::size_t p = 0; p < printed.size(); ++p) {
        EXPECT_EQ(printed[p].label, from_deck[p].label);
        ASSERT_EQ(printed[p].lines.size(), from_deck[p].lines.size());
        for (std::size_t l = 0; l < printed[p].lines.size(); ++l) {
          const auto& a = printed[p].lines[l].points;
          const auto& b = from_deck[p].lines[l].points;
          ASSERT_EQ(a.size(), b.size());
          for (std::size_t i = 0; i < a.size(); ++i) {
            EXPECT_NEAR(a[i].first, b[i].first, 0.011);
            EXPECT_NEAR(a[i].second, b[i].second, 0.02);
          }
        }
      }
    }
  }
}

TEST(Svg, RequestsTheInputCannotServe) {
  const Series series = deck_series("fig06");
  std::vector<std::string> warnings;
  PlotRequest request;
  request.figure = 8;  // t350 .. t480: fig06 stops at t300
  EXPECT_THROW(make_plot(series, request, warnings), PlotError);
  request.figure = 4;  // two runs
  EXPECT_THROW(make_plot(series, request, warnings), PlotError);
  request.figure = 7;  // the same timesteps, eps and dt: drawn, and told which figure it is
  warnings.clear();
  EXPECT_NO_THROW(make_plot(series, request, warnings));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("it is not the figure's run (it is figure 6's run)"),
            std::string::npos)
      << warnings[0];
  request = PlotRequest{};
  request.first_particle = 90;
  request.last_particle = 101;  // P100 is the last
  EXPECT_THROW(make_plot(series, request, warnings), PlotError);
  request = PlotRequest{};
  request.timesteps = {7};
  EXPECT_THROW(make_plot(series, request, warnings), PlotError);
  request = PlotRequest{};
  request.run = 2;
  EXPECT_THROW(make_plot(series, request, warnings), PlotError);

  // Figure 6's timesteps from Figure 1's linear run: drawn, with a warning.
  request = PlotRequest{};
  request.figure = 6;
  warnings.clear();
  EXPECT_NO_THROW(make_plot(deck_series("fig01"), request, warnings));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "figure 6 is eps = 0.02, dt = 0.001; run 1 of the input has eps = 0, "
            "dt = 0.001 (it is figure 1's run)");
}

TEST(Svg, EveryRunSkipsThoseWithoutAString) {
  // edges.deck: N = 1, 1, 0, -2, then strings of 2 to 150 particles.
  const Series series = deck_series("edges");
  std::vector<std::string> warnings;
  const Plot plot = make_plot(series, PlotRequest{}, warnings);
  ASSERT_GE(warnings.size(), 4u);
  EXPECT_EQ(warnings[3], "run 4 has N = -2: no string to draw");
  const auto panels = parse_svg(render_svg(plot));
  EXPECT_FALSE(panels.empty());
  EXPECT_DOUBLE_EQ(plot.x_min, 0);
  PlotRequest one;
  one.run = 4;
  EXPECT_THROW(make_plot(series, one, warnings), PlotError);
}

TEST(Svg, ParsesLists) {
  EXPECT_EQ(parse_timesteps("15,100,200"), (std::vector<int>{15, 100, 200}));
  EXPECT_EQ(parse_particles("25:75"), (std::pair<int, int>{25, 75}));
  EXPECT_THROW(parse_timesteps("15,,200"), PlotError);
  EXPECT_THROW(parse_timesteps("15x"), PlotError);
  EXPECT_THROW(parse_particles("75:25"), PlotError);
  EXPECT_THROW(parse_particles("25"), PlotError);
}

}  // namespace
}  // namespace solwave::analysis::test
