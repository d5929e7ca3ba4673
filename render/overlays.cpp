#include "render/overlays.hpp"

#include <algorithm>
#include <cmath>

namespace render {
namespace {

constexpr double kPi = 3.14159265358979323846;

Color alpha_of(Color c, double a) {
  c.a = static_cast<unsigned char>(std::lround(std::clamp(a, 0.0, 1.0) * c.a));
  return c;
}

}  // namespace

void BeliefOverlay::draw(Canvas& canvas, const Frame&) const {
  const double ppm = canvas.pixels_per_unit();
  if (!particles.empty()) {
    double wmax = 0.0;
    for (const Particle& p : particles) wmax = std::max(wmax, p.weight);
    const double r = particle_radius_px / ppm;
    for (const Particle& p : particles) {
      const double a = wmax > 0 ? 0.25 + 0.75 * p.weight / wmax : 1.0;
      canvas.disc({p.pos.x, p.pos.y}, r, alpha_of(color, a));
    }
  }
  if (ellipse) {
    // Principal axes of the 2×2 covariance: eigenvalues l1 >= l2 along angle theta.
    const double tr = cov_xx + cov_yy, det = cov_xx * cov_yy - cov_xy * cov_xy;
    const double disc_ = std::sqrt(std::max(0.0, tr * tr / 4.0 - det));
    const double l1 = std::max(0.0, tr / 2.0 + disc_), l2 = std::max(0.0, tr / 2.0 - disc_);
    const double theta = 0.5 * std::atan2(2.0 * cov_xy, cov_xx - cov_yy);
    const double a = sigmas * std::sqrt(l1), b = sigmas * std::sqrt(l2);
    const int n = 72;
    std::vector<Point> pts;
    pts.reserve(n);
    for (int i = 0; i < n; ++i) {
      const double t = 2.0 * kPi * i / n;
      const double ex = a * std::cos(t), ey = b * std::sin(t);
      pts.push_back({mean.x + ex * std::cos(theta) - ey * std::sin(theta),
                     mean.y + ex * std::sin(theta) + ey * std::cos(theta)});
    }
    canvas.polygon(pts, alpha_of(color, 0.22));
    canvas.polyline(pts, 1.5, color, true);
    canvas.disc({mean.x, mean.y}, 2.5 / ppm, color);
  }
}

Color TargetOverlay::kind_color(Kind kind) {
  switch (kind) {
    case Kind::Pass: return {0, 229, 255};
    case Kind::Shot: return {255, 145, 0};
    case Kind::Dribble: return {255, 255, 255};
  }
  return {255, 255, 255};
}

const char* TargetOverlay::kind_name(Kind kind) {
  switch (kind) {
    case Kind::Pass: return "pass";
    case Kind::Shot: return "shot";
    case Kind::Dribble: return "dribble";
  }
  return "";
}

void TargetOverlay::draw(Canvas& canvas, const Frame&) const {
  const Color c = color.a == 0 ? kind_color(kind) : color;
  const double ppm = canvas.pixels_per_unit();
  const double dx = to.x - from.x, dy = to.y - from.y, len = std::hypot(dx, dy);
  if (len > 1e-9) {
    const double ux = dx / len, uy = dy / len;
    const double head = std::min(len * 0.5, 12.0 / ppm), half = 6.0 / ppm;
    const Point base{to.x - ux * head, to.y - uy * head};
    if (kind == Kind::Dribble) {
      // Dribble: a dashed shaft (the ball stays at the feet).
      const double dash = 6.0 / ppm, gap = 4.0 / ppm, shaft = len - head;
      for (double s = 0.0; s < shaft; s += dash + gap) {
        const double e = std::min(shaft, s + dash);
        canvas.line({from.x + ux * s, from.y + uy * s}, {from.x + ux * e, from.y + uy * e}, 2.5, c);
      }
    } else {
      canvas.line({from.x, from.y}, base, kind == Kind::Shot ? 3.5 : 2.5, c);
    }
    canvas.polygon({{to.x, to.y}, {base.x - uy * half, base.y + ux * half}, {base.x + uy * half, base.y - ux * half}}, c);
  }
  canvas.circle({to.x, to.y}, 8.0 / ppm, 1.5, c);
  const std::string text = label.empty() ? kind_name(kind) : label;
  const Point at{to.x + 10.0 / ppm, to.y - 10.0 / ppm};
  canvas.text({at.x + 1.0 / ppm, at.y + 1.0 / ppm}, text, 13.0, Color{0, 0, 0, 170}, Align::Left, Weight::Bold);
  canvas.text(at, text, 13.0, c, Align::Left, Weight::Bold);
}

Color heat_color(double t) {
  if (!(t >= 0.0)) t = 0.0;  // NaN too
  t = std::min(t, 1.0);
  // Five stops; linear between them.
  static const Color stops[] = {{20, 30, 140}, {0, 190, 230}, {40, 200, 70}, {250, 220, 30}, {230, 30, 30}};
  const double s = t * 4.0;
  const int i = std::min(3, static_cast<int>(s));
  const double f = s - i;
  auto m = [&](unsigned char a, unsigned char b) { return static_cast<unsigned char>(std::lround(a + (b - a) * f)); };
  return {m(stops[i].r, stops[i + 1].r), m(stops[i].g, stops[i + 1].g), m(stops[i].b, stops[i + 1].b), 255};
}

void HeatMapOverlay::draw(Canvas& canvas, const Frame&) const {
  if (cols <= 0 || rows <= 0) return;
  if (values.size() != static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows))
    throw RenderError("heat map: " + std::to_string(values.size()) + " values for a " + std::to_string(cols) + "x" +
                      std::to_string(rows) + " grid");
  double vlo = lo, vhi = hi;
  if (vlo == vhi) {
    vlo = INFINITY;
    vhi = -INFINITY;
    for (double v : values)
      if (std::isfinite(v)) {
        vlo = std::min(vlo, v);
        vhi = std::max(vhi, v);
      }
    if (!std::isfinite(vlo)) return;
  }
  const double span = vhi > vlo ? vhi - vlo : 1.0;
  const double cw = (x1 - x0) / cols, ch = (y1 - y0) / rows;
  std::vector<Point> pts;
  std::vector<Color> cs;
  pts.reserve(values.size() * 6);
  cs.reserve(values.size() * 6);
  for (int r = 0; r < rows; ++r)
    for (int k = 0; k < cols; ++k) {
      const double v = values[static_cast<std::size_t>(r) * cols + k];
      if (!std::isfinite(v)) continue;
      Color c = heat_color((v - vlo) / span);
      c.a = static_cast<unsigned char>(std::clamp(alpha, 0, 255));
      const double ax = x0 + k * cw, ay = y0 + r * ch, bx = ax + cw, by = ay + ch;
      pts.insert(pts.end(), {{ax, ay}, {bx, ay}, {bx, by}, {ax, ay}, {bx, by}, {ax, by}});
      cs.insert(cs.end(), 6, c);
    }
  canvas.mesh(pts, cs);
}

}  // namespace render
