#include "render/plot.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <numbers>
#include <type_traits>

#include "grid/error.h"

#if defined(__SANITIZE_ADDRESS__)
// fontconfig (used by Cairo's text) leaks a few hundred bytes of its configuration per
// process, outside exsim's control; LeakSanitizer reads this hook in any binary that draws.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libfontconfig.so\n";
}
#endif

namespace exsim {

PlotColor paletteColor(int i) {
  // The "tab10" qualitative palette: distinguishable, print-safe, familiar from matplotlib.
  static const int kPalette[10][3] = {
      {31, 119, 180}, {255, 127, 14},  {44, 160, 44},   {214, 39, 40},  {148, 103, 189},
      {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};
  const int k = ((i % 10) + 10) % 10;
  return rgb8(kPalette[k][0], kPalette[k][1], kPalette[k][2]);
}

PlotColor rgb8(int r, int g, int b, double alpha) {
  return {r / 255.0, g / 255.0, b / 255.0, alpha};
}

std::vector<double> niceTicks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {};
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo <= 0.0) return {lo};
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * mag;
  for (double f : {1.0, 2.0, 2.5, 5.0, 10.0}) {
    if (f * mag >= raw * (1.0 - 1e-9)) {
      step = f * mag;
      break;
    }
  }
  std::vector<double> ticks;
  const double first = std::ceil(lo / step - 1e-9);
  for (double k = first;; k += 1.0) {
    double v = k * step;
    if (v > hi + 1e-9 * step) break;
    if (std::abs(v) < 1e-12 * step) v = 0.0;  // no "-0"
    ticks.push_back(v);
    if (ticks.size() > 1000) break;
  }
  return ticks;
}

std::string formatTick(double value, double step) {
  char buf[64];
  const double a = std::max(std::abs(value), std::abs(step));
  if (a >= 1e6 || (a > 0 && a < 1e-4)) {
    std::snprintf(buf, sizeof buf, "%g", value);
    return buf;
  }
  int decimals = 0;
  step = std::abs(step);
  while (decimals < 8 && step > 0) {
    const double scaled = step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) break;
    ++decimals;
  }
  if (std::abs(value) < 0.5 * std::pow(10.0, -decimals)) value = 0.0;
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  return buf;
}

// ---- Axes: collecting items ------------------------------------------------------------

void Axes::setXLimits(double lo, double hi) {
  fixed_x_ = true;
  x_lo_ = lo;
  x_hi_ = hi;
}

void Axes::setYLimits(double lo, double hi) {
  fixed_y_ = true;
  y_lo_ = lo;
  y_hi_ = hi;
}

void Axes::setXTicks(std::vector<double> positions, std::vector<std::string> labels) {
  xticks_ = std::move(positions);
  xtick_labels_ = std::move(labels);
}

void Axes::setYTicks(std::vector<double> positions, std::vector<std::string> labels) {
  yticks_ = std::move(positions);
  ytick_labels_ = std::move(labels);
}

void Axes::line(std::vector<double> x, std::vector<double> y, const LineStyle& style) {
  items_.emplace_back(Line{std::move(x), std::move(y), style});
}

void Axes::scatter(std::vector<double> x, std::vector<double> y, const MarkerStyle& style) {
  items_.emplace_back(Scatter{std::move(x), std::move(y), style});
}

void Axes::band(std::vector<double> x, std::vector<double> y_lo, std::vector<double> y_hi,
                const FillStyle& style) {
  items_.emplace_back(Band{std::move(x), std::move(y_lo), std::move(y_hi), style});
}

void Axes::polygon(std::vector<double> x, std::vector<double> y, const FillStyle& style) {
  items_.emplace_back(Polygon{std::move(x), std::move(y), style});
}

void Axes::circle(double cx, double cy, double radius, const FillStyle& style) {
  std::vector<double> x, y;
  const int n = 64;
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    x.push_back(cx + radius * std::cos(a));
    y.push_back(cy + radius * std::sin(a));
  }
  polygon(std::move(x), std::move(y), style);
}

void Axes::bars(std::vector<double> x, std::vector<double> heights, std::vector<double> errors,
                const BarStyle& style) {
  items_.emplace_back(Bars{std::move(x), std::move(heights), std::move(errors), style});
}

void Axes::hline(double y, const LineStyle& style) {
  items_.emplace_back(RefLine{true, y, style});
}
void Axes::vline(double x, const LineStyle& style) {
  items_.emplace_back(RefLine{false, x, style});
}

void Axes::text(double x, double y, std::string text, PlotColor color, double size_px) {
  items_.emplace_back(Text{x, y, std::move(text), color, size_px});
}

void Axes::image(std::shared_ptr<const RgbImage> image, double x0, double y0, double x1,
                 double y1) {
  if (!image || image->width() <= 0 || image->height() <= 0) return;
  items_.emplace_back(Image{std::move(image), x0, y0, x1, y1});
}

