#pragma once
// Geometric queries on closed quadrilateral surfaces: closedness, enclosed volume, area, centroid,
// smallest distance between surfaces and edge/triangle crossing tests through a uniform grid.
#include <array>
#include <limits>
#include <unordered_map>
#include <vector>

#include "core/vec3.hpp"

namespace legsim::anatomy {

struct Surface {
  std::vector<Vec3> nodes;
  std::vector<std::array<int, 4>> quads;  // 0-based, outward; a triangle repeats its 3rd node
};

struct ManifoldCheck {
  int boundary_edges = 0;     // edges used once
  int nonmanifold_edges = 0;  // edges used more than twice
  int misoriented_edges = 0;  // edges used twice in the same direction
  bool ok() const {
    return boundary_edges == 0 && nonmanifold_edges == 0 && misoriented_edges == 0;
  }
};

ManifoldCheck check_manifold(const Surface& s);
double surface_area(const Surface& s);
double enclosed_volume(const Surface& s);  // > 0 for outward normals
Vec3 enclosed_centroid(const Surface& s);
// The point of triangle abc closest to p, and its barycentric coordinates (weights of a, b, c).
struct TrianglePoint {
  Vec3 point;
  std::array<double, 3> bary;
};
TrianglePoint closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);
double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);
bool segment_crosses_triangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b,
                              const Vec3& c);

// Triangles of a surface in a uniform grid (keeps a reference: the surface must outlive it).
class SurfaceIndex {
 public:
  SurfaceIndex(const Surface& s, double cell);
  // Smallest distance from p to the surface, searching up to `radius` (infinity beyond).
  double distance(const Vec3& p, double radius) const;
  // Whether segment pq crosses a triangle; triangles holding node `skip_a` or `skip_b` (indices of
  // this surface, -1 for none) are ignored.
  bool crosses(const Vec3& p, const Vec3& q, int skip_a, int skip_b) const;

 private:
  struct Key {
    int i, j, k;
    bool operator==(const Key& o) const { return i == o.i && j == o.j && k == o.k; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return (static_cast<std::size_t>(k.i) * 73856093u) ^
             (static_cast<std::size_t>(k.j) * 19349663u) ^
             (static_cast<std::size_t>(k.k) * 83492791u);
    }
  };
  Key key(const Vec3& p) const;
  template <class F>
  void visit(const Vec3& lo, const Vec3& hi, F&& f) const;
  const Surface& s_;
  double cell_;
  std::vector<std::array<int, 3>> tris_;
  std::unordered_map<Key, std::vector<int>, KeyHash> grid_;
};

// Smallest distance between two surfaces (nodes of each against the facets of the other),
// searched up to `radius`.
double surface_distance(const Surface& a, const Surface& b, double radius);
// Whether any edge of one surface crosses a facet of the other.
bool surfaces_cross(const Surface& a, const Surface& b);
// Whether any edge crosses a facet of the same surface that does not share a node with it.
bool self_crosses(const Surface& a);

}  // namespace legsim::anatomy
