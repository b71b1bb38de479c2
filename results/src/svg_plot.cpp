#include "svg_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "html_text.hpp"
#include "sumonav/results/outage_statistics.hpp"

namespace sumonav::results::svg {

namespace {

std::string num(double v) { return html::trimmed(v, 1); }

struct Colour {
  const char* hex;
  const char* name;
};
constexpr Colour kBaselineColour = {"#d62728", "red"};
// Far from the baseline's red, the truth's black, the roads' grey and the outages' yellow.
constexpr std::array<Colour, 8> kPalette = {{{"#1f77b4", "blue"},
                                             {"#2ca02c", "green"},
                                             {"#9467bd", "purple"},
                                             {"#ff7f0e", "orange"},
                                             {"#8c564b", "brown"},
                                             {"#e377c2", "pink"},
                                             {"#17becf", "cyan"},
                                             {"#bcbd22", "olive"}}};

}  // namespace

std::string MethodStyle::stroke(const std::string& width, bool dashed) const {
  const std::string dash = dashed ? dashed_dash() : solid_dash();
  return "stroke=\"" + color + "\" stroke-width=\"" + width + "\"" +
         (dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"");
}

MethodStyle method_style(const std::vector<std::string>& methods, std::string_view id) {
  if (id == kBaselineMethod) return {kBaselineColour.hex, kBaselineColour.name, false};
  std::size_t k = 0;
  for (const std::string& m : methods) {
    if (m == id) break;
    if (m != kBaselineMethod) ++k;
  }
  const Colour& c = kPalette[k % kPalette.size()];
  return {c.hex, c.name, k >= kPalette.size()};
}

std::string colour_phrase(const std::vector<std::string>& methods, const std::string& last_separator) {
  std::string s;
  for (std::size_t i = 0; i < methods.size(); ++i) {
    if (i > 0) s += i + 1 == methods.size() ? last_separator : ", ";
    s += method_label(methods[i]) + " in " + method_style(methods, methods[i]).described();
  }
  return s;
}

std::vector<LegendEntry> method_legend(const std::vector<std::string>& methods) {
  std::vector<LegendEntry> entries;
  for (const std::string& id : methods) {
    const MethodStyle style = method_style(methods, id);
    entries.push_back({method_label(id), style.color, false, style.solid_dash()});
  }
  return entries;
}

double LinearScale::operator()(double v) const noexcept {
  if (d1 == d0) return r0;
  return r0 + (v - d0) * (r1 - r0) / (d1 - d0);
}

double nice_step(double raw) noexcept {
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double nice = f < 1.5 ? 1.0 : f < 3.0 ? 2.0 : f < 7.0 ? 5.0 : 10.0;
  return nice * mag;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double step = nice_step((hi - lo) / std::max(1, target));
  // Integer multiples of the step, so no rounding error accumulates along the axis.
  const double first = std::ceil(lo / step - 1e-9);
  const double last = std::floor(hi / step + 1e-9);
  for (double k = first; k <= last; k += 1.0) ticks.push_back(k * step);
  return ticks;
}

double nice_ceiling(double v, int target) {
  if (!(v > 0.0) || !std::isfinite(v)) return 1.0;
  const double step = nice_step(v / std::max(1, target));
  return std::ceil(v / step - 1e-9) * step;
}

std::string tick_label(double v, double step) {
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  return html::fixed(v, std::clamp(decimals, 0, 6));
}

std::string axes(const PlotArea& a, const LinearScale& x, const std::vector<double>& x_ticks, const LinearScale& y,
                 const std::vector<double>& y_ticks, const std::string& x_title, const std::string& y_title) {
  std::string s = "<g class=\"axes\">";
  s += "<rect x=\"" + num(a.x) + "\" y=\"" + num(a.y) + "\" width=\"" + num(a.w) + "\" height=\"" + num(a.h) +
       "\" fill=\"none\" stroke=\"#888\" stroke-width=\"1\"/>";
  const double x_step = x_ticks.size() > 1 ? x_ticks[1] - x_ticks[0] : 1.0;
  const double y_step = y_ticks.size() > 1 ? y_ticks[1] - y_ticks[0] : 1.0;
  const double bottom = a.y + a.h;
  for (const double t : x_ticks) {
    const double px = x(t);
    s += "<line x1=\"" + num(px) + "\" y1=\"" + num(bottom) + "\" x2=\"" + num(px) + "\" y2=\"" + num(bottom + 4) +
         "\" stroke=\"#888\"/>";
    s += text(px, bottom + 15, tick_label(t, x_step), "text-anchor=\"middle\" class=\"tick\"");
  }
  for (const double t : y_ticks) {
    const double py = y(t);
    s += "<line x1=\"" + num(a.x - 4) + "\" y1=\"" + num(py) + "\" x2=\"" + num(a.x + a.w) + "\" y2=\"" + num(py) +
         "\" stroke=\"#e4e4e4\"/>";
    s += text(a.x - 6, py + 4, tick_label(t, y_step), "text-anchor=\"end\" class=\"tick\"");
  }
  if (!x_title.empty()) s += text(a.x + a.w / 2, bottom + 30, x_title, "text-anchor=\"middle\" class=\"axis-title\"");
  if (!y_title.empty()) {
    const double cx = a.x - 38;
    const double cy = a.y + a.h / 2;
    s += text(cx, cy, y_title,
              "text-anchor=\"middle\" class=\"axis-title\" transform=\"rotate(-90 " + num(cx) + " " + num(cy) + ")\"");
  }
  s += "</g>";
  return s;
}

std::string polyline(const std::vector<std::pair<double, double>>& points, const std::string& attributes) {
  std::string s = "<polyline points=\"";
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) s += ' ';
    s += num(points[i].first) + "," + num(points[i].second);
  }
  s += "\" fill=\"none\" " + attributes + "/>";
  return s;
}

