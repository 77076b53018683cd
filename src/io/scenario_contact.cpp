// The scenario section `contacts:` (SI units), the YAML counterpart of the *CONTACT keywords,
// including the thesis cartilage law (law: gap_stress). Keys:
//   - id, title, type: surface_to_surface (two-way, default) | nodes_to_surface (one-way)
//     slave / master: {parts: [ids], segment_set: id, node_set: id, nodes: [ids],
//                      thickness: m (shell offset), scale: stiffness scale (SFS / SFM)}
//     law: penalty (default) | soft | force_curve | gap_stress
//     penalty_scale (zeta, SLSFAC), soft_scale (SOFSCL), cap_factor (Cmax of min(lambda, Cmax te)),
//     curve: id, curve_scale, gap: m, reference_thickness: m, rate_damping: Pa s,
//     viscous_damping: fraction of critical, friction: {static, dynamic, decay: s/m},
//     birth, death: s, initial_penetration: remove (default) | ignore, max_depth_fraction
#include <fmt/format.h>

#include "io/scenario.hpp"

namespace legsim {

namespace {

ContactSide read_side(const yaml::Map& m, const Model& model) {
  m.allow({"parts", "segment_set", "node_set", "nodes", "thickness", "scale", "one_sided"});
  ContactSide s;
  if (m.has("parts")) {
    s.parts = m.int_list("parts");
    for (int64_t p : s.parts)
      if (model.part_index(p) < 0) m.error("parts", fmt::format("part {} is not defined", p));
  }
  if (m.has("segment_set")) {
    const int64_t id = m.integer("segment_set");
    int found = -1;
    for (size_t i = 0; i < model.segment_sets.size(); ++i)
      if (model.segment_sets[i].id == id) found = static_cast<int>(i);
    if (found < 0)
      m.error("segment_set", fmt::format("segment set {} is not defined (segment sets come from "
                                         "keyword decks: *SET_SEGMENT)",
                                         id));
    s.segment_sets.push_back(found);
  }
  if (m.has("node_set") || m.has("nodes")) s.nodes = scenario_nodes(m, model, false);
  if (m.has("thickness")) s.thickness = m.positive("thickness");
  s.stiffness_scale = m.has("scale") ? m.positive("scale") : 1.0;
  s.one_sided_shells = m.boolean("one_sided", false);
  if (s.parts.empty() && s.segment_sets.empty() && s.nodes.empty())
    m.error("expected 'parts', 'segment_set', 'node_set' or 'nodes'");
  return s;
}

}  // namespace

void read_scenario_contacts(const yaml::Map& root, Model& model) {
  for (const yaml::Map& m : yaml::seq_of_maps(root, "contacts")) {
    m.allow({"id",
             "title",
             "type",
             "slave",
             "master",
             "law",
             "penalty_scale",
             "soft_scale",
             "cap_factor",
             "curve",
             "curve_scale",
             "gap",
             "reference_thickness",
             "rate_damping",
             "viscous_damping",
             "friction",
             "birth",
             "death",
             "initial_penetration",
             "max_depth_fraction"});
    ContactDef d;
    d.where = m.loc();
    d.id = m.integer("id");
    d.title = m.str("title", "");
    d.two_way = m.choice("type", {"surface_to_surface", "nodes_to_surface"},
                         "surface_to_surface") == "surface_to_surface";
    d.slave = read_side(m.map("slave"), model);
    d.master = read_side(m.map("master"), model);
    const std::string law =
        m.choice("law", {"penalty", "soft", "force_curve", "gap_stress"}, "penalty");
    d.law = law == "penalty"       ? ContactLaw::penalty
            : law == "soft"        ? ContactLaw::soft
            : law == "force_curve" ? ContactLaw::force_curve
                                   : ContactLaw::gap_stress;
    if (m.has("penalty_scale")) d.penalty_scale = m.positive("penalty_scale");
    if (m.has("soft_scale")) d.soft_scale = m.positive("soft_scale");
    d.cap_factor = m.non_negative("cap_factor", 0.0);
    if (m.has("curve")) d.curve = scenario_curve(m, "curve", model);
    if ((d.law == ContactLaw::force_curve || d.law == ContactLaw::gap_stress) && d.curve < 0)
      m.error(fmt::format("law {} needs 'curve'", law));
    d.curve_scale = m.num("curve_scale", 1.0);
    d.gap = m.non_negative("gap", 0.0);
    d.reference_thickness = m.non_negative("reference_thickness", 0.0);
    d.rate_damping = m.non_negative("rate_damping", 0.0);
    d.viscous_damping = m.non_negative("viscous_damping", 0.0);
    if (d.viscous_damping > 1)
      m.error("viscous_damping", "expected a fraction of critical damping in [0, 1]");
    if (m.has("friction")) {
      const yaml::Map f = m.map("friction");
      f.allow({"static", "dynamic", "decay"});
      d.static_friction = f.non_negative("static", 0.0);
      d.dynamic_friction = f.non_negative("dynamic", d.static_friction);
      d.friction_decay = f.non_negative("decay", 0.0);
    }
    d.birth = m.non_negative("birth", 0.0);
    d.death = m.num("death", 1e30);
    d.initial = m.choice("initial_penetration", {"remove", "ignore"}, "remove") == "remove"
                    ? InitialPenetration::remove
                    : InitialPenetration::ignore;
    if (m.has("max_depth_fraction")) d.max_depth_fraction = m.positive("max_depth_fraction");
    model.contacts.push_back(std::move(d));
  }
}

}  // namespace legsim
