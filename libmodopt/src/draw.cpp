#include "modopt/draw.hpp"

#include "modopt/dock_loads.hpp"
#include "modopt/subgroups.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace modopt {
namespace {

// Fixed text sizes (SVG units) for the heading and the legend; the cage drawing scales with cage_px.
constexpr double kTitlePx = 16, kTextPx = 12, kLineGap = 6, kPad = 12, kLegendRowPx = 18, kSwatchPx = 12;
// Longer bit strings go to the <title> element only: the visible heading would outgrow the picture.
constexpr int kMaxBitsInHeading = 48;

// A coordinate as SVG text: at most 2 decimals, C locale whatever the global one.
std::string num(double x) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << std::fixed << std::setprecision(2) << x;
  std::string t = out.str();
  t.erase(t.find_last_not_of('0') + 1);
  if (t.back() == '.') t.pop_back();
  return t == "-0" ? "0" : t;
}

// A value for a data attribute: 6 significant digits, C locale.
std::string value_text(double x) {
  std::ostringstream out;
  out.imbue(std::locale::classic());
  out << std::setprecision(6) << x;
  return out.str();
}

// Length of the UTF-8 sequence at s[i] when it encodes an XML 1.0 character, else 0.
std::size_t xml_char_length(const std::string& s, std::size_t i) {
  const auto byte = [&](std::size_t j) { return j < s.size() ? static_cast<unsigned char>(s[j]) : 0u; };
  const auto cont = [&](std::size_t j, unsigned lo = 0x80, unsigned hi = 0xBF) {
    return byte(j) >= lo && byte(j) <= hi;
  };
  const unsigned b = byte(i);
  if (b < 0x80) return b >= 0x20 || b == '\t' || b == '\n' || b == '\r' ? 1 : 0;
  if (b >= 0xC2 && b <= 0xDF) return cont(i + 1) ? 2 : 0;
  if (b >= 0xE0 && b <= 0xEF) {  // no overlong forms, no surrogates, no U+FFFE/U+FFFF
    if (!cont(i + 1, b == 0xE0 ? 0xA0 : 0x80, b == 0xED ? 0x9F : 0xBF) || !cont(i + 2)) return 0;
    return b == 0xEF && byte(i + 1) == 0xBF && byte(i + 2) >= 0xBE ? 0 : 3;
  }
  if (b >= 0xF0 && b <= 0xF4)
    return cont(i + 1, b == 0xF0 ? 0x90 : 0x80, b == 0xF4 ? 0x8F : 0xBF) && cont(i + 2) && cont(i + 3) ? 4 : 0;
  return 0;
}

// Text safe inside an XML element or attribute: markup escaped, and any byte that is not part of
// an XML character in UTF-8 (form names come from files) replaced by '?'.
std::string xml(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t length = xml_char_length(text, i);
    if (length == 0) {
      out += '?';
      ++i;
      continue;
    }
    switch (length == 1 ? text[i] : '\0') {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out.append(text, i, length);
    }
    i += length;
  }
  return out;
}

// Rough width of a line of text (0.6 em per character), enough to size the viewBox.
double text_width(const std::string& text, double font_px) {
  const auto characters = std::count_if(text.begin(), text.end(), [](char c) { return (c & 0xC0) != 0x80; });
  return 0.6 * font_px * static_cast<double>(characters);
}

// Colour of the g-th subgroup in search order: hues a golden angle apart, so that neighbours in
// the search differ most; light, so that the black indices and arrows stay readable.
std::string subgroup_colour(std::size_t g) {
  const double hue = std::fmod(static_cast<double>(g) * 137.50776405, 360.0) / 60.0, sat = 0.6, light = 0.75;
  const double chroma = (1 - std::abs(2 * light - 1)) * sat;
  const double second = chroma * (1 - std::abs(std::fmod(hue, 2.0) - 1)), base = light - chroma / 2;
  const double sectors[6][3] = {{chroma, second, 0}, {second, chroma, 0}, {0, chroma, second},
                                {0, second, chroma}, {second, 0, chroma}, {chroma, 0, second}};
  const auto& rgb = sectors[std::min(5, static_cast<int>(hue))];
  std::ostringstream out;
  out << '#' << std::hex << std::setfill('0');
  for (double channel : rgb) out << std::setw(2) << std::lround(255 * (channel + base));
  return out.str();
}

