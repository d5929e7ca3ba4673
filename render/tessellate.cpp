// Edge ramps: each edge gets a strip from 0.5 px inside (full alpha) to 0.5 px outside (zero
// alpha); vertices of those strips are offset along the mitre of the two adjacent edges, so
// neighbouring strips share vertices and no pixel is blended twice.
#include "render/tessellate.hpp"

#include <algorithm>
#include <cmath>

namespace render {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMiterLimit = 4.0;
constexpr double kChordError = 0.25;  // px

struct Section {
  std::uint32_t i[4];  // vertices across a stroke: outer, core, core, outer
};

Vertex vtx(Px p, Color c, double alpha) {
  Vertex v;
  v.x = static_cast<float>(p.x);
  v.y = static_cast<float>(p.y);
  v.r = c.r;
  v.g = c.g;
  v.b = c.b;
  v.a = static_cast<std::uint8_t>(std::lround(std::clamp(alpha, 0.0, 1.0) * c.a));
  return v;
}


Px sub(Px a, Px b) { return {a.x - b.x, a.y - b.y}; }
Px add(Px a, Px b) { return {a.x + b.x, a.y + b.y}; }
Px mul(Px a, double k) { return {a.x * k, a.y * k}; }
double len(Px a) { return std::hypot(a.x, a.y); }
Px unit(Px a) {
  const double l = len(a);
  return l > 0 ? Px{a.x / l, a.y / l} : Px{0, 0};
}
Px left_normal(Px dir) { return {-dir.y, dir.x}; }  // dir rotated +90° (surface pixels)

// Points with consecutive duplicates (closer than 1e-6 px) removed.
std::vector<Px> dedupe(const std::vector<Px>& in, bool closed) {
  std::vector<Px> out;
  out.reserve(in.size());
  for (const Px& p : in)
    if (out.empty() || len(sub(p, out.back())) > 1e-6) out.push_back(p);
  if (closed)
    while (out.size() > 1 && len(sub(out.front(), out.back())) <= 1e-6) out.pop_back();
  return out;
}

// Mitre vector at a vertex between edges with unit normals n0 and n1 (same side): the
// offset that moves both edges by one unit.
Px miter(Px n0, Px n1) {
  Px m = add(n0, n1);
  const double d = 1.0 + (n0.x * n1.x + n0.y * n1.y);
  if (d < 1e-9) return n0;  // a full reversal: fall back to one normal
  m = mul(m, 1.0 / d);
  const double l = len(m);
  if (l > kMiterLimit) m = mul(m, kMiterLimit / l);
  return m;
}

}  // namespace

int circle_segments(double radius_px, double span_deg) {
  const double r = std::max(radius_px, 0.5);
  // Chords within 0.25 px of the circle: the one-pixel edge ramp hides the polygon, and the
  // Canvas moves the vertices out so the area stays the circle's.
  const double step = 2.0 * std::acos(std::max(1.0 - kChordError / r, -1.0));
  const int full = static_cast<int>(std::ceil(2.0 * kPi / step));
  const int n = static_cast<int>(std::ceil(std::clamp(full, 8, 512) * std::fabs(span_deg) / 360.0));
  return std::max(n, 2);
}

void fill_convex(const std::vector<Px>& points, Color c, Mesh& out) {
  const std::vector<Px> p = dedupe(points, true);
  const std::size_t n = p.size();
  if (n < 3 || c.a == 0) return;
  double area2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Px& a = p[i];
    const Px& b = p[(i + 1) % n];
    area2 += a.x * b.y - b.x * a.y;
  }
  if (std::fabs(area2) < 1e-9) return;
  // Outward normal of edge i (p[i] -> p[i+1]): for positive area (counter-clockwise in
  // y-down pixels means clockwise on screen) the right-hand normal points out.
  const double s = area2 > 0 ? -1.0 : 1.0;
  std::vector<Px> normals(n);
  for (std::size_t i = 0; i < n; ++i) normals[i] = mul(left_normal(unit(sub(p[(i + 1) % n], p[i]))), s);
  std::vector<Px> inner(n), outer(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Px m = miter(normals[(i + n - 1) % n], normals[i]);
    inner[i] = sub(p[i], mul(m, 0.5));
    outer[i] = add(p[i], mul(m, 0.5));
  }
  const std::uint32_t in0 = static_cast<std::uint32_t>(out.vertices.size());
  for (std::size_t i = 0; i < n; ++i) out.add(vtx(inner[i], c, 1.0));
  const std::uint32_t out0 = static_cast<std::uint32_t>(out.vertices.size());
  for (std::size_t i = 0; i < n; ++i) out.add(vtx(outer[i], c, 0.0));
  for (std::uint32_t i = 1; i + 1 < n; ++i) out.tri(in0, in0 + i, in0 + i + 1);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t j = static_cast<std::uint32_t>((i + 1) % n);
    out.quad(in0 + i, in0 + j, out0 + j, out0 + i);
  }
}