std::string text(double x, double y, const std::string& content, const std::string& attributes) {
  return "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\"" + (attributes.empty() ? "" : " " + attributes) + ">" +
         html::escape(content) + "</text>";
}

std::string open(double width, double height, const std::string& label) {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + num(width) + " " + num(height) + "\" width=\"" +
         num(width) + "\" height=\"" + num(height) + "\" role=\"img\" aria-label=\"" + html::escape(label) + "\">";
}

namespace {
// From one entry's swatch to the next: swatch and gap (20), the label, a gap.
double legend_advance(const LegendEntry& e) { return 32 + 7.0 * static_cast<double>(e.label.size()); }
}  // namespace

std::string legend(double x, double y, const std::vector<LegendEntry>& entries) {
  std::string s = "<g class=\"legend\">";
  double cx = x;
  for (const LegendEntry& e : entries) {
    if (e.dot) {
      s += "<circle cx=\"" + num(cx + 6) + "\" cy=\"" + num(y - 4) + "\" r=\"4\" fill=\"" + e.color + "\"/>";
    } else {
      s += "<line x1=\"" + num(cx) + "\" y1=\"" + num(y - 4) + "\" x2=\"" + num(cx + 16) + "\" y2=\"" + num(y - 4) +
           "\" stroke=\"" + e.color + "\" stroke-width=\"" + (e.dash.empty() ? "3" : "2") + "\"" +
           (e.dash.empty() ? std::string() : " stroke-dasharray=\"" + e.dash + "\"") + "/>";
    }
    s += text(cx + 20, y, e.label);
    cx += legend_advance(e);
  }
  s += "</g>";
  return s;
}

double legend_width(const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return 0.0;
  double w = 0.0;
  for (std::size_t i = 0; i + 1 < entries.size(); ++i) w += legend_advance(entries[i]);
  return w + 20.0 + 5.8 * static_cast<double>(entries.back().label.size());
}

}  // namespace sumonav::results::svg
