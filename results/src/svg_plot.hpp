#pragma once
// Small building blocks of the report's SVG figures: linear scales, "nice" ticks, axes,
// polylines and legends. Coordinates are SVG user units (CSS pixels at 100 % zoom), y down.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sumonav::results::svg {

/// Colours shared by every figure.
inline constexpr const char* kColorTruth = "#222222";
inline constexpr const char* kColorRoad = "#d0d0d0";
inline constexpr const char* kColorOutage = "#ffcc33";

/// The stroke-dasharray of dashed lines (the 95th-percentile curves, guide lines).
inline constexpr const char* kDash = "5 3";
/// Dotted and dash-dotted: the solid and dashed curves of a method beyond the palette.
inline constexpr const char* kDot = "1.5 2.5";
inline constexpr const char* kDashDot = "6 2 1.5 2";

/// How a method is drawn, the same in every figure.
struct MethodStyle {
  std::string color;       ///< stroke and fill
  std::string color_name;  ///< for captions: "red", "blue", ...
  /// Beyond the palette colours repeat, so such a method's curves are dotted (its dashed
  /// ones dash-dotted) and its bars half transparent.
  bool alternate = false;
  /// The stroke-dasharray of its main curves ("" solid) and of its dashed ones.
  std::string solid_dash() const { return alternate ? kDot : ""; }
  std::string dashed_dash() const { return alternate ? kDashDot : kDash; }
  /// Attributes of a curve `width` wide: stroke, stroke-width and, unless solid, its dasharray.
  std::string stroke(const std::string& width, bool dashed = false) const;
  /// "red", "dotted blue", ...
  std::string described() const { return alternate ? "dotted " + color_name : color_name; }
};

/// The style of method `id`, one of `methods` (the methods run): kBaselineMethod red, the
/// others in their order blue, green, purple, orange, brown, pink, cyan, olive, then the same
/// colours again as alternates. Whether the baseline ran or not, the first other method is
/// blue, so a method keeps its look in runs of other method sets as far as can be.
MethodStyle method_style(const std::vector<std::string>& methods, std::string_view id);

/// "KF in red and KF-PCI in blue": each method's label and colour, the last joined by
/// `last_separator` (" and ", ", ").
std::string colour_phrase(const std::vector<std::string>& methods, const std::string& last_separator);

/// Maps [d0, d1] onto [r0, r1] linearly (d0 == d1 maps everything onto r0).
struct LinearScale {
  double d0 = 0.0, d1 = 1.0, r0 = 0.0, r1 = 1.0;
  double operator()(double v) const noexcept;
};

/// A 1, 2 or 5 times a power of ten close to `raw` (raw > 0).
double nice_step(double raw) noexcept;

/// Multiples of a nice step inside [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target);

/// The smallest multiple of nice_step(v / target) at or above v: the top of an axis starting at
/// 0 that shows v. Returns 1 for a v that is not positive and finite.
double nice_ceiling(double v, int target);

/// A tick label for `v` with as many decimals as `step` needs.
std::string tick_label(double v, double step);

/// The rectangle a chart plots into.
struct PlotArea {
  double x = 0.0, y = 0.0, w = 0.0, h = 0.0;
};

/// A frame around `area` with ticks, tick labels and axis titles (escaped here).
std::string axes(const PlotArea& area, const LinearScale& x, const std::vector<double>& x_ticks, const LinearScale& y,
                 const std::vector<double>& y_ticks, const std::string& x_title, const std::string& y_title);

/// A <polyline> through `points` (already in user units) with the given extra attributes.
std::string polyline(const std::vector<std::pair<double, double>>& points, const std::string& attributes);

/// `<text>` at (x, y) with escaped content and extra attributes.
std::string text(double x, double y, const std::string& content, const std::string& attributes = "");

/// The opening tag of a figure's <svg> of the given size, with an accessible label.
std::string open(double width, double height, const std::string& label);

/// One legend entry: a colour swatch (line, dashed line or dot) and its label.
struct LegendEntry {
  std::string label;
  std::string color;
  bool dot = false;
  std::string dash;  ///< the line's stroke-dasharray; "" for a solid line
};

/// A horizontal legend starting at (x, y); returns the markup.
std::string legend(double x, double y, const std::vector<LegendEntry>& entries);

/// About how far legend() reaches to the right of its x (to the end of the last label, at
/// about 5.8 px per character of the 11 px text), so a figure can be made wide enough.
double legend_width(const std::vector<LegendEntry>& entries);

/// The legend entries of `methods`, one line swatch each.
std::vector<LegendEntry> method_legend(const std::vector<std::string>& methods);

}  // namespace sumonav::results::svg
