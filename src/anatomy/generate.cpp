// The generated leg: each bone is a BodySpec (sections lofted along an axis, lids at both ends)
// whose shape functions come from the parameter file; articular pairs are built as offsets of a
// shared analytic surface (cylinder, plane, sphere) by the cartilage gap, or, for the fibula, by
// placing the bone so that the measured smallest distance equals the gap.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "anatomy/body.hpp"
#include "anatomy/flesh.hpp"
#include "anatomy/geometry.hpp"
#include "anatomy/mesh.hpp"
#include "anatomy/params.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"

namespace legsim::anatomy {

namespace {

constexpr double kPi = constants::pi;

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3 - 2 * t);
}

// Knot table interpolated with smoothstep between knots (C1, same at every level).
double table(const std::vector<std::pair<double, double>>& k, double t) {
  if (t <= k.front().first) return k.front().second;
  for (std::size_t i = 1; i < k.size(); ++i)
    if (t <= k[i].first) {
      const double s = smoothstep((t - k[i - 1].first) / (k[i].first - k[i - 1].first));
      return k[i - 1].second + s * (k[i].second - k[i - 1].second);
    }
  return k.back().second;
}

// Height h(d) of a circular arc of radius r (h = sqrt(r^2 - d^2) for |d| <= de), continued beyond
// de by a curve whose slope dh/d|d| turns from the arc's tangent to `s_end` over `ease`. With
// s_end >= the tangent slope the curve turns away from the circle's inside, so it stays outside.
double arc_eased(double d, double r, double de, double ease, double s_end = 0.0) {
  const double ad = std::abs(d);
  if (ad <= de) return std::sqrt(r * r - ad * ad);
  const double he = std::sqrt(r * r - de * de), s0 = -de / he;
  const double t = ad - de;
  if (t <= ease) return he + s0 * t + (s_end - s0) * t * t / (2 * ease);
  return he + 0.5 * (s0 + s_end) * ease + s_end * (t - ease);
}

// max(t, 0) with its corner rounded over |t| < w: a quadratic, C1, at or above both lines and
// equal to them outside the band (a surface blended with it keeps its gaps away from the band).
double fillet_ramp(double t, double w) {
  return t >= w ? t : (t <= -w ? 0.0 : (t + w) * (t + w) / (4 * w));
}

// min(a, b) rounded the same way (b exactly where a is beyond it by w or more).
double fillet_min(double a, double b, double w) {
  const double t = a - b;
  return t >= w ? b : a - fillet_ramp(t, w);
}

// max(a, b) rounded the same way: at or above both, a exactly where it is beyond b by w or more.
double fillet_max(double a, double b, double w) {
  return b + fillet_ramp(a - b, w);
}

// Three passes of: every face of `kind` whose nodes all lie `on` an analytic concave surface has
// a `sag` (how far its chords lie on the convex partner's side of that surface), and each node
// moves away from the partner (`lift`) by the largest sag of its faces.
void relieve_faces(BodyMesh& m, int kind, const std::function<bool(const Vec3&)>& on,
                   const std::function<double(const BodyFace&)>& sag,
                   const std::function<void(Vec3&, double)>& lift) {
  for (int pass = 0; pass < 3; ++pass) {
    std::map<int, double> push;
    for (const auto& fc : m.faces) {
      if (fc.kind != kind) continue;
      if (!std::all_of(fc.n.begin(), fc.n.end(), [&](int i) { return on(m.nodes[i]); })) continue;
      const double d = sag(fc);
      for (int i : fc.n) push[i] = std::max(push[i], d);
    }
    for (const auto& [i, d] : push)
      if (d > 0) lift(m.nodes[i], d);
  }
}

// A concave articular lid (nodes on radius rt about an axis or centre) has facets whose centres
// lie inside rt by their chord sag, closer to the convex partner than the gap. Pushing each node
// out by the largest sag of its faces puts the facets, not only the nodes, at the gap, at every
// level. `radial` gives a point's offset from the axis (or centre).
void relieve_concave(BodyMesh& m, int kind, const std::function<Vec3(const Vec3&)>& radial,
                     double rt, double fraction = 1.0) {
  relieve_faces(
      m, kind, [&](const Vec3& q) { return std::abs(norm(radial(q)) - rt) < 0.05 * rt; },
      [&](const BodyFace& fc) {
        Vec3 c{};
        for (int i : fc.n) c += m.nodes[i];
        return fraction * (rt - norm(radial(c / 4.0)));
      },
      [&](Vec3& q, double d) { q += d * normalized(radial(q)); });
}

// The same for a concave face given as a height z = surface(x, y) (z down, the convex partner
// below): a face whose nodes all lie on it within `tol` sags below it between them, at the
// centre or at the centroid of a triangle of either diagonal split (the gap is measured on
// triangles), and its nodes rise.
void relieve_concave_height(BodyMesh& m, int kind,
                            const std::function<double(double, double)>& surface, double tol) {
  relieve_faces(
      m, kind, [&](const Vec3& q) { return std::abs(q.z - surface(q.x, q.y)) < tol; },
      [&](const BodyFace& fc) {
        double deficit = 0;
        auto sag = [&](const Vec3& q) { deficit = std::max(deficit, q.z - surface(q.x, q.y)); };
        Vec3 c{};
        for (int i : fc.n) c += m.nodes[i];
        sag(c / 4.0);
        for (int k = 0; k < 4; ++k)
          sag((m.nodes[fc.n[k]] + m.nodes[fc.n[(k + 1) % 4]] + m.nodes[fc.n[(k + 2) % 4]]) / 3.0);
        return deficit;
      },
      [](Vec3& q, double d) { q.z -= d; });
}

struct Bone {
  std::string name;
  BodySpec spec;
  BodyMesh mesh;
};

Surface surface_of(const Bone& b) {
  Surface s;
  s.nodes = b.mesh.nodes;
  for (const auto& f : b.mesh.faces) s.quads.push_back(f.n);
  return s;
}

// Mid-level quantities shared by several bones (SI, heel-origin SAE frame).
struct Frame {
  double x_a, z_a, R, z_dome, z_tb;  // ankle axis, dome radius, dome apex z, talus bottom z
  double x_t0, x_t1, z_pf, z_mm_tip, z_plat, x_tib;
  double x_k, z_k, Rc;
  double y_mm_inner;  // medial malleolus starts medial of this y
  // Subtalar facet: the talus's plantar face is a cylinder of radius st_R about an x-parallel
  // axis st_R below its crest (at y = 0, z = z_tb); the calcaneus's top the concentric one at the
  // gap, so the gap is exact. Beyond st_ycap (clear of the talus) the calcaneus's top eases to
  // level over st_ease instead of falling on (the sustentaculum stays a shelf). The cylinder is
  // the posterior facet, under the talar body: from st_x0 to st_x1 it fades to the plane under the
  // neck and head (the head is convex, on the navicular; grooved, its end section hung 1.4 mm
  // lower and the tarsal body holding it grew by as much). st_R = 0: a flat plane. The facet's z
  // at (x, y), `offset` below the talus's:
  double subtalar_z(double x, double y, double offset) const {
    if (st_R <= 0) return z_tb + offset;
    const double r = st_R - offset;
    const double de = offset > 0 ? std::min(st_ycap, 0.9 * r) : 0.95 * r;
    const double keep = 1 - smoothstep((x - st_x0) / (st_x1 - st_x0));
    return z_tb + offset + keep * (r - arc_eased(std::min(std::abs(y), 0.99 * r), r, de, st_ease));
  }
  // The calcaneus's top over the fade: the talus's plantar face slopes along x there, so the
  // vertical offset that keeps the gap normal to it is the gap over the slope's cosine (a
  // first-order correction of at most 0.03 mm; level 1's smallest distance in the fade, 0.94 mm,
  // is not this slope's).
  double subtalar_top(double x, double y, double gap) const {
    constexpr double h = 1e-4;
    const double sx = (subtalar_z(x + h, y, 0.0) - subtalar_z(x - h, y, 0.0)) / (2 * h);
    return subtalar_z(x, y, gap) + gap * (std::sqrt(1 + sx * sx) - 1);
  }
  double st_R = 0, st_ycap = 0, st_ease = 0, st_x0 = 0, st_x1 = 0;
};

