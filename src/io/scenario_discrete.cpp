// Scenario sections `discrete:` (point masses and discrete elements) and `sensors:` (sensor
// channels, CFC filter requests, output rate), SI units; examples/ligament.yaml shows them.
//
// discrete:
//   masses:   - {nodes | node_set, mass}
//   elements: - {type: spring|ligament|muscle|external_force|bushing, id, name, cfc,
//                nodes: [a, b] (or body_a / body_b: rigid body ids, or patch_a / patch_b:
//                {nodes | node_set, weights}, an end at the weighted mean of the nodes, the
//                weights even if not given and scaled to sum to one), ...}
//     spring, ligament: stiffness | curve (force vs deflection), unloading_stiffness |
//       unloading_curve, hysteresis_slope (0: jump), damping | damping_curve, free_length;
//       ligament only: strain_curves, pretension_force | pretension_strain, failure_force,
//       failure_strain
//     muscle: max_force, optimal_length, max_velocity, activation_curve, tau_activation,
//       tau_deactivation, passive: none|curve|soleus|gastrocnemius, passive_curve, passive_scale,
//       rest_length, tendon_stiffness, tendon_slack, initial_ce_length, fl_width, fv_shape,
//       fv_lengthening, damping
//     external_force: curve (tension vs time), scale
//     bushing: x/y/z: {stiffness | curve, unloading_*, hysteresis_slope, damping}, axis_x, axis_y
// sensors:
//   output_rate: Hz of channels_filtered.csv (0: the history rate)
//   filters: - {prefix: channel-name prefix ("" = all), cfc: 60|180|600|1000}
//   items:
//     - {type: section, name, cfc, elements | element_set | parts, point, normal, x_axis,
//        frame_nodes | body (the plane moves with them)}
//     - {type: accelerometer, name, cfc, frame_nodes: [origin, +x, x-y plane] | body, offset}
//     - {type: orientation, name, cfc, proximal: {frame_nodes | body}, distal: {...},
//        sequence: ZXY, angles: [three names], zero_at_start}
//     - {type: kinematics, name, cfc, node | body, quantity: displacement|velocity|acceleration}
#include <fmt/format.h>

#include <algorithm>

#include "io/scenario.hpp"

