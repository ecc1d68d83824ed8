#include "analysis/svg_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>

#include "analysis/markup.hpp"
#include "analysis/ticks.hpp"

namespace solwave::analysis {

namespace {

// The page, in px.
constexpr double kWidth = 860, kLeft = 64, kRight = 24;
constexpr double kPlotWidth = kWidth - kLeft - kRight;
// A panel is 150 px high; a figure of one panel (4 and 5) gets 300. Each
// panel's label stands above its frame, clear of the curve.
constexpr double kPanelHeight = 150, kSinglePanelHeight = 300, kPanelGap = 26;
constexpr double kTitleLine = 30, kNoteLine = 18, kBottom = 56;

// A tick's label: k steps from zero, as "0.25" or "-0.1".
std::string tick_label(long k, double step) {
  std::string label = fmt::format("{:.6g}", static_cast<double>(k) * step);
  return label == "-0" ? "0" : label;
}

std::string dash(Stroke stroke) {
  switch (stroke) {
    case Stroke::dotted: return R"( stroke-dasharray="1.5 2.5")";
    case Stroke::dashed: return R"( stroke-dasharray="6 3")";
    case Stroke::solid: return "";
  }
  // A long dash and n - 2 dots.
  std::string pattern = "10 3";
  for (int i = 2; i < static_cast<int>(stroke); ++i) pattern += " 1.5 3";
  return fmt::format(R"( stroke-dasharray="{}")", pattern);
}

std::string stroke_name(Stroke stroke) {
  switch (stroke) {
    case Stroke::dotted: return "dotted";
    case Stroke::dashed: return "dashed";
    case Stroke::solid: return "solid";
  }
  return fmt::format("dash-dot-{}", static_cast<int>(stroke) - 2);
}

// The report style's marks, each drawn about its point in a box of 6 x 6
// px: the filled and the open ones alternate, so that neighbours in an
// overlay differ most.
constexpr const char* kMarkShapes[kMarks] = {
    R"(<circle r="2" fill="#000"/>)",
    R"(<circle r="2.2" fill="#fff" stroke="#000" stroke-width="1"/>)",
    R"(<path d="M-2.2 -2.2L2.2 2.2M-2.2 2.2L2.2 -2.2" stroke="#000" stroke-width="0.9"/>)",
    R"(<path d="M-2.6 0H2.6M0 -2.6V2.6" stroke="#000" stroke-width="0.9"/>)",
    R"(<path d="M-1.9 -1.9h3.8v3.8h-3.8Z" fill="#fff" stroke="#000" stroke-width="0.8"/>)",
    R"(<path d="M-1.9 -1.9h3.8v3.8h-3.8Z" fill="#000"/>)",
    R"(<path d="M0 -2.4L2.2 1.6H-2.2Z" fill="#fff" stroke="#000" stroke-width="0.8"/>)",
    R"(<path d="M0 -2.4L2.2 1.6H-2.2Z" fill="#000"/>)",
    R"(<path d="M0 -2.6L2.6 0L0 2.6L-2.6 0Z" fill="#fff" stroke="#000" stroke-width="0.8"/>)",
    R"(<path d="M0 -2.6L2.6 0L0 2.6L-2.6 0Z" fill="#000"/>)",
    R"(<path d="M-2.6 0H2.6M0 -2.6V2.6M-1.8 -1.8L1.8 1.8M-1.8 1.8L1.8 -1.8" stroke="#000" stroke-width="0.8"/>)",
    R"(<path d="M0 2.4L2.2 -1.6H-2.2Z" fill="#fff" stroke="#000" stroke-width="0.8"/>)",
};
constexpr const char* kMarkWords[kMarks] = {"dots",           "open circles",
                                            "crosses",        "pluses",
                                            "open squares",   "squares",
                                            "open triangles", "triangles",
                                            "open diamonds",  "diamonds",
                                            "asterisks",      "open inverted triangles"};

int mark_of(Stroke stroke) {
  const int n = static_cast<int>(stroke);
  return n >= 0 && n < kMarks ? n : 0;
}

}  // namespace

std::string mark_words(Stroke stroke) { return kMarkWords[mark_of(stroke)]; }

std::string run_look(Stroke stroke, FigureStyle style) {
  if (style == FigureStyle::report) return stroke_words(stroke) + ", " + mark_words(stroke);
  return stroke_words(stroke);
}

std::string stroke_words(Stroke stroke) {
  const int n = static_cast<int>(stroke);
  if (n < 3) return stroke_name(stroke);
  return fmt::format("dash and {} dot{}", n - 2, n == 3 ? "" : "s");
}

YRange y_range(const Plot& plot) {
  double low = 0, high = 0;  // the axis is always in the range
  for (const Panel& panel : plot.panels)
    for (const Curve& curve : panel.curves)
      for (std::size_t i = 0; i < curve.y.size(); ++i)
        if (std::isfinite(curve.y[i]) && curve.x[i] >= plot.x_min && curve.x[i] <= plot.x_max) {
          low = std::min(low, curve.y[i]);
          high = std::max(high, curve.y[i]);
        }
  return ticked_range(low, high, 5);
}

namespace {

// Where things go on the page, shared by the parts of the figure.
struct Layout {
  const Plot& plot;
  bool report;  // the report's style
  YRange yr;
  double x_span, x_step;
  double header;        // above the first panel
  double panel_height;  // each panel's
  TickIndices x_ticks, y_ticks;
  std::size_t panels;

