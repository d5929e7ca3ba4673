#include "agents/world_model/self_localization.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "agents/world_model/field_marks.hpp"
#include "agents/world_model/seen_quantities.hpp"
#include "sim/field.hpp"

namespace agents::world_model {
namespace {

using sim::Vec2;
using sim::field::kPitchHalfLength;
using sim::field::kPitchHalfWidth;

// One named landmark of the see: where it is, and how far and in which direction
// (relative to the head, radians) it was seen, with the inverse variances of both.
struct MarkSighting {
  Vec2 at;
  double dist = 0.0, dir = 0.0;
  double w_dist = 0.0, w_dir = 0.0;  // 0: not measured
};

// Rounding to whole degrees: uniform within half a degree.
const double kDirVariance = std::pow(sim::deg2rad(0.5), 2) / 3.0;
constexpr int kMaxIterations = 6;
// The nearest marks carry nearly all the information (distance errors grow with distance,
// directions are equally good near and far); more only cost time.
constexpr int kMaxMarks = 12;

// One seen line: its id, printed direction (degrees) and distance.
struct LineSighting {
  int id = 0;
  double dir = 0.0;
  double dist = 0.0;
  bool has_dist = false;
};

struct Sightings {
  std::array<MarkSighting, kNumMarks> marks;
  int n = 0;
  std::array<LineSighting, 4> lines{};
  int n_seen_lines = 0;
  // Head-angle readings from the lines (both sides of each line), radians.
  std::array<double, 8> line_heads{};
  int n_lines = 0;
};

// Keeps the kMaxMarks nearest marks by printed distance (those without one last).
void keep_nearest(Sightings& s) {
  if (s.n <= kMaxMarks) return;
  auto key = [](const MarkSighting& m) { return m.dist >= 0.0 ? m.dist : 1e9; };
  std::partial_sort(s.marks.begin(), s.marks.begin() + kMaxMarks, s.marks.begin() + s.n,
                    [&](const MarkSighting& a, const MarkSighting& b) { return key(a) < key(b); });
  s.n = kMaxMarks;
}

void collect(const sim::See& see, double step, Sightings& s) {
  for (const sim::SeenObject& o : see.objects) {
    if (o.kind == sim::SeenKind::Line && !o.close && o.id >= 0 && o.id < 4 && s.n_lines + 4 <= 8) {
      s.lines[static_cast<std::size_t>(s.n_seen_lines++)] = {o.id, static_cast<double>(o.dir), o.dist, o.has_dist};
      for (bool outside : {false, true}) {
        s.line_heads[static_cast<std::size_t>(s.n_lines++)] = head_from_line(o.id, o.dir, outside, true);
        if (o.dir == 0) s.line_heads[static_cast<std::size_t>(s.n_lines++)] = head_from_line(o.id, o.dir, outside, false);
      }
      continue;
    }
    // A close entry ((F), (G)) does not name its landmark: a client cannot use it here.
    if ((o.kind != sim::SeenKind::Flag && o.kind != sim::SeenKind::Goal) || o.close) continue;
    if (o.id < 0 || o.id >= kNumMarks || s.n >= kNumMarks) continue;
    MarkSighting m;
    m.at = kMarks[static_cast<std::size_t>(o.id)];
    m.dir = sim::deg2rad(o.dir);
    m.w_dir = 1.0 / kDirVariance;
    m.dist = o.has_dist ? o.dist : -1.0;  // the printed distance, until keep_nearest
    s.marks[static_cast<std::size_t>(s.n++)] = m;
  }
  keep_nearest(s);
  for (int i = 0; i < s.n; ++i) {
    MarkSighting& m = s.marks[static_cast<std::size_t>(i)];
    if (m.dist < 0.0) {
      m.dist = 0.0;
      continue;
    }
    const Range r = seen_distance_range(m.dist, step);
    m.dist = r.mid();
    // Uniform within the interval; a floor keeps a zero-width interval from dominating.
    m.w_dist = 3.0 / std::max(r.half_width() * r.half_width(), 1e-4);
  }
}

// Where the marks put the player when its head angle is `head`: the mean of each mark's
// position minus its seen offset, nearer marks weighing more.
Vec2 position_for_head(const Sightings& s, double head) {
  Vec2 sum;
  double wsum = 0.0;
  for (int i = 0; i < s.n; ++i) {
    const MarkSighting& m = s.marks[static_cast<std::size_t>(i)];
    if (m.w_dist == 0.0) continue;
    const double w = 1.0 / (1.0 + m.dist * m.dist);
    sum += (m.at - Vec2::polar(m.dist, head + m.dir)) * w;
    wsum += w;
  }
  return wsum > 0.0 ? sum / wsum : Vec2{};
}

// How far the seen lines are from what pose (p, head) would show (spec §8.6), as a sum of
// normalized squared residuals of their directions and distances; a line the pose could
// not see counts heavily.
double line_cost(const Sightings& s, Vec2 p, double head, double step) {
  double cost = 0.0;
  for (int i = 0; i < s.n_seen_lines; ++i) {
    const LineSighting& l = s.lines[static_cast<std::size_t>(i)];
    double normal = 0.0, offset = 0.0;
    switch (static_cast<FieldLine>(l.id)) {
      case FieldLine::Left: normal = p.x < -kPitchHalfLength ? 0.0 : sim::kPi; offset = -kPitchHalfLength - p.x; break;
      case FieldLine::Right: normal = p.x > kPitchHalfLength ? sim::kPi : 0.0; offset = kPitchHalfLength - p.x; break;
      case FieldLine::Top: normal = p.y < -kPitchHalfWidth ? 0.5 * sim::kPi : -0.5 * sim::kPi; offset = -kPitchHalfWidth - p.y; break;
      case FieldLine::Bottom: normal = p.y > kPitchHalfWidth ? -0.5 * sim::kPi : 0.5 * sim::kPi; offset = kPitchHalfWidth - p.y; break;
    }
    const double sigma = sim::normalize_angle(normal - head);
    if (std::fabs(sigma) >= 0.5 * sim::kPi) {
      cost += 100.0;
      continue;
    }
    const double dir = sim::rad2deg(sigma > 0.0 ? sigma - 0.5 * sim::kPi : sigma + 0.5 * sim::kPi);
    // A line has no direction along itself: DIR -90 and 90 are the same sight (sigma near 0).
    const double e_dir = std::remainder(dir - l.dir, 180.0);
    cost += e_dir * e_dir / (0.25 / 3.0);
    if (l.has_dist) {
      const Range r = seen_distance_range(l.dist, step);
      const double e = std::fabs(offset / std::cos(sigma)) - r.mid();
      cost += 3.0 * e * e / std::max(r.half_width() * r.half_width(), 1e-4);
    }
  }
  return cost;
}

// The normalized squared residuals of pose (p, head); `line_head` (if finite) is one more
// measurement of the head angle.
struct Normal {
  double h[3][3] = {};
  double g[3] = {};
  double mark_cost = 0.0;  // the marks' residuals only (not the line's head reading)
  int mark_residuals = 0;
};

Normal normal_equations(const Sightings& s, Vec2 p, double head, double line_head, double line_weight) {
  Normal ne;
  auto add = [&](const double j[3], double e, double w) {
    for (int a = 0; a < 3; ++a) {
      ne.g[a] += w * j[a] * e;
      for (int b = 0; b < 3; ++b) ne.h[a][b] += w * j[a] * j[b];
    }
    ne.mark_cost += w * e * e;
    ++ne.mark_residuals;
  };
  for (int i = 0; i < s.n; ++i) {
    const MarkSighting& m = s.marks[static_cast<std::size_t>(i)];
    const Vec2 d = m.at - p;
    const double r2 = d.r2();
    if (r2 < 1e-4) continue;  // standing on the mark: no direction
    const double r = std::sqrt(r2);
    if (m.w_dist > 0.0) {
      const double j[3] = {-d.x / r, -d.y / r, 0.0};
      add(j, m.dist - r, m.w_dist);
    }
    const double j[3] = {d.y / r2, -d.x / r2, -1.0};
    add(j, sim::normalize_angle(m.dir - (std::atan2(d.y, d.x) - head)), m.w_dir);
  }
  if (std::isfinite(line_head)) {
    const double e = sim::normalize_angle(line_head - head);
    ne.g[2] += line_weight * e;
    ne.h[2][2] += line_weight;
  }
  return ne;
}

// Solves the 3×3 symmetric system h·x = g; false when it is singular.
bool solve3(const double h[3][3], const double g[3], double x[3], double inv[3][3]) {
  const double c00 = h[1][1] * h[2][2] - h[1][2] * h[2][1];
  const double c01 = h[1][2] * h[2][0] - h[1][0] * h[2][2];
  const double c02 = h[1][0] * h[2][1] - h[1][1] * h[2][0];
  const double det = h[0][0] * c00 + h[0][1] * c01 + h[0][2] * c02;
  if (!(std::fabs(det) > 1e-12)) return false;
  const double k = 1.0 / det;
  inv[0][0] = c00 * k;
  inv[0][1] = (h[0][2] * h[2][1] - h[0][1] * h[2][2]) * k;
  inv[0][2] = (h[0][1] * h[1][2] - h[0][2] * h[1][1]) * k;
  inv[1][0] = c01 * k;
  inv[1][1] = (h[0][0] * h[2][2] - h[0][2] * h[2][0]) * k;
  inv[1][2] = (h[0][2] * h[1][0] - h[0][0] * h[1][2]) * k;
  inv[2][0] = c02 * k;
  inv[2][1] = (h[0][1] * h[2][0] - h[0][0] * h[2][1]) * k;
  inv[2][2] = (h[0][0] * h[1][1] - h[0][1] * h[1][0]) * k;
  for (int a = 0; a < 3; ++a) x[a] = inv[a][0] * g[0] + inv[a][1] * g[1] + inv[a][2] * g[2];
  return true;
}

// Gauss-Newton from (p, head). Returns the fit with its final cost.
PoseFit refine(const Sightings& s, Vec2 p, double head, double line_head, double line_weight, double step) {
  double inv[3][3] = {};
  Normal ne;
  bool solved = false;
  for (int it = 0; it < kMaxIterations; ++it) {
    ne = normal_equations(s, p, head, line_head, line_weight);
    double dx[3];
    solved = solve3(ne.h, ne.g, dx, inv);
    if (!solved) break;
    p += Vec2{dx[0], dx[1]};
    head = sim::normalize_angle(head + dx[2]);
    // A millimetre and a thousandth of a degree: far below what the see can tell.
    if (std::fabs(dx[0]) + std::fabs(dx[1]) < 1e-3 && std::fabs(dx[2]) < 2e-5) break;
  }
  // The residuals and the covariance of the last iteration: the final step was negligible.
  PoseFit fit;
  fit.pose = {p, head};
  fit.marks = s.n;
  const int residuals = ne.mark_residuals + 2 * s.n_seen_lines;
  fit.rms = residuals > 0 ? std::sqrt((ne.mark_cost + line_cost(s, p, head, step)) / residuals) : 0.0;
  if (solved) fit.pos_sigma = std::sqrt(std::max(0.0, 0.5 * (inv[0][0] + inv[1][1])));
  return fit;
}

// With a single mark the position follows from the head angle alone.
PoseFit single_mark(const Sightings& s, double head) {
  PoseFit fit;
  fit.pose = {position_for_head(s, head), head};
  fit.marks = s.n;
  fit.pos_sigma = 0.01 * s.marks[0].dist + 0.1;
  return fit;
}

}  // namespace

double head_from_line(int line_id, int dir_deg, bool outside, bool plus) {
  // The outward normal of the line as seen from the pitch side, flipped beyond it.
  double normal = 0.0;
  switch (static_cast<FieldLine>(line_id)) {
    case FieldLine::Left: normal = sim::kPi; break;
    case FieldLine::Right: normal = 0.0; break;
    case FieldLine::Top: normal = -0.5 * sim::kPi; break;
    case FieldLine::Bottom: normal = 0.5 * sim::kPi; break;
  }
  if (outside) normal += sim::kPi;
  // DIR = sigma - 90 for sigma > 0, sigma + 90 otherwise (sigma = normal - head).
  const double sigma_deg = dir_deg < 0 ? dir_deg + 90.0 : (dir_deg > 0 ? dir_deg - 90.0 : (plus ? 90.0 : -90.0));
  return sim::normalize_angle(normal - sim::deg2rad(sigma_deg));
}

std::optional<PoseFit> fit_pose(const sim::See& see, const std::optional<Pose>& prior, double quantize_step_l) {
  Sightings s;
  collect(see, quantize_step_l, s);
  int with_dist = 0;
  for (int i = 0; i < s.n; ++i) with_dist += s.marks[static_cast<std::size_t>(i)].w_dist > 0.0 ? 1 : 0;
  if (with_dist == 0) return std::nullopt;

  // Candidate head angles: each reading of each line, else the prior, else eight compass points.
  std::array<double, 8> heads{};
  int n_heads = 0;
  for (int i = 0; i < s.n_lines; ++i) heads[static_cast<std::size_t>(n_heads++)] = s.line_heads[static_cast<std::size_t>(i)];
  if (n_heads == 0 && prior) heads[static_cast<std::size_t>(n_heads++)] = prior->head;
  if (n_heads == 0)
    for (int k = 0; k < 8; ++k) heads[static_cast<std::size_t>(n_heads++)] = sim::normalize_angle(k * sim::kPi / 4.0);
  const bool from_lines = s.n_lines > 0;

  // Order the candidates: with a prior, nearest the prior first; else by how well they
  // explain the marks.
  std::array<double, 8> score{};
  std::array<int, 8> order{};
  for (int i = 0; i < n_heads; ++i) {
    const double h = heads[static_cast<std::size_t>(i)];
    if (prior) {
      score[static_cast<std::size_t>(i)] = std::fabs(sim::normalize_angle(h - prior->head));
    } else {
      const Vec2 p = position_for_head(s, h);
      score[static_cast<std::size_t>(i)] = normal_equations(s, p, h, NAN, 0.0).mark_cost + line_cost(s, p, h, quantize_step_l);
    }
    order[static_cast<std::size_t>(i)] = i;
  }
  std::sort(order.begin(), order.begin() + n_heads,
            [&](int a, int b) { return score[static_cast<std::size_t>(a)] < score[static_cast<std::size_t>(b)]; });

  if (with_dist < 2 && s.n < 2) {
    if (!from_lines && !prior) return std::nullopt;  // nothing fixes the head angle
    // The line readings (or the prior) give the head; the line's distance tells the readings apart.
    double h = heads[static_cast<std::size_t>(order[0])];
    double best = 1e300;
    for (int i = 0; from_lines && i < n_heads; ++i) {
      const double c = heads[static_cast<std::size_t>(i)];
      const double cost = line_cost(s, position_for_head(s, c), c, quantize_step_l);
      if (cost < best) {
        best = cost;
        h = c;
      }
    }
    return single_mark(s, h);
  }

  std::optional<PoseFit> best;
  const double line_weight = 1.0 / kDirVariance;
  for (int k = 0; k < n_heads; ++k) {
    const double h = heads[static_cast<std::size_t>(order[static_cast<std::size_t>(k)])];
    // The prior's position is a good enough start for the reading nearest its head.
    const Vec2 start = prior && k == 0 ? prior->pos : position_for_head(s, h);
    const PoseFit fit = refine(s, start, h, from_lines ? h : NAN, line_weight, quantize_step_l);
    if (!best || fit.rms < best->rms) best = fit;
    if (best->rms < 2.5) break;  // consistent with the quantization (about 1): no need to look further
  }
  return best;
}

}  // namespace agents::world_model