namespace legsim {

using yaml::Map;

namespace {

int32_t node_of(const Map& m, const Model& model, const char* key, int64_t id) {
  const int i = model.node_index(id);
  if (i < 0) m.error(key, fmt::format("node {} is not defined", id));
  return i;
}

ForceLaw read_law(const Map& m, const Model& model) {
  ForceLaw l;
  if (m.has("curve"))
    l.curve = scenario_curve(m, "curve", model);
  else
    l.stiffness = m.non_negative("stiffness", 0.0);
  if (m.has("unloading_curve"))
    l.unload_curve = scenario_curve(m, "unloading_curve", model);
  else
    l.unload_stiffness = m.non_negative("unloading_stiffness", 0.0);
  l.hysteresis_slope = m.non_negative("hysteresis_slope", 0.0);
  return l;
}

// A patch end (discrete_defs.hpp): the weighted mean of some nodes.
DiscreteEnd read_patch(const Map& parent, const char* key, const Model& model) {
  const Map p = parent.map(key);
  p.allow({"nodes", "node_set", "weights"});
  DiscreteEnd e;
  e.patch = scenario_nodes(p, model, false);
  const size_t n = e.patch.size();
  if (n == 0) p.error("expected 'nodes' or 'node_set' with at least one node");
  if (p.has("weights")) {
    const YAML::Node w = p.node("weights");
    if (!w.IsSequence() || w.size() != n)
      p.error("weights", fmt::format("expected a list of {} weights, one per node", n));
    for (const auto& x : w) {
      const double v = yaml::as_number(p.file(), x, p.path() + ".weights");
      if (!(v > 0)) p.error("weights", fmt::format("each weight must be > 0 (got {})", v));
      e.weights.push_back(v);
    }
  } else {
    e.weights.assign(n, 1.0);
  }
  double sum = 0;
  for (double v : e.weights) sum += v;
  for (double& v : e.weights) v /= sum;
  return e;
}

void read_ends(const Map& m, const Model& model, DiscreteElementDef& e) {
  if (m.has("nodes")) {
    const auto ids = m.int_list("nodes");
    if (ids.size() != 2) m.error("nodes", "expected two node ids [end a, end b]");
    e.a.node = node_of(m, model, "nodes", ids[0]);
    e.b.node = node_of(m, model, "nodes", ids[1]);
  }
  // A rigid body instead of a node at either end (through the body's reference node).
  if (m.has("body_a")) {
    e.a.node = -1;
    e.a.body = m.integer("body_a");
  }
  if (m.has("body_b")) {
    e.b.node = -1;
    e.b.body = m.integer("body_b");
  }
  if (m.has("patch_a")) {
    e.a = read_patch(m, "patch_a", model);
    e.a.node = -1;
  }
  if (m.has("patch_b")) {
    e.b = read_patch(m, "patch_b", model);
    e.b.node = -1;
  }
  auto missing = [](const DiscreteEnd& x) { return x.node < 0 && x.body == 0 && !x.is_patch(); };
  if (missing(e.a) || missing(e.b))
    m.error(
        "expected 'nodes: [a, b]' (or 'body_a' / 'body_b' for an end on a rigid body, "
        "'patch_a' / 'patch_b' for an end on a patch of nodes)");
}

void read_discrete(const Map& root, Model& model) {
  const Map d = root.map("discrete");
  d.allow({"masses", "elements"});
  for (const Map& m : yaml::seq_of_maps(d, "masses")) {
    m.allow({"nodes", "node_set", "mass"});
    const double mass = m.positive("mass");
    for (int32_t n : scenario_nodes(m, model, false))
      model.discrete.masses.push_back({n, mass, m.loc()});
  }
  for (const Map& m : yaml::seq_of_maps(d, "elements")) {
    const std::string type =
        m.choice("type", {"spring", "ligament", "muscle", "external_force", "bushing"}, nullptr);
    DiscreteElementDef e;
    e.where = m.loc();
    e.id = m.integer("id", static_cast<int64_t>(model.discrete.elements.size()) + 1);
    e.name = m.str("name", "");
    const int cfc = static_cast<int>(m.integer("cfc", 0));
    static const std::initializer_list<const char*> common = {
        "type", "id", "name", "nodes", "body_a", "body_b", "patch_a", "patch_b", "cfc"};
    auto allow = [&](std::initializer_list<const char*> extra) {
      std::vector<const char*> keys(common);
      keys.insert(keys.end(), extra);
      for (auto it = m.self().begin(); it != m.self().end(); ++it) {
        const std::string k = it->first.Scalar();
        if (std::find_if(keys.begin(), keys.end(), [&](const char* a) { return k == a; }) ==
            keys.end()) {
          std::string list;
          for (const char* a : keys) list += std::string(list.empty() ? "" : ", ") + a;
          throw InputError(yaml::where(m.file(), it->first),
                           fmt::format("{}: unknown key '{}' for a {} element; expected one of: {}",
                                       m.path(), k, type, list));
        }
      }
    };
    read_ends(m, model, e);
    if (type == "spring" || type == "ligament") {
      e.kind = type == "spring" ? DiscreteKind::spring : DiscreteKind::ligament;
      allow({"stiffness", "curve", "unloading_stiffness", "unloading_curve", "hysteresis_slope",
             "damping", "damping_curve", "free_length", "strain_curves", "pretension_force",
             "pretension_strain", "failure_force", "failure_strain"});
      e.law = read_law(m, model);
      e.damping = m.non_negative("damping", 0.0);
      if (m.has("damping_curve")) e.damping_curve = scenario_curve(m, "damping_curve", model);
      if (m.has("free_length")) e.free_length = m.positive("free_length");
      if (e.kind == DiscreteKind::ligament) {
        e.strain_abscissa = m.boolean("strain_curves", false);
        if (m.has("pretension_force") && m.has("pretension_strain"))
          m.error("pretension_force",
                  "give either pretension_force or pretension_strain, not both");
        if (m.has("pretension_force")) {
          e.pretension = Pretension::force;
          e.pretension_value = m.non_negative("pretension_force", 0.0);
        } else if (m.has("pretension_strain")) {
          e.pretension = Pretension::strain;
          e.pretension_value = m.num("pretension_strain");
        }
        e.failure_force = m.non_negative("failure_force", 0.0);
        e.failure_strain = m.non_negative("failure_strain", 0.0);
      } else if (m.has("pretension_force") || m.has("pretension_strain") ||
                 m.has("failure_force") || m.has("failure_strain") || m.has("strain_curves")) {
        m.error("pretension, failure and strain curves are for ligaments (type: ligament)");
      }
    } else if (type == "muscle") {
      e.kind = DiscreteKind::muscle;
      allow({"max_force", "optimal_length", "max_velocity", "activation_curve", "tau_activation",
             "tau_deactivation", "passive", "passive_curve", "passive_scale", "rest_length",
             "tendon_stiffness", "tendon_slack", "initial_ce_length", "fl_width", "fv_shape",
             "fv_lengthening", "damping"});
      MuscleDef& u = e.muscle;
      u.max_force = m.non_negative("max_force", 0.0);
      u.optimal_length = m.non_negative("optimal_length", 0.0);
      u.max_velocity = m.non_negative("max_velocity", 0.0);
      if (m.has("activation_curve"))
        u.activation_curve = scenario_curve(m, "activation_curve", model);
      u.tau_activation = m.non_negative("tau_activation", 0.0);
      u.tau_deactivation = m.non_negative("tau_deactivation", 0.0);
      const std::string p =
          m.choice("passive", {"none", "curve", "soleus", "gastrocnemius"}, "none");
      u.passive = p == "none"     ? PassiveMuscle::none
                  : p == "curve"  ? PassiveMuscle::curve
                  : p == "soleus" ? PassiveMuscle::soleus
                                  : PassiveMuscle::gastrocnemius;
      if (m.has("passive_curve")) u.passive_curve = scenario_curve(m, "passive_curve", model);
      u.passive_scale = m.non_negative("passive_scale", 1.0);
      u.rest_length = m.non_negative("rest_length", 0.0);
      u.tendon_stiffness = m.non_negative("tendon_stiffness", 0.0);
      u.tendon_slack = m.non_negative("tendon_slack", 0.0);
      u.initial_ce_length = m.non_negative("initial_ce_length", 0.0);
      u.fl_width = m.non_negative("fl_width", 0.0);
      u.fv_shape = m.non_negative("fv_shape", 0.0);
      u.fv_lengthening = m.non_negative("fv_lengthening", 0.0);
      u.damping = m.non_negative("damping", 0.0);
    } else if (type == "external_force") {
      e.kind = DiscreteKind::external_force;
      allow({"curve", "scale"});
      e.force_curve = scenario_curve(m, "curve", model);
      e.scale = m.num("scale", 1.0);
    } else {
      e.kind = DiscreteKind::bushing;
      allow({"x", "y", "z", "axis_x", "axis_y"});
      const char* axes[3] = {"x", "y", "z"};
      for (int k = 0; k < 3; ++k) {
        if (!m.has(axes[k])) continue;
        const Map a = m.map(axes[k]);
        a.allow({"stiffness", "curve", "unloading_stiffness", "unloading_curve", "hysteresis_slope",
                 "damping"});
        e.axes[k] = read_law(a, model);
        e.axis_damping[k] = a.non_negative("damping", 0.0);
      }
      // The bushing frame from two directions (x, and y made normal to it); global by default.
      const Vec3 ax = normalized(m.vec3("axis_x", {1, 0, 0}));
      Vec3 ay = m.vec3("axis_y", {0, 1, 0});
      ay = normalized(ay - dot(ay, ax) * ax);
      if (norm(ax) == 0 || norm(ay) == 0)
        m.error("axis_y", "axis_x and axis_y must be non-zero and not parallel");
      const Vec3 az = cross(ax, ay);
      for (int c = 0; c < 3; ++c) {
        e.frame(0, c) = ax[c];
        e.frame(1, c) = ay[c];
        e.frame(2, c) = az[c];
      }
    }
    if (cfc != 0) model.sensors.filters.push_back({e.channel_name() + "_", cfc, m.loc("cfc")});
    model.discrete.elements.push_back(std::move(e));
  }
}

FrameRef read_frame(const Map& m, const Model& model, const char* what) {
  FrameRef f;
  if (m.has("frame_nodes")) {
    const char* key = "frame_nodes";
    const auto ids = m.int_list(key);
    if (ids.size() != 3)
      m.error(key, fmt::format(
                       "the {} needs three node ids: origin, a node on +x, a node in the x-y plane",
                       what));
    for (int k = 0; k < 3; ++k) f.nodes[k] = node_of(m, model, key, ids[k]);
  } else if (m.has("body")) {
    f.body = m.integer("body");
  } else {
    m.error(fmt::format("the {} needs 'frame_nodes: [origin, +x, x-y plane]' or 'body: id'", what));
  }
  return f;
}

std::vector<int64_t> section_elements(const Map& m, const Model& model) {
  std::vector<int64_t> out;
  if (m.has("elements")) return m.int_list("elements");
  if (m.has("element_set")) {
    const int64_t id = m.integer("element_set");
    for (const auto& s : model.element_sets)
      if (s.id == id) return s.elements;
    m.error("element_set", fmt::format("element set {} is not defined", id));
  }
  if (m.has("parts")) {
    const auto parts = m.int_list("parts");
    for (size_t e = 0; e < model.hexes.size(); ++e)
      if (std::find(parts.begin(), parts.end(), model.hexes.part_id[e]) != parts.end())
        out.push_back(model.hexes.id[e]);
    if (out.empty()) m.error("parts", "these parts have no solid elements");
    return out;
  }
  m.error("expected 'elements', 'element_set' or 'parts' (the solids the plane cuts)");
}

void read_sensors(const Map& root, Model& model) {
  const Map sm = root.map("sensors");
  sm.allow({"output_rate", "filters", "items"});
  model.sensors.output_rate = sm.non_negative("output_rate", 0.0);
  for (const Map& f : yaml::seq_of_maps(sm, "filters")) {
    f.allow({"prefix", "cfc"});
    model.sensors.filters.push_back(
        {f.str("prefix", ""), static_cast<int>(f.integer("cfc")), f.loc("cfc")});
  }
  for (const Map& m : yaml::seq_of_maps(sm, "items")) {
    SensorDef s;
    s.where = m.loc();
    const std::string type =
        m.choice("type", {"section", "accelerometer", "orientation", "kinematics"}, nullptr);
    s.name = m.str("name");
    s.cfc = static_cast<int>(m.integer("cfc", 0));
    if (type == "section") {
      m.allow({"type", "name", "cfc", "elements", "element_set", "parts", "point", "normal",
               "x_axis", "frame_nodes", "body"});
      s.kind = SensorKind::section;
      s.elements = section_elements(m, model);
      s.point = m.vec3("point");
      s.normal = m.vec3("normal");
      s.x_axis = m.vec3("x_axis", {1, 0, 0});
      if (m.has("frame_nodes") || m.has("body")) s.moving = read_frame(m, model, "moving frame");
    } else if (type == "accelerometer") {
      m.allow({"type", "name", "cfc", "frame_nodes", "body", "offset"});
      s.kind = SensorKind::accelerometer;
      s.a = read_frame(m, model, "accelerometer frame");
      s.offset = m.vec3("offset", {});
    } else if (type == "orientation") {
      m.allow({"type", "name", "cfc", "proximal", "distal", "sequence", "angles", "zero_at_start"});
      s.kind = SensorKind::orientation;
      for (const char* side : {"proximal", "distal"}) m.map(side).allow({"frame_nodes", "body"});
      s.a = read_frame(m.map("proximal"), model, "proximal frame");
      s.b = read_frame(m.map("distal"), model, "distal frame");
      s.sequence = m.str("sequence", s.sequence);
      if (m.has("angles")) {
        const YAML::Node a = m.node("angles");
        if (!a.IsSequence() || a.size() != 3) m.error("angles", "expected three angle names");
        for (int k = 0; k < 3; ++k) s.angle_names[k] = a[k].as<std::string>();
      }
      s.zero_at_start = m.boolean("zero_at_start", false);
    } else {
      m.allow({"type", "name", "cfc", "node", "body", "quantity"});
      s.kind = SensorKind::kinematics;
      if (m.has("node"))
        s.node = node_of(m, model, "node", m.integer("node"));
      else
        s.a.body = m.integer("body");
      const std::string q =
          m.choice("quantity", {"displacement", "velocity", "acceleration"}, "displacement");
      s.quantity = q == "displacement" ? Quantity::displacement
                   : q == "velocity"   ? Quantity::velocity
                                       : Quantity::acceleration;
    }
    model.sensors.sensors.push_back(std::move(s));
  }
}

}  // namespace

void read_scenario_discrete(const Map& root, Model& model) {
  read_discrete(root, model);
}
void read_scenario_sensors(const Map& root, Model& model) {
  read_sensors(root, model);
}

}  // namespace legsim