namespace {

struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
};

// Grows a degenerate or empty range to something drawable, then pads it.
void finishRange(Range& r, double margin, bool zero_floor) {
  if (!r.valid()) {
    r.lo = 0.0;
    r.hi = 1.0;
    return;
  }
  if (r.hi - r.lo <= 0.0) {
    const double pad = r.lo == 0.0 ? 1.0 : 0.1 * std::abs(r.lo);
    r.lo -= pad;
    r.hi += pad;
    if (zero_floor && r.lo < 0.0) r.lo = 0.0;
    return;
  }
  const double pad = margin * (r.hi - r.lo);
  const bool keep_zero = zero_floor && r.lo >= 0.0;
  r.lo -= pad;
  r.hi += pad;
  if (keep_zero) r.lo = std::max(r.lo, 0.0);
}

}  // namespace

std::vector<double> Axes::limits() const {
  Range rx, ry;
  bool has_bars = false;
  for (const Item& item : items_) {
    if (const auto* l = std::get_if<Line>(&item)) {
      for (std::size_t i = 0; i < std::min(l->x.size(), l->y.size()); ++i) {
        if (std::isfinite(l->x[i]) && std::isfinite(l->y[i])) {
          rx.add(l->x[i]);
          ry.add(l->y[i]);
        }
      }
    } else if (const auto* s = std::get_if<Scatter>(&item)) {
      for (std::size_t i = 0; i < std::min(s->x.size(), s->y.size()); ++i) {
        rx.add(s->x[i]);
        ry.add(s->y[i]);
      }
    } else if (const auto* b = std::get_if<Band>(&item)) {
      for (double v : b->x) rx.add(v);
      for (double v : b->lo) ry.add(v);
      for (double v : b->hi) ry.add(v);
    } else if (const auto* p = std::get_if<Polygon>(&item)) {
      for (double v : p->x) rx.add(v);
      for (double v : p->y) ry.add(v);
    } else if (const auto* br = std::get_if<Bars>(&item)) {
      has_bars = true;
      ry.add(0.0);
      for (std::size_t i = 0; i < br->x.size(); ++i) {
        rx.add(br->x[i] - 0.5 * br->style.width);
        rx.add(br->x[i] + 0.5 * br->style.width);
        if (i < br->h.size()) {
          const double e =
              i < br->err.size() && std::isfinite(br->err[i]) ? std::abs(br->err[i]) : 0.0;
          ry.add(br->h[i] + e);
          ry.add(br->h[i] - e);
        }
      }
    } else if (const auto* r = std::get_if<RefLine>(&item)) {
      (r->horizontal ? ry : rx).add(r->v);
    } else if (const auto* t = std::get_if<Text>(&item)) {
      rx.add(t->x);
      ry.add(t->y);
    } else if (const auto* im = std::get_if<Image>(&item)) {
      rx.add(im->x0);
      rx.add(im->x1);
      ry.add(im->y0);
      ry.add(im->y1);
    }
  }
  finishRange(rx, margin_, false);
  finishRange(ry, margin_, has_bars);
  if (fixed_x_) rx = {x_lo_, x_hi_};
  if (fixed_y_) ry = {y_lo_, y_hi_};
  return {rx.lo, rx.hi, ry.lo, ry.hi};
}

void groupedBars(Axes& axes, const std::vector<std::string>& categories,
                 const std::vector<BarSeries>& series, double group_width) {
  const std::size_t n = std::max<std::size_t>(1, series.size());
  const double w = group_width / static_cast<double>(n);
  for (std::size_t k = 0; k < series.size(); ++k) {
    std::vector<double> x;
    for (std::size_t c = 0; c < series[k].values.size(); ++c) {
      x.push_back(static_cast<double>(c) - 0.5 * group_width + (static_cast<double>(k) + 0.5) * w);
    }
    BarStyle style;
    style.width = w * 0.92;
    style.fill.fill = paletteColor(static_cast<int>(k));
    style.fill.label = series[k].label;
    axes.bars(std::move(x), series[k].values, series[k].errors, style);
  }
  std::vector<double> pos;
  for (std::size_t c = 0; c < categories.size(); ++c) pos.push_back(static_cast<double>(c));
  axes.setXTicks(pos, categories);
  axes.setXLimits(-0.5, static_cast<double>(categories.size()) - 0.5);
  axes.setLegend(LegendPosition::Best);
}

// ---- Drawing ---------------------------------------------------------------------------

struct AxesPainter {
  cairo_t* cr;
  const Axes& ax;
  double font_px;
  // Plot area in device units and the data window it shows.
  double px0 = 0, py0 = 0, pw = 1, ph = 1;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;

  double devX(double x) const { return px0 + (x - x0) / (x1 - x0) * pw; }
  double devY(double y) const { return py0 + ph - (y - y0) / (y1 - y0) * ph; }

