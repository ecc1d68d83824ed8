#include "analysis/animation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>

#include "analysis/animation_script.hpp"  // made from animation.js at build time
#include "analysis/markup.hpp"
#include "analysis/ticks.hpp"

namespace solwave::analysis {

namespace {

// A JSON string that is also safe inside <script>: no "</script>", no
// markup, every control character escaped.
std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == '<' || c == '>' || c == '&' || c == 0x7f) {
      out += fmt::format("\\u{:04x}", c);
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

// A number for the page's data: the shortest decimal of its REAL when it
// is one (the program's values are single precision), else of its double
// (a double-precision CSV, a tick step below a REAL's range), none of the
// locale's, and "null" for what JSON cannot hold.
std::string json_number(double value) {
  if (!std::isfinite(value)) return "null";
  const float single = static_cast<float>(value);
  std::string text =
      static_cast<double>(single) == value ? fmt::format("{}", single) : fmt::format("{}", value);
  return text == "-0" ? "0" : text;
}

const char* stroke_name(AnimationStroke stroke) {
  switch (stroke) {
    case AnimationStroke::dotted: return "dotted";
    case AnimationStroke::dashed: return "dashed";
    case AnimationStroke::dash_dot: return "dash-dot";
    case AnimationStroke::solid: break;
  }
  return "solid";
}

void append_base64(std::string& out, const std::vector<std::uint8_t>& bytes) {
  static constexpr char kDigits[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t v = (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += kDigits[(v >> 6) & 63];
    out += kDigits[v & 63];
  }
  if (const std::size_t rest = bytes.size() - i; rest > 0) {
    const std::uint32_t v = (bytes[i] << 16) | (rest == 2 ? bytes[i + 1] << 8 : 0);
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += rest == 2 ? kDigits[(v >> 6) & 63] : '=';
    out += '=';
  }
}

// The run's largest |y| over every frame: the full scale of its 16-bit
// values (1 for a string that never moves).
double amplitude(const AnimationRun& run) {
  double largest = 0;
  for (const std::vector<double>& frame : run.frames)
    for (double y : frame)
      if (std::isfinite(y)) largest = std::max(largest, std::fabs(y));
  return largest > 0 ? largest : 1;
}

// Each y as round(32767 y / amplitude), little-endian; -32768 marks a NaN.
std::vector<std::uint8_t> quantised(const AnimationRun& run, double amp) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(run.frames.size() * run.x.size() * 2);
  for (const std::vector<double>& frame : run.frames)
    for (double y : frame) {
      const long q = std::isfinite(y) ? std::lround(y / amp * 32767.0) : -32768;
      const auto u =
          static_cast<std::uint16_t>(static_cast<std::int16_t>(std::clamp(q, -32768L, 32767L)));
      bytes.push_back(static_cast<std::uint8_t>(u & 0xff));
      bytes.push_back(static_cast<std::uint8_t>(u >> 8));
    }
  return bytes;
}

void check(const Animation& animation) {
  if (animation.frames.empty()) throw AnimationError("no printed timestep to animate");
  if (animation.runs.empty()) throw AnimationError("no run to animate");
  for (const AnimationRun& run : animation.runs) {
    if (run.x.empty()) throw AnimationError("no particle to animate");
    if (run.frames.size() != animation.frames.size())
      throw AnimationError("a run has another number of frames than the animation");
    for (const std::vector<double>& frame : run.frames)
      if (frame.size() != run.x.size())
        throw AnimationError("a frame has another number of particles than its run");
  }
}

constexpr const char* kStyle = R"CSS(
body { font-family: sans-serif; margin: 16px; color: #000; background: #fff; }
h1 { font-size: 18px; margin: 0 0 4px 0; font-weight: normal; }
p.note { font-size: 13px; margin: 0; }
#controls { width: 860px; margin-top: 6px; font-size: 13px; }
#controls button, #controls select { font: inherit; }
#slider { width: 100%; margin: 6px 0 0 0; }
#marks { position: relative; height: 22px; }
#marks .mark { position: absolute; white-space: nowrap; font-size: 11px; padding: 0 2px;
  border: none; border-left: 1px solid #000; background: none; cursor: pointer; }
#frame-label { font-size: 13px; margin-top: 4px; white-space: pre; }
)CSS";

}  // namespace

AnimationScale animation_scale(const Animation& animation) {
  AnimationScale scale;
  bool first_x = true;
  double low = 0, high = 0;  // the axis is always in the range
  for (const AnimationRun& run : animation.runs) {
    for (double x : run.x) {
      if (!std::isfinite(x)) continue;
      scale.x_min = first_x ? x : std::min(scale.x_min, x);
      scale.x_max = first_x ? x : std::max(scale.x_max, x);
      first_x = false;
    }
    for (const std::vector<double>& frame : run.frames)
      for (double y : frame)
        if (std::isfinite(y)) {
          low = std::min(low, y);
          high = std::max(high, y);
        }
  }
  if (!(scale.x_max > scale.x_min)) scale.x_max = scale.x_min + 1;
  const TickedRange y = ticked_range(low, high, 5);
  scale.y_low = y.low;
  scale.y_high = y.high;
  scale.y_step = y.step;
  return scale;
}

std::string render_html(const Animation& animation) {
  check(animation);
  const AnimationScale scale = animation_scale(animation);
  std::string page;
  auto out = std::back_inserter(page);
  fmt::format_to(out,
                 "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                 "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; "
                 "script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data:\">\n"
                 "<title>{}</title>\n<style>{}</style>\n</head>\n<body>\n",
                 markup_text(animation.title), kStyle);
  fmt::format_to(out, "<h1>{}</h1>\n", markup_text(animation.title));
  for (const std::string& note : animation.notes)
    fmt::format_to(out, "<p class=\"note\">{}</p>\n", markup_text(note));
  fmt::format_to(out,
                 "<canvas id=\"string\" width=\"860\" height=\"378\"></canvas>\n"
                 "<div id=\"controls\">\n"
                 "<button id=\"first\" title=\"first frame (Home)\">|&lt;</button>\n"
                 "<button id=\"back\" title=\"one frame back (left arrow)\">&lt;</button>\n"
                 "<button id=\"play\" title=\"play or pause (space)\">play</button>\n"
                 "<button id=\"forward\" title=\"one frame on (right arrow)\">&gt;</button>\n"
                 "<button id=\"last\" title=\"last frame (End)\">&gt;|</button>\n"
                 "<label>speed <select id=\"speed\">"
                 "<option value=\"0.25\">0.25x</option><option value=\"0.5\">0.5x</option>"
                 "<option value=\"1\" selected>1x</option><option value=\"2\">2x</option>"
                 "<option value=\"4\">4x</option><option value=\"8\">8x</option>"
                 "<option value=\"1000\">every screen refresh</option></select></label>\n"
                 " {} frames per second at 1x\n"
                 "<input type=\"range\" id=\"slider\" min=\"0\" max=\"0\" step=\"1\" value=\"0\" "
                 "aria-label=\"frame\">\n"
                 "<div id=\"marks\"></div>\n"
                 "<div id=\"frame-label\"></div>\n"
                 "</div>\n",
                 animation.fps);

  // The data: JSON, with each run's frames as one base64 string, written
  // straight into the page.
  page += "<script type=\"application/json\" id=\"solwave-data\">";
  std::string& data = page;
  data += "{";
  data += "\"fps\":" + std::to_string(animation.fps);
  data += fmt::format(
      ",\"scale\":{{\"xMin\":{},\"xMax\":{},\"xStep\":{},\"yLow\":{},\"yHigh\":{},\"yStep\":{}}}",
      json_number(scale.x_min), json_number(scale.x_max),
      json_number(tick_step(scale.x_max - scale.x_min, 10)), json_number(scale.y_low),
      json_number(scale.y_high), json_number(scale.y_step));
  data += ",\"frames\":[";
  for (std::size_t f = 0; f < animation.frames.size(); ++f) {
    if (f > 0) data += ',';
    std::string t = fmt::format("{:.6g}", animation.frames[f].t);
    data += fmt::format("[{},{}]", animation.frames[f].timestep, json_string(t));
  }
  data += "],\"marks\":[";
  for (std::size_t m = 0; m < animation.marked_timesteps.size(); ++m)
    data += (m > 0 ? "," : "") + std::to_string(animation.marked_timesteps[m]);
  data += "],\"marksLabel\":" + json_string(animation.marks_label);
  data += ",\"runs\":[";
  for (std::size_t r = 0; r < animation.runs.size(); ++r) {
    const AnimationRun& run = animation.runs[r];
    const double amp = amplitude(run);
    if (r > 0) data += ',';
    data += "{\"label\":" + json_string(run.label);
    data += fmt::format(",\"stroke\":\"{}\",\"amplitude\":{},\"x\":[", stroke_name(run.stroke),
                        json_number(amp));
    for (std::size_t i = 0; i < run.x.size(); ++i)
      data += (i > 0 ? "," : "") + json_number(run.x[i]);
    data += "],\"data\":\"";
    append_base64(data, quantised(run, amp));
    data += "\"}";
  }
  data += "]}";
  page += "</script>\n";
  fmt::format_to(out, "<script>\n{}</script>\n</body>\n</html>\n", kAnimationScript);
  return page;
}

}  // namespace solwave::analysis
