// Geometry of the generated leg: closed outward surfaces, no intersections, cartilage gaps,
// mesh quality, dimensions against the parameter file, convergence, presets and mirroring.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "anatomy/geometry.hpp"
#include "anatomy/quality.hpp"
#include "common.hpp"
#include "core/error.hpp"

namespace legsim::anatomy {
namespace {

using test::flesh_surface;
using test::kBones;
using test::leg;
using test::params;

class Levels : public ::testing::TestWithParam<int> {};
INSTANTIATE_TEST_SUITE_P(Anatomy, Levels, ::testing::Values(0, 1, 2));

TEST_P(Levels, EveryBoneSurfaceIsClosedManifoldAndOutward) {
  const LegMesh& m = leg("male50", GetParam());
  for (const char* b : kBones) {
    const Surface s = surface_of_bone(m, b);
    const ManifoldCheck c = check_manifold(s);
    EXPECT_TRUE(c.ok()) << b << ": boundary " << c.boundary_edges << " nonmanifold "
                        << c.nonmanifold_edges << " misoriented " << c.misoriented_edges;
    EXPECT_GT(enclosed_volume(s), 0.0) << b << " normals point inwards";
  }
}

TEST_P(Levels, NoSurfaceIntersectsItselfOrAnother) {
  const LegMesh& m = leg("male50", GetParam());
  std::vector<Surface> s;
  std::vector<std::string> names(std::begin(kBones), std::end(kBones));
  for (const char* b : kBones) s.push_back(surface_of_bone(m, b));
  s.push_back(flesh_surface(m));
  names.push_back("plantar flesh");
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_FALSE(self_crosses(s[i])) << names[i];
    for (std::size_t j = i + 1; j < s.size(); ++j)
      EXPECT_FALSE(surfaces_cross(s[i], s[j])) << names[i] << " / " << names[j];
  }
}

TEST_P(Levels, FleshIsOneClosedOutwardBlockOverTheWholeSole) {
  // The flesh boundary is closed and outward; its sole spans the skin foot length (ANSUR II male
  // p50 foot length 271 mm) with no gap: every sole face sits on z = 0 facing the footplate.
  const LegMesh& m = leg("male50", GetParam());
  const AnatomyParams& p = params("male50");
  const Surface f = flesh_surface(m);
  EXPECT_TRUE(check_manifold(f).ok());
  EXPECT_GT(enclosed_volume(f), 0.0);
  const SegmentSet* sole = m.find_segment_set("flesh_sole");
  ASSERT_NE(sole, nullptr);
  double xmin = 1, xmax = -1, area = 0;
  for (const auto& q : sole->faces) {
    const Vec3 a = m.node(q[0]), b = m.node(q[1]), c = m.node(q[2]), d = m.node(q[3]);
    for (const Vec3& v : {a, b, c, d}) {
      EXPECT_EQ(v.z, 0.0);
      xmin = std::min(xmin, v.x), xmax = std::max(xmax, v.x);
    }
    const Vec3 n = cross(c - a, d - b);
    EXPECT_GT(n.z, 0.0);  // outward = towards the footplate (+z)
    area += 0.5 * n.z;
  }
  EXPECT_NEAR(xmax - xmin, p.get("foot_length"), 1e-9);
  // Projected area of the closed block's underside on the sole plane equals the sole set's area
  // (no hole). (The dorsal block's undersides over the bones also face down, off that plane.)
  double below = 0;
  for (const auto& q : f.quads) {
    const Vec3 n = cross(f.nodes[q[2]] - f.nodes[q[0]], f.nodes[q[3]] - f.nodes[q[1]]);
    bool on_sole = true;
    for (int i : q) on_sole = on_sole && f.nodes[i].z == 0.0;
    if (n.z > 0 && on_sole) below += 0.5 * n.z;
  }
  EXPECT_NEAR(below, area, 1e-9);
}

void expect_gaps(const LegMesh& m, const AnatomyParams& p, const std::string& what) {
  // model-spec section 8: each articular pair starts exactly at its cartilage gap (0.1 mm).
  for (const auto& pr : articular_pairs()) {
    const double gap = p.get(pr.gap_parameter);
    const double d =
        surface_distance(surface_of_bone(m, pr.a), surface_of_bone(m, pr.b), gap + 0.01);
    EXPECT_NEAR(d, gap, 1e-4) << what << " " << pr.a << "-" << pr.b;
  }
}

TEST_P(Levels, ArticularPairsStartAtTheirGap) {
  expect_gaps(leg("male50", GetParam()), params("male50"), "male50");
}

TEST(AnatomyGaps, OtherPresetsStartAtTheirGap) {
  for (int level : {0, 1, 2}) {
    expect_gaps(leg("female05", level), params("female05"),
                "female05 level " + std::to_string(level));
    expect_gaps(leg("male95", level), params("male95"), "male95 level " + std::to_string(level));
  }
}

void expect_quality(const LegMesh& m, const std::string& what) {
  // reference/anatomy.md (VIVA+): aspect < 10, skew < 60, warping < 15, Jacobian > 0.3, angles
  // 20-160 deg for every FE element (bone shells and hexes, flesh hexes), element by element, at
  // every level (before the node placement about 3 % of the level-0 elements warped more; before
  // the flesh top placement and the finer node steps 0.02-0.11 % of the flesh hexes and up to 4
  // tibia rim elements at level 2).
  const QualityLimits lim;
  auto check = [&](const Quality& q, const std::string& part, long long id) {
    EXPECT_LT(q.aspect, lim.aspect) << what << " " << part << " element " << id;
    EXPECT_LT(q.skew, lim.skew) << what << " " << part << " element " << id;
    EXPECT_GT(q.jacobian, lim.jacobian) << what << " " << part << " element " << id;
    EXPECT_GE(q.min_angle, lim.min_angle) << what << " " << part << " element " << id;
    EXPECT_LE(q.max_angle, lim.max_angle) << what << " " << part << " element " << id;
    EXPECT_LT(q.warping, lim.warping) << what << " " << part << " element " << id;
  };
  for (std::size_t e = 0; e < m.shells.size(); ++e) {
    const auto& s = m.shells[e];
    if (m.parts[m.shell_part[e]].rigid) {
      // The forefoot bodies' surfaces are rigid contact surfaces: no folded or degenerate quad
      // (a folded one flips the contact normal), warping bounded: 1-3 tarsal quads at level 0
      // and the toe block's lateral tip at level 2 reach 16-19 deg (measured; the socket's rim
      // warped 49 deg before its nodes moved under the two-way gap test).
      const Quality q = quad_quality({m.node(s[0]), m.node(s[1]), m.node(s[2]), m.node(s[3])});
      const std::string& part = m.parts[m.shell_part[e]].name;
      EXPECT_GT(q.jacobian, lim.jacobian) << what << " " << part << " element " << e + 1;
      EXPECT_LT(q.aspect, lim.aspect) << what << " " << part << " element " << e + 1;
      EXPECT_LT(q.skew, lim.skew) << what << " " << part << " element " << e + 1;
      EXPECT_LT(q.warping, 20.0) << what << " " << part << " element " << e + 1;
      continue;
    }
    check(quad_quality({m.node(s[0]), m.node(s[1]), m.node(s[2]), m.node(s[3])}),
          m.parts[m.shell_part[e]].name, static_cast<long long>(e) + 1);
  }
  for (std::size_t e = 0; e < m.hexes.size(); ++e) {
    std::array<Vec3, 8> p;
    for (int i = 0; i < 8; ++i) p[i] = m.node(m.hexes[e][i]);
    check(hex_quality(p), m.parts[m.hex_part[e]].name, static_cast<long long>(e) + 1);
  }
}

TEST_P(Levels, FiniteElementQualityWithinVivaLimits) {
  expect_quality(leg("male50", GetParam()), "male50 level " + std::to_string(GetParam()));
}

TEST(AnatomyQuality, OtherPresetsWithinVivaLimits) {
  // The presets scale lengths and breadths separately (ANSUR II), which flattens the female05
  // talus and calcaneus: the limits must hold for every preset, not only the base male50.
  // (female05 level 2 had 7 calcaneus hexes at 60.1 deg skew under the sustentaculum before the
  // calcaneus core followed the shelf.)
  for (int level : {0, 1, 2}) {
    expect_quality(leg("female05", level), "female05 level " + std::to_string(level));
    expect_quality(leg("male95", level), "male95 level " + std::to_string(level));
  }
}

TEST(AnatomyQuality, MetricsOfKnownShapes) {
  // A unit square and cube are perfect; a 10:1 rectangle has aspect 10; a rhombus of 45 deg has
  // skew 45 and corner angles 45/135.
  const Quality sq = quad_quality({Vec3{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  EXPECT_NEAR(sq.aspect, 1, 1e-12);
  EXPECT_NEAR(sq.jacobian, 1, 1e-12);
  EXPECT_NEAR(sq.warping, 0, 1e-9);
  const Quality rect = quad_quality({Vec3{0, 0, 0}, {10, 0, 0}, {10, 1, 0}, {0, 1, 0}});
  EXPECT_NEAR(rect.aspect, 10, 1e-12);
  const double c = std::sqrt(0.5);
  const Quality rh = quad_quality({Vec3{0, 0, 0}, {1, 0, 0}, {1 + c, c, 0}, {c, c, 0}});
  EXPECT_NEAR(rh.min_angle, 45, 1e-9);
  EXPECT_NEAR(rh.max_angle, 135, 1e-9);
  EXPECT_NEAR(rh.skew, 45, 1e-9);
  const Quality warped = quad_quality({Vec3{0, 0, 0}, {1, 0, 0}, {1, 1, 0.3}, {0, 1, 0}});
  EXPECT_GT(warped.warping, 10);
  const Quality cube = hex_quality(
      {Vec3{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}});
  EXPECT_NEAR(cube.jacobian, 1, 1e-12);
  const Quality inverted = hex_quality(
      {Vec3{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}, {0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1}});
  EXPECT_LT(inverted.jacobian, 0);
}

// Dimensions measured on the mesh, for comparison with the parameter file.
struct Measured {
  double tibia_length, plateau_width, malleolar_spacing, foot_length, dome_radius;
};

Measured measure(const LegMesh& m, const AnatomyParams& p) {
  Measured r{};
  const Vec3 tip = m.node(m.find_node_set("landmark_medial_malleolus_tip")->nodes[0]);
  const Vec3 plat = m.node(m.find_node_set("landmark_tibial_plateau_centre")->nodes[0]);
  r.tibia_length = tip.z - plat.z;
  const Surface tib = surface_of_bone(m, "tibia"), fib = surface_of_bone(m, "fibula");
  double ymin = 1e9, ymax = -1e9, zlow_t = -1e9, zlow_f = -1e9;
  for (const auto& q : tib.nodes)
    if (q.z < plat.z + 0.005) ymin = std::min(ymin, q.y), ymax = std::max(ymax, q.y);
  r.plateau_width = ymax - ymin;
  for (const auto& q : tib.nodes) zlow_t = std::max(zlow_t, q.z);
  for (const auto& q : fib.nodes) zlow_f = std::max(zlow_f, q.z);
  double ymed = 1e9, ylat = -1e9;
  for (const auto& q : tib.nodes)
    if (q.z > zlow_t - 0.03) ymed = std::min(ymed, q.y);
  for (const auto& q : fib.nodes)
    if (q.z > zlow_f - 0.03) ylat = std::max(ylat, q.y);
  r.malleolar_spacing = ylat - ymed;
  double xmin = 1e9, xmax = -1e9;
  for (const auto& q : surface_of_bone(m, "calcaneus").nodes) xmin = std::min(xmin, q.x);
  for (const auto& q : surface_of_bone(m, "phalanges").nodes) xmax = std::max(xmax, q.x);
  r.foot_length =
      xmax + p.get("toe_soft_tissue_anterior") - (xmin - p.get("heel_soft_tissue_posterior"));
  // Talar dome: least-squares circle (Kasa fit) through the dome nodes in the sagittal plane.
  int reg = 0;
  for (std::size_t i = 0; i < m.regions.size(); ++i)
    if (m.regions[i].bone == "talus" && m.regions[i].name == "dome") reg = static_cast<int>(i) + 1;
  // Nodes of the dome region near the sagittal mid-plane, within 0.75 R of the apex (the dome's
  // anterior and posterior borders blend into the neck and the posterior process).
  const Vec3 apex = m.node(m.find_node_set("landmark_talar_dome_apex")->nodes[0]);
  const double window = 0.75 * p.get("talar_dome_radius");
  std::map<int, Vec3> pts;
  for (std::size_t e = 0; e < m.shells.size(); ++e)
    if (m.shell_region[e] == reg)
      for (int id : m.shells[e])
        if (std::abs(m.node(id).y) < 0.004 && std::abs(m.node(id).x - apex.x) <= window)
          pts[id] = m.node(id);
  double sx = 0, sz = 0, sxx = 0, szz = 0, sxz = 0, sxr = 0, szr = 0, sr = 0;
  const double n = static_cast<double>(pts.size());
  for (const auto& [id, q] : pts) {
    const double rr = q.x * q.x + q.z * q.z;
    sx += q.x, sz += q.z, sxx += q.x * q.x, szz += q.z * q.z, sxz += q.x * q.z;
    sxr += q.x * rr, szr += q.z * rr, sr += rr;
  }
  // Solve [sxx sxz sx; sxz szz sz; sx sz n] [a b c] = [sxr szr sr]; x^2+z^2 = a x + b z + c.
  const Mat3 A = [&] {
    Mat3 a;
    a.m = {sxx, sxz, sx, sxz, szz, sz, sx, sz, n};
    return a;
  }();
  const Vec3 rhs{sxr, szr, sr};
  const double d = det(A);
  auto solve = [&](int col) {
    Mat3 b = A;
    for (int i = 0; i < 3; ++i) b(i, col) = rhs[i];
    return det(b) / d;
  };
  const double a = solve(0), b = solve(1), c = solve(2);
  r.dome_radius = std::sqrt(c + 0.25 * (a * a + b * b));
  EXPECT_GE(pts.size(), 5u);
  return r;
}

TEST_P(Levels, DimensionsMatchTheParameterFile) {
  const AnatomyParams& p = params("male50");
  const Measured r = measure(leg("male50", GetParam()), p);
  EXPECT_NEAR(r.tibia_length / p.get("tibia_length"), 1.0, 0.02);
  EXPECT_NEAR(r.plateau_width / p.get("tibial_plateau_width"), 1.0, 0.02);
  EXPECT_NEAR(r.malleolar_spacing / p.get("malleolar_spacing"), 1.0, 0.02);
  EXPECT_NEAR(r.foot_length / p.get("foot_length"), 1.0, 0.02);
  EXPECT_NEAR(r.dome_radius / p.get("talar_dome_radius"), 1.0, 0.02);
}

TEST(AnatomyPresets, GeneratedLegsFollowAnsurRatios) {
  // ANSUR II (US Army 2012) female p5 / male p50 / male p95: tibia length proxy 338/394/437,
  // foot length 226/271/293, bimalleolar breadth 61/75/81 mm.
  const Measured m50 = measure(leg("male50", 1), params("male50"));
  const Measured f05 = measure(leg("female05", 1), params("female05"));
  const Measured m95 = measure(leg("male95", 1), params("male95"));
  EXPECT_NEAR(f05.tibia_length / m50.tibia_length, 338.0 / 394.0, 0.02 * 338.0 / 394.0);
  EXPECT_NEAR(m95.tibia_length / m50.tibia_length, 437.0 / 394.0, 0.02 * 437.0 / 394.0);
  EXPECT_NEAR(f05.foot_length / m50.foot_length, 226.0 / 271.0, 0.02 * 226.0 / 271.0);
  EXPECT_NEAR(m95.foot_length / m50.foot_length, 293.0 / 271.0, 0.02 * 293.0 / 271.0);
  EXPECT_NEAR(f05.malleolar_spacing / m50.malleolar_spacing, 61.0 / 75.0, 0.02 * 61.0 / 75.0);
  EXPECT_NEAR(m95.malleolar_spacing / m50.malleolar_spacing, 81.0 / 75.0, 0.02 * 81.0 / 75.0);
}

TEST(AnatomyConvergence, VolumesAndAreasChangeLessThanOnePercentFromLevel1To2) {
  // FE bones, the tarsal body and the plantar flesh (the metatarsal and phalanx bodies are
  // re-fitted to their CG targets at each level and are not part of this check).
  for (const char* b : {"femur", "tibia", "fibula", "talus", "calcaneus", "tarsals"}) {
    const Surface s1 = surface_of_bone(leg("male50", 1), b),
                  s2 = surface_of_bone(leg("male50", 2), b);
    EXPECT_NEAR(enclosed_volume(s1) / enclosed_volume(s2), 1.0, 0.01) << b;
    EXPECT_NEAR(surface_area(s1) / surface_area(s2), 1.0, 0.01) << b;
  }
  const Surface f1 = flesh_surface(leg("male50", 1)), f2 = flesh_surface(leg("male50", 2));
  EXPECT_NEAR(enclosed_volume(f1) / enclosed_volume(f2), 1.0, 0.01) << "plantar flesh";
  EXPECT_NEAR(surface_area(f1) / surface_area(f2), 1.0, 0.01) << "plantar flesh";
}

TEST(AnatomyRefinement, EachLevelHasFourTimesTheShellsAndEightTimesTheSolids) {
  const LegMesh& a = leg("male50", 0);
  const LegMesh& b = leg("male50", 1);
  EXPECT_EQ(b.shells.size(), 4 * a.shells.size());
  auto bone_hexes = [](const LegMesh& m) {
    std::size_t n = 0;
    for (int p : m.hex_part) n += m.parts[p].name != "plantar_tissue";
    return n;
  };
  EXPECT_EQ(bone_hexes(b), 8 * bone_hexes(a));
  // Thesis Table C.1: about 1400 cortical shells at the thesis's resolution (level 0).
  std::size_t cortical = 0;
  for (int p : a.shell_part) cortical += !a.parts[p].rigid;
  EXPECT_GT(cortical, 1000u);
  EXPECT_LT(cortical, 2200u);
}

TEST(AnatomyMirror, LeftIsTheMirrorOfRight) {
  const LegMesh& r = leg("male50", 1);
  const LegMesh& l = leg("male50", 1, Side::left);
  ASSERT_EQ(r.num_nodes(), l.num_nodes());
  ASSERT_EQ(r.shells.size(), l.shells.size());
  for (std::size_t i = 0; i < r.num_nodes(); ++i) {
    EXPECT_EQ(l.x[i], r.x[i]);
    EXPECT_EQ(l.y[i], -r.y[i]);
    EXPECT_EQ(l.z[i], r.z[i]);
  }
  // Same faces, reversed so that normals stay outward.
  EXPECT_EQ(l.shells[7][0], r.shells[7][0]);
  EXPECT_EQ(l.shells[7][1], r.shells[7][3]);
  for (const char* b : kBones) {
    const Surface s = surface_of_bone(l, b);
    EXPECT_TRUE(check_manifold(s).ok()) << b;
    EXPECT_GT(enclosed_volume(s), 0.0) << b;
  }
}

TEST(AnatomyForefoot, RigidBodyCentresOfGravity) {
  // Thesis Table C.2 (model-spec section 4, re-based on the heel origin by thesis_cg_origin_x).
  // Heights are fitted (tarsal front descent, metatarsal base height, toe height): within 4 mm,
  // the tarsals within 8 mm (their front stays the OpenSim arch clearance above the heel).
  // The whole distances are bounded by what the ANSUR/OpenSim foot allows (docs/anatomy.md): the
  // thesis CGs are 41 and 52 mm apart in x where the bones' extents put their centroids about 60
  // mm apart, and the toes 33 mm lateral of the metatarsals where the 102 mm foot breadth leaves
  // room for about 15: each body is within 16 mm (the tarsal body was 32 mm off).
  // The surfaces follow each other heel to toe: tarsals, metatarsals, phalanges.
  for (const char* preset : {"female05", "male50", "male95"}) {
    const LegMesh& m = leg(preset, 1);
    std::map<std::string, Vec3> c;
    for (const auto& rb : m.rigid_bodies) {
      c[rb.name] = enclosed_centroid(surface_of_bone(m, rb.name));
      EXPECT_LT(norm(c[rb.name] - rb.cg_target), 0.016) << preset << " " << rb.name;
      EXPECT_NEAR(c[rb.name].z, rb.cg_target.z, rb.name == "tarsals" ? 0.008 : 0.004)
          << preset << " " << rb.name;
    }
    EXPECT_NEAR(c["tarsals"].y, m.rigid_bodies[0].cg_target.y, 0.001) << preset;
    EXPECT_LT(c["tarsals"].x, c["metatarsals"].x);
    EXPECT_LT(c["metatarsals"].x, c["phalanges"].x);
  }
}

TEST(AnatomyForefoot, FootprintIsTheAnsurFootBreadth) {
  // ANSUR II foot breadth (female p5 85, male p50 102, male p95 111 mm, over the skin at the
  // ball): the flesh footprint, metatarsal heads plus the side soft tissue, within 2.5 %, with the
  // toes inside the heads' breadth (the toe block was 33 mm lateral, giving 138 mm).
  for (const char* preset : {"female05", "male50", "male95"}) {
    const LegMesh& m = leg(preset, 1);
    const Surface f = flesh_surface(m);
    double lo = 1, hi = -1;
    for (const auto& q : f.nodes) lo = std::min(lo, q.y), hi = std::max(hi, q.y);
    EXPECT_NEAR((hi - lo) / params(preset).get("foot_breadth"), 1.0, 0.025) << preset;
    double mlo = 1, mhi = -1, plo = 1, phi = -1;
    for (const auto& q : surface_of_bone(m, "metatarsals").nodes)
      mlo = std::min(mlo, q.y), mhi = std::max(mhi, q.y);
    for (const auto& q : surface_of_bone(m, "phalanges").nodes)
      plo = std::min(plo, q.y), phi = std::max(phi, q.y);
    EXPECT_GE(plo, mlo - 1e-4) << preset;
    EXPECT_LE(phi, mhi + 1e-4) << preset;
  }
}

TEST(AnatomyForefoot, FootSkeletonHasAMedialArch) {
  // A foot skeleton stands on the calcaneal tuberosity and the metatarsal heads: under the arch
  // (between the calcaneus and the heads) the tarsal body and the metatarsal bases lie clearly
  // higher than both supports (OpenSim gait2392 foot: 12-17 mm).
  const LegMesh& m = leg("male50", 1);
  auto lowest = [&](const char* bone) {
    double z = -1;
    for (const auto& q : surface_of_bone(m, bone).nodes) z = std::max(z, q.z);
    return -z;
  };
  const double heel = lowest("calcaneus"), tarsal = lowest("tarsals"),
               heads = lowest("metatarsals");
  EXPECT_GT(tarsal, heel + 0.012);
  EXPECT_GT(tarsal, heads + 0.012);
  // The metatarsal fan widens from its bases to its heads.
  const Surface s = surface_of_bone(m, "metatarsals");
  double x0 = 1, x1 = -1;
  for (const auto& q : s.nodes) x0 = std::min(x0, q.x), x1 = std::max(x1, q.x);
  auto breadth = [&](double x) {
    double lo = 1, hi = -1;
    for (const auto& q : s.nodes)
      if (std::abs(q.x - x) < 0.004) lo = std::min(lo, q.y), hi = std::max(hi, q.y);
    return hi - lo;
  };
  EXPECT_GT(breadth(x1 - 0.2 * (x1 - x0)), 1.2 * breadth(x0 + 0.05 * (x1 - x0)));
}

TEST(AnatomyBones, CalcaneusDimensionsAndSustentaculum) {
  // OpenSim gait2392 foot.vtp (data/anatomy/anatomy.yaml): length 77, height 49, width 41 mm with
  // the sustentaculum tali projecting about 9 mm medially from the upper body.
  const LegMesh& m = leg("male50", 1);
  const AnatomyParams& p = params("male50");
  const Surface s = surface_of_bone(m, "calcaneus");
  Vec3 lo{1, 1, 1}, hi{-1, -1, -1};
  for (const auto& q : s.nodes) {
    lo = {std::min(lo.x, q.x), std::min(lo.y, q.y), std::min(lo.z, q.z)};
    hi = {std::max(hi.x, q.x), std::max(hi.y, q.y), std::max(hi.z, q.z)};
  }
  EXPECT_NEAR((hi.x - lo.x) / p.get("calcaneus_length"), 1.0, 0.02);
  EXPECT_NEAR((hi.z - lo.z) / p.get("calcaneus_height"), 1.0, 0.02);
  EXPECT_NEAR(hi.y / (0.5 * p.get("calcaneus_width")), 1.0, 0.02);  // lateral half: no shelf
  EXPECT_NEAR(-lo.y - 0.5 * p.get("calcaneus_width"), p.get("sustentaculum_projection"), 0.002);
}

// The calcaneus's subtalar articular faces within 10 mm of the crest (y = 0; inside the talus's
// breadth, clear of the bone's rounded edges) whose centres lie between x0 and x1: each face's
// centre y and its tilt about the x axis (rad, from the outward normal; + lateral).
std::vector<std::pair<double, double>> subtalar_tilts(const LegMesh& m, double x0 = -1,
                                                      double x1 = 1) {
  const SegmentSet* s = m.find_segment_set("articular_calcaneus_talus_on_calcaneus");
  EXPECT_NE(s, nullptr);
  std::vector<std::pair<double, double>> out;
  if (!s) return out;
  for (const auto& f : s->faces) {
    const Vec3 c = 0.25 * (m.node(f[0]) + m.node(f[1]) + m.node(f[2]) + m.node(f[3]));
    const Vec3 n = cross(m.node(f[2]) - m.node(f[0]), m.node(f[3]) - m.node(f[1]));
    if (std::abs(c.y) > 0.010 || n.z > -0.5 * norm(n) || c.x < x0 || c.x > x1) continue;
    out.push_back({c.y, std::atan2(n.y, -n.z)});
  }
  return out;
}

// The posterior facet ends with the trochlea, and the ridge has faded to the plane over the next
// 0.3 talus lengths (anatomy/generate.cpp, Frame::subtalar_z).
double facet_end_x(const AnatomyParams& p) {
  return p.get("ankle_axis_x") + 0.5 * p.get("trochlea_length");
}
double fade_end_x(const AnatomyParams& p) {
  return facet_end_x(p) + 0.3 * p.get("talus_length");
}

TEST(AnatomySubtalar, DefaultFacetIsTheRidgeTheModelIsCalibratedOn) {
  // anatomy.yaml: the default bend is the anatomical 40 deg (the radius test below) under the
  // talar body, fading towards the plane under the neck and head, which are convex (on the
  // navicular); the flat plane everywhere is the option `subtalar_facet_bend: 0`. A default
  // reverted to the plane fails the first loop, a ridge run on under the neck the second, an
  // option that no longer flattens the facet the third.
  const AnatomyParams& p = params("male50");
  const LegMesh& m = leg("male50", 1);
  int bent = 0;
  for (const auto& [y, t] : subtalar_tilts(m, -1, facet_end_x(p)))
    if (std::abs(y) > 0.004) {
      EXPECT_GT(std::abs(t), 0.05) << "face at y = " << y;
      ++bent;
    }
  EXPECT_GT(bent, 4);
  // In front of 0.6 of the fade (the calcaneus ends inside it), a face keeps at most a third of
  // the ridge's tilt (1 - smoothstep(0.6) = 0.35), which is at least |y| / 55 mm.
  const double x_front = facet_end_x(p) + 0.6 * (fade_end_x(p) - facet_end_x(p));
  int front = 0;
  for (const auto& [y, t] : subtalar_tilts(m, x_front)) {
    if (std::abs(y) < 0.002) continue;
    EXPECT_LT(std::abs(t), 0.36 * std::abs(y) / 0.038) << "under the neck, face at y = " << y;
    ++front;
  }
  EXPECT_GT(front, 2);
  const AnatomyParams flat = load_anatomy_params("male50", {{"subtalar_facet_bend", 0.0}});
  const auto tilts = subtalar_tilts(generate_leg(flat, Side::right, 1));
  EXPECT_GT(tilts.size(), 20u);
  for (const auto& [y, t] : tilts) EXPECT_LT(std::abs(t), 1e-6) << "flat, face at y = " << y;
}

TEST(AnatomyPlantar, LayersThroughTheFleshNeverFewerThanTheMinimum) {
  // The plantar flesh is a 48 x 16 column grid at level 0, twice as fine per level, with two hex
  // layers per level but never fewer than anatomy.yaml's plantar_min_layers (3): three at level
  // 0, four at level 1. The dorsal flesh is not counted.
  auto plantar = [](const LegMesh& m) {
    int n = 0;
    for (std::size_t e = 0; e < m.hexes.size(); ++e)
      n += m.parts[m.hex_part[e]].name == "plantar_tissue" && m.hex_region[e] > 0 &&
           m.regions[m.hex_region[e] - 1].name != "dorsum";
    return n;
  };
  EXPECT_EQ(plantar(leg("male50", 0)), 48 * 16 * 3);
  EXPECT_EQ(plantar(leg("male50", 1)), 96 * 32 * 4);
  const AnatomyParams two = load_anatomy_params("male50", {{"plantar_min_layers", 2.0}});
  EXPECT_EQ(plantar(generate_leg(two, Side::right, 0)), 48 * 16 * 2);
  // A count that is not whole is bad input, named, not truncated.
  const AnatomyParams half = load_anatomy_params("male50", {{"plantar_min_layers", 2.5}});
  try {
    generate_leg(half, Side::right, 0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("plantar_min_layers"), std::string::npos) << e.what();
  }
}

// The parts with a shell node that lies elsewhere in `on` than in `off` (same node numbering).
std::set<std::string> moved_parts(const LegMesh& on, const LegMesh& off) {
  std::set<std::string> moved;
  for (std::size_t e = 0; e < on.shells.size(); ++e)
    for (int id : on.shells[e])
      if (norm(on.node(id) - off.node(id)) > 1e-9) moved.insert(on.parts[on.shell_part[e]].name);
  return moved;
}

namespace {
// female05 level 0 with both of the talus's faces on uniform angles (the corner options off).
LegMesh uniform_talus() {
  return generate_leg(load_anatomy_params("female05", {{"talus_dome_edge_nodes", 0.0},
                                                       {"talus_subtalar_edge_corners", 0.0}}),
                      Side::right, 0);
}
}  // namespace

TEST(AnatomyTalus, DomeEdgeNodesOptionMovesOnlyTheTalusAndTakesZeroOneOrTwo) {
  // talus_dome_edge_nodes: 1 moves the dome's quarter nodes onto its flat's edges, 2 (the
  // default) the dome quarter's corners (body.hpp edge_quarters and edge_corners, tested on an
  // analytic prism in test_body.cpp); against 0, uniform angles, with the subtalar face on
  // uniform angles throughout. Other values are bad input, named.
  const LegMesh off = uniform_talus();
  for (double option : {1.0, 2.0}) {
    const LegMesh on = generate_leg(
        load_anatomy_params(
            "female05", {{"talus_dome_edge_nodes", option}, {"talus_subtalar_edge_corners", 0.0}}),
        Side::right, 0);
    ASSERT_EQ(on.num_nodes(), off.num_nodes());
    const std::set<std::string> moved = moved_parts(on, off);
    EXPECT_TRUE(moved.count("talus_cortical")) << "option " << option << " moved no dome node";
    // The talus's neighbours across a gap follow it: the forefoot's socket at either option,
    // and at 2, whose side quarters stretch too, the plafond and the malleoli that the mesher's
    // node placement keeps at their gaps (0.9 mm at most, female05 level 0). Nothing else moves.
    for (const auto& name : moved)
      EXPECT_TRUE(
          name == "talus_cortical" || name == "tarsals_rigid" ||
          (option == 2.0 && (name.rfind("tibia_", 0) == 0 || name.rfind("fibula_", 0) == 0)))
          << "option " << option << ": " << name;
  }
  try {
    generate_leg(load_anatomy_params("female05", {{"talus_dome_edge_nodes", 3.0}}), Side::right, 0);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("talus_dome_edge_nodes"), std::string::npos) << e.what();
  }
}

TEST(AnatomyTalus, SubtalarEdgeCornersMoveThePlantarFaceAndRefuseTheQuarterNodes) {
  // talus_subtalar_edge_corners: 1 (the default) puts the corners of the talus's plantar quarter
  // on the edges of its subtalar face; against 0, with the dome on uniform angles in both.
  // A bone has one edge placement, so it refuses talus_dome_edge_nodes 1; 2 is bad input.
  const LegMesh off = uniform_talus();
  const LegMesh on = generate_leg(
      load_anatomy_params("female05",
                          {{"talus_subtalar_edge_corners", 1.0}, {"talus_dome_edge_nodes", 0.0}}),
      Side::right, 0);
  ASSERT_EQ(on.num_nodes(), off.num_nodes());
  // z points down (SAE): the plantar face lies below the talus's mid-height. The side quarters
  // stretch to meet the moved corners, so nodes above it move too; other bones only where the
  // mesher keeps a gap to the talus.
  double zmin = 1, zmax = -1;
  for (std::size_t e = 0; e < off.shells.size(); ++e)
    if (off.parts[off.shell_part[e]].name == "talus_cortical")
      for (int id : off.shells[e])
        zmin = std::min(zmin, off.node(id).z), zmax = std::max(zmax, off.node(id).z);
  int below = 0;
  for (std::size_t e = 0; e < on.shells.size(); ++e)
    if (on.parts[on.shell_part[e]].name == "talus_cortical")
      for (int id : on.shells[e])
        if (norm(on.node(id) - off.node(id)) > 1e-9 && off.node(id).z > 0.5 * (zmin + zmax))
          ++below;
  EXPECT_GT(below, 0) << "no plantar node moved";
  for (const auto& name : moved_parts(on, off))
    EXPECT_TRUE(name == "talus_cortical" || name == "tarsals_rigid" ||
                name.rfind("tibia_", 0) == 0 || name.rfind("fibula_", 0) == 0)
        << name;
  for (auto [sub, dome] : {std::pair{1.0, 1.0}, std::pair{2.0, 0.0}}) {
    try {
      generate_leg(load_anatomy_params("female05", {{"talus_subtalar_edge_corners", sub},
                                                    {"talus_dome_edge_nodes", dome}}),
                   Side::right, 0);
      ADD_FAILURE() << "expected InputError for " << sub << " with " << dome;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("talus_subtalar_edge_corners"), std::string::npos)
          << e.what();
    }
  }
}

TEST(AnatomySubtalar, RidgeIsACylinderFromItsBendAndKeepsTheGap) {
  // Foot Ankle Int 1996;17:751-757 (data/anatomy/anatomy.yaml): the posterior calcaneal facet's
  // two portions meet at about 40 deg. Spread over the talus's breadth at the ankle axis (32 mm
  // on male50), the facet is a cylinder about an x-parallel axis of radius 32 mm / 40 deg, about
  // 45 mm: each face of the posterior facet tilts by asin(y / R). A flat facet (tilt 0) or a bend
  // in the wrong sense (the crest a groove) fails.
  const AnatomyParams p = load_anatomy_params("male50", {{"subtalar_facet_bend", 40.0}});
  for (int level : {0, 1}) {
    const LegMesh m = generate_leg(p, Side::right, level);
    const std::string what = "level " + std::to_string(level);
    int n = 0;
    for (const auto& [y, t] : subtalar_tilts(m, -1, facet_end_x(p))) {
      if (std::abs(y) < 0.002) continue;
      const double r = y / std::sin(t);
      EXPECT_GT(r, 0.038) << what << ", face at y = " << y;
      EXPECT_LT(r, 0.055) << what << ", face at y = " << y;
      ++n;
    }
    EXPECT_GT(n, 4) << what;
    expect_gaps(m, p, "male50 ridge " + what);
  }
}

TEST(AnatomySets, LigamentLandmarkAndArticularSetsExist) {
  const LegMesh& m = leg("male50", 1);
  for (const char* n : {"lig_ATiT_tibia",
                        "lig_ATiT_talus",
                        "lig_PTiT_tibia",
                        "lig_PTiT_talus",
                        "lig_TiC_tibia",
                        "lig_TiC_calcaneus",
                        "lig_ATaF_fibula",
                        "lig_ATaF_talus",
                        "lig_PTaF_fibula",
                        "lig_PTaF_talus",
                        "lig_CaF_fibula",
                        "lig_CaF_calcaneus",
                        "lig_ATiF_tibia",
                        "lig_ATiF_fibula",
                        "lig_PTiF_tibia",
                        "lig_PTiF_fibula",
                        "lig_TaN_talus",
                        "lig_TaN_tarsals",
                        "iom_fibula_proximal",
                        "iom_tibia_proximal",
                        "muscle_achilles_insertion",
                        "sensor_tibia_cube",
                        "sensor_foot_cube",
                        "landmark_ankle_axis",
                        "landmark_heel_origin",
                        "landmark_metatarsal_heads",
                        "loadcell_tibia_plane"}) {
    const NodeSet* s = m.find_node_set(n);
    ASSERT_NE(s, nullptr) << n;
    EXPECT_FALSE(s->nodes.empty()) << n;
  }
  EXPECT_GE(m.find_node_set("lig_ATaF_fibula")->nodes.size(), 3u);
  EXPECT_EQ(m.find_node_set("landmark_metatarsal_heads")->nodes.size(), 5u);
  // The load-cell plane is a ring of the tibia at mid-shaft: all its nodes share one z.
  const NodeSet* lc = m.find_node_set("loadcell_tibia_plane");
  for (int id : lc->nodes) EXPECT_EQ(m.node(id).z, m.node(lc->nodes[0]).z);
  for (const auto& pr : articular_pairs())
    for (const char* side : {pr.a, pr.b}) {
      const std::string n = std::string("articular_") + pr.a + "_" + pr.b + "_on_" + side;
      const SegmentSet* s = m.find_segment_set(n);
      ASSERT_NE(s, nullptr) << n;
      EXPECT_FALSE(s->faces.empty()) << n;
    }
  // Lateral malleolus lower and more posterior than the medial (reference/anatomy.md).
  const Vec3 med = m.node(m.find_node_set("landmark_medial_malleolus_tip")->nodes[0]);
  const Vec3 lat = m.node(m.find_node_set("landmark_lateral_malleolus_tip")->nodes[0]);
  EXPECT_GT(lat.z, med.z);
  EXPECT_LT(lat.x, med.x);
}

// The Achilles insertion spreads over its footprint (radius 10 mm, anatomy.yaml) at every level,
// so the tendon's kilonewtons load a fixed area of the 0.1 mm calcaneal cortex. On the 4 mm patch
// it kept three nodes at levels 0 and 1, and uva-7d tore the cortex at level 1.
TEST(AnatomySets, AchillesInsertionSpreadsOverItsFootprintAtEveryLevel) {
  Vec3 mean[3];
  std::size_t count[3]{};
  for (int level = 0; level < 3; ++level) {
    const LegMesh& m = leg("male50", level);
    const AttachmentWeights* a = m.find_attachment_weights("muscle_achilles_insertion");
    ASSERT_NE(a, nullptr);
    count[level] = a->nodes.size();
    double wmax = 0;
    for (std::size_t i = 0; i < a->nodes.size(); ++i) {
      mean[level] += a->weights[i] * m.node(a->nodes[i]);
      wmax = std::max(wmax, a->weights[i]);
    }
    double spread = 0;  // weighted RMS distance of the nodes from their mean
    for (std::size_t i = 0; i < a->nodes.size(); ++i) {
      const Vec3 d = m.node(a->nodes[i]) - mean[level];
      spread += a->weights[i] * dot(d, d);
    }
    EXPECT_GT(std::sqrt(spread), 4e-3) << "level " << level;
    if (level > 0) {
      EXPECT_LT(wmax, 0.1) << "level " << level;
    }
  }
  // About four times the nodes per level (the element edges halve), the same point to 1 mm.
  EXPECT_GE(count[1], 3 * count[0]);
  EXPECT_GE(count[2], 3 * count[1]);
  EXPECT_LT(norm(mean[0] - mean[2]), 1e-3);
  EXPECT_LT(norm(mean[1] - mean[2]), 1e-3);
}

TEST(AnatomyRegions, ElementsCarryInjuryRegions) {
  const LegMesh& m = leg("male50", 1);
  std::set<std::string> names;
  for (const auto& r : m.regions) names.insert(r.bone + ":" + r.name);
  for (const char* n :
       {"tibia:plateau", "tibia:diaphysis", "tibia:pilon", "tibia:medial_malleolus",
        "fibula:lateral_malleolus", "talus:dome", "talus:neck", "calcaneus:posterior_facet",
        "calcaneus:tuberosity", "plantar:heel_pad", "plantar:midfoot", "plantar:forefoot_pad"})
    EXPECT_TRUE(names.count(n)) << n;
  // Every medial-malleolus element lies medial (y < 0 on the right leg) of the talus.
  for (std::size_t e = 0; e < m.shells.size(); ++e) {
    const int r = m.shell_region[e];
    if (r > 0 && m.regions[r - 1].name == "medial_malleolus") {
      EXPECT_LT(m.node(m.shells[e][0]).y, 0);
    }
  }
}

TEST(AnatomyPlantar, HeelPadIsAboutTwentyMillimetres) {
  // Uzel et al. 2006: unloaded heel pad 20 +/- 2 mm; the flesh's inner face under the heel lies on
  // the calcaneus (within the 1 mm by which facets are kept off the bone), on its flat plantar
  // face (its middle: the face turns up into the sides over calcaneus_plantar_fillet).
  const LegMesh& m = leg("male50", 1);
  const SegmentSet* inner = m.find_segment_set("flesh_inner_calcaneus");
  ASSERT_NE(inner, nullptr);
  ASSERT_FALSE(inner->faces.empty());
  const Surface cs = surface_of_bone(m, "calcaneus");
  const SurfaceIndex cal(cs, 0.005);
  const AnatomyParams& p = params("male50");
  const double L = p.get("calcaneus_length"), W = p.get("calcaneus_width");
  int flat = 0;
  for (const auto& f : inner->faces)
    for (int id : f) {
      const Vec3 q = m.node(id);
      EXPECT_LT(cal.distance(q, 0.002), 0.001);
      if (q.x > 0.15 * L && q.x < 0.5 * L && std::abs(q.y) < 0.1 * W) {
        // On the face, or below it by no more than the top placement's contact bound (0.9 of
        // the 1 mm contact tolerance, flesh.cpp) where it untwisted a top face.
        EXPECT_LE(-q.z, p.get("heel_pad_thickness") + 1e-9);
        EXPECT_GT(-q.z, p.get("heel_pad_thickness") - 0.0009 - 1e-9);
        flat += std::abs(-q.z - p.get("heel_pad_thickness")) < 1e-9;
      }
    }
  EXPECT_GT(flat, 10);
}

TEST(AnatomyPlantar, FleshTouchesHeelHeadsAndToesAndIsThinnerUnderTheHeads) {
  // Issue 6: about 20 mm under the heel, thinner under the metatarsal heads (Uzel et al. 2006;
  // forefoot pad value in the data file); each touched bone has its inner segment set, every
  // face of which lies within 1 mm of that bone and faces it (outward from the flesh = up, -z).
  const LegMesh& m = leg("male50", 1);
  const AnatomyParams& p = params("male50");
  std::map<std::string, double> thick;
  for (const char* b : {"calcaneus", "metatarsals", "phalanges"}) {
    const SegmentSet* s = m.find_segment_set(std::string("flesh_inner_") + b);
    ASSERT_NE(s, nullptr) << b;
    ASSERT_FALSE(s->faces.empty()) << b;
    const Surface bs = surface_of_bone(m, b);
    const SurfaceIndex idx(bs, 0.005);
    double hmin = 1;
    for (const auto& q : s->faces) {
      for (int id : q) {
        EXPECT_LT(idx.distance(m.node(id), 0.002), 0.001) << b;
        hmin = std::min(hmin, -m.node(id).z);
      }
      const Vec3 n = cross(m.node(q[2]) - m.node(q[0]), m.node(q[3]) - m.node(q[1]));
      EXPECT_LT(n.z, 0.0) << b;
    }
    thick[b] = hmin;
  }
  EXPECT_NEAR(thick["metatarsals"], p.get("forefoot_pad_thickness"), 0.001);
  EXPECT_LT(thick["metatarsals"], thick["calcaneus"] - 0.005);
}

TEST(AnatomyPlantar, FleshWrapsTheSidesAndBackOfTheHeel) {
  // Around the calcaneus the flesh rises above the heel pad (a cup), and the heel footprint is
  // about the ANSUR II male p50 heel breadth (72 mm) wide.
  const LegMesh& m = leg("male50", 1);
  const AnatomyParams& p = params("male50");
  const Surface f = flesh_surface(m);
  const double xs = 0.3 * p.get("calcaneus_length");
  double ylo = 1, yhi = -1, hmed = 0, hlat = 0, hback = 0;
  for (const auto& q : f.nodes) {
    if (std::abs(q.x - xs) < 0.005) {
      ylo = std::min(ylo, q.y), yhi = std::max(yhi, q.y);
      if (q.y < -0.025) hmed = std::max(hmed, -q.z);
      if (q.y > 0.025) hlat = std::max(hlat, -q.z);
    }
    if (q.x < -0.002) hback = std::max(hback, -q.z);
  }
  EXPECT_NEAR((yhi - ylo) / 0.072, 1.0, 0.08);
  const double pad = p.get("heel_pad_thickness");
  EXPECT_GT(hmed, pad + 0.004);
  EXPECT_GT(hlat, pad + 0.004);
  EXPECT_GT(hback, pad + 0.002);
}

TEST(AnatomyDorsal, FleshCoversTheDorsumWithItsThickness) {
  // Issue 6: the foot flesh round the foot skeleton, its inner surface on the bones. Every
  // up-facing facet of the tarsal (in front of the tibia and fibula), metatarsal and phalanx
  // bodies has flesh above it; where the dorsal flesh lies on a bone (its inner sets) the skin is
  // dorsal_soft_tissue_thickness above it (placeholder, a few mm). No penetration of the bones is
  // checked by NoSurfaceIntersectsItselfOrAnother, quality by FiniteElementQualityWithinVivaLimits.
  for (int level : {0, 1}) {
    const LegMesh& m = leg("male50", level);
    const AnatomyParams& p = params("male50");
    const double t = p.get("dorsal_soft_tissue_thickness");
    const Surface f = flesh_surface(m);
    std::vector<std::array<Vec3, 4>> skin;  // up-facing flesh faces
    for (const auto& q : f.quads) {
      const Vec3 n = cross(f.nodes[q[2]] - f.nodes[q[0]], f.nodes[q[3]] - f.nodes[q[1]]);
      if (n.z < 0) skin.push_back({f.nodes[q[0]], f.nodes[q[1]], f.nodes[q[2]], f.nodes[q[3]]});
    }
    auto inside = [](const std::array<Vec3, 4>& q, double x, double y) {
      int sign = 0;
      for (int i = 0; i < 4; ++i) {
        const Vec3 a = q[i], b = q[(i + 1) % 4];
        const double c = (b.x - a.x) * (y - a.y) - (b.y - a.y) * (x - a.x);
        if (std::abs(c) < 1e-15) continue;
        const int sg = c > 0 ? 1 : -1;
        if (sign != 0 && sg != sign) return false;
        sign = sg;
      }
      return true;
    };
    double x_leg = -1;
    for (const char* b : {"tibia", "fibula"})
      for (const auto& q : surface_of_bone(m, b).nodes) x_leg = std::max(x_leg, q.x);
    for (const char* b : {"tarsals", "metatarsals", "phalanges"}) {
      const Surface bs = surface_of_bone(m, b);
      int up = 0, covered = 0;
      for (const auto& q : bs.quads) {
        const Vec3 a = bs.nodes[q[0]], c2 = bs.nodes[q[2]];
        const Vec3 n = cross(c2 - a, bs.nodes[q[3]] - bs.nodes[q[1]]);
        const Vec3 c = 0.25 * (a + bs.nodes[q[1]] + c2 + bs.nodes[q[3]]);
        if (n.z >= 0 || c.x < x_leg + 0.005) continue;
        ++up;
        for (const auto& s4 : skin)
          if (s4[0].z < c.z && inside(s4, c.x, c.y)) {
            ++covered;
            break;
          }
      }
      EXPECT_GT(up, 10) << b;
      EXPECT_EQ(covered, up) << "level " << level << " " << b;
      // The inner set (where the underside lies on the bone: the tarsal and toe tops; the
      // metatarsal top descends faster than the dorsal_bone_slope the flesh follows): faces
      // within 1 mm of the bone, facing it (down, +z), the skin t above.
      const SegmentSet* s = m.find_segment_set(std::string("flesh_dorsal_inner_") + b);
      if (std::string(b) != "metatarsals") {
        ASSERT_NE(s, nullptr) << b;
        EXPECT_GT(s->faces.size(), 4u) << b;
      }
      if (!s) continue;
      const SurfaceIndex idx(bs, 0.005);
      std::map<std::pair<double, double>, double> top;  // skin height over each column
      for (std::size_t i = 0; i < m.num_nodes(); ++i) {
        auto [it, fresh] = top.try_emplace({m.x[i], m.y[i]}, m.z[i]);
        if (!fresh) it->second = std::min(it->second, m.z[i]);
      }
      for (const auto& q : s->faces) {
        for (int id : q) {
          const Vec3 v = m.node(id);
          EXPECT_LT(idx.distance(v, 0.002), 0.001) << b;
          EXPECT_NEAR(v.z - top.at({v.x, v.y}), t, 1e-9) << b;
        }
        const Vec3 n = cross(m.node(q[2]) - m.node(q[0]), m.node(q[3]) - m.node(q[1]));
        EXPECT_GT(n.z, 0.0) << b;
      }
    }
  }
  // The plantar inner sets (the leg model's bone-flesh contact) keep their names; the dorsal
  // block carries its own region.
  const LegMesh& m = leg("male50", 1);
  EXPECT_NE(m.find_segment_set("flesh_inner_calcaneus"), nullptr);
  bool dorsum = false;
  for (const auto& r : m.regions) dorsum = dorsum || (r.bone == "plantar" && r.name == "dorsum");
  EXPECT_TRUE(dorsum);
}

TEST(AnatomyFemur, TwoCondylesWithTheNotchBetweenAndTheGrooveInFront) {
  // Distal femur (OpenSim gait2392 femur_r.vtp): a medial and a lateral condyle, both reaching
  // the contact cylinder (their lowest points, towards the tibia, +z), with the intercondylar
  // notch between them femur_notch_depth shallower, and the patellar groove on the anterior
  // (-z) side deeper than the ridges on either side.
  for (const char* preset : {"female05", "male50", "male95"})
    for (int level : {0, 1, 2}) {
      if (level == 2 && std::string(preset) != "male50") continue;
      const LegMesh& m = leg(preset, level);
      const AnatomyParams& p = params(preset);
      const Surface s = surface_of_bone(m, "femur");
      const double nd = p.get("femur_notch_depth"), nw = p.get("femur_notch_width");
      double low_med = -1, low_lat = -1, low_mid = -1, y_med = 0, y_lat = 0, xlow = 0;
      for (const auto& q : s.nodes) {
        if (q.y < 0 && q.z > low_med) low_med = q.z, y_med = q.y;
        if (q.y > 0 && q.z > low_lat) low_lat = q.z, y_lat = q.y, xlow = q.x;
        if (std::abs(q.y) < 1e-9) low_mid = std::max(low_mid, q.z);
      }
      const std::string what = std::string(preset) + " level " + std::to_string(level);
      EXPECT_NEAR(low_med, low_lat, 1e-9) << what;
      EXPECT_LT(y_med, -0.5 * nw) << what;
      EXPECT_GT(y_lat, 0.5 * nw) << what;
      EXPECT_NEAR(low_lat - low_mid, nd, 2e-4) << what;
      // Anterior side over the condyles: the groove floor below both ridges.
      double top_med = 1, top_lat = 1, top_mid = 1;
      for (const auto& q : s.nodes) {
        if (std::abs(q.x - xlow) > 0.01) continue;
        if (q.y < -0.25 * nw) top_med = std::min(top_med, q.z);
        if (q.y > 0.25 * nw) top_lat = std::min(top_lat, q.z);
        if (std::abs(q.y) < 1e-9) top_mid = std::min(top_mid, q.z);
      }
      EXPECT_GT(top_mid, top_med + 0.002) << what;
      EXPECT_GT(top_mid, top_lat + 0.002) << what;
    }
}

}  // namespace
}  // namespace legsim::anatomy