  void setColor(const PlotColor& c) const { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }
  void setFont(double size, bool bold = false) const {
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr, size);
  }
  double textWidth(const std::string& s) const {
    cairo_text_extents_t e;
    cairo_text_extents(cr, s.c_str(), &e);
    return e.x_advance;
  }
  void setLine(const LineStyle& s) const {
    setColor(s.color);
    cairo_set_line_width(cr, s.width_px);
    cairo_set_dash(cr, s.dash.empty() ? nullptr : s.dash.data(), static_cast<int>(s.dash.size()),
                   0.0);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
  }

  struct Ticks {
    std::vector<double> pos;
    std::vector<std::string> labels;
  };
  Ticks ticks(double lo, double hi, const std::vector<double>& fixed,
              const std::vector<std::string>& fixed_labels, int target) const {
    Ticks t;
    if (!fixed.empty()) {
      for (std::size_t i = 0; i < fixed.size(); ++i) {
        if (fixed[i] < std::min(lo, hi) - 1e-12 || fixed[i] > std::max(lo, hi) + 1e-12) continue;
        t.pos.push_back(fixed[i]);
        t.labels.push_back(i < fixed_labels.size() ? fixed_labels[i]
                                                   : formatTick(fixed[i], fixed[i]));
      }
      return t;
    }
    t.pos = niceTicks(lo, hi, target);
    const double step = t.pos.size() > 1 ? t.pos[1] - t.pos[0] : std::abs(hi - lo);
    for (double v : t.pos) t.labels.push_back(formatTick(v, step));
    return t;
  }

  double legendWidth() const {
    setFont(font_px);
    double w = 0;
    for (const auto& e : legendEntries()) w = std::max(w, textWidth(e.second));
    return w > 0 ? w + 3.2 * font_px + 12 : 0.0;
  }

  // (item index, label) for every labelled item.
  std::vector<std::pair<std::size_t, std::string>> legendEntries() const {
    std::vector<std::pair<std::size_t, std::string>> out;
    for (std::size_t i = 0; i < ax.items_.size(); ++i) {
      std::string label;
      std::visit(
          [&](const auto& it) {
            using T = std::decay_t<decltype(it)>;
            if constexpr (std::is_same_v<T, Axes::Bars>) {
              label = it.style.fill.label;
            } else if constexpr (std::is_same_v<T, Axes::Text> || std::is_same_v<T, Axes::Image>) {
              label = {};
            } else {
              label = it.style.label;
            }
          },
          ax.items_[i]);
      if (!label.empty()) out.emplace_back(i, label);
    }
    return out;
  }

  // Lays out the plot area inside the outer rectangle and fixes the data window.
  void layout(double ox, double oy, double ow, double oh) {
    const std::vector<double> lim = ax.limits();
    const double pad = 0.5 * font_px;
    const double tick_len = 0.4 * font_px;
    const double right_extra =
        ax.legend_ == LegendPosition::OutsideRight ? legendWidth() + pad : 0.0;
    for (int pass = 0; pass < 2; ++pass) {
      if (pass == 0) {
        x0 = lim[0], x1 = lim[1], y0 = lim[2], y1 = lim[3];
      }
      setFont(font_px);
      const Ticks yt = ticks(y0, y1, ax.yticks_, ax.ytick_labels_,
                             std::max(3, static_cast<int>(ph / (3 * font_px))));
      double ytw = 0;
      for (const auto& l : yt.labels) ytw = std::max(ytw, textWidth(l));
      const double left =
          pad + (ax.ylabel_.empty() ? 0.0 : 1.2 * font_px * 1.1 + pad) + ytw + tick_len + pad;
      const double top = pad + (ax.title_.empty() ? 0.0 : 1.25 * font_px * 1.3 + pad);
      const double bottom =
          pad + (ax.xlabel_.empty() ? 0.0 : 1.1 * font_px * 1.3 + pad) + font_px * 1.3 + tick_len;
      px0 = ox + left;
      py0 = oy + top;
      pw = std::max(10.0, ow - left - pad - right_extra - 0.5 * font_px);
      ph = std::max(10.0, oh - top - bottom);
      x0 = lim[0], x1 = lim[1], y0 = lim[2], y1 = lim[3];
      if (ax.equal_aspect_) {
        // One metre is the same number of pixels on both axes: grow the range that is short.
        const double s = std::min(pw / (x1 - x0), ph / (y1 - y0));
        const double cx = 0.5 * (x0 + x1), cy = 0.5 * (y0 + y1);
        x0 = cx - 0.5 * pw / s;
        x1 = cx + 0.5 * pw / s;
        y0 = cy - 0.5 * ph / s;
        y1 = cy + 0.5 * ph / s;
      }
    }
  }

  void drawFrameAndTicks() const {
    const double tick_len = 0.4 * font_px;
    const int xt_target = std::max(3, static_cast<int>(pw / (6 * font_px)));
    const int yt_target = std::max(3, static_cast<int>(ph / (3 * font_px)));
    const Ticks xt = ticks(x0, x1, ax.xticks_, ax.xtick_labels_, xt_target);
    const Ticks yt = ticks(y0, y1, ax.yticks_, ax.ytick_labels_, yt_target);
    if (ax.grid_) {
      cairo_set_source_rgb(cr, 0.88, 0.88, 0.88);
      cairo_set_line_width(cr, 0.8);
      cairo_set_dash(cr, nullptr, 0, 0);
      if (ax.xticks_.empty()) {
        for (double v : xt.pos) {
          cairo_move_to(cr, std::round(devX(v)) + 0.5, py0);
          cairo_line_to(cr, std::round(devX(v)) + 0.5, py0 + ph);
        }
      }
      for (double v : yt.pos) {
        cairo_move_to(cr, px0, std::round(devY(v)) + 0.5);
        cairo_line_to(cr, px0 + pw, std::round(devY(v)) + 0.5);
      }
      cairo_stroke(cr);
    }
    cairo_set_source_rgb(cr, 0.15, 0.15, 0.15);
    cairo_set_line_width(cr, 1.0);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_rectangle(cr, std::round(px0) + 0.5, std::round(py0) + 0.5, std::round(pw),
                    std::round(ph));
    cairo_stroke(cr);
    setFont(font_px);
    cairo_font_extents_t fe;
    cairo_font_extents(cr, &fe);
    for (std::size_t i = 0; i < xt.pos.size(); ++i) {
      const double x = devX(xt.pos[i]);
      cairo_move_to(cr, x, py0 + ph);
      cairo_line_to(cr, x, py0 + ph + tick_len);
      cairo_stroke(cr);
      cairo_move_to(cr, x - 0.5 * textWidth(xt.labels[i]), py0 + ph + tick_len + fe.ascent + 2);
      cairo_show_text(cr, xt.labels[i].c_str());
    }
    for (std::size_t i = 0; i < yt.pos.size(); ++i) {
      const double y = devY(yt.pos[i]);
      cairo_move_to(cr, px0, y);
      cairo_line_to(cr, px0 - tick_len, y);
      cairo_stroke(cr);
      cairo_move_to(cr, px0 - tick_len - 3 - textWidth(yt.labels[i]), y + 0.35 * fe.ascent);
      cairo_show_text(cr, yt.labels[i].c_str());
    }
    if (!ax.xlabel_.empty()) {
      setFont(1.1 * font_px);
      cairo_move_to(cr, px0 + 0.5 * pw - 0.5 * textWidth(ax.xlabel_),
                    py0 + ph + tick_len + 1.3 * font_px + 1.3 * 1.1 * font_px);
      cairo_show_text(cr, ax.xlabel_.c_str());
    }
    if (!ax.ylabel_.empty()) {
      setFont(1.1 * font_px);
      double ytw = 0;
      setFont(font_px);
      for (const auto& l : yt.labels) ytw = std::max(ytw, textWidth(l));
      setFont(1.1 * font_px);
      cairo_save(cr);
      cairo_move_to(cr, px0 - tick_len - 3 - ytw - 0.6 * font_px,
                    py0 + 0.5 * ph + 0.5 * textWidth(ax.ylabel_));
      cairo_rotate(cr, -std::numbers::pi / 2.0);
      cairo_show_text(cr, ax.ylabel_.c_str());
      cairo_restore(cr);
    }
    if (!ax.title_.empty()) {
      setFont(1.25 * font_px, true);
      cairo_move_to(cr, px0 + 0.5 * pw - 0.5 * textWidth(ax.title_), py0 - 0.6 * font_px);
      cairo_show_text(cr, ax.title_.c_str());
    }
  }

  void marker(double x, double y, const MarkerStyle& m) const {
    const double r = 0.5 * m.size_px;
    switch (m.shape) {
      case MarkerShape::Circle:
        cairo_new_sub_path(cr);
        cairo_arc(cr, x, y, r, 0, 2 * std::numbers::pi);
        break;
      case MarkerShape::Square:
        cairo_rectangle(cr, x - r, y - r, 2 * r, 2 * r);
        break;
      case MarkerShape::Triangle:
        cairo_move_to(cr, x, y - r);
        cairo_line_to(cr, x + r, y + r);
        cairo_line_to(cr, x - r, y + r);
        cairo_close_path(cr);
        break;
      case MarkerShape::Cross:
        cairo_move_to(cr, x - r, y - r);
        cairo_line_to(cr, x + r, y + r);
        cairo_move_to(cr, x - r, y + r);
        cairo_line_to(cr, x + r, y - r);
        break;
      case MarkerShape::Plus:
        cairo_move_to(cr, x - r, y);
        cairo_line_to(cr, x + r, y);
        cairo_move_to(cr, x, y - r);
        cairo_line_to(cr, x, y + r);
        break;
    }
    setColor(m.color);
    const bool stroke_only =
        !m.filled || m.shape == MarkerShape::Cross || m.shape == MarkerShape::Plus;
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_set_line_width(cr, 1.3);
    if (stroke_only) {
      cairo_stroke(cr);
    } else {
      cairo_fill(cr);
    }
  }

  void fillPath(const FillStyle& f) const {
    setColor(f.fill);
    if (f.edge_width_px > 0) {
      cairo_fill_preserve(cr);
      setColor(f.edge);
      cairo_set_line_width(cr, f.edge_width_px);
      cairo_set_dash(cr, nullptr, 0, 0);
      cairo_stroke(cr);
    } else {
      cairo_fill(cr);
    }
  }

  void drawItem(const Axes::Item& item) const {
    if (const auto* l = std::get_if<Axes::Line>(&item)) {
      bool pen = false;
      for (std::size_t i = 0; i < std::min(l->x.size(), l->y.size()); ++i) {
        if (!std::isfinite(l->x[i]) || !std::isfinite(l->y[i])) {
          pen = false;
          continue;
        }
        if (pen) {
          cairo_line_to(cr, devX(l->x[i]), devY(l->y[i]));
        } else {
          cairo_move_to(cr, devX(l->x[i]), devY(l->y[i]));
        }
        pen = true;
      }
      setLine(l->style);
      cairo_stroke(cr);
    } else if (const auto* s = std::get_if<Axes::Scatter>(&item)) {
      for (std::size_t i = 0; i < std::min(s->x.size(), s->y.size()); ++i) {
        if (std::isfinite(s->x[i]) && std::isfinite(s->y[i]))
          marker(devX(s->x[i]), devY(s->y[i]), s->style);
      }
    } else if (const auto* b = std::get_if<Axes::Band>(&item)) {
      const std::size_t n = std::min({b->x.size(), b->lo.size(), b->hi.size()});
      std::size_t i = 0;
      while (i < n) {  // one polygon per run of finite samples
        std::size_t j = i;
        while (j < n && std::isfinite(b->x[j]) && std::isfinite(b->lo[j]) &&
               std::isfinite(b->hi[j]))
          ++j;
        if (j > i + 1) {
          cairo_move_to(cr, devX(b->x[i]), devY(b->hi[i]));
          for (std::size_t k = i + 1; k < j; ++k) cairo_line_to(cr, devX(b->x[k]), devY(b->hi[k]));
          for (std::size_t k = j; k-- > i;) cairo_line_to(cr, devX(b->x[k]), devY(b->lo[k]));
          cairo_close_path(cr);
          fillPath(b->style);
        }
        i = j + 1;
      }
    } else if (const auto* p = std::get_if<Axes::Polygon>(&item)) {
      const std::size_t n = std::min(p->x.size(), p->y.size());
      if (n < 2) return;
      cairo_move_to(cr, devX(p->x[0]), devY(p->y[0]));
      for (std::size_t k = 1; k < n; ++k) cairo_line_to(cr, devX(p->x[k]), devY(p->y[k]));
      cairo_close_path(cr);
      fillPath(p->style);
    } else if (const auto* br = std::get_if<Axes::Bars>(&item)) {
      for (std::size_t i = 0; i < std::min(br->x.size(), br->h.size()); ++i) {
        if (!std::isfinite(br->h[i])) continue;
        const double xl = devX(br->x[i] - 0.5 * br->style.width),
                     xr = devX(br->x[i] + 0.5 * br->style.width);
        const double yt = devY(std::max(0.0, br->h[i])), yb = devY(std::min(0.0, br->h[i]));
        cairo_rectangle(cr, xl, yt, xr - xl, yb - yt);
        fillPath(br->style.fill);
        if (i < br->err.size() && std::isfinite(br->err[i]) && br->err[i] != 0.0) {
          const double xc = devX(br->x[i]);
          const double e = std::abs(br->err[i]);
          setColor(br->style.error_color);
          cairo_set_line_width(cr, br->style.error_width_px);
          cairo_set_dash(cr, nullptr, 0, 0);
          cairo_move_to(cr, xc, devY(br->h[i] - e));
          cairo_line_to(cr, xc, devY(br->h[i] + e));
          for (double yv : {br->h[i] - e, br->h[i] + e}) {
            cairo_move_to(cr, xc - 0.5 * br->style.cap_px, devY(yv));
            cairo_line_to(cr, xc + 0.5 * br->style.cap_px, devY(yv));
          }
          cairo_stroke(cr);
        }
      }
    } else if (const auto* r = std::get_if<Axes::RefLine>(&item)) {
      if (r->horizontal) {
        cairo_move_to(cr, px0, devY(r->v));
        cairo_line_to(cr, px0 + pw, devY(r->v));
      } else {
        cairo_move_to(cr, devX(r->v), py0);
        cairo_line_to(cr, devX(r->v), py0 + ph);
      }
      setLine(r->style);
      cairo_stroke(cr);
    } else if (const auto* t = std::get_if<Axes::Text>(&item)) {
      setFont(t->size_px > 0 ? t->size_px : font_px);
      setColor(t->color);
      cairo_move_to(cr, devX(t->x), devY(t->y));
      cairo_show_text(cr, t->text.c_str());
    } else if (const auto* im = std::get_if<Axes::Image>(&item)) {
      drawImage(*im);
    }
  }

  void drawImage(const Axes::Image& im) const {
    const RgbImage& img = *im.image;
    cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, img.width(), img.height());
    if (cairo_surface_status(s) != CAIRO_STATUS_SUCCESS) {
      cairo_surface_destroy(s);
      return;
    }
    cairo_surface_flush(s);
    unsigned char* data = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    for (int y = 0; y < img.height(); ++y) {
      auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
      for (int x = 0; x < img.width(); ++x) {
        const Rgb& c = img.at(x, y);
        row[x] = (std::uint32_t{c.r} << 16) | (std::uint32_t{c.g} << 8) | c.b;
      }
    }
    cairo_surface_mark_dirty(s);
    const double dx0 = devX(im.x0), dx1 = devX(im.x1), dy0 = devY(im.y1), dy1 = devY(im.y0);
    const double sx = (dx1 - dx0) / img.width(), sy = (dy1 - dy0) / img.height();
    cairo_save(cr);
    cairo_translate(cr, dx0, dy0);
    cairo_scale(cr, sx, sy);
    cairo_set_source_surface(cr, s, 0, 0);
    // Enlarged map cells stay square; a shrunk image is filtered rather than aliased.
    cairo_pattern_set_filter(cairo_get_source(cr), std::abs(sx) >= 1.0 && std::abs(sy) >= 1.0
                                                       ? CAIRO_FILTER_NEAREST
                                                       : CAIRO_FILTER_GOOD);
    cairo_rectangle(cr, 0, 0, img.width(), img.height());
    cairo_fill(cr);
    cairo_restore(cr);
    cairo_surface_destroy(s);
  }

  // How much data a legend box at (lx, ly, w, h) would hide: points of lines, markers and
  // bands inside it (segments sampled so long lines count), plus covered bar area in px^2 / 16.
  double dataUnder(double lx, double ly, double w, double h) const {
    auto inside = [&](double x, double y) {
      return x >= lx && x <= lx + w && y >= ly && y <= ly + h;
    };
    double cost = 0.0;
    auto polyline = [&](const std::vector<double>& xs, const std::vector<double>& ys) {
      for (std::size_t i = 0; i < std::min(xs.size(), ys.size()); ++i) {
        if (!std::isfinite(xs[i]) || !std::isfinite(ys[i])) continue;
        const double x = devX(xs[i]), y = devY(ys[i]);
        cost += inside(x, y);
        if (i + 1 < std::min(xs.size(), ys.size()) && std::isfinite(xs[i + 1]) &&
            std::isfinite(ys[i + 1])) {
          const double x2 = devX(xs[i + 1]), y2 = devY(ys[i + 1]);
          const int n = std::min(200, static_cast<int>(std::hypot(x2 - x, y2 - y) / 8.0));
          for (int k = 1; k < n; ++k) cost += inside(x + (x2 - x) * k / n, y + (y2 - y) * k / n);
        }
      }
    };
    for (const Axes::Item& item : ax.items_) {
      if (const auto* l = std::get_if<Axes::Line>(&item)) polyline(l->x, l->y);
      if (const auto* sc = std::get_if<Axes::Scatter>(&item)) {
        for (std::size_t i = 0; i < std::min(sc->x.size(), sc->y.size()); ++i)
          cost += 4.0 * inside(devX(sc->x[i]), devY(sc->y[i]));
      }
      if (const auto* b = std::get_if<Axes::Band>(&item)) {
        polyline(b->x, b->lo);
        polyline(b->x, b->hi);
      }
      if (const auto* p = std::get_if<Axes::Polygon>(&item)) polyline(p->x, p->y);
      if (const auto* br = std::get_if<Axes::Bars>(&item)) {
        for (std::size_t i = 0; i < std::min(br->x.size(), br->h.size()); ++i) {
          const double e =
              i < br->err.size() && std::isfinite(br->err[i]) ? std::abs(br->err[i]) : 0.0;
          const double top = br->h[i] >= 0 ? br->h[i] + e : 0.0,
                       bottom = br->h[i] >= 0 ? 0.0 : br->h[i] - e;
          const double ix = std::min(lx + w, devX(br->x[i] + 0.5 * br->style.width)) -
                            std::max(lx, devX(br->x[i] - 0.5 * br->style.width));
          const double iy = std::min(ly + h, devY(bottom)) - std::max(ly, devY(top));
          if (ix > 0 && iy > 0) cost += ix * iy / 16.0;
        }
      }
    }
    return cost;
  }

  void drawLegend() const {
    const auto entries = legendEntries();
    if (ax.legend_ == LegendPosition::None || entries.empty()) return;
    setFont(font_px);
    const double row = 1.45 * font_px;
    const double glyph = 2.2 * font_px;
    const double w = legendWidth();
    const double h = row * static_cast<double>(entries.size()) + 0.6 * font_px;
    const double inset = 0.6 * font_px;
    auto corner = [&](LegendPosition pos, double& lx, double& ly) {
      lx = px0 + pw - w - inset;
      ly = py0 + inset;
      if (pos == LegendPosition::UpperLeft || pos == LegendPosition::LowerLeft) lx = px0 + inset;
      if (pos == LegendPosition::LowerRight || pos == LegendPosition::LowerLeft)
        ly = py0 + ph - h - inset;
      if (pos == LegendPosition::OutsideRight) lx = px0 + pw + inset;
    };
    double lx = 0, ly = 0;
    LegendPosition pos = ax.legend_;
    if (pos == LegendPosition::Best) {
      double best = std::numeric_limits<double>::infinity();
      for (LegendPosition c : {LegendPosition::UpperRight, LegendPosition::UpperLeft,
                               LegendPosition::LowerRight, LegendPosition::LowerLeft}) {
        corner(c, lx, ly);
        const double cost = dataUnder(lx, ly, w, h);
        if (cost < best - 1e-9) {
          best = cost;
          pos = c;
        }
      }
    }
    corner(pos, lx, ly);
    cairo_rectangle(cr, lx, ly, w, h);
    cairo_set_source_rgba(cr, 1, 1, 1, 0.88);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.7, 0.7, 0.7);
    cairo_set_line_width(cr, 0.8);
    cairo_set_dash(cr, nullptr, 0, 0);
    cairo_stroke(cr);
    cairo_font_extents_t fe;
    cairo_font_extents(cr, &fe);
    for (std::size_t k = 0; k < entries.size(); ++k) {
      const double cy = ly + 0.3 * font_px + row * (static_cast<double>(k) + 0.5);
      const double gx = lx + 0.5 * font_px;
      const Axes::Item& item = ax.items_[entries[k].first];
      if (const auto* l = std::get_if<Axes::Line>(&item)) {
        cairo_move_to(cr, gx, cy);
        cairo_line_to(cr, gx + glyph, cy);
        setLine(l->style);
        cairo_stroke(cr);
      } else if (const auto* r = std::get_if<Axes::RefLine>(&item)) {
        cairo_move_to(cr, gx, cy);
        cairo_line_to(cr, gx + glyph, cy);
        setLine(r->style);
        cairo_stroke(cr);
      } else if (const auto* s = std::get_if<Axes::Scatter>(&item)) {
        marker(gx + 0.5 * glyph, cy, s->style);
      } else {
        const FillStyle* f = nullptr;
        if (const auto* b = std::get_if<Axes::Band>(&item)) f = &b->style;
        if (const auto* p = std::get_if<Axes::Polygon>(&item)) f = &p->style;
        if (const auto* br = std::get_if<Axes::Bars>(&item)) f = &br->style.fill;
        if (f) {
          cairo_rectangle(cr, gx + 0.15 * glyph, cy - 0.35 * font_px, 0.7 * glyph, 0.7 * font_px);
          fillPath(*f);
        }
      }
      setFont(font_px);
      cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
      cairo_move_to(cr, gx + glyph + 0.5 * font_px, cy + 0.35 * fe.ascent);
      cairo_show_text(cr, entries[k].second.c_str());
    }
  }

  void draw(double ox, double oy, double ow, double oh) {
    layout(ox, oy, ow, oh);
    cairo_save(cr);
    cairo_rectangle(cr, px0, py0, pw, ph);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_fill(cr);
    cairo_restore(cr);
    drawFrameAndTicks();
    cairo_save(cr);
    cairo_rectangle(cr, px0, py0, pw, ph);
    cairo_clip(cr);
    for (const auto& item : ax.items_) drawItem(item);
    cairo_restore(cr);
    drawLegend();
  }
};

