#include "anatomy/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace legsim::anatomy {

namespace {

std::vector<std::array<int, 3>> triangles(const Surface& s) {
  std::vector<std::array<int, 3>> t;
  t.reserve(2 * s.quads.size());
  for (const auto& q : s.quads) {
    t.push_back({q[0], q[1], q[2]});
    if (q[3] != q[2]) t.push_back({q[0], q[2], q[3]});
  }
  return t;
}

}  // namespace

ManifoldCheck check_manifold(const Surface& s) {
  std::map<std::pair<int, int>, std::pair<int, int>> edges;  // (min,max) -> (forward, backward)
  for (const auto& q : s.quads) {
    const int nv = q[3] == q[2] ? 3 : 4;
    for (int i = 0; i < nv; ++i) {
      const int a = q[i], b = q[(i + 1) % nv];
      auto& e = edges[{std::min(a, b), std::max(a, b)}];
      (a < b ? e.first : e.second)++;
    }
  }
  ManifoldCheck c;
  for (const auto& [k, e] : edges) {
    const int n = e.first + e.second;
    if (n == 1)
      ++c.boundary_edges;
    else if (n > 2)
      ++c.nonmanifold_edges;
    else if (e.first != 1)
      ++c.misoriented_edges;
  }
  return c;
}

double surface_area(const Surface& s) {
  double a = 0;
  for (const auto& t : triangles(s))
    a += 0.5 * norm(cross(s.nodes[t[1]] - s.nodes[t[0]], s.nodes[t[2]] - s.nodes[t[0]]));
  return a;
}

double enclosed_volume(const Surface& s) {
  double v = 0;
  for (const auto& t : triangles(s))
    v += dot(s.nodes[t[0]], cross(s.nodes[t[1]], s.nodes[t[2]])) / 6.0;
  return v;
}

Vec3 enclosed_centroid(const Surface& s) {
  // Tetrahedra from a reference point inside the bounding box keep round-off small.
  Vec3 ref{};
  for (const auto& p : s.nodes) ref += p;
  ref = ref / static_cast<double>(s.nodes.size());
  double v = 0;
  Vec3 c{};
  for (const auto& t : triangles(s)) {
    const Vec3 a = s.nodes[t[0]] - ref, b = s.nodes[t[1]] - ref, d = s.nodes[t[2]] - ref;
    const double dv = dot(a, cross(b, d)) / 6.0;
    v += dv;
    c += (dv / 4.0) * (a + b + d);
  }
  return ref + c / v;
}

TrianglePoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b,
                                        const Vec3& c) {
  // Voronoi regions of the triangle (Ericson, Real-Time Collision Detection 5.1.5).
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return {a, {1, 0, 0}};
  const Vec3 bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return {b, {0, 1, 0}};
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    const double t = d1 / (d1 - d3);
    return {a + t * ab, {1 - t, t, 0}};
  }
  const Vec3 cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return {c, {0, 0, 1}};
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    const double t = d2 / (d2 - d6);
    return {a + t * ac, {1 - t, 0, t}};
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double t = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return {b + t * (c - b), {0, 1 - t, t}};
  }
  const double den = 1.0 / (va + vb + vc);
  const double v = vb * den, w = vc * den;
  return {a + v * ab + w * ac, {1 - v - w, v, w}};
}

double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return norm(p - closest_point_on_triangle(p, a, b, c).point);
}

bool segment_crosses_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                              const Vec3& c) {
  // Moller-Trumbore restricted to the segment; touching within round-off does not count.
  const Vec3 d = q - p, e1 = b - a, e2 = c - a;
  const Vec3 h = cross(d, e2);
  const double det = dot(e1, h);
  const double scale = norm(e1) * norm(e2) * norm(d);
  if (std::abs(det) <= 1e-12 * scale) return false;
  const double f = 1.0 / det;
  const Vec3 sv = p - a;
  const double u = f * dot(sv, h);
  constexpr double eps = 1e-9;
  if (u < eps || u > 1 - eps) return false;
  const Vec3 qv = cross(sv, e1);
  const double v = f * dot(d, qv);
  if (v < eps || u + v > 1 - eps) return false;
  const double t = f * dot(e2, qv);
  return t > eps && t < 1 - eps;
}

