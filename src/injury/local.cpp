#include "injury/local.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "core/error.hpp"

namespace legsim::injury {

using nlohmann::json;

namespace {

constexpr uint8_t vtk_triangle = 5, vtk_quad = 9, vtk_hexahedron = 12;

double tet_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return dot(b - a, cross(c - a, d - a)) / 6.0;
}

// One element's criterion for its region: value against threshold, with the time arrays that
// say when the value was reached.
struct ElementCheck {
  std::string criterion;
  double value = 0, threshold = 0, time = 0;
  bool has_time = false;  // the state carries the time array of this peak
};

struct Context {
  const std::map<int, RegionLabel>& regions;
  const std::map<int, PartLabel>& parts;
  const CriteriaData& c;
};

double get(const DataArray* a, size_t i, double fallback = 0.0) {
  return a ? a->at(i) : fallback;
}

bool is_trabecular(const VtuState& s, size_t cell, const Context& ctx) {
  const auto* part = s.cell("part_id");
  if (part) {
    const auto it = ctx.parts.find(static_cast<int>(part->at(cell)));
    if (it != ctx.parts.end()) {
      if (it->second.name.find("trabecular") != std::string::npos) return true;
      if (it->second.name.find("cortical") != std::string::npos) return false;
    }
  }
  // model-spec section 2: cortical bone is shells, trabecular bone solids.
  return s.types[cell] == vtk_hexahedron;
}

// The checks of a cell's region mode; empty when the cell is outside a known bone region.
std::vector<ElementCheck> checks(const VtuState& s, size_t i, const Context& ctx,
                                 const RegionLabel& r, const std::string& mode) {
  std::vector<ElementCheck> out;
  const auto b = ctx.c.bones.find(r.bone);
  if (b == ctx.c.bones.end()) return out;
  const BoneLimits& lim = b->second;
  if (mode == "shear") {
    if (const auto* vm = s.cell("max_von_mises"))
      out.push_back({"von_mises", vm->at(i),
                     is_trabecular(s, i, ctx) ? lim.trabecular_yield : lim.cortical_yield,
                     get(s.cell("t_max_von_mises"), i), s.cell("t_max_von_mises") != nullptr});
  } else {
    // Trabecular bone crushes at a small fraction of the cortex's stress.
    const bool trabecular = is_trabecular(s, i, ctx);
    const double principal_limit =
        trabecular ? lim.trabecular_crush_principal : lim.crush_principal;
    const double pressure_limit = trabecular ? lim.trabecular_crush_pressure : lim.crush_pressure;
    const auto* p1 = s.cell("max_principal1");
    const auto* p3 = s.cell("min_principal3");
    if (p1 || p3) {
      const double a = get(p1, i, -std::numeric_limits<double>::infinity());
      const double c3 = p3 ? -p3->at(i) : -std::numeric_limits<double>::infinity();
      if (a >= c3)
        out.push_back({"first_principal_stress", a, principal_limit,
                       get(s.cell("t_max_principal1"), i), s.cell("t_max_principal1") != nullptr});
      else
        out.push_back({"third_principal_stress", c3, principal_limit,
                       get(s.cell("t_min_principal3"), i), s.cell("t_min_principal3") != nullptr});
    }
    if (const auto* pr = s.cell("max_pressure"))
      out.push_back({"pressure", pr->at(i), pressure_limit, get(s.cell("t_max_pressure"), i),
                     s.cell("t_max_pressure") != nullptr});
  }
  return out;
}

// One criterion over one population of a region (its shells or its solids): the worst element,
// the first time any passed, and the elements past it with the time each passed and its measure.
struct Hits {
  ElementCheck check;
  double ratio = -1, first = std::numeric_limits<double>::quiet_NaN();
  int64_t element = -1;
  std::vector<std::pair<double, double>> time_measure;
  double total = 0;  // the population's measure