// ---- Figure ----------------------------------------------------------------------------

Figure::Figure(int width_px, int height_px)
    : width_(std::max(1, width_px)), height_(std::max(1, height_px)) {}
Figure::~Figure() = default;
Figure::Figure(Figure&&) noexcept = default;
Figure& Figure::operator=(Figure&&) noexcept = default;

Axes& Figure::subplot(int rows, int cols, int index, int row_span, int col_span) {
  rows = std::max(1, rows);
  cols = std::max(1, cols);
  const int r = index / cols, c = index % cols;
  return addAxes(static_cast<double>(c) / cols, static_cast<double>(r) / rows,
                 static_cast<double>(std::max(1, col_span)) / cols,
                 static_cast<double>(std::max(1, row_span)) / rows);
}

Axes& Figure::addAxes(double left, double top, double width, double height) {
  axes_.push_back(std::make_unique<Axes>());
  Axes& a = *axes_.back();
  a.fx_ = left;
  a.fy_ = top;
  a.fw_ = width;
  a.fh_ = height;
  return a;
}

void Figure::draw(void* context) const {
  auto* cr = static_cast<cairo_t*>(context);
  cairo_set_source_rgb(cr, 1, 1, 1);
  cairo_paint(cr);
  double top = 0.0;
  if (!title_.empty()) {
    cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
    cairo_set_font_size(cr, 1.5 * font_px_);
    cairo_text_extents_t e;
    cairo_text_extents(cr, title_.c_str(), &e);
    cairo_set_source_rgb(cr, 0.05, 0.05, 0.05);
    cairo_move_to(cr, 0.5 * (width_ - e.x_advance), 2.0 * font_px_);
    cairo_show_text(cr, title_.c_str());
    top = 2.8 * font_px_;
  }
  const double h = height_ - top;
  for (const auto& a : axes_) {
    AxesPainter painter{cr, *a, font_px_};
    painter.draw(a->fx_ * width_, top + a->fy_ * h, a->fw_ * width_, a->fh_ * h);
  }
}