// Path of an arrow centred on (x, y) along the unit direction (dx, dy), heads at both ends or at
// the far end only; length and head size are fractions of the cage side c.
std::string arrow_path(double x, double y, double dx, double dy, double c, double half_length, bool both_ends) {
  const double head = 0.12 * c, half_width = 0.07 * c;
  const auto at = [&](double along, double across) {
    return num(x + along * dx - across * dy) + ' ' + num(y + along * dy + across * dx);
  };
  const auto head_at = [&](double tip, double back) {
    return " M" + at(tip, 0) + " L" + at(tip - back, half_width) + " L" + at(tip - back, -half_width) + " Z";
  };
  const double start = both_ends ? -half_length + head : -half_length;
  std::string d = "M" + at(start, 0) + " L" + at(half_length - head, 0) + head_at(half_length, head);
  if (both_ends) d += head_at(-half_length, -head);
  return d;
}

// Colour of a dock's utilisation: green at 0, yellow at 0.5, red from 1 (the dock opens) on.
std::string utilisation_colour(double u) {
  const double t = std::clamp(u, 0.0, 1.0);
  const double red = t < 0.5 ? 2 * t : 1.0, green = t < 0.5 ? 1.0 : 2 * (1 - t);
  std::ostringstream out;
  out << '#' << std::hex << std::setfill('0') << std::setw(2) << std::lround(40 + 175 * red) << std::setw(2)
      << std::lround(40 + 140 * green) << std::setw(2) << 40;
  return out.str();
}

std::string subgroup_label(const Subgroups& groups, std::size_t g) {
  std::string text = std::to_string(g + 1) + ". G" + std::to_string(groups.size() - g) + " (" +
                     std::to_string(groups[g].size()) + "):";
  for (int i : groups[g]) text += ' ' + std::to_string(i);
  return text;
}

}  // namespace