  void offer(const ElementCheck& k, double r, int64_t e, double passed, double measure) {
    if (r > ratio) check = k, ratio = r, element = e;
    if (std::isnan(passed)) return;
    if (std::isnan(first) || passed < first) first = passed;
    time_measure.push_back({passed, measure});
  }
  double past_fraction() const {
    double sum = 0;
    for (const auto& h : time_measure) sum += h.second;
    return total > 0 ? sum / total : 0.0;
  }
  // The time at which the elements past the criterion, in the order they passed it, first made
  // up `fraction` of the population (FractureExtent); NaN when they never did. Fraction 0 gives
  // the first element's time.
  double extent_time(double fraction) {
    if (time_measure.empty() || !(total > 0)) return std::numeric_limits<double>::quiet_NaN();
    std::sort(time_measure.begin(), time_measure.end());
    double sum = 0;
    for (const auto& [t, m] : time_measure) {
      sum += m;
      if (sum >= fraction * total) return t;
    }
    return std::numeric_limits<double>::quiet_NaN();
  }
};

struct Peak {
  double value = -std::numeric_limits<double>::infinity(), time = 0;
  int64_t element = -1;
  void offer(double v, double t, int64_t e) {
    if (v > value) value = v, time = t, element = e;
  }
  json to_json() const {
    if (element < 0) return nullptr;
    return {{"value", value}, {"time", time}, {"element", element}};
  }
};

// The element populations that can make the bone's fracture; an empty list is a bone that is
// assessed and reported but not judged (criteria.yaml: the rig-loaded distal femur).
json fracture_from(bool shells, bool solids) {
  json a = json::array();
  if (shells) a.push_back("shells");
  if (solids) a.push_back("solids");
  return a;
}

}  // namespace

double cell_measure(const VtuState& s, size_t c) {
  const auto n = s.cell_nodes(c);
  const auto p = [&](size_t k) { return s.points[static_cast<size_t>(n[k])]; };
  if (s.types[c] == vtk_hexahedron && n.size() == 8) {
    // Six tetrahedra around the diagonal 0-6.
    static const int tets[6][2] = {{1, 2}, {2, 3}, {3, 7}, {7, 4}, {4, 5}, {5, 1}};
    double v = 0;
    for (const auto& t : tets)
      v += tet_volume(p(0), p(static_cast<size_t>(t[0])), p(static_cast<size_t>(t[1])), p(6));
    return std::abs(v);
  }
  if (s.types[c] == vtk_quad && n.size() == 4) return 0.5 * norm(cross(p(2) - p(0), p(3) - p(1)));
  if (s.types[c] == vtk_triangle && n.size() == 3)
    return 0.5 * norm(cross(p(1) - p(0), p(2) - p(0)));
  return 0.0;
}

std::vector<double> fracture_ratio(const VtuState& s, const std::map<int, RegionLabel>& regions,
                                   const std::map<int, PartLabel>& parts, const CriteriaData& c) {
  const Context ctx{regions, parts, c};
  std::vector<double> out(s.cells(), 0.0);
  const auto* rid = s.cell("region_id");
  if (!rid) return out;
  for (size_t i = 0; i < s.cells(); ++i) {
    const auto it = regions.find(static_cast<int>(rid->at(i)));
    if (it == regions.end()) continue;
    for (const auto& k :
         checks(s, i, ctx, it->second, c.region_mode(it->second.bone, it->second.name)))
      if (k.threshold > 0) out[i] = std::max(out[i], k.value / k.threshold);
  }
  return out;
}