  explicit Layout(const Plot& p)
      : plot(p),
        report(p.style == FigureStyle::report),
        yr(y_range(p)),
        x_span(p.x_max > p.x_min ? p.x_max - p.x_min : 1),
        x_step(tick_step(x_span, 10)),
        header(kTitleLine + kNoteLine * static_cast<double>(p.notes.size() + p.legend.size()) + 30),
        panel_height(p.panels.size() == 1 ? kSinglePanelHeight : kPanelHeight),
        x_ticks(tick_indices(p.x_min, p.x_max, x_step)),
        y_ticks(tick_indices(yr.low, yr.high, yr.step)),
        panels(p.panels.size()) {}

  double px(double x) const { return kLeft + (x - plot.x_min) / x_span * kPlotWidth; }
  // The bottom of the last panel.
  double bottom() const {
    const double n = static_cast<double>(panels);
    return header + n * panel_height + (panels > 0 ? n - 1 : 0) * kPanelGap;
  }
};

using Out = std::back_insert_iterator<std::string>;

// The title, the notes and the markers every vertex of a curve carries.
void write_head(Out out, const Layout& at) {
  const Plot& plot = at.plot;
  fmt::format_to(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  fmt::format_to(out,
                 "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.0f}\" height=\"{1:.0f}\" "
                 "viewBox=\"0 0 {0:.0f} {1:.0f}\" font-family=\"Helvetica, Arial, sans-serif\">\n",
                 kWidth, std::ceil(at.bottom() + kBottom));
  fmt::format_to(out, "<title>{}</title>\n", markup_text(plot.title));
  if (std::any_of(plot.panels.begin(), plot.panels.end(), [](const Panel& panel) {
        return std::any_of(panel.curves.begin(), panel.curves.end(),
                           [](const Curve& c) { return c.sampled; });
      }))
    fmt::format_to(out,
                   "<desc>More particles than pixel columns: each curve of class \"sampled\" "
                   "keeps only the lowest and the highest point of each of the {} pixel columns, "
                   "in the string's order, so every extreme is drawn; it has no particle "
                   "dots.</desc>\n",
                   kPlotColumns);
  if (at.report) {
    // The particles: each run's mark at every vertex of its line, as many
    // marks as the plot has runs.
    int marks = 1;
    for (const Panel& panel : plot.panels)
      for (const Curve& curve : panel.curves) marks = std::max(marks, mark_of(curve.stroke) + 1);
    for (const auto& [stroke, text] : plot.legend) marks = std::max(marks, mark_of(stroke) + 1);
    fmt::format_to(out, "<defs>\n");
    for (int m = 0; m < marks; ++m)
      fmt::format_to(out,
                     "<marker id=\"mark-{}\" viewBox=\"-3 -3 6 6\" markerWidth=\"6\" "
                     "markerHeight=\"6\" markerUnits=\"userSpaceOnUse\">{}</marker>\n",
                     m, kMarkShapes[m]);
    fmt::format_to(out, "</defs>\n");
  } else {
    // The particles: a dot at every vertex of a line; open for a dotted line.
    fmt::format_to(
        out,
        "<defs>\n"
        "<marker id=\"point\" viewBox=\"-2 -2 4 4\" markerWidth=\"4\" markerHeight=\"4\" "
        "markerUnits=\"userSpaceOnUse\"><circle r=\"1.6\" fill=\"#000\"/></marker>\n"
        "<marker id=\"open-point\" viewBox=\"-2 -2 4 4\" markerWidth=\"4\" "
        "markerHeight=\"4\" markerUnits=\"userSpaceOnUse\"><circle r=\"1.4\" "
        "fill=\"#fff\" stroke=\"#000\" stroke-width=\"0.6\"/></marker>\n"
        "</defs>\n");
  }
  fmt::format_to(out, "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>\n");
  fmt::format_to(
      out, "<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\" font-size=\"18\">{}</text>\n",
      kWidth / 2, kTitleLine - 6, markup_text(plot.title));
  for (std::size_t i = 0; i < plot.notes.size(); ++i)
    fmt::format_to(
        out, "<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\" font-size=\"13\">{}</text>\n",
        kWidth / 2, kTitleLine + kNoteLine * static_cast<double>(i + 1) - 4,
        markup_text(plot.notes[i]));
}

// The legend of an overlay of more than three runs: each stroke drawn (in
// the report's style with its mark on it).
void write_legend(Out out, const Layout& at) {
  const Plot& plot = at.plot;
  for (std::size_t i = 0; i < plot.legend.size(); ++i) {
    const double y = kTitleLine + kNoteLine * static_cast<double>(plot.notes.size() + i + 1) - 8;
    const Stroke stroke = plot.legend[i].first;
    if (at.report)
      fmt::format_to(out,
                     "<g class=\"legend\"><polyline points=\"{:.2f},{:.2f} {:.2f},{:.2f} "
                     "{:.2f},{:.2f}\" fill=\"none\" stroke=\"#000\" stroke-width=\"1\"{} "
                     "marker-mid=\"url(#mark-{})\"/><text x=\"{:.2f}\" y=\"{:.2f}\" "
                     "font-size=\"13\">{}: {}</text></g>\n",
                     kWidth / 2 - 150, y, kWidth / 2 - 120, y, kWidth / 2 - 90, y, dash(stroke),
                     mark_of(stroke), kWidth / 2 - 80, y + 4, markup_text(plot.legend[i].second),
                     run_look(stroke, plot.style));
    else
      fmt::format_to(out,
                     "<g class=\"legend\"><line x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" "
                     "y2=\"{:.2f}\" stroke=\"#000\" stroke-width=\"1.1\"{}/><text x=\"{:.2f}\" "
                     "y=\"{:.2f}\" font-size=\"13\">{}: {}</text></g>\n",
                     kWidth / 2 - 150, y, kWidth / 2 - 90, y, dash(stroke), kWidth / 2 - 80, y + 4,
                     markup_text(plot.legend[i].second), stroke_words(stroke));
  }
}

// One curve, a polyline per unbroken stretch of its points.
template <class Py>
void write_curve(Out out, const Layout& at, const Curve& curve, Py py) {
  const char* width = at.report ? "1" : "1.1";
  const std::string marker =
      at.report ? fmt::format("mark-{}", mark_of(curve.stroke))
                : std::string(curve.stroke == Stroke::dotted ? "open-point" : "point");
  std::string points;
  auto flush = [&] {
    if (points.empty()) return;
    if (curve.sampled)
      fmt::format_to(out,
                     "<polyline class=\"curve {0} sampled\" points=\"{1}\" fill=\"none\" "
                     "stroke=\"#000\" stroke-width=\"{3}\"{2}/>\n",
                     stroke_name(curve.stroke), points, dash(curve.stroke), width);
    else
      fmt::format_to(out,
                     "<polyline class=\"curve {0}\" points=\"{1}\" fill=\"none\" stroke=\"#000\" "
                     "stroke-width=\"{4}\"{2} marker-start=\"url(#{3})\" marker-mid=\"url(#{3})\" "
                     "marker-end=\"url(#{3})\"/>\n",
                     stroke_name(curve.stroke), points, dash(curve.stroke), marker, width);
    points.clear();
  };
  for (std::size_t i = 0; i < curve.x.size(); ++i) {
    if (!std::isfinite(curve.y[i])) {
      flush();
      continue;
    }
    if (!points.empty()) points += ' ';
    points += fmt::format("{:.2f},{:.2f}", at.px(curve.x[i]), py(curve.y[i]));
  }
  flush();
}

// Panel p: its frame or axes, ticks, labels and curves.
void write_panel(Out out, const Layout& at, std::size_t p) {
  const Panel& panel = at.plot.panels[p];
  const YRange& yr = at.yr;
  const double top = at.header + static_cast<double>(p) * (at.panel_height + kPanelGap);
  const double panel_height = at.panel_height;
  auto py = [&](double y) { return top + (yr.high - y) / (yr.high - yr.low) * panel_height; };
  auto px = [&](double x) { return at.px(x); };
  fmt::format_to(out, "<g class=\"panel\" id=\"panel-{}\">\n", p + 1);
  std::string ticks;
  if (at.report) {
    // A line drawing's axes: y up the left side, x along y = 0, each
    // lettered at its end; ticks out of the y axis and under the x axis.
    fmt::format_to(out,
                   "<path class=\"axes\" d=\"M{0:.2f} {1:.2f}V{2:.2f}M{0:.2f} {3:.2f}H{4:.2f}\" "
                   "fill=\"none\" stroke=\"#000\" stroke-width=\"0.8\"/>\n",
                   kLeft, top, top + panel_height, py(0), kLeft + kPlotWidth);
    for (long k = at.y_ticks.first; k <= at.y_ticks.last; ++k)
      ticks += fmt::format("M{:.2f} {:.2f}h-5", kLeft, py(static_cast<double>(k) * yr.step));
    for (long k = at.x_ticks.first; k <= at.x_ticks.last; ++k)
      ticks += fmt::format("M{:.2f} {:.2f}v4", px(static_cast<double>(k) * at.x_step), py(0));
  } else {
    fmt::format_to(
        out,
        "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\" fill=\"none\" "
        "stroke=\"#000\" stroke-width=\"0.8\"/>\n",
        kLeft, top, kPlotWidth, panel_height);
    fmt::format_to(out,
                   "<line class=\"axis\" x1=\"{:.2f}\" y1=\"{:.2f}\" x2=\"{:.2f}\" y2=\"{:.2f}\" "
                   "stroke=\"#999\" stroke-width=\"0.6\"/>\n",
                   kLeft, py(0), kLeft + kPlotWidth, py(0));
    // Ticks: y on the left with labels, x along the bottom.
    for (long k = at.y_ticks.first; k <= at.y_ticks.last; ++k)
      ticks += fmt::format("M{:.2f} {:.2f}h5", kLeft, py(static_cast<double>(k) * yr.step));
    for (long k = at.x_ticks.first; k <= at.x_ticks.last; ++k)
      ticks += fmt::format("M{:.2f} {:.2f}v-5", px(static_cast<double>(k) * at.x_step),
                           top + panel_height);
  }
  fmt::format_to(out, "<path d=\"{}\" stroke=\"#000\" stroke-width=\"0.8\"/>\n", ticks);
  const double label_gap = at.report ? 8 : 4;
  for (long k = at.y_ticks.first; k <= at.y_ticks.last; ++k)
    fmt::format_to(
        out, "<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"end\" font-size=\"11\">{}</text>\n",
        kLeft - label_gap, py(static_cast<double>(k) * yr.step) + 4, tick_label(k, yr.step));
  if (at.report) {
    fmt::format_to(out,
                   "<text class=\"letter\" x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\" "
                   "font-family=\"serif\" font-style=\"italic\" font-size=\"14\">y</text>\n",
                   kLeft, top - 5);
    fmt::format_to(out,
                   "<text class=\"letter\" x=\"{:.2f}\" y=\"{:.2f}\" font-family=\"serif\" "
                   "font-style=\"italic\" font-size=\"14\">x</text>\n",
                   kLeft + kPlotWidth + 5, py(0) + 4);
    fmt::format_to(out,
                   "<text class=\"label\" x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"end\" "
                   "font-size=\"14\">{}</text>\n",
                   kLeft + kPlotWidth, top - 6, markup_text(panel.label));
  } else {
    fmt::format_to(out,
                   "<text class=\"label\" x=\"{:.2f}\" y=\"{:.2f}\" font-size=\"14\">{}</text>\n",
                   kLeft + 2, top - 6, markup_text(panel.label));
  }
  for (const Curve& curve : panel.curves) write_curve(out, at, curve, py);
  fmt::format_to(out, "</g>\n");
}

// The x labels under the last panel.
void write_foot(Out out, const Layout& at) {
  const double bottom = at.bottom();
  for (long k = at.x_ticks.first; k <= at.x_ticks.last; ++k)
    fmt::format_to(
        out, "<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\" font-size=\"11\">{}</text>\n",
        at.px(static_cast<double>(k) * at.x_step), bottom + 16, tick_label(k, at.x_step));
  if (!at.report)  // the report's style letters each panel's axis instead
    fmt::format_to(
        out, "<text x=\"{:.2f}\" y=\"{:.2f}\" text-anchor=\"middle\" font-size=\"13\">x</text>\n",
        kLeft + kPlotWidth / 2, bottom + 40);
  fmt::format_to(out, "</svg>\n");
}

}  // namespace

std::string render_svg(const Plot& plot) {
  const Layout at(plot);
  std::string svg;
  auto out = std::back_inserter(svg);
  write_head(out, at);
  write_legend(out, at);
  for (std::size_t p = 0; p < at.panels; ++p) write_panel(out, at, p);
  write_foot(out, at);
  return svg;
}

}  // namespace solwave::analysis