namespace {

std::string extensionOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

void commit(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw InputError(path + ": cannot rename the temporary file: " + ec.message());
  }
}

void checkSurface(cairo_surface_t* s, const std::string& tmp, const std::string& path) {
  const cairo_status_t st = cairo_surface_status(s);
  if (st != CAIRO_STATUS_SUCCESS) {
    cairo_surface_destroy(s);
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw InputError(path + ": cannot write the figure: " + cairo_status_to_string(st));
  }
}

}  // namespace

void Figure::save(const std::string& path) const {
  const std::string ext = extensionOf(path);
  if (ext == ".png") return savePng(path);
  if (ext == ".svg") return saveSvg(path);
  if (ext == ".pdf") return savePdf(path);
  throw InputError(path + ": unknown figure format '" + ext + "', expected .png, .svg or .pdf");
}

void Figure::savePng(const std::string& path) const {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_, height_);
  checkSurface(s, "", path);
  cairo_t* cr = cairo_create(s);
  draw(cr);
  cairo_destroy(cr);
  const std::string tmp = path + ".tmp";
  const cairo_status_t st = cairo_surface_write_to_png(s, tmp.c_str());
  cairo_surface_destroy(s);
  if (st != CAIRO_STATUS_SUCCESS) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw InputError(path + ": cannot write the PNG: " + cairo_status_to_string(st));
  }
  commit(tmp, path);
}