std::string draw_svg(const Structure& s, const Config* k, const DrawOptions& options) {
  const int n = s.size();
  if (k && static_cast<int>(k->size()) != n)
    throw std::invalid_argument("the configuration has " + std::to_string(k->size()) + " bits for " +
                                std::to_string(n) + " modules");
  if (k && std::any_of(k->begin(), k->end(), [](std::uint8_t b) { return b > 1; }))
    throw std::invalid_argument("a configuration bit must be 0 or 1");
  const double c = options.cage_px;
  if (!(c >= kMinCagePx && c <= kMaxCagePx))
    throw std::invalid_argument("the cage size must be between " + num(kMinCagePx) + " and " + num(kMaxCagePx) +
                                " pixels, got " + num(c));

  // Module centres in cage sides about the centre of mass (S's origin), +y up.
  std::vector<double> u(n), v(n);
  for (int i = 0; i < n; ++i) u[i] = s.positions()[i].x() / s.spacing_m(), v[i] = s.positions()[i].y() / s.spacing_m();
  double umin = *std::min_element(u.begin(), u.end()), umax = *std::max_element(u.begin(), u.end());
  double vmin = *std::min_element(v.begin(), v.end()), vmax = *std::max_element(v.begin(), v.end());
  // With the axes, the centre of mass (S's origin) is in the picture too: a payload at a position_m
  // can put it outside the modules' cells.
  if (options.show_axes)
    umin = std::min(umin, 0.0), umax = std::max(umax, 0.0), vmin = std::min(vmin, 0.0), vmax = std::max(vmax, 0.0);
  const double width_s = (umax - umin + 1) * c, height_s = (vmax - vmin + 1) * c;

  const std::vector<Dock> docks = options.dock_utilisation.empty() ? std::vector<Dock>{} : docks_of(s);
  if (docks.size() != options.dock_utilisation.size())
    throw std::invalid_argument("dock utilisation: " + std::to_string(options.dock_utilisation.size()) +
                                " values for " + std::to_string(docks_of(s).size()) + " docks");
  int worst = -1;
  for (std::size_t e = 0; e < docks.size(); ++e) {
    const double u = options.dock_utilisation[e];
    if (!(u >= 0) || !std::isfinite(u))
      throw std::invalid_argument("dock utilisation " + num(u) + " of dock " + std::to_string(e) +
                                  " is not a finite value >= 0");
    if (worst < 0 || u > options.dock_utilisation[worst]) worst = static_cast<int>(e);
  }

  const Subgroups groups = options.show_subgroups ? create_subgroups(s) : Subgroups{};
  std::vector<std::size_t> group_of(n);
  for (std::size_t g = 0; g < groups.size(); ++g)
    for (int i : groups[g]) group_of[i] = g;

  // Heading: form name, configuration, and what the arrows mean.
  std::vector<std::string> lines{s.form().name};
  std::string summary = "form " + s.form().name;
  if (k) {
    const std::string bits = to_string(*k);
    const long perpendicular = std::count(k->begin(), k->end(), 1);
    lines.push_back(
        (n <= kMaxBitsInHeading ? "configuration " + bits : "configuration of " + std::to_string(n) + " bits") + ": " +
        std::to_string(perpendicular) + " of " + std::to_string(n) + " perpendicular");
    // Two short lines rather than one long one, so that the heading does not widen a small structure's canvas.
    lines.push_back("\u2195 k=0 parallel: force tilts along y");
    lines.push_back("\u2194 k=1 perpendicular: force tilts along x");
    summary += ", configuration " + bits;
  } else {
    lines.push_back("no configuration given: force planes not drawn");
    summary += ", no configuration";
  }
  if (worst >= 0) {
    std::ostringstream text;
    text << "docks by peak utilisation (green 0, red 1: opens); worst " << docks[worst].first << "-"
         << docks[worst].second << ": " << num(options.dock_utilisation[worst]);
    lines.push_back(text.str());
  }
  double heading_width = text_width(lines[0], kTitlePx);
  for (std::size_t l = 1; l < lines.size(); ++l) heading_width = std::max(heading_width, text_width(lines[l], kTextPx));
  const double heading_height = kPad + kTitlePx + (lines.size() - 1) * (kLineGap + kTextPx) + kPad;

  // Layout: heading on top, the structure below it with a margin (wide enough for the axes when they
  // are drawn: they reach 0.9 c beyond the centre of mass), the legend to its right.
  const double margin = options.show_axes ? std::max(c, 3 * kTextPx) : kPad, left = margin,
               top = heading_height + margin;
  const auto px = [&](double uu) { return left + (uu - umin + 0.5) * c; };
  const auto py = [&](double vv) { return top + (vmax - vv + 0.5) * c; };
  // The legend fills columns about as tall as the structure, so that a large form's many
  // subgroups do not make the picture a tall strip.
  const std::string legend_title = "subgroups of Alg. 2, numbered in search order";
  const auto per_column = static_cast<std::size_t>(std::max(8.0, std::floor(height_s / kLegendRowPx) - 1));
  double column_width = 0, legend_width = 0, legend_height = 0;
  if (!groups.empty()) {
    for (std::size_t g = 0; g < groups.size(); ++g)
      column_width = std::max(column_width, kSwatchPx + kLineGap + text_width(subgroup_label(groups, g), kTextPx));
    column_width += 2 * kPad;
    const std::size_t columns = (groups.size() + per_column - 1) / per_column;
    legend_width = std::max(text_width(legend_title, kTextPx), columns * column_width);
    legend_height = (std::min(groups.size(), per_column) + 1) * kLegendRowPx;
  }
  const double legend_left = left + width_s + margin;
  const double width = std::max(legend_left + (groups.empty() ? 0 : legend_width + kPad), 2 * kPad + heading_width);
  const double height = std::max(top + height_s + margin, top + legend_height + kPad);

  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " << num(width) << ' ' << num(height) << "\" width=\""
      << num(width) << "\" height=\"" << num(height) << "\" font-family=\"sans-serif\">\n"
      << "<title>" << xml(summary) << "</title>\n"
      << "<rect class=\"background\" width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  double baseline = kPad + kTitlePx;
  svg << "<text class=\"title\" x=\"" << num(kPad) << "\" y=\"" << num(baseline) << "\" font-size=\"" << num(kTitlePx)
      << "\" font-weight=\"bold\">" << xml(lines[0]) << "</text>\n";
  for (std::size_t l = 1; l < lines.size(); ++l) {
    baseline += kLineGap + kTextPx;
    svg << "<text class=\"heading\" x=\"" << num(kPad) << "\" y=\"" << num(baseline) << "\" font-size=\""
        << num(kTextPx) << "\">" << xml(lines[l]) << "</text>\n";
  }

  const double inset = 0.015 * c, stroke = std::max(1.0, c / 24);
  svg << "<g class=\"cages\" stroke=\"#333333\" stroke-width=\"" << num(stroke) << "\">\n";
  for (int i = 0; i < n; ++i) {
    const std::string kind = !k ? "module" : (*k)[i] ? "module perpendicular" : "module parallel";
    svg << "<rect class=\"" << kind << "\" data-index=\"" << i << '"';
    if (!groups.empty()) svg << " data-subgroup=\"" << group_of[i] << '"';
    svg << " x=\"" << num(px(u[i]) - c / 2 + inset) << "\" y=\"" << num(py(v[i]) - c / 2 + inset) << "\" width=\""
        << num(c - 2 * inset) << "\" height=\"" << num(c - 2 * inset) << "\" rx=\"" << num(0.08 * c) << "\" fill=\""
        << (groups.empty() ? "#f2f2f2" : subgroup_colour(group_of[i])) << "\"/>\n";
  }
  svg << "</g>\n";

  if (k) {  // the force of a module tilts along its y axis: y of S for k = 0, x of S for k = 1
    svg << "<g class=\"force-planes\" fill=\"#1a1a1a\" stroke=\"#1a1a1a\" stroke-width=\"" << num(c / 20) << "\">\n";
    for (int i = 0; i < n; ++i) {
      const bool along_x = (*k)[i];
      svg << "<path class=\"force-plane " << (along_x ? "along-x" : "along-y") << "\" data-index=\"" << i << "\" d=\""
          << arrow_path(px(u[i]), py(v[i]), along_x ? 1 : 0, along_x ? 0 : 1, c, 0.36 * c, true) << "\"/>\n";
    }
    svg << "</g>\n";
  }

  if (!docks.empty()) {  // on the shared edge of the two cages, across the dock's normal
    svg << "<g class=\"docks\" stroke-width=\"" << num(c / 8) << "\" stroke-linecap=\"round\">\n";
    for (std::size_t e = 0; e < docks.size(); ++e) {
      const Dock& d = docks[e];
      const double x = px(d.point.x() / s.spacing_m()), y = py(d.point.y() / s.spacing_m());
      const double tx = -d.frame(1, 0), ty = -d.frame(0, 0);  // along the edge, in SVG (y down)
      svg << "<line class=\"dock" << (static_cast<int>(e) == worst ? " worst" : "") << "\" data-dock=\"" << e
          << "\" data-utilisation=\"" << value_text(options.dock_utilisation[e]) << "\" x1=\"" << num(x - 0.3 * c * tx)
          << "\" y1=\"" << num(y - 0.3 * c * ty) << "\" x2=\"" << num(x + 0.3 * c * tx) << "\" y2=\""
          << num(y + 0.3 * c * ty) << "\" stroke=\"" << utilisation_colour(options.dock_utilisation[e]) << "\"/>\n";
    }
    const Dock& d = docks[worst];
    svg << "<circle class=\"worst-dock\" cx=\"" << num(px(d.point.x() / s.spacing_m())) << "\" cy=\""
        << num(py(d.point.y() / s.spacing_m())) << "\" r=\"" << num(0.42 * c)
        << "\" fill=\"none\" stroke=\"#1a1a1a\" stroke-width=\"" << num(c / 24) << "\" stroke-dasharray=\""
        << num(c / 10) << "\"/>\n</g>\n";
  }

  // Indices in the top-left corner, small enough to stay clear of a force-plane arrow.
  const double index_px = 0.26 * c * std::min(1.0, 2.0 / std::to_string(n - 1).size());
  svg << "<g class=\"indices\" font-size=\"" << num(index_px) << "\" fill=\"#1a1a1a\">\n";
  for (int i = 0; i < n; ++i)
    svg << "<text class=\"index\" data-index=\"" << i << "\" x=\"" << num(px(u[i]) - 0.4 * c) << "\" y=\""
        << num(py(v[i]) - 0.4 * c + index_px) << "\">" << i << "</text>\n";
  svg << "</g>\n";

  // Axes of S at the centre of mass, drawn last so that they stay visible; each label sits on a
  // white copy of itself (a halo) so that it reads over a cage edge.
  if (options.show_axes) {
    const double axis = 0.9 * c, label_px = 0.3 * c, ox = px(0), oy = py(0);
    const auto label = [&](double x, double y, const char* colour, const char* text) {
      for (const char* paint : {"fill=\"white\" stroke=\"white\"", colour})
        svg << "<text class=\"axis-label\" x=\"" << num(x) << "\" y=\"" << num(y) << "\" " << paint << '>' << text
            << "</text>\n";
    };
    svg << "<g class=\"axes\" stroke-width=\"" << num(c / 20) << "\" font-size=\"" << num(label_px) << "\">\n"
        << "<path class=\"axis x\" fill=\"#c62828\" stroke=\"#c62828\" d=\""
        << arrow_path(ox + axis / 2, oy, 1, 0, c, axis / 2, false) << "\"/>\n"
        << "<path class=\"axis y\" fill=\"#2e7d32\" stroke=\"#2e7d32\" d=\""
        << arrow_path(ox, oy - axis / 2, 0, -1, c, axis / 2, false) << "\"/>\n"
        << "<circle class=\"com\" cx=\"" << num(ox) << "\" cy=\"" << num(oy) << "\" r=\"" << num(0.06 * c)
        << "\" fill=\"#1a1a1a\"/>\n";
    label(ox + axis + 0.08 * c, oy + label_px / 3, "fill=\"#c62828\" stroke=\"none\"", "x");
    label(ox - label_px / 3, oy - axis - 0.08 * c, "fill=\"#2e7d32\" stroke=\"none\"", "y");
    svg << "</g>\n";
  }

  if (!groups.empty()) {
    svg << "<g class=\"legend\" font-size=\"" << num(kTextPx) << "\">\n"
        << "<text x=\"" << num(legend_left) << "\" y=\"" << num(top + kTextPx) << "\">" << legend_title << "</text>\n";
    for (std::size_t g = 0; g < groups.size(); ++g) {
      const double x = legend_left + (g / per_column) * column_width, row = top + (g % per_column + 1) * kLegendRowPx;
      svg << "<g class=\"legend-item\" data-subgroup=\"" << g << "\"><rect class=\"swatch\" x=\"" << num(x) << "\" y=\""
          << num(row + kTextPx - kSwatchPx) << "\" width=\"" << num(kSwatchPx) << "\" height=\"" << num(kSwatchPx)
          << "\" fill=\"" << subgroup_colour(g) << "\" stroke=\"#333333\"/><text x=\"" << num(x + kSwatchPx + kLineGap)
          << "\" y=\"" << num(row + kTextPx) << "\">" << subgroup_label(groups, g) << "</text></g>\n";
    }
    svg << "</g>\n";
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace modopt