void fill_fan(Px centre, const std::vector<Px>& rim, Color c, Mesh& out) {
  if (rim.size() < 2 || c.a == 0) return;
  // Rim vertices move 0.5 px along the radius: inner at full alpha, outer at zero.
  std::vector<Px> inner(rim.size()), outer(rim.size());
  for (std::size_t i = 0; i < rim.size(); ++i) {
    const Px d = unit(sub(rim[i], centre));
    inner[i] = sub(rim[i], mul(d, 0.5));
    outer[i] = add(rim[i], mul(d, 0.5));
  }
  const std::uint32_t vc = out.add(vtx(centre, c, 1.0));
  const std::uint32_t in0 = static_cast<std::uint32_t>(out.vertices.size());
  for (const Px& q : inner) out.add(vtx(q, c, 1.0));
  const std::uint32_t out0 = static_cast<std::uint32_t>(out.vertices.size());
  for (const Px& q : outer) out.add(vtx(q, c, 0.0));
  for (std::uint32_t i = 0; i + 1 < rim.size(); ++i) {
    out.tri(vc, in0 + i, in0 + i + 1);
    out.quad(in0 + i, in0 + i + 1, out0 + i + 1, out0 + i);
  }
}

void stroke(const std::vector<Px>& points, double width, Color c, bool closed, Mesh& out) {
  std::vector<Px> p = dedupe(points, closed);
  if (p.size() < 2 || c.a == 0 || !(width > 0)) {
    return;
  }
  if (p.size() == 2) closed = false;
  // Cross-section: offsets from the centre line and their alphas.
  const double h = width / 2.0;
  double core, edge, alpha;
  if (width >= 1.0) {
    core = h - 0.5;
    edge = h + 0.5;
    alpha = 1.0;
  } else {
    core = 0.0;
    edge = 1.0;
    alpha = width;
  }
  const std::size_t n = p.size();
  const std::size_t segs = closed ? n : n - 1;
  std::vector<Px> seg_normal(segs), seg_dir(segs);
  for (std::size_t i = 0; i < segs; ++i) {
    seg_dir[i] = unit(sub(p[(i + 1) % n], p[i]));
    seg_normal[i] = left_normal(seg_dir[i]);
  }
  // Per vertex: the mitre (unit offset of the centre line's sides).
  std::vector<Px> m(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (closed) m[i] = miter(seg_normal[(i + segs - 1) % segs], seg_normal[i % segs]);
    else if (i == 0) m[i] = seg_normal[0];
    else if (i == n - 1) m[i] = seg_normal[segs - 1];
    else m[i] = miter(seg_normal[i - 1], seg_normal[i]);
  }
  // Open ends: the body stops 0.5 px short of each end and a ramp runs 0.5 px beyond it.
  std::vector<Px> c_pts = p;
  if (!closed) {
    const double l0 = len(sub(p[1], p[0]));
    const double l1 = len(sub(p[n - 1], p[n - 2]));
    c_pts[0] = add(p[0], mul(seg_dir[0], std::min(0.5, l0 / 2)));
    c_pts[n - 1] = sub(p[n - 1], mul(seg_dir[segs - 1], std::min(0.5, l1 / 2)));
  }
  // Thin strokes (and exactly one pixel wide) have no core: the two ramps meet at the centre.
  const bool no_core = core <= 0.0;
  auto section = [&](Px at, Px mv, double a) {
    Section v;
    v.i[0] = out.add(vtx(sub(at, mul(mv, edge)), c, 0.0));
    v.i[1] = out.add(vtx(sub(at, mul(mv, core)), c, a));
    v.i[2] = no_core ? v.i[1] : out.add(vtx(add(at, mul(mv, core)), c, a));
    v.i[3] = out.add(vtx(add(at, mul(mv, edge)), c, 0.0));
    return v;
  };
  auto bridge = [&](const Section& a, const Section& b) {
    out.quad(a.i[0], b.i[0], b.i[1], a.i[1]);
    if (!no_core) out.quad(a.i[1], b.i[1], b.i[2], a.i[2]);
    out.quad(a.i[2], b.i[2], b.i[3], a.i[3]);
  };
  const Section first = section(c_pts[0], m[0], alpha);
  Section prev = first;
  if (!closed) bridge(section(sub(p[0], mul(seg_dir[0], 0.5)), m[0], 0.0), prev);
  for (std::size_t i = 1; i <= segs; ++i) {
    const std::size_t k = i % n;
    const Section cur = closed && k == 0 ? first : section(c_pts[k], m[k], alpha);
    bridge(prev, cur);
    prev = cur;
  }
  if (!closed) bridge(prev, section(add(p[n - 1], mul(seg_dir[segs - 1], 0.5)), m[n - 1], 0.0));
}

}  // namespace render