SurfaceIndex::SurfaceIndex(const Surface& s, double cell)
    : s_(s), cell_(cell), tris_(triangles(s)) {
  for (int t = 0; t < static_cast<int>(tris_.size()); ++t) {
    Vec3 lo = s.nodes[tris_[t][0]], hi = lo;
    for (int i = 1; i < 3; ++i) {
      const Vec3& p = s.nodes[tris_[t][i]];
      lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
      hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
    }
    const Key a = key(lo), b = key(hi);
    for (int i = a.i; i <= b.i; ++i)
      for (int j = a.j; j <= b.j; ++j)
        for (int k = a.k; k <= b.k; ++k) grid_[Key{i, j, k}].push_back(t);
  }
}

SurfaceIndex::Key SurfaceIndex::key(const Vec3& p) const {
  return {static_cast<int>(std::floor(p.x / cell_)), static_cast<int>(std::floor(p.y / cell_)),
          static_cast<int>(std::floor(p.z / cell_))};
}

template <class F>
void SurfaceIndex::visit(const Vec3& lo, const Vec3& hi, F&& f) const {
  const Key a = key(lo), b = key(hi);
  for (int i = a.i; i <= b.i; ++i)
    for (int j = a.j; j <= b.j; ++j)
      for (int k = a.k; k <= b.k; ++k) {
        auto it = grid_.find(Key{i, j, k});
        if (it == grid_.end()) continue;
        for (int t : it->second) f(t);
      }
}

double SurfaceIndex::distance(const Vec3& p, double radius) const {
  double best = std::numeric_limits<double>::infinity();
  const Vec3 r{radius, radius, radius};
  visit(p - r, p + r, [&](int t) {
    const auto& tr = tris_[t];
    best = std::min(best,
                    point_triangle_distance(p, s_.nodes[tr[0]], s_.nodes[tr[1]], s_.nodes[tr[2]]));
  });
  return best <= radius ? best : std::numeric_limits<double>::infinity();
}

bool SurfaceIndex::crosses(const Vec3& p, const Vec3& q, int skip_a, int skip_b) const {
  const Vec3 lo{std::min(p.x, q.x), std::min(p.y, q.y), std::min(p.z, q.z)};
  const Vec3 hi{std::max(p.x, q.x), std::max(p.y, q.y), std::max(p.z, q.z)};
  bool hit = false;
  visit(lo, hi, [&](int t) {
    if (hit) return;
    const auto& tr = tris_[t];
    for (int i = 0; i < 3; ++i)
      if (tr[i] == skip_a || tr[i] == skip_b) return;
    hit = segment_crosses_triangle(p, q, s_.nodes[tr[0]], s_.nodes[tr[1]], s_.nodes[tr[2]]);
  });
  return hit;
}

namespace {

double mean_edge(const Surface& s) {
  double sum = 0;
  int n = 0;
  for (const auto& q : s.quads)
    for (int i = 0; i < 4; ++i) {
      sum += norm(s.nodes[q[(i + 1) % 4]] - s.nodes[q[i]]);
      ++n;
    }
  return n > 0 ? sum / n : 1.0;
}

template <class F>
void for_each_edge(const Surface& s, F&& f) {
  for (const auto& q : s.quads) {
    const int nv = q[3] == q[2] ? 3 : 4;
    for (int i = 0; i < nv; ++i) {
      const int a = q[i], b = q[(i + 1) % nv];
      if (a < b)
        f(a, b);
      else
        f(b, a);  // each interior edge is then seen twice: harmless for a yes/no test
    }
  }
}

}  // namespace

double surface_distance(const Surface& a, const Surface& b, double radius) {
  const double cell = std::max(radius, 0.5 * (mean_edge(a) + mean_edge(b)));
  const SurfaceIndex ia(a, cell), ib(b, cell);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : a.nodes) best = std::min(best, ib.distance(p, radius));
  for (const auto& p : b.nodes) best = std::min(best, ia.distance(p, radius));
  return best;
}

bool surfaces_cross(const Surface& a, const Surface& b) {
  const double cell = 0.5 * (mean_edge(a) + mean_edge(b));
  const SurfaceIndex ia(a, cell), ib(b, cell);
  bool hit = false;
  for_each_edge(a, [&](int p, int q) {
    if (!hit) hit = ib.crosses(a.nodes[p], a.nodes[q], -1, -1);
  });
  for_each_edge(b, [&](int p, int q) {
    if (!hit) hit = ia.crosses(b.nodes[p], b.nodes[q], -1, -1);
  });
  return hit;
}

bool self_crosses(const Surface& a) {
  const SurfaceIndex ia(a, mean_edge(a));
  bool hit = false;
  for_each_edge(a, [&](int p, int q) {
    if (!hit) hit = ia.crosses(a.nodes[p], a.nodes[q], p, q);
  });
  return hit;
}

}  // namespace legsim::anatomy