// An attachment's weights over the surface nodes around the target t. The patch: the nodes within
// `radius` of t's closest surface point p, and the corners of p's triangle. The weights: the even
// ones, u = 1/n, changed as little as possible (in the u-weighted norm) to move their mean to p in
// the tangent plane: w_i = u (1 + b . d_i) with C b = p - c, c the even mean, d_i = x_i - c and C
// the patch's second moment sum u d_i d_i^T, all in the plane. Where that leaves a weight under a
// quarter of u (p near the patch's rim: the few nodes of a coarse mesh), the weights are p's
// barycentric coordinates in its triangle instead.
AttachmentWeights weigh_attachment(const Surface& s, const std::vector<int>& gid, const Vec3& t,
                                   double radius, const std::string& name) {
  TrianglePoint best{};
  std::array<int, 3> tri{};
  double dmin = std::numeric_limits<double>::infinity();
  for (const auto& q : s.quads)
    for (const std::array<int, 3>& c :
         {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
      if (c[1] == c[2]) continue;  // a triangle's repeated corner
      const TrianglePoint tp =
          closest_point_on_triangle(t, s.nodes[c[0]], s.nodes[c[1]], s.nodes[c[2]]);
      const double d = norm(tp.point - t);
      if (d < dmin) dmin = d, best = tp, tri = c;
    }
  const Vec3 p = best.point;
  std::vector<int> patch(tri.begin(), tri.end());
  for (std::size_t i = 0; i < s.nodes.size(); ++i)
    if (norm(s.nodes[i] - p) <= radius) patch.push_back(static_cast<int>(i));
  std::sort(patch.begin(), patch.end(), [&](int a, int b) { return gid[a] < gid[b]; });
  patch.erase(std::unique(patch.begin(), patch.end()), patch.end());
  const Vec3 nrm = cross(s.nodes[tri[1]] - s.nodes[tri[0]], s.nodes[tri[2]] - s.nodes[tri[0]]);
  const Vec3 e1 = (s.nodes[tri[1]] - s.nodes[tri[0]]) / norm(s.nodes[tri[1]] - s.nodes[tri[0]]);
  const Vec3 e2 = cross(nrm / norm(nrm), e1);
  const double u = 1.0 / static_cast<double>(patch.size());
  Vec3 c;
  for (int i : patch) c += u * s.nodes[i];
  double c00 = 0, c01 = 0, c11 = 0;
  for (int i : patch) {
    const Vec3 d = s.nodes[i] - c;
    c00 += u * dot(d, e1) * dot(d, e1);
    c01 += u * dot(d, e1) * dot(d, e2);
    c11 += u * dot(d, e2) * dot(d, e2);
  }
  const double det = c00 * c11 - c01 * c01;
  AttachmentWeights a{name, {}, {}};
  bool spread = patch.size() >= 3 && det > 1e-9 * (c00 + c11) * (c00 + c11);
  if (spread) {
    const double r1 = dot(p - c, e1), r2 = dot(p - c, e2);
    const double b1 = (c11 * r1 - c01 * r2) / det, b2 = (c00 * r2 - c01 * r1) / det;
    for (int i : patch) {
      const Vec3 d = s.nodes[i] - c;
      const double w = u * (1.0 + b1 * dot(d, e1) + b2 * dot(d, e2));
      if (!(w >= 0.25 * u)) spread = false;
      a.nodes.push_back(gid[i]);
      a.weights.push_back(w);
    }
  }
  if (!spread) {
    a.nodes.clear();
    a.weights.clear();
    for (int k = 0; k < 3; ++k)
      if (best.bary[k] > 1e-9) {
        a.nodes.push_back(gid[tri[k]]);
        a.weights.push_back(best.bary[k]);
      }
  }
  double sum = 0;
  for (double w : a.weights) sum += w;
  for (double& w : a.weights) w /= sum;
  return a;
}

}  // namespace

const AttachmentWeights* LegMesh::find_attachment_weights(const std::string& name) const {
  for (const auto& a : attachment_weights)
    if (a.name == name) return &a;
  return nullptr;
}

int LegMesh::find_part(const std::string& name) const {
  for (std::size_t i = 0; i < parts.size(); ++i)
    if (parts[i].name == name) return static_cast<int>(i);
  return -1;
}
const NodeSet* LegMesh::find_node_set(const std::string& name) const {
  for (const auto& s : node_sets)
    if (s.name == name) return &s;
  return nullptr;
}
const SegmentSet* LegMesh::find_segment_set(const std::string& name) const {
  for (const auto& s : segment_sets)
    if (s.name == name) return &s;
  return nullptr;
}

std::vector<std::array<int, 4>> bone_surface(const LegMesh& mesh, const std::string& bone) {
  std::vector<std::array<int, 4>> out;
  for (std::size_t e = 0; e < mesh.shells.size(); ++e)
    if (mesh.parts[mesh.shell_part[e]].bone == bone) out.push_back(mesh.shells[e]);
  return out;
}

namespace {

// Segment limits along the tibia on level-0 cell boundaries (30 cells), so every level splits
// the parts in the same place.
constexpr double kTibiaProximal = 6.0 / 30.0, kTibiaDistal = 26.0 / 30.0;

struct Head {
  double x = 0, y = 0, z = 0, R = 0, dmax = 0;
};

using Classifier = std::function<std::pair<std::string, std::string>(
    const Vec3& centroid, const Vec3& normal, double tau, int kind, bool solid)>;

class Generator {
 public:
  Generator(const AnatomyParams& p, int level) : p_(p), r_(1 << level) {}
  LegMesh run();

 private:
  double P(const char* n) const { return p_.get(n); }
  // A count from the data (layers, smoothing steps): a cast would truncate 2.5 to 2 unseen.
  int count(const char* n) const {
    const double v = P(n);
    if (!(v >= 0 && v <= 1e6) || v != std::floor(v))
      throw InputError(std::string("anatomy data: ") + n + " must be a whole number >= 0, got " +
                       std::to_string(v));
    return static_cast<int>(v);
  }
  double S(const char* g) const { return p_.scale.at(g); }
  void frame();
  Bone talus();
  Bone calcaneus();
  Bone tibia(double y_lat_outer);
  Bone femur();
  Bone fibula(double dy_head, double dy_mall);
  Bone rigid(const std::string& name, double x0, double x1, std::function<SectionBox(double)> box,
             std::function<double(double, double)> lid0, bool round1, int n = 4, int layers = 1,
             std::function<double(double)> tilt = nullptr);
  void assemble(const Bone& b, const Classifier& cls);
  int part(const std::string& name, const std::string& bone, PartKind kind);
  int region(const std::string& bone, const std::string& name);
  void flesh(double x_mid_end, double x_fore, double x_toes);
  void improve_bones(const std::vector<Bone*>& moving, const std::vector<const Bone*>& others);
  void sets();
  double talus_half_width(double x) const;
  double talus_centre_y(double tau) const;

