#pragma once
// What every campaign figure's gnuplot script shares, so that they read as one paper's figures:
// the terminal (SVG or PDF, chosen when gnuplot runs), fixed panel margins (plot areas that line
// up whatever their tick labels' widths), one style per run, and axis units scaled so that one
// axis has one tick format (mm, not 0.001 beside 1e-05).
#include <cmath>
#include <sstream>
#include <string>

namespace freefloat::experiment_detail {

/// A number as a title shows it: 600, 0.5 (not 600.000000).
inline std::string number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

/// `text` as a gnuplot string in single quotes (a quote in it doubled), enhanced text's
/// subscripts and all: set names and variants' names come from the user's files.
/// A space right after a sub- or superscript (p_x (kg m/s)) is written as enhanced text's
/// invisible "&{i}": SVG renderers drop a text span's leading space.
inline std::string quoted(const std::string& text) {
  std::string out = "'";
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    out += ch == '\'' ? std::string("''") : std::string(1, ch);
    if ((ch != '_' && ch != '^') || i + 1 >= text.size()) continue;
    std::size_t end = i + 1;  // the script's last character
    if (text[end] == '{') end = std::min(text.find('}', end), text.size() - 1);
    out += text.substr(i + 1, end - i);
    i = end;
    if (i + 1 < text.size() && text[i + 1] == ' ') out += "&{i}", ++i;
  }
  return out + "'";
}

/// The script's head: `figure_format` ('svg' unless gnuplot is run with -e "figure_format='pdf'")
/// picks the terminal and NAME.svg or NAME.pdf. PDF at 1 in per 140 px (900 px: a page's 6.4 in
/// text width) in an 8 pt font, so that it is printed at its size.
inline std::string figureHead(const std::string& name, int width_px, int height_px) {
  std::ostringstream s;
  s << "# Redraw: gnuplot " << name << ".gp (SVG), or gnuplot -e \"figure_format='pdf'\" " << name
    << ".gp\nif (!exists('figure_format')) figure_format = 'svg'\n"
    << "if (figure_format eq 'pdf') {\n  set terminal pdfcairo size " << width_px / 140.0 << "in,"
    << height_px / 140.0 << "in enhanced font 'Sans,8' linewidth 1\n  set output '" << name
    << ".pdf'\n} else {\n  set terminal svg size " << width_px << "," << height_px
    << " dynamic enhanced font 'Sans,11' background rgb 'white'\n  set output '" << name << ".svg'\n}\n"
    << "set encoding utf8\nset datafile separator ','\nset grid lt 1 lw 0.5 lc rgb '#d0d0d0'\n";
  return s.str();
}

/// Where panel (row, col) of a rows x cols grid draws its plot area, in screen fractions: every
/// panel of a figure the same size, their edges aligned. `top` leaves room for the title and
/// the key above the grid.
struct PanelGrid {
  int rows = 1, cols = 1;
  double left = 0.11, right = 0.98, top = 0.89, bottom = 0.07, hgap = 0.08, vgap = 0.025;

  std::string margins(int row, int col) const {
    const double w = (right - left - hgap * (cols - 1)) / cols, h = (top - bottom - vgap * (rows - 1)) / rows;
    const double l = left + col * (w + hgap), t = top - row * (h + vgap);
    std::ostringstream s;
    s << "set lmargin at screen " << l << "\nset rmargin at screen " << l + w << "\nset tmargin at screen "
      << t << "\nset bmargin at screen " << t - h << "\n";
    return s.str();
  }
};

/// The key of a figure, above its panels and outside them: set once, before the first plot.
inline std::string keyAbove(double y = 0.925) {
  std::ostringstream s;
  s << "set key at screen 0.5," << y << " center center horizontal box opaque samplen 3 spacing 1.1\n";
  return s.str();
}

/// A quantity's axis in a unit that puts its largest magnitude in [1, 1000): m as mm, µm, nm;
/// rad as mrad, µrad; others as "10^{-3} unit". `using` multiplies the column by `factor`.
struct AxisUnit {
  double factor = 1.0;
  std::string unit;
};

inline AxisUnit axisUnit(double largest, const std::string& si) {
  if (!(largest > 0.0) || !std::isfinite(largest) || largest >= 1.0) return {1.0, si};
  int e = 0;  // the power of 1000 below the value
  while (largest * std::pow(1000.0, e) < 1.0 && e < 4) ++e;
  const double factor = std::pow(1000.0, e);
  if (si == "m" || si == "rad") {
    static constexpr const char* kPrefixes[] = {"", "m", "µ", "n", "p"};
    return {factor, kPrefixes[e] + si};
  }
  return {factor, "10^{-" + std::to_string(3 * e) + "} " + si};
}

/// `set ytics STEP` for data from `lo` to `hi`: 1, 2 or 5 times a power of ten, 4 to 8 ticks
/// (gnuplot's own choice crowds ten or more on a tall range); gnuplot's choice if the range is empty.
inline std::string yTics(double lo, double hi) {
  const double raw = (hi - lo) / 5.0;
  if (!(raw > 0.0) || !std::isfinite(raw)) return "set ytics autofreq\n";
  const double decade = std::pow(10.0, std::floor(std::log10(raw))), m = raw / decade;
  return "set ytics " + number((m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0) * decade) + "\n";
}

/// Each run's line style in every figure (Okabe-Ito colours, safe for colour-blind readers; the
/// best result also dashed, so it stays apart in grey).
struct RunStyle {
  const char* color;
  double width;
  int dash;
};

inline std::string lineStyle(const RunStyle& s) {
  std::ostringstream out;
  out << "with lines lw " << s.width << " dt " << s.dash << " lc rgb '" << s.color << "'";
  return out.str();
}

}  // namespace freefloat::experiment_detail