std::vector<RegionAssessment> assess_regions(const std::vector<PvdEntry>& states,
                                             const std::map<int, RegionLabel>& regions,
                                             const std::map<int, PartLabel>& parts,
                                             const CriteriaData& c,
                                             std::vector<std::string>& skipped) {
  std::vector<RegionAssessment> out;
  if (states.empty()) {
    skipped.push_back("local assessment: no field states in fields/result.pvd");
    return out;
  }
  const Context ctx{regions, parts, c};
  const VtuState first = read_vtu(states.front().file);
  if (!first.cell("region_id")) {
    skipped.push_back("local assessment: cell array region_id missing");
    return out;
  }
  for (const char* a : {"max_von_mises", "max_principal1", "min_principal3", "max_pressure"})
    if (!first.cell(a))
      skipped.push_back(std::string("local assessment: cell array ") + a + " missing");
  for (const auto& [id, r] : regions)
    if (!c.bones.count(r.bone))
      skipped.push_back("region " + r.name + ": no limits for bone \"" + r.bone + "\" in " +
                        c.source);
  const size_t ncell = first.cells();
  std::vector<double> measure(ncell);
  for (size_t i = 0; i < ncell; ++i) measure[i] = cell_measure(first, i);

  // First time each element passed yield and each of its checks (NaN: not yet).
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> yield_time(ncell, nan);
  std::vector<std::vector<double>> check_time(ncell);
  VtuState s;
  for (size_t k = 0; k < states.size(); ++k) {
    s = k == 0 ? first : read_vtu(states[k].file);
    if (s.cells() != ncell)
      throw InputError(SourceLocation{states[k].file, 0, 0},
                       "expected " + std::to_string(ncell) +
                           " cells as in the first state, found " + std::to_string(s.cells()));
    const auto* rid = s.cell("region_id");
    if (!rid)
      throw InputError(SourceLocation{states[k].file, 0, 0}, "cell array region_id missing");
    for (size_t i = 0; i < ncell; ++i) {
      const auto it = regions.find(static_cast<int>(rid->at(i)));
      if (it == regions.end()) continue;
      const auto b = c.bones.find(it->second.bone);
      if (b == c.bones.end()) continue;
      const double yield =
          is_trabecular(s, i, ctx) ? b->second.trabecular_yield : b->second.cortical_yield;
      if (std::isnan(yield_time[i]) && get(s.cell("max_von_mises"), i) >= yield)
        yield_time[i] =
            s.cell("t_max_von_mises") ? s.cell("t_max_von_mises")->at(i) : states[k].time;
      const auto ch =
          checks(s, i, ctx, it->second, c.region_mode(it->second.bone, it->second.name));
      check_time[i].resize(ch.size(), nan);
      for (size_t q = 0; q < ch.size(); ++q)
        if (std::isnan(check_time[i][q]) && ch[q].value >= ch[q].threshold)
          check_time[i][q] = ch[q].has_time ? ch[q].time : states[k].time;
    }
  }

  // s is now the last state: its running peaks are the peaks of the run.
  const auto* rid = s.cell("region_id");
  const auto* eid = s.cell("element_id");
  for (const auto& [id, label] : regions) {
    RegionAssessment ra;
    ra.label = label;
    ra.mode = c.region_mode(label.bone, label.name);
    Peak vm, p1, p3, pr, eps;
    size_t count = 0, yielded = 0;
    double vol = 0, vol_y = 0, area = 0, area_y = 0, first_yield = nan;
    struct Best {
      Hits shells, solids;
      const Hits& worst() const { return solids.ratio > shells.ratio ? solids : shells; }
      double first() const {
        return std::isnan(shells.first)   ? solids.first
               : std::isnan(solids.first) ? shells.first
                                          : std::min(shells.first, solids.first);
      }
    };
    std::map<std::string, Best> best;
    for (size_t i = 0; i < ncell; ++i) {
      if (static_cast<int>(rid->at(i)) != id) continue;
      ++count;
      const int64_t e = eid ? static_cast<int64_t>(eid->at(i)) : static_cast<int64_t>(i);
      if (const auto* a = s.cell("max_von_mises"))
        vm.offer(a->at(i), get(s.cell("t_max_von_mises"), i), e);
      if (const auto* a = s.cell("max_principal1"))
        p1.offer(a->at(i), get(s.cell("t_max_principal1"), i), e);
      if (const auto* a = s.cell("min_principal3"))
        p3.offer(-a->at(i), get(s.cell("t_min_principal3"), i), e);
      if (const auto* a = s.cell("max_pressure"))
        pr.offer(a->at(i), get(s.cell("t_max_pressure"), i), e);
      if (const auto* a = s.cell("max_plastic_strain")) eps.offer(a->at(i), 0.0, e);
      const bool solid = s.types[i] == vtk_hexahedron;
      (solid ? vol : area) += measure[i];
      if (!std::isnan(yield_time[i])) {
        ++yielded;
        (solid ? vol_y : area_y) += measure[i];
        if (std::isnan(first_yield) || yield_time[i] < first_yield) first_yield = yield_time[i];
      }
      const auto ch = checks(s, i, ctx, label, ra.mode);
      for (size_t q = 0; q < ch.size(); ++q) {
        // Criteria of one name compete by ratio; "third_principal_stress" and "first_..." share
        // one slot so that the region reports its worst principal stress.
        const std::string slot = ch[q].criterion == "pressure"    ? "pressure"
                                 : ch[q].criterion == "von_mises" ? "von_mises"
                                                                  : "principal";
        Best& bst = best[slot];
        const double ratio = ch[q].threshold > 0 ? ch[q].value / ch[q].threshold : 0.0;
        const double ft = q < check_time[i].size() ? check_time[i][q] : nan;
        (solid ? bst.solids : bst.shells).offer(ch[q], ratio, e, ft, measure[i]);
      }
    }
    const FractureExtent& fx = c.fracture_extent;
    const auto lim = c.bones.find(label.bone);
    const bool from_shells = lim != c.bones.end() && lim->second.fracture_from_shells,
               from_solids = lim != c.bones.end() && lim->second.fracture_from_solids;
    const auto opt = [](double v) -> json { return std::isnan(v) ? json(nullptr) : json(v); };
    json crit = json::array();
    std::optional<json> fracture;
    double fracture_time = std::numeric_limits<double>::infinity();
    for (auto& [slot, b] : best) {
      b.shells.total = area;
      b.solids.total = vol;
      const double t_shells = from_shells ? b.shells.extent_time(fx.shell_area_fraction) : nan,
                   t_solids = from_solids ? b.solids.extent_time(fx.solid_volume_fraction) : nan;
      // The population that reached the extent first makes the fracture and gives its figures.
      const bool by_solids = !std::isnan(t_solids) && !(t_shells < t_solids);
      const double t_extent = by_solids ? t_solids : t_shells;
      const Hits& w = b.worst();
      const json past = {{"area_fraction", b.shells.past_fraction()},
                         {"volume_fraction", b.solids.past_fraction()}};
      crit.push_back({{"criterion", w.check.criterion},
                      {"value", w.check.value},
                      {"threshold", w.check.threshold},
                      {"ratio", w.ratio},
                      {"element", w.element},
                      {"time", opt(b.first())},
                      {"exceeded", w.ratio >= 1.0},
                      {"past", past},
                      {"extent_time", opt(t_extent)}});
      if (!std::isnan(t_extent) && t_extent < fracture_time) {
        const Hits& f = by_solids ? b.solids : b.shells;
        fracture_time = t_extent;
        fracture = json{{"bone", label.bone},
                        {"region", label.name},
                        {"criterion", f.check.criterion},
                        {"time", t_extent},
                        {"value", f.check.value},
                        {"threshold", f.check.threshold},
                        {"element", f.element},
                        {"elements", by_solids ? "solids" : "shells"},
                        {"first_element_time", opt(f.first)},
                        {"past", past},
                        {"mode", ra.mode}};
      }
    }
    ra.summary = {
        {"id", id},
        {"bone", label.bone},
        {"name", label.name},
        {"mode", ra.mode},
        {"elements", count},
        {"peak_von_mises", vm.to_json()},
        {"peak_principal1", p1.to_json()},
        {"peak_compression_principal3", p3.to_json()},
        {"peak_pressure", pr.to_json()},
        {"peak_plastic_strain",
         eps.element >= 0 ? json{{"value", eps.value}, {"element", eps.element}} : json(nullptr)},
        {"past_yield",
         {{"count", yielded},
          {"volume_fraction", vol > 0 ? vol_y / vol : 0.0},
          {"area_fraction", area > 0 ? area_y / area : 0.0},
          {"first_time", opt(first_yield)}}},
        {"criteria", crit},
        {"fracture_from", fracture_from(from_shells, from_solids)}};
    ra.fracture = fracture ? *fracture : json(nullptr);
    if (count == 0) skipped.push_back("region " + label.name + ": no elements carry its region_id");
    out.push_back(std::move(ra));
  }
  return out;
}

}  // namespace legsim::injury