  const AnatomyParams& p_;
  int r_;
  Frame f_{};
  Head head_{};
  double calc_front_ = 0;
  LegMesh mesh_;
  std::map<std::string, Bone> bones_;
  std::map<std::string, std::vector<int>> gid_;  // bone -> local node -> global id (0 unused)
};

void Generator::frame() {
  Frame& f = f_;
  f.R = P("talar_dome_radius");
  f.x_a = P("ankle_axis_x");
  f.z_a = -(P("heel_pad_thickness") + P("ankle_axis_above_calcaneus"));
  f.z_dome = f.z_a - f.R;
  f.z_tb = f.z_dome + P("talus_height");
  f.x_t0 = f.x_a - 0.5 * P("trochlea_length") - 0.004 * S("foot_length");
  f.x_t1 = f.x_t0 + P("talus_length");
  f.z_pf = f.z_dome - P("gap_talus_tibia");
  f.z_mm_tip = f.z_pf + P("medial_malleolus_below_plafond");
  f.z_plat = f.z_mm_tip - P("tibia_length");
  f.x_tib = f.x_a + 0.001 * S("foot_length");
  f.Rc = P("femur_condyle_radius");
  f.x_k = f.x_tib;
  f.z_k = f.z_plat - (f.Rc + P("gap_femur_tibia"));
  f.y_mm_inner = -(0.5 * P("trochlea_breadth_anterior") + 0.002 + P("gap_talus_tibia") + 0.002);
  // The facet's bend spreads evenly over the talus's breadth at the ankle axis.
  const double bend = P("subtalar_facet_bend");
  f.st_R = bend > 0 ? 2 * talus_half_width(f.x_a) / bend : 0.0;
  // The talus's widest reach from y = 0 (its neck turns medially), plus a margin.
  for (int i = 0; i <= 64; ++i) {
    const double tau = i / 64.0, x = f.x_t0 + tau * (f.x_t1 - f.x_t0);
    const double uc = talus_centre_y(tau);
    f.st_ycap = std::max(f.st_ycap, std::abs(uc) + talus_half_width(x) + 0.002);
  }
  f.st_ease = 0.25 * f.st_ycap;
  // The posterior facet ends with the trochlea; the fade spans the talar neck.
  f.st_x0 = f.x_a + 0.5 * P("trochlea_length");
  f.st_x1 = f.st_x0 + 0.3 * P("talus_length");
}

// Neck and head turn medially (OpenSim talus: the head's lateral edge retreats, its medial edge
// stays): the section centre moves medially (-y on the right leg) in front of the trochlea.
double Generator::talus_centre_y(double tau) const {
  return -P("talus_neck_medial_shift") * smoothstep((tau - 0.6) / 0.4);
}

double Generator::talus_half_width(double x) const {
  const double ba = 0.5 * P("trochlea_breadth_anterior") + 0.002;
  const double bp = 0.5 * P("trochlea_breadth_posterior") + 0.002;
  const double t = (x - f_.x_t0) / (f_.x_t1 - f_.x_t0);
  return table({{0.0, bp}, {0.6, ba}, {0.75, 0.8 * ba}, {1.0, 0.8 * ba}}, t);
}

// Talus, swept posterior to anterior (u = y, v = z, w = x). Flat top on the dome cylinder about
// the (y-parallel) ankle axis, plantar face on the subtalar facet (flat, or concave on the
// calcaneus's ridge), spherical head.
Bone Generator::talus() {
  const Frame f = f_;
  Bone b{"talus", {}, {}};
  BodySpec& s = b.spec;
  s.e1 = {0, 1, 0};
  s.e2 = {0, 0, 1};
  s.e3 = {1, 0, 0};
  s.n = 4 * r_;
  s.m = 8 * r_;
  s.layers = 2 * r_;
  s.w0 = f.x_t0;
  s.w1 = f.x_t1;
  const double R = f.R, de = 0.8 * R, ease = 0.35 * R, xa = f.x_a, za = f.z_a;
  auto top = [=](double x) { return za - arc_eased(x - xa, R, de, ease); };
  const double L = f.x_t1 - f.x_t0, x0 = f.x_t0;
  std::vector<double> hw(65);
  for (int i = 0; i <= 64; ++i) hw[i] = talus_half_width(x0 + L * i / 64.0);
  auto half_width = [=](double x) {
    const double t = std::clamp((x - x0) / L, 0.0, 1.0) * 64;
    const int i = std::min(static_cast<int>(t), 63);
    return hw[i] + (t - i) * (hw[i + 1] - hw[i]);
  };
  // On a ridge the plantar face hangs below the crest towards the sides; the box reaches the lower
  // of its two side drops so that the outline's overshoot meets the cut.
  auto bottom = [=](double x, double y) { return f.subtalar_z(x, y, 0.0); };
  auto box = [=, this](double tau) {
    const double x = x0 + tau * L, uc = talus_centre_y(tau), a = half_width(x);
    const double zb = std::max(bottom(x, uc - a), bottom(x, uc + a));
    return SectionBox{uc, 0.5 * (top(x) + zb), a, 0.5 * (zb - top(x))};
  };
  s.box = box;
  s.outline = [=](double tau, double th) {
    const SectionBox bx = box(tau);
    const double over = std::sin(th) < 0 ? 1.2 : 1.15;  // overshoot, cut flat by the hook
    auto o = superellipse(bx.a, bx.b * over, 3.0, th);
    return std::array<double, 2>{bx.uc + o[0], bx.vc + o[1]};
  };
  auto hook = [=](double& u, double& v, double w) { v = std::clamp(v, top(w), bottom(w, u)); };
  s.hook = hook;
  const int dome_edges = count("talus_dome_edge_nodes");
  if (dome_edges > 2)
    throw InputError("anatomy data: talus_dome_edge_nodes must be 0, 1 or 2, got " +
                     std::to_string(dome_edges));
  if (dome_edges >= 1) s.edge_quarters = 0b1000;  // the dome (-z)
  const int subtalar_corners = count("talus_subtalar_edge_corners");
  if (subtalar_corners > 1 || (subtalar_corners == 1 && dome_edges == 1))
    throw InputError(
        "anatomy data: talus_subtalar_edge_corners must be 0 or 1, and 1 needs "
        "talus_dome_edge_nodes 0 or 2 (a bone has one edge placement), got " +
        std::to_string(subtalar_corners) + " with talus_dome_edge_nodes " +
        std::to_string(dome_edges));
  if (subtalar_corners == 1) s.edge_quarters |= 0b0010;  // the plantar (subtalar) face (+z)
  s.edge_corners = dome_edges == 2 || subtalar_corners == 1;
  // The section's box down to the crest, as on a flat facet: the end caps are shaped on it (the
  // ridge's lower sides would drop the head and bring the socket's rim under the crest closer
  // than the gap, and bulge the posterior lid past the cut).
  auto crest_box = [=](double tau) {
    SectionBox bx = box(tau);
    const double x = x0 + tau * L;
    bx.vc = 0.5 * (top(x) + bottom(x, bx.uc));
    bx.b = 0.5 * (bottom(x, bx.uc) - top(x));
    return bx;
  };
  // Spherical head: its centre sits behind the anterior end so that the whole end section lies
  // inside the sphere (the forefoot's posterior face is this sphere offset by the gap).
  const SectionBox hb = crest_box(1.0);
  double dmax = 0;
  for (int i = 0; i < 256; ++i) {
    auto o = s.outline(1.0, 2 * kPi * i / 256);
    double u = o[0] * 1.03, v = hb.vc + 1.03 * (o[1] - hb.vc);  // covers the area correction
    hook(u, v, f.x_t1);
    dmax = std::max(dmax, std::hypot(u - hb.uc, v - hb.vc));
  }
  dmax *= 1.05;
  // The head radius from the data, enlarged where the end section would not fit inside it.
  const double Rh = std::max(P("talus_head_radius"), 1.25 * dmax);
  const double xh = f.x_t1 - std::sqrt(std::max(Rh * Rh - dmax * dmax, 0.25 * Rh * Rh));
  head_ = {xh, hb.uc, hb.vc, Rh, dmax};
  s.lid1 = [=](double u, double v) {
    const double d = std::min(std::hypot(u - hb.uc, v - hb.vc), dmax);
    return xh + std::sqrt(Rh * Rh - d * d) - f.x_t1;
  };
  s.blend1 = 0.5;
  // The posterior lid's bulge ends on the cut at the crest.
  const SectionBox b0 = crest_box(0.0);
  const double bulge = 0.002 * S("foot_length");
  s.lid0 = [=](double u, double v) {
    const double q = 1 - std::pow((u - b0.uc) / b0.a, 2) - std::pow((v - b0.vc) / b0.b, 2);
    return -bulge * std::max(q, 0.0);
  };
  s.blend0 = 0.25;
  s.solid = [](double) { return true; };
  b.mesh = mesh_body(s);
  if (f.st_R > 0) {
    const double zax = f.z_tb + f.st_R;
    relieve_concave(
        b.mesh, 0,
        [=](const Vec3& q) {
          return Vec3{0, q.y, q.z - zax};
        },
        f.st_R);
  }
  // With its corners on the face's edges the plantar quarter's cells span the whole face, and
  // where the ridge fades to the plane under the neck (no longer on the cylinder above) their
  // chords sag onto the calcaneus: 0.11 mm at female05 level 0 unrelieved.
  // The face's nodes lie on it to round-off; 0.3 mm, above any sag, keeps a node lifted by an
  // earlier pass on it for the next.
  if (subtalar_corners == 1)
    relieve_concave_height(
        b.mesh, 0, [=](double x, double y) { return f.subtalar_z(x, y, 0.0); }, 3e-4);
  return b;
}

// Calcaneus (u = y, v = z, w = x) from its posterior-most point (x = 0) forward: flat plantar
// face on the heel pad, the subtalar facet on top (the talus's plantar face offset by the gap:
// flat, or a ridge), the tuberosity rising behind, a flat cuboid facet in front.
Bone Generator::calcaneus() {
  Bone b{"calcaneus", {}, {}};
  BodySpec& s = b.spec;
  s.e1 = {0, 1, 0};
  s.e2 = {0, 0, 1};
  s.e3 = {1, 0, 0};
  s.n = 4 * r_;
  s.m = 12 * r_;
  s.layers = 2 * r_;
  const double L = P("calcaneus_length"), H = P("calcaneus_height"), W = P("calcaneus_width");
  const double zcb = -P("heel_pad_thickness"), zct = f_.z_tb + P("gap_calcaneus_talus");
  const double bulge = 0.003 * S("foot_length");
  s.w0 = bulge;
  s.w1 = L;
  calc_front_ = L;
  auto bottom = [=](double x) { return table({{0.55, zcb}, {1.0, zcb - 0.18 * H}}, x / L); };
  // Tuberosity: its rounded top peaks behind the posterior facet, its plantar part is the flat
  // weight-bearing face; in front the anterior process lifts off the pad.
  auto top = [=](double x) {
    return table({{0.0, zcb - 0.85 * H}, {0.12, zcb - H}, {0.3, zct}}, x / L);
  };
  // The ridge fades in over the tuberosity's front slope, behind the talus.
  const Frame f = f_;
  const double gap = P("gap_calcaneus_talus");
  auto top_at = [=](double x, double y) {
    return top(x) + smoothstep((x / L - 0.12) / 0.18) * (f.subtalar_top(x, y, gap) - zct);
  };
  // Sustentaculum tali: a shelf projecting medially (-y) from the upper medial corner under the
  // talar neck (middle facet), over tau 0.45-0.8.
  const double sus = P("sustentaculum_projection");
  auto along_of = [](double tau) {
    return smoothstep((tau - 0.3) / 0.22) * (1 - smoothstep((tau - 0.66) / 0.22));
  };
  // The core follows part of the shelf medially: with a centred core the ring layers under the
  // shelf shear by the whole projection (female05 level 2 reached 60.3 deg skew there).
  const double core_shift = P("sustentaculum_core_shift");
  auto box = [=](double tau) {
    const double x = bulge + tau * (L - bulge);
    return SectionBox{-core_shift * sus * along_of(tau), 0.5 * (top(x) + bottom(x)),
                      table({{0.0, 0.36 * W}, {0.4, 0.5 * W}, {1.0, 0.36 * W}}, tau),
                      0.5 * (bottom(x) - top(x))};
  };
  s.box = box;
  s.outline = [=](double tau, double th) {
    const SectionBox bx = box(tau);
    const double over = std::sin(th) < 0 ? 1.3 : 1.15;
    auto o = superellipse(bx.a, bx.b * over, 3.0, th);
    const double along = along_of(tau);
    const double dth = std::remainder(th + 0.8 * kPi, 2 * kPi);  // peak at the upper medial corner
    const double around = std::abs(dth) < 1.8 ? std::pow(std::cos(0.5 * kPi * dth / 1.8), 2) : 0.0;
    return std::array<double, 2>{o[0] - sus * along * around, bx.vc + o[1]};
  };
  // The plantar face turns up into the sides over a quadratic fillet (C1, inside both the flat
  // face and the outline, equal to them outside the band): the flesh tops follow this face, and
  // a crease running across their plan grid twists them. The top cut meets the sides over a
  // narrower fillet, below the cut (away from the talus): on the ridge its rim runs obliquely
  // across the section grid, and a sharp one warped female05 level-2 shells to 17 deg.
  const double eps = P("calcaneus_plantar_fillet"), eps_top = P("calcaneus_facet_rim_fillet");
  s.hook = [=](double& u, double& v, double w) {
    v = fillet_max(fillet_min(v, bottom(w), eps), top_at(w, u), eps_top);
  };
  const SectionBox b0 = box(0.0);
  s.lid0 = [=](double u, double v) {
    const double q = 1 - std::pow((u - b0.uc) / b0.a, 2) - std::pow((v - b0.vc) / b0.b, 2);
    return -bulge * std::max(q, 0.0);
  };
  s.blend0 = 0.25;
  s.solid = [](double) { return true; };
  b.mesh = mesh_body(s);
  return b;
}

// Tibia (u = x, v = y, w = z) from the plateau (tau 0) to the plafond (tau 1). The plateau is the
// femoral condyle cylinder offset by the femur-tibia gap; the plafond the talar dome cylinder
// offset by the talus-tibia gap; the medial malleolus hangs down medial of the talus.
Bone Generator::tibia(double y_lat_outer) {
  const Frame f = f_;
  Bone b{"tibia", {}, {}};
  BodySpec& s = b.spec;
  s.n = 4 * r_;
  s.m = 30 * r_;
  s.layers = 2 * r_;
  s.w0 = f.z_plat;
  s.w1 = f.z_pf;
  const double pw = 0.5 * P("tibial_plateau_width"), pap = 0.5 * P("tibial_plateau_ap");
  const double sap = 0.5 * P("tibia_midshaft_ap"), sml = 0.5 * P("tibia_midshaft_ml");
  const double dap = 0.5 * P("tibia_distal_ap"), crest = P("tibia_crest");
  // Distal ML extent: medial face of the medial malleolus at the malleolar spacing from the
  // lateral face of the lateral malleolus; lateral edge short of the fibula.
  const double y_med_outer = y_lat_outer - P("malleolar_spacing");
  const double y_lat_edge = 0.5 * P("trochlea_breadth_posterior");
  const double dvc = 0.5 * (y_med_outer + y_lat_edge), dml = 0.5 * (y_lat_edge - y_med_outer);
  const double xt = f.x_tib;
  auto box = [=](double t) {
    return SectionBox{xt, table({{0.75, 0.0}, {0.95, dvc}}, t),
                      table({{0.04, pap}, {0.22, sap}, {0.75, 1.05 * sap}, {0.95, dap}}, t),
                      table({{0.04, pw}, {0.22, sml}, {0.75, 1.1 * sml}, {0.95, dml}}, t)};
  };
  s.box = box;
  s.outline = [=](double t, double th) {
    const SectionBox bx = box(t);
    const double p = table({{0.0, 3.0}, {0.2, 2.2}, {0.8, 2.2}, {1.0, 3.0}}, t);
    const double w = table({{0.15, 0.0}, {0.3, 1.0}, {0.7, 1.0}, {0.85, 0.0}}, t);
    auto o = superellipse(bx.a, bx.b, p, th);
    const double k = 1 + crest * w * std::cos(3 * th);  // anterior crest, flat posterior face
    return std::array<double, 2>{bx.uc + k * o[0], bx.vc + k * o[1]};
  };
  const double hp = std::max(2 * s.core_frac * pap / s.n, (1 - s.core_frac) * pap / s.layers);
  const double Rp0 = f.Rc + P("gap_femur_tibia"), Rp = Rp0;
  (void)hp;
  s.lid0 = [=](double u, double) {
    return f.z_k + arc_eased(u - f.x_k, Rp, 0.5 * Rp, 0.2 * Rp) - f.z_plat;
  };
  s.blend0 = 0.08;
  const double ht = std::max(2 * s.core_frac * dap / s.n, (1 - s.core_frac) * dap / s.layers);
  const double Rt0 = f.R + P("gap_talus_tibia");
  const double Rt = Rt0, D = f.z_mm_tip - f.z_pf;
  (void)ht;
  const double wmm = 0.012 * S("leg_breadth");
  s.lid1 = [=](double u, double v) {
    // The lips ease over 0.25 R (0.2 R curved the level-2 anterior lip too tightly for 15 deg).
    const double cyl = f.z_a - arc_eased(u - f.x_a, Rt, 0.7 * Rt, 0.25 * Rt, 0.5) - f.z_pf;
    const double sm = smoothstep((f.y_mm_inner - v) / wmm);
    const double sx = std::max(0.0, 1 - std::pow((u - f.x_a) / dap, 2));
    return cyl * (1 - sm) + sm * D * (0.6 + 0.4 * sx);
  };
  s.blend1 = 0.1;
  s.solid = [](double t) { return t < kTibiaProximal || t > kTibiaDistal; };
  b.mesh = mesh_body(s);
  const double xk = f.x_k, zk = f.z_k, xa = f.x_a, za = f.z_a;
  // The plateau's relief is partial: the condyles' own facets sag inwards too, and the full
  // relief left male95 level 0 0.1 mm wide of the femur-tibia gap (0.45 of it: 0.1006 mm).
  relieve_concave(
      b.mesh, 1,
      [=](const Vec3& q) {
        return Vec3{q.x - xk, 0, q.z - zk};
      },
      Rp0, 0.40);
  relieve_concave(
      b.mesh, 2,
      [=](const Vec3& q) {
        return Vec3{q.x - xa, 0, q.z - za};
      },
      Rt0);
  return b;
}

// Distal femur, horizontal with the knee at 90 degrees (u = y, v = z, w = x, hip behind): its
// plantar side is the posterior condyles, cut flat to the condyle cylinder about the knee axis.
Bone Generator::femur() {
  const Frame f = f_;
  Bone b{"femur", {}, {}};
  BodySpec& s = b.spec;
  s.e1 = {0, 1, 0};
  s.e2 = {0, 0, 1};
  s.e3 = {1, 0, 0};
  s.n = 4 * r_;
  s.m = 8 * r_;
  s.layers = 2 * r_;
  const double Rc = f.Rc, xk = f.x_k, zk = f.z_k;
  const double x1 = xk + 0.55 * Rc, x0 = x1 - P("femur_modelled_length");
  s.w0 = x0;
  s.w1 = x1;
  const double sr = 0.5 * P("femur_shaft_diameter"), cw = 0.5 * P("femur_condyle_width");
  const double ch = P("femur_condyle_height"), zs = zk - 0.1 * Rc;
  auto cyl = [=](double x) { return zk + arc_eased(x - xk, Rc, 0.75 * Rc, 0.6 * Rc); };
  auto top = [=](double t) { return table({{0.45, zs - sr}, {0.8, zk + Rc - ch}}, t); };
  auto box = [=](double t) {
    const double x = x0 + t * (x1 - x0);
    const double bot = std::max(cyl(x), zs + sr * 0.8);
    return SectionBox{0, 0.5 * (top(t) + bot), table({{0.45, sr}, {0.8, cw}, {1.0, 0.95 * cw}}, t),
                      0.5 * (bot - top(t))};
  };
  s.box = box;
  s.outline = [=](double t, double th) {
    const SectionBox bx = box(t);
    const double over = std::sin(th) > 0 ? 1.2 : 1.0;
    auto o = superellipse(bx.a, bx.b * over, 2.5, th);
    return std::array<double, 2>{o[0], bx.vc + o[1]};
  };
  // Two condyles: the intercondylar notch between them on the posterior (tibial, +z) side and
  // round the distal end, the patellar groove on the anterior side (OpenSim gait2392
  // femur_r.vtp). Both fade in from t 0.55, where the shaft flares into the condyles.
  // The widths are the eased features' full widths (walls at most 3 depth / width steep).
  const double nd = P("femur_notch_depth"), nw = 0.5 * P("femur_notch_width");
  const double gd = P("femur_groove_depth"), gw = P("femur_groove_width");
  auto along = [](double t) { return smoothstep((t - 0.55) / 0.25); };
  auto notch = [=](double t, double u) {
    return nd * along(t) * (1 - smoothstep(std::abs(u) / nw));
  };
  auto groove = [=](double t, double u) {
    return gd * along(t) * (1 - smoothstep(std::abs(u) / gw));
  };
  s.hook = [=](double& u, double& v, double w) {
    const double t = (w - x0) / (x1 - x0);
    v = std::min(v, cyl(w) - notch(t, u));
    v = std::max(v, top(t) + groove(t, u));
  };
  // The core follows most of both features (across the core height), so the ring layers under
  // the notch keep their thickness.
  const double cf = s.core_frac, follow = P("femur_core_follow");
  s.core_warp = [=](double t, double u, double v) {
    const SectionBox bx = box(t);
    const double f = std::clamp((v - (bx.vc - cf * bx.b)) / (2 * cf * bx.b), 0.0, 1.0);
    return follow * (groove(t, u) * (1 - f) - notch(t, u) * f);
  };
  const SectionBox b1 = box(1.0);
  const double bulge = 0.15 * Rc;
  s.lid1 = [=](double u, double v) {
    const double q = 1 - std::pow((u - b1.uc) / b1.a, 2) - std::pow((v - b1.vc) / b1.b, 2);
    const double dz = v - zk;
    const double bound = (dz > 0 ? std::sqrt(std::max(Rc * Rc - dz * dz, 0.0)) : Rc) + xk - x1;
    // Round the distal end: the notch below the knee axis, the groove above it.
    const double below = smoothstep(dz / (0.6 * Rc)), above = smoothstep(-dz / (0.6 * Rc));
    const double cut = 0.5 * notch(1.0, u) * below + groove(1.0, u) * above;
    return std::min(bulge * std::max(q, 0.0), std::max(bound, 0.0)) - cut;
  };
  s.blend1 = 0.35;
  s.solid = [](double t) { return t > 0.375; };
  b.mesh = mesh_body(s);
  return b;
}

// Fibula (u = x, v = y, w = z), straight between the head centre and the malleolus centre; its
// lateral malleolus tip is lower and more posterior than the medial one (ankle axis angles).
Bone Generator::fibula(double dy_head, double dy_mall) {
  const Frame f = f_;
  Bone b{"fibula", {}, {}};
  BodySpec& s = b.spec;
  s.n = 2 * r_;
  s.m = 30 * r_;
  s.layers = r_;
  const double hd = P("fibula_head_diameter"), lap = P("lateral_malleolus_ap");
  const double lml = P("lateral_malleolus_ml");
  const double spacing = P("malleolar_spacing");
  const double z_top = f.z_plat + P("fibula_head_below_plateau");
  const double z_tip = f.z_mm_tip + spacing * std::tan(P("ankle_axis_frontal_inclination"));
  const double x_m = f.x_tib - spacing * std::tan(P("ankle_axis_transverse_inclination"));
  const double y_m = talus_half_width(x_m) + P("gap_talus_fibula") + 0.5 * lml + dy_mall;
  const double x_h = f.x_tib - 0.35 * P("tibial_plateau_ap");
  const double y_h = 0.5 * P("tibial_plateau_width") + dy_head;
  const double hb = 0.25 * hd, tb = 0.3 * lap;
  s.w0 = z_top + hb;
  s.w1 = z_tip - tb;
  const double ap = 0.5 * P("fibula_midshaft_ap"), ml = 0.5 * P("fibula_midshaft_ml");
  auto box = [=](double t) {
    return SectionBox{x_h + t * (x_m - x_h), y_h + t * (y_m - y_h),
                      table({{0.07, 0.5 * hd}, {0.2, ap}, {0.75, ap}, {0.9, 0.5 * lap}}, t),
                      table({{0.07, 0.5 * hd}, {0.2, ml}, {0.75, ml}, {0.9, 0.5 * lml}}, t)};
  };
  s.box = box;
  s.outline = [=](double t, double th) {
    const SectionBox bx = box(t);
    auto o = superellipse(bx.a, bx.b, 2.0, th);
    return std::array<double, 2>{bx.uc + o[0], bx.vc + o[1]};
  };
  const SectionBox b0 = box(0.0), b1 = box(1.0);
  s.lid0 = [=](double u, double v) {
    const double q = 1 - std::pow((u - b0.uc) / b0.a, 2) - std::pow((v - b0.vc) / b0.b, 2);
    return -hb * std::max(q, 0.0);
  };
  s.blend0 = 0.1;
  s.lid1 = [=](double u, double v) {
    const double q = 1 - std::pow((u - b1.uc) / b1.a, 2) - std::pow((v - b1.vc) / b1.b, 2);
    return tb * std::max(q, 0.0);
  };
  s.blend1 = 0.15;
  b.mesh = mesh_body(s);
  return b;
}

// A forefoot rigid body (u = y, v = z, w = x), shells only. `tilt` (tau -> dv/du) lifts the
// medial side (u < 0 on the right foot) for the transverse arch; the hook keeps the plantar
// face above the sole-side bound of the untilted box so that the tilt does not push it down.
Bone Generator::rigid(const std::string& name, double x0, double x1,
                      std::function<SectionBox(double)> box,
                      std::function<double(double, double)> lid0, bool round1, int n, int layers,
                      std::function<double(double)> tilt) {
  Bone b{name, {}, {}};
  BodySpec& s = b.spec;
  s.e1 = {0, 1, 0};
  s.e2 = {0, 0, 1};
  s.e3 = {1, 0, 0};
  s.n = n * r_;
  s.m = 6 * r_;
  s.layers = layers * r_;
  const SectionBox b1 = box(1.0);
  const double bulge = round1 ? 0.5 * std::min(b1.a, b1.b) : 0.0;
  s.w0 = x0;
  s.w1 = x1 - bulge;
  s.box = box;
  s.outline = [=](double t, double th) {
    const SectionBox bx = box(t);
    auto o = superellipse(bx.a, bx.b, 2.5, th);
    const double k = tilt ? tilt(t) : 0.0;
    return std::array<double, 2>{bx.uc + o[0], bx.vc + o[1] + k * o[0]};
  };
  if (tilt) {
    // The core tilts with the outline: an untilted core under a tilted rim folds the lid's quads.
    s.core_warp = [=](double t, double u, double) { return tilt(t) * (u - box(t).uc); };
  }
  if (lid0) {
    s.lid0 = std::move(lid0);
    s.blend0 = 0.5;
  }
  if (round1) {
    s.lid1 = [=](double u, double v) {
      const double q = 1 - std::pow((u - b1.uc) / b1.a, 2) - std::pow((v - b1.vc) / b1.b, 2);
      return bulge * std::max(q, 0.0);
    };
    s.blend1 = 0.4;
  }
  b.mesh = mesh_body(s);
  return b;
}

int Generator::part(const std::string& name, const std::string& bone, PartKind kind) {
  const int i = mesh_.find_part(name);
  if (i >= 0) return i;
  Part pt;
  pt.name = name;
  pt.bone = bone;
  pt.kind = kind;
  auto it = p_.parts.find(name);
  if (it == p_.parts.end()) throw InputError("anatomy data: no properties for part '" + name + "'");
  pt.thickness = kind == PartKind::shell ? it->second.thickness : 0.0;
  pt.density = it->second.density;
  pt.target_mass = it->second.target_mass;
  pt.rigid = name.ends_with("_rigid");
  mesh_.parts.push_back(pt);
  return static_cast<int>(mesh_.parts.size()) - 1;
}

int Generator::region(const std::string& bone, const std::string& name) {
  if (name.empty()) return 0;
  for (std::size_t i = 0; i < mesh_.regions.size(); ++i)
    if (mesh_.regions[i].bone == bone && mesh_.regions[i].name == name)
      return static_cast<int>(i) + 1;
  mesh_.regions.push_back({bone, name});
  return static_cast<int>(mesh_.regions.size());
}

void Generator::assemble(const Bone& b, const Classifier& cls) {
  const BodyMesh& m = b.mesh;
  std::vector<char> used(m.nodes.size(), 0);
  for (const auto& fc : m.faces)
    for (int i : fc.n) used[i] = 1;
  for (const auto& h : m.hexes)
    for (int i : h) used[i] = 1;
  std::vector<int>& g = gid_[b.name];
  g.assign(m.nodes.size(), 0);
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    if (used[i]) g[i] = mesh_.add_node(m.nodes[i]);
  for (const auto& fc : m.faces) {
    Vec3 c{};
    for (int i : fc.n) c += m.nodes[i];
    c = c / 4.0;
    const Vec3 nrm =
        normalized(cross(m.nodes[fc.n[2]] - m.nodes[fc.n[0]], m.nodes[fc.n[3]] - m.nodes[fc.n[1]]));
    auto [pn, rn] = cls(c, nrm, fc.tau, fc.kind, false);
    mesh_.shells.push_back({g[fc.n[0]], g[fc.n[1]], g[fc.n[2]], g[fc.n[3]]});
    mesh_.shell_part.push_back(part(pn, b.name, PartKind::shell));
    mesh_.shell_region.push_back(region(b.name, rn));
  }
  for (std::size_t e = 0; e < m.hexes.size(); ++e) {
    const auto& h = m.hexes[e];
    Vec3 c{};
    for (int i : h) c += m.nodes[i];
    c = c / 8.0;
    auto [pn, rn] = cls(c, Vec3{}, m.hex_tau[e], 0, true);
    std::array<int, 8> gh{};
    for (int i = 0; i < 8; ++i) gh[i] = g[h[i]];
    mesh_.hexes.push_back(gh);
    mesh_.hex_part.push_back(part(pn, b.name, PartKind::solid));
    mesh_.hex_region.push_back(region(b.name, rn));
  }
  bones_[b.name] = b;
}

// Node placement within the quality limits (body.hpp improve_body) on the FE bones and the
// forefoot bodies, once every bone and gap is settled. What may move keeps the gaps: a convex
// partner's nodes slide along its own analytic surface (talar dome and head, femoral condyles,
// the calcaneus's subtalar ridge and cuboid facet), which keeps their distance to the partner. On
// the concave partners (the tibia's plateau and plafond, the talus's subtalar face, the tarsal
// body's socket and cuboid facet) a move is kept only if the gap holds both ways, as the gap is
// measured (nodes of each surface against the facets of the other): the moved node against the
// partner's facets, and the partner's nodes against the moved node's faces. Nodes near the fibula
// stay (it was placed by iteration against the measured distances).
void Generator::improve_bones(const std::vector<Bone*>& moving,
                              const std::vector<const Bone*>& others) {
  const double margin = 0.002;
  std::map<std::string, Surface> surf;
  for (const Bone* b : moving) surf[b->name] = surface_of(*b);
  for (const Bone* b : others) surf[b->name] = surface_of(*b);
  const double g_fib = std::max(P("gap_talus_fibula"), P("gap_tibia_fibula")) + margin;
  const SurfaceIndex fib(surf.at("fibula"), 0.005);
  // A concave partner: its facets (for the moved node) and its nodes in a grid (for the faces).
  struct Concave {
    std::unique_ptr<SurfaceIndex> index;
    const std::vector<Vec3>* nodes;
    double gap;
    std::map<std::array<int, 3>, std::vector<int>> grid;
  };
  constexpr double kCell = 0.005;
  auto cell = [](const Vec3& q) {
    return std::array<int, 3>{static_cast<int>(std::floor(q.x / kCell)),
                              static_cast<int>(std::floor(q.y / kCell)),
                              static_cast<int>(std::floor(q.z / kCell))};
  };
  for (Bone* b : moving) {
    BodyMesh& m = b->mesh;
    std::vector<Concave> concave;
    auto add = [&](const char* partner, double gap) {
      const Surface& ps = surf.at(partner);
      Concave c{std::make_unique<SurfaceIndex>(ps, kCell), &ps.nodes, gap, {}};
      for (int i = 0; i < static_cast<int>(ps.nodes.size()); ++i)
        c.grid[cell(ps.nodes[i])].push_back(i);
      concave.push_back(std::move(c));
    };
    if (b->name == "tibia") {
      add("femur", P("gap_femur_tibia"));
      add("talus", P("gap_talus_tibia"));
    }
    if (b->name == "talus") add("calcaneus", P("gap_calcaneus_talus"));
    if (b->name == "tarsals") {
      add("talus", P("gap_talus_forefoot"));
      add("calcaneus", P("gap_calcaneus_forefoot"));
    }
    std::vector<char> frozen(m.nodes.size(), 0);
    for (std::size_t i = 0; i < frozen.size(); ++i) {
      if (m.param[i].kind == NodeParam::interior) continue;
      if (std::isfinite(fib.distance(m.nodes[i], g_fib))) frozen[i] = 1;
    }
    std::vector<std::vector<int>> faces_of(m.nodes.size());
    for (int f = 0; f < static_cast<int>(m.faces.size()); ++f)
      for (int i : m.faces[f].n) faces_of[i].push_back(f);
    auto admissible = [&](int node) {
      for (const Concave& c : concave) {
        const double gap = c.gap;
        if (c.index->distance(m.nodes[node], gap) < gap) return false;
        for (int f : faces_of[node]) {
          const auto& n = m.faces[f].n;
          Vec3 lo = m.nodes[n[0]], hi = lo;
          for (int k : n) {
            const Vec3& q = m.nodes[k];
            lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
            hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
          }
          const Vec3 g{gap, gap, gap};
          const auto c0 = cell(lo - g), c1 = cell(hi + g);
          for (int i = c0[0]; i <= c1[0]; ++i)
            for (int j = c0[1]; j <= c1[1]; ++j)
              for (int k = c0[2]; k <= c1[2]; ++k) {
                auto it = c.grid.find({i, j, k});
                if (it == c.grid.end()) continue;
                for (int pn : it->second) {
                  const Vec3& p = (*c.nodes)[pn];
                  const double d = std::min(
                      point_triangle_distance(p, m.nodes[n[0]], m.nodes[n[1]], m.nodes[n[2]]),
                      point_triangle_distance(p, m.nodes[n[0]], m.nodes[n[2]], m.nodes[n[3]]));
                  if (d < gap) return false;
                }
              }
        }
      }
      return true;
    };
    // The forefoot bodies are rigid: their shells are contact surfaces, not finite elements.
    const bool rigid = std::any_of(p_.rigid_bodies.begin(), p_.rigid_bodies.end(),
                                   [&](const auto& rb) { return rb.name == b->name; });
    improve_body(b->spec, m, frozen, admissible, !rigid);
  }
}

// Plantar and heel flesh (flesh.hpp) over a footprint that follows the calcaneus, metatarsal and
// phalanx outlines widened by the side soft tissue, with its free height: a cup around the heel,
// a thinner sole under the arch and under the toes.
void Generator::flesh(double x_mid_end, double x_fore, double x_toes) {
  const char* names[] = {"calcaneus", "talus", "tarsals", "metatarsals", "phalanges"};
  std::vector<Surface> surfs;
  for (const char* n : names) surfs.push_back(surface_of(bones_.at(n)));
  std::vector<FleshBone> fb;
  for (std::size_t i = 0; i < surfs.size(); ++i) fb.push_back({names[i], &surfs[i]});

  FleshSpec sp;
  sp.x0 = -P("heel_soft_tissue_posterior");
  sp.x1 = P("foot_length") + sp.x0;
  // Footprint edges: y extent of the outline bones in 1 mm bins, gaps interpolated, smoothed
  // over +/- 8 mm, widened by the side soft tissue.
  const double side = 0.5 * (P("foot_breadth") - P("metatarsal_head_breadth"));
  const int nb = static_cast<int>(std::ceil((sp.x1 - sp.x0) / 0.001)) + 1;
  std::vector<double> lo(nb, 1e9), hi(nb, -1e9);
  for (int k : {0, 3, 4}) {  // calcaneus, metatarsals, phalanges
    const Surface& s = surfs[k];
    for (const auto& p : s.nodes) {
      const int b = std::clamp(static_cast<int>(std::lround((p.x - sp.x0) / 0.001)), 0, nb - 1);
      lo[b] = std::min(lo[b], p.y), hi[b] = std::max(hi[b], p.y);
    }
  }
  // The tarsal body stands out of that outline on the lateral side (it is 76 mm broad, centred
  // 12 mm lateral on the thesis CG): the footprint also covers it plus the dorsal flesh, so that
  // the dorsal block, whose columns share the plan grid, closes over its sides.
  const double dors = P("dorsal_soft_tissue_thickness");
  std::vector<double> lo_t(nb, 1e9), hi_t(nb, -1e9);
  for (const auto& p : surfs[2].nodes) {
    const int b = std::clamp(static_cast<int>(std::lround((p.x - sp.x0) / 0.001)), 0, nb - 1);
    lo_t[b] = std::min(lo_t[b], p.y - dors - 0.001),
    hi_t[b] = std::max(hi_t[b], p.y + dors + 0.001);
  }
  std::vector<int> filled;
  for (int b = 0; b < nb; ++b)
    if (lo[b] < 1e8) filled.push_back(b);
  for (int b = 0, f = 0; b < nb; ++b) {
    while (f + 1 < static_cast<int>(filled.size()) && filled[f + 1] <= b) ++f;
    const int a = filled[f], c = filled[std::min<std::size_t>(f + 1, filled.size() - 1)];
    if (b <= a || a == c) {  // before the first or after the last filled bin
      lo[b] = lo[a], hi[b] = hi[a];
      continue;
    }
    const double t = static_cast<double>(b - a) / (c - a);
    lo[b] = lo[a] + t * (lo[c] - lo[a]), hi[b] = hi[a] + t * (hi[c] - hi[a]);
  }
  for (int b = 0; b < nb; ++b) lo[b] -= side, hi[b] += side;
  // Envelope with edge slope at most 0.3 (the footprint covers the bones without sudden steps,
  // which would shear the columns in plan), then smoothed.
  std::vector<double> elo(nb), ehi(nb), slo(nb), shi(nb);
  // The tarsal bulge eases in at 0.5 (0.3 would carry it back to the heel, whose breadth is the
  // ANSUR heel breadth).
  for (int b = 0; b < nb; ++b) {
    elo[b] = lo[b], ehi[b] = hi[b];
    for (int k = 0; k < nb; ++k) {
      const double d = 0.3 * 0.001 * std::abs(b - k), dt = 0.5 * 0.001 * std::abs(b - k);
      elo[b] = std::min({elo[b], lo[k] + d, lo_t[k] + dt});
      ehi[b] = std::max({ehi[b], hi[k] - d, hi_t[k] - dt});
    }
  }
  for (int b = 0; b < nb; ++b) {
    double s0 = 0, s1 = 0;
    int n = 0;
    for (int k = std::max(0, b - 8); k <= std::min(nb - 1, b + 8); ++k)
      s0 += elo[k], s1 += ehi[k], ++n;
    slo[b] = s0 / n, shi[b] = s1 / n;
  }
  const double x0 = sp.x0;
  sp.edges = [=](double x) {
    const double t = std::clamp((x - x0) / 0.001, 0.0, nb - 1.0);
    const int b = std::min(static_cast<int>(t), nb - 2);
    const double w = t - b;
    return std::array<double, 2>{slo[b] + w * (slo[b + 1] - slo[b]),
                                 shi[b] + w * (shi[b + 1] - shi[b])};
  };
  const double Lc = P("calcaneus_length"), hw = P("heel_wrap_height");
  const double hm = P("midfoot_sole_thickness"), ht = P("toe_sole_thickness");
  sp.free_height = [=](double x, double) {
    return table({{0.6 * Lc, hw}, {x_mid_end, hm}, {x_fore, hm}, {x_toes, ht}}, x);
  };
  sp.slope = 0.5;
  sp.min_height = P("sole_min_thickness");
  sp.contact_tol = 0.001;
  sp.smoothing = count("plantar_smoothing") * r_ * r_;  // same diffusion length
  sp.top_max_move = P("flesh_top_max_move");
  sp.nx = 48 * r_;
  sp.ny = 16 * r_;
  // Layers through the plantar flesh: two per level, but never fewer than the data's minimum, so
  // that the heel pad keeps a few one-point hexes through its depth where an edge presses into it.
  sp.nz = std::max(2 * r_, count("plantar_min_layers"));
  // Dorsal flesh from just in front of the tibia and fibula (its columns must not pass under
  // them) to the toe tip.
  double x_leg = -1e9;
  for (const char* n : {"tibia", "fibula"})
    for (const auto& q : bones_.at(n).mesh.nodes) x_leg = std::max(x_leg, q.x);
  sp.dorsal_x0 = x_leg + P("dorsal_clearance_leg");
  sp.dorsal_thickness = dors;
  sp.dorsal_slope = P("dorsal_envelope_slope");
  sp.dorsal_bone_slope = P("dorsal_bone_slope");
  sp.nz_dorsal = r_;
  sp.dorsal_smoothing = count("dorsal_smoothing") * r_ * r_;
  const FleshMesh fm = mesh_flesh(sp, fb);

  std::vector<int> g(fm.nodes.size());
  for (std::size_t i = 0; i < fm.nodes.size(); ++i) g[i] = mesh_.add_node(fm.nodes[i]);
  const int pid = part("plantar_tissue", "plantar", PartKind::solid);
  const int heel = region("plantar", "heel_pad"), mid = region("plantar", "midfoot"),
            fore = region("plantar", "forefoot_pad"), dorsum = region("plantar", "dorsum");
  for (std::size_t e = 0; e < fm.hexes.size(); ++e) {
    std::array<int, 8> hx{};
    for (int i = 0; i < 8; ++i) hx[i] = g[fm.hexes[e][i]];
    mesh_.hexes.push_back(hx);
    mesh_.hex_part.push_back(pid);
    const double x = fm.hex_x[e];
    mesh_.hex_region.push_back(
        fm.hex_dorsal[e] ? dorsum : (x < calc_front_ ? heel : (x < x_fore ? mid : fore)));
  }
  auto global = [&](const std::vector<std::array<int, 4>>& faces, const std::string& name) {
    SegmentSet ss{name, {}};
    for (const auto& q : faces) ss.faces.push_back({g[q[0]], g[q[1]], g[q[2]], g[q[3]]});
    mesh_.segment_sets.push_back(ss);
  };
  // Inner surface per bone (the bone-flesh contacts) and the sole (the footplate contact).
  for (const auto& [bone, faces] : fm.inner) global(faces, "flesh_inner_" + bone);
  for (const auto& [bone, faces] : fm.dorsal_inner) global(faces, "flesh_dorsal_inner_" + bone);
  global(fm.sole, "flesh_sole");
}

LegMesh Generator::run() {
  frame();
  const Frame f = f_;
  const double sfl = S("foot_length");

  Bone tal = talus();
  Bone cal = calcaneus();
  Bone fem = femur();
  // Tibia and fibula together: the medial malleolus is placed at the malleolar spacing from the
  // fibula's lateral face, the fibula by its gaps to the talus and tibia; two rounds settle both.
  const Surface s_tal = surface_of(tal);
  const double g_tf = P("gap_talus_fibula"), g_tibf = P("gap_tibia_fibula");
  double y_lat = talus_half_width(f.x_a - 0.007) + g_tf + P("lateral_malleolus_ml");
  double dyh = 0, dym = 0;
  Bone tib, fib;
  for (int round = 0; round < 3; ++round) {
    tib = tibia(y_lat);
    const Surface s_tib = surface_of(tib);
    for (int it = 0; it < 12; ++it) {
      fib = fibula(dyh, dym);
      const Surface s_fib = surface_of(fib);
      const double d1 = surface_distance(s_fib, s_tal, 0.01);
      const double d2 = surface_distance(s_fib, s_tib, 0.015);
      const double e1 = std::isfinite(d1) ? g_tf - d1 : -0.003;
      const double e2 = std::isfinite(d2) ? g_tibf - d2 : -0.003;
      if (std::abs(e1) < 1e-7 && std::abs(e2) < 1e-7) break;
      dym += e1;
      dyh += e2;
    }
    // Lateral face of the lateral malleolus (lowest 30 mm of the fibula).
    double zlow = -1e9, ymax = -1e9;
    for (const auto& q : fib.mesh.nodes) zlow = std::max(zlow, q.z);
    for (const auto& q : fib.mesh.nodes)
      if (q.z > zlow - 0.03) ymax = std::max(ymax, q.y);
    if (std::abs(ymax - y_lat) < 1e-6) break;
    y_lat = ymax;
  }

  // Forefoot bodies: CGs on the thesis targets (re-based on the heel origin), the tarsal body's
  // posterior face the talar head sphere and the calcaneal cuboid facet offset by their gaps.
  const double x_cg0 = P("thesis_cg_origin_x");
  auto target = [&](const std::string& n) {
    for (const auto& rb : p_.rigid_bodies)
      if (rb.name == n) return Vec3{rb.cg[0] + x_cg0, rb.cg[1], rb.cg[2]};
    throw InputError("anatomy data: no rigid body '" + n + "'");
  };
  const Head h = head_;
  const double sfb = S("foot_breadth"), sfh = S("foot_height");
  const double margin = 0.002 * sfb;
  const int tn = 6, tlay = 3;
  const double Rs0 = h.R + P("gap_talus_forefoot"), Rs = Rs0;
  const double de = h.dmax * Rs / h.R, xs_e = std::sqrt(Rs * Rs - de * de), slope = de / xs_e;
  const double x_plane = calc_front_ + P("gap_calcaneus_forefoot");
  auto post = [=](double u, double v) {
    const double d = std::hypot(u - h.y, v - h.z);
    const double xs = h.x + (d <= de ? std::sqrt(Rs * Rs - d * d) : xs_e - slope * (d - de));
    // The socket's rim blends into the calcaneal-facet plane over +-w (a quad across a crease is
    // warped): a quadratic fillet, above both surfaces and equal to them outside the band, so
    // the gaps, measured away from the rim, stay.
    return fillet_ramp(xs - x_plane, 0.15 * h.R);
  };
  const Vec3 t_tar = target("tarsals"), t_met = target("metatarsals"), t_pha = target("phalanges");
  // Tarsal body (navicular, cuboid, cuneiforms): from the talar head / cuboid facet to the
  // tarsometatarsal line, thinner in front and descending towards the metatarsal bases (the
  // dorsum and the medial arch slope down). Its rear must hold the talar head; its y centre and
  // the front's descent are fitted to the thesis CG (its x is set by the bone's extent).
  const double tx1 = P("tarsometatarsal_x");
  const double ta = std::max(0.5 * P("tarsal_breadth"), h.dmax + 2 * margin);
  const double tb = std::max(0.5 * P("tarsal_height"), h.dmax + 2 * margin);
  const double ylim = ta - h.dmax - margin, zlim = tb - h.dmax - margin;
  const double tzc = std::clamp(t_tar.z, h.z - zlim, h.z + zlim);
  const double taper = P("tarsal_front_height_ratio");
  double tyc = std::clamp(t_tar.y, h.y - ylim, h.y + ylim), drop = 0;
  auto tar_box_of = [=](double yc, double dz) {
    return [=](double t) {
      const double s = smoothstep(t);
      return SectionBox{yc, tzc + s * ((1 - taper) * tb + dz), ta * (1 - 0.2 * s),
                        tb * (1 - s * (1 - taper))};
    };
  };
  Bone tar;
  // The front may descend until its underside is the arch clearance above the heel's.
  const double drop_max =
      std::max(0.0, -(P("heel_pad_thickness") + P("arch_clearance")) - (tzc + tb));
  for (int it = 0; it < 12; ++it) {
    tar = rigid("tarsals", x_plane, tx1, tar_box_of(tyc, drop), post, false, tn, tlay);
    const Vec3 c = enclosed_centroid(surface_of(tar));
    tyc = std::clamp(tyc + t_tar.y - c.y, h.y - ylim, h.y + ylim);
    drop = std::clamp(drop + 1.6 * (t_tar.z - c.z), 0.0, drop_max);
  }
  const auto tar_box = tar_box_of(tyc, drop);
  {
    const Vec3 hc{h.x, h.y, h.z};
    relieve_concave(
        tar.mesh, 1, [=](const Vec3& q) { return q - hc; }, Rs0);
  }
  const double g_tm = P("gap_tarsal_metatarsal");
  const double pad = P("forefoot_pad_thickness");
  const double mx0 = tx1 + g_tm;
  const double mx1 = P("ball_of_foot_length") - P("heel_soft_tissue_posterior") + 0.008 * sfl;
  const double mb1 = 0.009 * sfh, ma1 = 0.5 * P("metatarsal_head_breadth");
  const double ma0 = 0.5 * P("metatarsal_base_breadth");
  const SectionBox tf = tar_box(1.0);
  const double px0 = mx1 + g_tm;
  const double px1 =
      P("foot_length") - P("heel_soft_tissue_posterior") - P("toe_soft_tissue_anterior");
  const double pa0 = P("toe_breadth_ratio") * ma1;
  // Metatarsal body: five rays fused in a fan, high at the bases (on the tarsal front; medial side
  // lifted: transverse arch), wide and flat at the heads, which rest on the forefoot pad across
  // the metatarsal head breadth. Phalanges: a flat toe block behind the heads' lateral edge,
  // tapering to the tips. Everything in front of the tarsals lies within the heads' breadth, so
  // the footprint is the foot breadth (ANSUR II). The bases' medial edge is in line with the
  // heads' (the straight medial border of the foot), the toes' lateral edge with the fifth
  // head's. Fitted: the heads' y centre (least squares on both bodies' CG y: the thesis puts the
  // toes 33 mm lateral of the metatarsals, more than the breadth allows), the base breadth (CG
  // x) and height (CG z), the toe taper (CG x) and height (CG z).
  double yf = 0.5 * (t_met.y + t_pha.y), mk = 1.0, myb = yf - ma1 + mk * ma0;
  double pk = 0.5, pzc = t_pha.z, mh = 1.0;
  Bone met, pha;
  for (int outer = 0; outer < 8; ++outer) {
    for (int it = 0; it < 10; ++it) {
      // Base height fitted to the CG z (raised dorsally, its underside on the tarsal front's).
      const double bb = 0.85 * tf.b * mh;
      const SectionBox b0{myb, tf.vc + 0.85 * tf.b - bb, mk * ma0, bb};
      const SectionBox b1{yf, -pad - mb1, ma1, mb1};
      auto box = [=](double t) {
        // Fast spread and descent from the bases: the shafts run down the arch and flatten
        // towards the heads, which lie on the pad.
        const double s = 1 - (1 - t) * (1 - t);
        return SectionBox{b0.uc + s * (b1.uc - b0.uc), b0.vc + s * (b1.vc - b0.vc),
                          b0.a + s * (b1.a - b0.a), b0.b + s * (b1.b - b0.b)};
      };
      met = rigid("metatarsals", mx0, mx1, box, nullptr, true, 4, 1,
                  [](double t) { return 0.35 * (1 - t) * (1 - t); });
      const Vec3 c = enclosed_centroid(surface_of(met));
      mk = std::clamp(mk * std::exp(3.0 * (c.x - t_met.x) / (mx1 - mx0)), 0.75, 1.0);
      myb = yf - ma1 + mk * ma0;
      mh = std::clamp(mh * std::exp(-2.0 * (t_met.z - c.z) / tf.b), 0.8, 1.6);
    }
    const double ylat = yf + ma1;
    for (int it = 0; it < 10; ++it) {
      auto box = [=](double t) {
        const double a = pa0 * (1 + t * (pk - 1)), b = 0.010 * sfh * (1 + t * (pk - 1));
        return SectionBox{ylat - a, pzc, a, b};
      };
      pha = rigid("phalanges", px0, px1, box, nullptr, true);
      const Vec3 c = enclosed_centroid(surface_of(pha));
      pk = std::clamp(pk * std::exp(3.0 * (t_pha.x - c.x) / (px1 - px0)), 0.15, 1.0);
      pzc += t_pha.z - c.z;
    }
    const double em = enclosed_centroid(surface_of(met)).y - t_met.y;
    const double ep = enclosed_centroid(surface_of(pha)).y - t_pha.y;
    yf -= 0.5 * (em + ep);
  }

  improve_bones({&fem, &tib, &tal, &cal, &tar, &met, &pha}, {&fib});

  // Parts and anatomical regions by position along and around each bone.
  const double tl = P("tibia_length");
  (void)tl;
  assemble(fem, [&](const Vec3& c, const Vec3&, double, int, bool solid) {
    std::string r =
        c.x < f.x_k - f.Rc ? "shaft" : (c.y >= 0 ? "lateral_condyle" : "medial_condyle");
    return std::pair{std::string(solid ? "femur_trabecular" : "femur_cortical"), r};
  });
  assemble(tib, [&](const Vec3& c, const Vec3&, double tau, int kind, bool solid) {
    const bool prox = kind == 1 || (kind != 2 && tau < kTibiaProximal);
    const bool dist = kind == 2 || (kind != 1 && tau > kTibiaDistal);
    std::string seg = prox ? "proximal" : (dist ? "distal" : "diaphysis");
    std::string r =
        prox ? "plateau"
             : (dist ? (c.y < f.y_mm_inner ? "medial_malleolus" : "pilon") : "diaphysis");
    std::string pn = "tibia_" + seg + (solid ? "_trabecular" : "_cortical");
    return std::pair{pn, r};
  });
  assemble(fib, [&](const Vec3&, const Vec3&, double tau, int kind, bool) {
    const bool prox = kind == 1 || (kind != 2 && tau < 0.1);
    const bool dist = kind == 2 || (kind != 1 && tau > 25.0 / 30.0);
    std::string seg = prox ? "proximal" : (dist ? "distal" : "diaphysis");
    std::string r = prox ? "head" : (dist ? "lateral_malleolus" : "diaphysis");
    return std::pair{"fibula_" + seg + "_cortical", r};
  });
  const double xe = f.x_a + 0.8 * f.R;
  assemble(tal, [&](const Vec3& c, const Vec3& n, double, int, bool solid) {
    std::string r = c.x > h.x ? "head" : (c.x > xe ? "neck" : "body");
    if (!solid && n.z < -0.6 && std::abs(c.x - f.x_a) <= 0.8 * f.R) r = "dome";
    if (!solid && n.z > 0.6) r = "subtalar_facet";
    return std::pair{std::string(solid ? "talus_trabecular" : "talus_cortical"), r};
  });
  const double xtub = 0.26 * P("calcaneus_length");
  assemble(cal, [&](const Vec3& c, const Vec3& n, double, int kind, bool solid) {
    std::string r = c.x < xtub ? "tuberosity" : "body";
    if (!solid && kind == 2) r = "cuboid_facet";
    if (!solid && kind == 0 && n.z < -0.6 && c.x >= f.x_t0) {
      if (c.x < f.x_a + 0.3 * f.R)
        r = "posterior_facet";
      else if (c.x < f.x_a + 0.9 * f.R)
        r = "middle_facet";
      else
        r = "anterior_facet";
    }
    return std::pair{std::string(solid ? "calcaneus_trabecular" : "calcaneus_cortical"), r};
  });
  for (Bone* b : {&tar, &met, &pha}) {
    const std::string pn = b->name + "_rigid";
    assemble(*b, [pn](const Vec3&, const Vec3&, double, int, bool) {
      return std::pair{pn, std::string()};
    });
    RigidBody rb;
    rb.name = b->name;
    rb.part = mesh_.find_part(pn);
    for (const auto& t : p_.rigid_bodies)
      if (t.name == b->name) {
        rb.mass = t.mass;
        rb.cg_target = Vec3{t.cg[0] + x_cg0, t.cg[1], t.cg[2]};
        rb.inertia = t.inertia;
      }
    mesh_.rigid_bodies.push_back(rb);
  }
  flesh(x_plane + 0.02 * sfl, 0.5 * (mx0 + mx1), px0 + 0.01 * sfl);
  sets();
  return mesh_;
}

void Generator::sets() {
  // Surface nodes of each bone (global ids), for attachments and articular sets.
  std::map<std::string, Surface> surf;
  std::map<std::string, std::vector<int>> surf_gid;
  for (const auto& [name, b] : bones_) {
    const auto& g = gid_.at(name);
    std::map<int, int> local;
    Surface s;
    std::vector<int> ids;
    for (const auto& fc : b.mesh.faces) {
      std::array<int, 4> q{};
      for (int i = 0; i < 4; ++i) {
        auto [it, fresh] = local.try_emplace(fc.n[i], static_cast<int>(s.nodes.size()));
        if (fresh) {
          s.nodes.push_back(b.mesh.nodes[fc.n[i]]);
          ids.push_back(g[fc.n[i]]);
        }
        q[i] = it->second;
      }
      s.quads.push_back(q);
    }
    surf[name] = std::move(s);
    surf_gid[name] = std::move(ids);
  }
  for (const auto& a : p_.attachments) {
    const double rad = a.radius > 0 ? a.radius : P("attachment_radius");
    auto it = bones_.find(a.bone);
    if (it == bones_.end())
      throw InputError("anatomy data: attachment '" + a.name + "' on unknown bone '" + a.bone +
                       "'");
    const Vec3 target = body_surface_point(it->second.spec, a.tau, a.theta);
    const Surface& s = surf.at(a.bone);
    std::vector<std::pair<double, int>> d;
    for (std::size_t i = 0; i < s.nodes.size(); ++i)
      d.push_back({norm(s.nodes[i] - target), static_cast<int>(i)});
    std::sort(d.begin(), d.end());
    NodeSet ns{a.name, {}};
    for (std::size_t i = 0; i < d.size(); ++i)
      if (i < 3 || d[i].first <= rad) ns.nodes.push_back(surf_gid.at(a.bone)[d[i].second]);
    std::sort(ns.nodes.begin(), ns.nodes.end());
    mesh_.node_sets.push_back(ns);
    mesh_.attachment_weights.push_back(
        weigh_attachment(s, surf_gid.at(a.bone), target, rad, a.name));
  }
  auto extreme = [&](const std::string& bone, auto score) {
    const Surface& s = surf.at(bone);
    int best = 0;
    for (std::size_t i = 1; i < s.nodes.size(); ++i)
      if (score(s.nodes[i]) > score(s.nodes[best])) best = static_cast<int>(i);
    return surf_gid.at(bone)[best];
  };
  const double yin = f_.y_mm_inner;
  const int mm_tip = extreme("tibia", [&](const Vec3& p) { return p.y < yin ? p.z : -1e9; });
  const int lm_tip = extreme("fibula", [](const Vec3& p) { return p.z; });
  mesh_.node_sets.push_back({"landmark_medial_malleolus_tip", {mm_tip}});
  mesh_.node_sets.push_back({"landmark_lateral_malleolus_tip", {lm_tip}});
  mesh_.node_sets.push_back({"landmark_ankle_axis", {mm_tip, lm_tip}});
  const Vec3 pc{f_.x_tib, 0, f_.z_plat};
  mesh_.node_sets.push_back({"landmark_tibial_plateau_centre",
                             {extreme("tibia", [&](const Vec3& p) { return -norm(p - pc); })}});
  mesh_.node_sets.push_back({"landmark_talar_dome_apex", {extreme("talus", [&](const Vec3& p) {
                               return -norm(p - Vec3{f_.x_a, 0, f_.z_dome});
                             })}});
  mesh_.node_sets.push_back(
      {"landmark_calcaneus_posterior", {extreme("calcaneus", [](const Vec3& p) { return -p.x; })}});
  {
    // Heel origin: the plantar tissue's sole node nearest the origin.
    int best = 0;
    double bd = 1e9;
    for (std::size_t i = 0; i < mesh_.num_nodes(); ++i) {
      const double d = std::hypot(mesh_.x[i], mesh_.y[i], mesh_.z[i]);
      if (d < bd) bd = d, best = static_cast<int>(i) + 1;
    }
    mesh_.node_sets.push_back({"landmark_heel_origin", {best}});
  }
  {
    // Metatarsal heads: five points across the anterior plantar edge of the metatarsal body.
    const Bone& mb = bones_.at("metatarsals");
    NodeSet ns{"landmark_metatarsal_heads", {}};
    for (int k = 0; k < 5; ++k) {
      const double th = kPi / 2 + (k - 2) * 0.35;
      const Vec3 t = body_surface_point(mb.spec, 0.9, th);
      ns.nodes.push_back(extreme("metatarsals", [&](const Vec3& p) { return -norm(p - t); }));
    }
    mesh_.node_sets.push_back(ns);
  }
  {
    // Tibia load-cell plane: the ring of surface nodes nearest mid-shaft.
    const Surface& s = surf.at("tibia");
    const double zm = 0.5 * (f_.z_plat + f_.z_pf);
    double zbest = 1e9;
    for (const auto& p : s.nodes)
      if (std::abs(p.z - zm) < std::abs(zbest - zm)) zbest = p.z;
    NodeSet ns{"loadcell_tibia_plane", {}};
    for (std::size_t i = 0; i < s.nodes.size(); ++i)
      if (std::abs(s.nodes[i].z - zbest) < 1e-9) ns.nodes.push_back(surf_gid.at("tibia")[i]);
    std::sort(ns.nodes.begin(), ns.nodes.end());
    mesh_.node_sets.push_back(ns);
  }
  // Articular surfaces: faces of each bone of a pair lying within gap + tolerance of the other.
  struct Pair {
    const char *a, *b, *gap;
  };
  const Pair pairs[] = {{"femur", "tibia", "gap_femur_tibia"},
                        {"tibia", "fibula", "gap_tibia_fibula"},
                        {"talus", "tibia", "gap_talus_tibia"},
                        {"talus", "fibula", "gap_talus_fibula"},
                        {"calcaneus", "talus", "gap_calcaneus_talus"},
                        {"talus", "tarsals", "gap_talus_forefoot"},
                        {"calcaneus", "tarsals", "gap_calcaneus_forefoot"}};
  for (const auto& pr : pairs) {
    const double tol = P(pr.gap) + 0.001;
    for (int side = 0; side < 2; ++side) {
      const std::string self = side == 0 ? pr.a : pr.b, other = side == 0 ? pr.b : pr.a;
      const Surface& s = surf.at(self);
      const SurfaceIndex idx(surf.at(other), 0.005);
      SegmentSet ss{std::string("articular_") + pr.a + "_" + pr.b + "_on_" + self, {}};
      std::vector<double> dn(s.nodes.size());
      for (std::size_t i = 0; i < s.nodes.size(); ++i) dn[i] = idx.distance(s.nodes[i], tol);
      const auto& ids = surf_gid.at(self);
      for (const auto& q : s.quads)
        if (std::isfinite(dn[q[0]]) || std::isfinite(dn[q[1]]) || std::isfinite(dn[q[2]]) ||
            std::isfinite(dn[q[3]]))
          ss.faces.push_back({ids[q[0]], ids[q[1]], ids[q[2]], ids[q[3]]});
      mesh_.segment_sets.push_back(ss);
    }
  }
}

}  // namespace

LegMesh generate_leg(const AnatomyParams& params, Side side, int level) {
  if (level < 0 || level > 4)
    throw InputError("anatomy: level " + std::to_string(level) + " out of range (expected 0-4)");
  LegMesh m = Generator(params, level).run();
  if (side == Side::left) {
    for (double& y : m.y) y = -y;
    for (auto& s : m.shells) s = {s[0], s[3], s[2], s[1]};
    for (auto& h : m.hexes) h = {h[0], h[3], h[2], h[1], h[4], h[7], h[6], h[5]};
    for (auto& ss : m.segment_sets)
      for (auto& q : ss.faces) q = {q[0], q[3], q[2], q[1]};
    for (auto& rb : m.rigid_bodies) rb.cg_target.y = -rb.cg_target.y;
  }
  return m;
}

}  // namespace legsim::anatomy