RgbImage Figure::toImage() const {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_RGB24, width_, height_);
  checkSurface(s, "", "figure");
  cairo_t* cr = cairo_create(s);
  draw(cr);
  cairo_destroy(cr);
  cairo_surface_flush(s);
  RgbImage img(width_, height_);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  for (int y = 0; y < height_; ++y) {
    // RGB24 is a native-endian 32-bit word 0x00RRGGBB per pixel.
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < width_; ++x) {
      const std::uint32_t v = row[x];
      img.at(x, y) = {static_cast<std::uint8_t>((v >> 16) & 0xff),
                      static_cast<std::uint8_t>((v >> 8) & 0xff),
                      static_cast<std::uint8_t>(v & 0xff)};
    }
  }
  cairo_surface_destroy(s);
  return img;
}

void Figure::saveSvg(const std::string& path) const {
  const std::string tmp = path + ".tmp";
  cairo_surface_t* s = cairo_svg_surface_create(tmp.c_str(), width_, height_);
  checkSurface(s, tmp, path);
  cairo_t* cr = cairo_create(s);
  draw(cr);
  cairo_destroy(cr);
  cairo_surface_finish(s);
  checkSurface(s, tmp, path);
  cairo_surface_destroy(s);
  commit(tmp, path);
}

void Figure::savePdf(const std::string& path) const {
  const std::string tmp = path + ".tmp";
  cairo_surface_t* s = cairo_pdf_surface_create(tmp.c_str(), width_, height_);
  checkSurface(s, tmp, path);
  cairo_t* cr = cairo_create(s);
  draw(cr);
  cairo_destroy(cr);
  cairo_surface_finish(s);
  checkSurface(s, tmp, path);
  cairo_surface_destroy(s);
  commit(tmp, path);
}

}  // namespace exsim
