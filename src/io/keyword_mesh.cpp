// Geometry and topology keywords: *NODE, *ELEMENT_SOLID, *ELEMENT_SHELL(_THICKNESS), *PART,
// *SECTION_SOLID, *SECTION_SHELL and the *SET_* lists. Card layouts follow the LS-DYNA Keyword
// User's Manual, Vol. I (R13, 2021).
#include <fmt/format.h>

#include <unordered_map>

#include "core/constants.hpp"
#include "io/keyword_common.hpp"

namespace legsim {

namespace {

// Node ids are resolved after the whole deck is read (elements may come before their nodes).
struct PendingElement {
  size_t index;                  // into HexElements or ShellElements
  std::array<int64_t, 8> ids{};  // 0: not given
  std::array<int16_t, 8> column{};
  SourceLocation where;
};

struct PendingIds {
  size_t set;  // index into Model::node_sets or ::segment_sets
  std::vector<int64_t> ids;
  std::vector<SourceLocation> where;
};

struct MeshState {
  bool registered = false;
  size_t first_new_node = 0;
  std::vector<SourceLocation> node_where;  // of the nodes this read added
  std::vector<PendingElement> hexes, shells;
  std::vector<PendingIds> node_sets, segment_sets;
};

int32_t resolve(KeywordContext& c, int64_t id, const SourceLocation& card, int column,
                const char* what) {
  SourceLocation at = card;
  at.column = column;
  const int i = c.model.node_index(id);
  if (i < 0) throw InputError(at, fmt::format("{}: node {} is not defined", what, id));
  return i;
}

void resolve_mesh(KeywordContext& c) {
  auto& st = c.state<MeshState>("mesh");
  for (const auto& p : st.hexes) {
    auto& n = c.model.hexes.nodes[p.index];
    for (int k = 0; k < 8; ++k) n[k] = resolve(c, p.ids[k], p.where, p.column[k], "*ELEMENT_SOLID");
  }
  for (const auto& p : st.shells) {
    auto& n = c.model.shells.nodes[p.index];
    for (int k = 0; k < 4; ++k) n[k] = resolve(c, p.ids[k], p.where, p.column[k], "*ELEMENT_SHELL");
  }
  for (const auto& p : st.node_sets) {
    auto& s = c.model.node_sets[p.set];
    for (size_t k = 0; k < p.ids.size(); ++k) s.nodes.push_back(c.node(p.ids[k], p.where[k]));
  }
  for (const auto& p : st.segment_sets) {
    auto& s = c.model.segment_sets[p.set];
    for (size_t k = 0; k + 4 <= p.ids.size(); k += 4) {
      std::array<int32_t, 4> seg{};
      for (size_t j = 0; j < 4; ++j) seg[j] = c.node(p.ids[k + j], p.where[k + j]);
      s.segments.push_back(seg);
    }
  }
  st = MeshState{};
}

// Registers the once-per-read passes: duplicate node ids, then node ids -> indices.
MeshState& mesh_state(KeywordContext& ctx) {
  auto& st = ctx.state<MeshState>("mesh");
  if (!st.registered) {
    st.registered = true;
    st.first_new_node = ctx.model.nodes.size();
    ctx.defer(KeywordContext::Phase::nodes, [](KeywordContext& c) {
      auto& s = c.state<MeshState>("mesh");
      std::unordered_map<int64_t, size_t> seen;
      seen.reserve(c.model.nodes.size());
      for (size_t i = 0; i < c.model.nodes.size(); ++i) {
        auto [it, fresh] = seen.emplace(c.model.nodes.id[i], i);
        if (fresh) continue;
        const size_t k = i - s.first_new_node;
        throw InputError(
            i >= s.first_new_node && k < s.node_where.size() ? s.node_where[k] : SourceLocation{},
            fmt::format("*NODE: node id {} is defined twice", c.model.nodes.id[i]));
      }
    });
    ctx.defer(KeywordContext::Phase::elements, resolve_mesh);
  }
  return st;
}

void read_node(const KeywordBlock& b, KeywordContext& ctx) {
  auto& st = mesh_state(ctx);
  CardCursor cur(b);
  const double L = ctx.units.length;
  while (cur.more()) {
    const KeywordCard& card = cur.next_data("a node card (NID X Y Z TC RC)");
    const auto f = card.fields({8, 16, 16, 16, 8, 8});
    const int64_t id = f.integer(0);
    if (id <= 0)
      throw InputError(f.where(0), fmt::format("*NODE: expected a node id > 0, got {}", id));
    ctx.model.nodes.add(id, f.real(1) * L, f.real(2) * L, f.real(3) * L);
    st.node_where.push_back(card.where());
    if (f.integer(4) != 0 || f.integer(5) != 0)
      ctx.unsupported(f.where(4), fmt::format("*NODE {}: TC/RC nodal constraints", id));
  }
}

// Missing trailing nodes repeat the last one given: LS-DYNA writes tetrahedra and wedges as
// degenerate hexahedra (N4 = N5 = ... = N8), and a 3-node shell as N3 = N4.
void fill_degenerate(std::array<int64_t, 8>& ids, std::array<int16_t, 8>& col, int n, int min_given,
                     const KeywordFields& f, int first_field, const char* kw) {
  for (int k = 0; k < min_given; ++k)
    if (ids[k] == 0)
      throw InputError(f.where(first_field + k),
                       fmt::format("{}: node N{} is missing: expected a node id", kw, k + 1));
  for (int k = min_given; k < n; ++k)
    if (ids[k] == 0) {
      ids[k] = ids[k - 1];
      col[k] = col[k - 1];
    }
}

void add_solid(KeywordContext& ctx, MeshState& st, int64_t eid, int64_t pid,
               const KeywordFields& nodes, int first, const SourceLocation& where) {
  PendingElement p;
  for (int k = 0; k < 8; ++k) {
    p.ids[k] = nodes.integer(first + k);
    p.column[k] = static_cast<int16_t>(nodes.where(first + k).column);
  }
  fill_degenerate(p.ids, p.column, 8, 4, nodes, first, "*ELEMENT_SOLID");
  auto& h = ctx.model.hexes;
  p.index = h.size();
  p.where = nodes.where(first);
  p.where.column = 1;
  h.id.push_back(eid);
  h.part_id.push_back(pid);
  h.nodes.push_back({});
  h.where.push_back(where);
  st.hexes.push_back(std::move(p));
}

// Two layouts exist: one card (EID PID N1..N8, 10 fields of 8) and, since R7, two cards (EID PID;
// N1..N10). The first card of the block tells which: the two-card layout leaves fields 3-10 blank.
void read_element_solid(const KeywordBlock& b, KeywordContext& ctx) {
  auto& st = mesh_state(ctx);
  CardCursor cur(b);
  bool two_card = false, decided = false;
  while (cur.more()) {
    const KeywordCard& c1 = cur.next_data("an element card (EID PID N1 ... N8)");
    const auto f = c1.fields(8, 10);
    if (!decided) {
      decided = true;
      two_card = true;
      for (int k = 2; k < 10; ++k) two_card = two_card && f.blank(k);
    }
    const int64_t eid = f.integer(0), pid = f.integer(1);
    if (eid <= 0)
      throw InputError(f.where(0),
                       fmt::format("*ELEMENT_SOLID: expected an element id > 0, got {}", eid));
    if (pid <= 0)
      throw InputError(f.where(1), fmt::format("*ELEMENT_SOLID {}: expected a part id > 0", eid));
    if (!two_card) {
      add_solid(ctx, st, eid, pid, f, 2, c1.where());
      continue;
    }
    const KeywordCard& c2 =
        cur.next(fmt::format("the node card (N1 ... N10) of solid element {}", eid));
    const auto n = c2.fields(8, 10);
    if (n.integer(8) != 0 || n.integer(9) != 0)
      throw InputError(n.where(8), fmt::format("*ELEMENT_SOLID {}: 10-node tetrahedra (N9, N10) "
                                               "are not supported; expected at most 8 nodes",
                                               eid));
    add_solid(ctx, st, eid, pid, n, 0, c1.where());
  }
}

void read_element_shell(const KeywordBlock& b, KeywordContext& ctx, bool thickness) {
  auto& st = mesh_state(ctx);
  CardCursor cur(b);
  const double L = ctx.units.length;
  while (cur.more()) {
    const KeywordCard& c1 = cur.next_data("an element card (EID PID N1 N2 N3 N4)");
    const auto f = c1.fields(8, 10);
    const int64_t eid = f.integer(0), pid = f.integer(1);
    if (eid <= 0)
      throw InputError(f.where(0),
                       fmt::format("*ELEMENT_SHELL: expected an element id > 0, got {}", eid));
    if (pid <= 0)
      throw InputError(f.where(1), fmt::format("*ELEMENT_SHELL {}: expected a part id > 0", eid));
    for (int k = 6; k < 10; ++k)
      if (f.integer(k) != 0)
        throw InputError(f.where(k), fmt::format("*ELEMENT_SHELL {}: 8-node shells are not "
                                                 "supported; expected 3 or 4 nodes",
                                                 eid));
    PendingElement p;
    for (int k = 0; k < 4; ++k) {
      p.ids[k] = f.integer(2 + k);
      p.column[k] = static_cast<int16_t>(f.where(2 + k).column);
    }
    fill_degenerate(p.ids, p.column, 4, 3, f, 2, "*ELEMENT_SHELL");
    std::array<double, 4> t{0, 0, 0, 0};
    if (thickness) {
      const auto tf =
          cur.next(fmt::format("the thickness card (THIC1 ... THIC4 BETA) of shell {}", eid))
              .fields(16, 5);
      for (int k = 0; k < 4; ++k) t[k] = tf.real(k) * L;
    }
    auto& s = ctx.model.shells;
    p.index = s.size();
    p.where = c1.where();
    s.id.push_back(eid);
    s.part_id.push_back(pid);
    s.nodes.push_back({});
    s.thickness.push_back(t);
    s.where.push_back(c1.where());
    st.shells.push_back(std::move(p));
  }
}

struct HourglassDefs {
  std::unordered_map<int64_t, HourglassControl> by_id;
};

void read_part(const KeywordBlock& b, KeywordContext& ctx) {
  CardCursor cur(b);
  while (cur.more()) {
    const std::string heading = cur.next("the heading card").title(70);
    const auto f = cur.next("card 2 (PID SECID MID EOSID HGID GRAV ADPOPT TMID)").fields(10, 8);
    Part p;
    p.id = f.integer(0);
    p.name = heading;
    p.section_id = f.integer(1);
    p.material_id = f.integer(2);
    p.where = f.where(0);
    if (p.id <= 0)
      throw InputError(f.where(0), fmt::format("*PART: expected a part id > 0, got {}", p.id));
    if (ctx.model.part_index(p.id) >= 0)
      throw InputError(f.where(0), fmt::format("*PART: part {} is defined twice", p.id));
    if (f.integer(3) != 0) ctx.unsupported(f.where(3), fmt::format("*PART {}: EOSID", p.id));
    if (f.integer(7) != 0) ctx.unsupported(f.where(7), fmt::format("*PART {}: TMID", p.id));
    const int64_t hgid = f.integer(4);
    const size_t index = ctx.model.parts.size();
    ctx.model.parts.push_back(std::move(p));
    if (hgid != 0) {
      const SourceLocation at = f.where(4);
      ctx.defer(KeywordContext::Phase::references, [=](KeywordContext& c) {
        const auto& defs = c.state<HourglassDefs>("hourglass").by_id;
        auto it = defs.find(hgid);
        if (it == defs.end())
          throw InputError(at, fmt::format("*PART: hourglass definition HGID {} is not defined "
                                           "(expected a *HOURGLASS with that HGID)",
                                           hgid));
        c.model.parts[index].hourglass = it->second;
      });
    }
  }
}

void check_new_section(KeywordContext& ctx, int64_t id, const SourceLocation& at, const char* kw) {
  if (id <= 0) throw InputError(at, fmt::format("{}: expected a section id > 0, got {}", kw, id));
  if (ctx.model.section_index(id) >= 0)
    throw InputError(at, fmt::format("{}: section {} is defined twice", kw, id));
}

void read_section_solid(const KeywordBlock& b, KeywordContext& ctx) {
  CardCursor cur(b);
  while (cur.more()) {
    if (b.title) cur.next("the title card");
    const auto f = cur.next("card 1 (SECID ELFORM AET)").fields(10, 8);
    Section s;
    s.id = f.integer(0);
    check_new_section(ctx, s.id, f.where(0), "*SECTION_SOLID");
    s.kind = SectionKind::solid;
    // ELFORM 1 (one-point) or 2 (fully integrated, foams); Model::finalize rejects the others at
    // this card.
    s.element_formulation = static_cast<int>(f.integer(1, 1));
    if (s.element_formulation == 0) s.element_formulation = 1;  // LS-DYNA: 0 means the default 1
    s.where = f.where(0);
    ctx.model.sections.push_back(s);
  }
}

void read_section_shell(const KeywordBlock& b, KeywordContext& ctx) {
  CardCursor cur(b);
  const double L = ctx.units.length;
  while (cur.more()) {
    if (b.title) cur.next("the title card");
    const auto f = cur.next("card 1 (SECID ELFORM SHRF NIP PROPT QR ICOMP SETYP)").fields(10, 8);
    Section s;
    s.id = f.integer(0);
    check_new_section(ctx, s.id, f.where(0), "*SECTION_SHELL");
    s.kind = SectionKind::shell;
    s.where = f.where(0);
    // Blank or 0 take the defaults: ELFORM 2 (Belytschko-Tsay), NIP 2.
    s.element_formulation = static_cast<int>(f.integer(1, 2));
    if (s.element_formulation == 0) s.element_formulation = 2;
    s.through_thickness_points = static_cast<int>(f.integer(3, 2));
    if (s.through_thickness_points == 0) s.through_thickness_points = 2;
    const int64_t icomp = f.integer(6);
    const auto t = cur.next("card 2 (T1 T2 T3 T4 NLOC MAREA IDOF EDGSET)").fields(10, 8);
    s.thickness = t.real(0) * L;
    for (int k = 0; k < 4; ++k) s.node_thickness[k] = t.real(k, t.real(0)) * L;
    for (int k = 1; k < 4; ++k)
      if (s.node_thickness[k] == 0) s.node_thickness[k] = s.thickness;  // 0 means T1
    if (!(s.thickness > 0))
      throw InputError(t.where(0),
                       fmt::format("*SECTION_SHELL {}: expected a thickness T1 > 0", s.id));
    if (icomp == 1) {
      ctx.unsupported(f.where(6), fmt::format("*SECTION_SHELL {}: ICOMP=1 layer angles", s.id));
      for (int k = 0; k < (s.through_thickness_points + 7) / 8; ++k) cur.next("a card of angles");
    }
    ctx.model.sections.push_back(s);
  }
}

// One set per keyword: card 1 (SID ...), then ids 8 to a card.
struct SetHeader {
  int64_t id = 0;
  std::string name;
  SourceLocation where;
};

SetHeader read_set_header(const KeywordBlock& b, CardCursor& cur) {
  SetHeader h;
  if (b.title) h.name = cur.next("the title card").title();
  const auto f = cur.next("card 1 (SID ...)").fields(10, 8);
  h.id = f.integer(0);
  h.where = f.where(0);
  if (h.id <= 0)
    throw InputError(f.where(0), fmt::format("{}: expected a set id > 0, got {}", b.keyword, h.id));
  return h;
}

void read_id_list(CardCursor& cur, std::vector<int64_t>& ids, std::vector<SourceLocation>* where) {
  while (cur.more()) {
    const auto f = cur.next_data("a card of ids").fields(10, 8);
    for (int k = 0; k < 8; ++k) {
      const int64_t id = f.integer(k);
      if (id == 0) continue;
      ids.push_back(id);
      if (where) where->push_back(f.where(k));
    }
  }
}

void read_set_node(const KeywordBlock& b, KeywordContext& ctx) {
  auto& st = mesh_state(ctx);
  CardCursor cur(b);
  const SetHeader h = read_set_header(b, cur);
  if (ctx.model.node_set_index(h.id) >= 0)
    throw InputError(h.where, fmt::format("{}: node set {} is defined twice", b.keyword, h.id));
  PendingIds p;
  p.set = ctx.model.node_sets.size();
  read_id_list(cur, p.ids, &p.where);
  ctx.model.node_sets.push_back(NodeSet{h.id, h.name, {}});
  st.node_sets.push_back(std::move(p));
}

void read_set_part(const KeywordBlock& b, KeywordContext& ctx) {
  CardCursor cur(b);
  const SetHeader h = read_set_header(b, cur);
  if (ctx.model.part_set_index(h.id) >= 0)
    throw InputError(h.where, fmt::format("{}: part set {} is defined twice", b.keyword, h.id));
  PartSet s{h.id, h.name, {}};
  std::vector<SourceLocation> where;
  read_id_list(cur, s.parts, &where);
  ctx.model.part_sets.push_back(s);
  ctx.defer(KeywordContext::Phase::references, [s, where](KeywordContext& c) {
    for (size_t k = 0; k < s.parts.size(); ++k) c.part(s.parts[k], where[k]);
  });
}

void read_set_elements(const KeywordBlock& b, KeywordContext& ctx, bool shells) {
  CardCursor cur(b);
  const SetHeader h = read_set_header(b, cur);
  for (const auto& s : ctx.model.element_sets)
    if (s.id == h.id && s.shells == shells)
      throw InputError(h.where,
                       fmt::format("{}: element set {} is defined twice", b.keyword, h.id));
  ElementSet s{h.id, h.name, shells, {}};
  std::vector<SourceLocation> where;
  read_id_list(cur, s.elements, &where);
  ctx.model.element_sets.push_back(s);
  ctx.defer(KeywordContext::Phase::references, [s, where, kw = b.keyword](KeywordContext& c) {
    for (size_t k = 0; k < s.elements.size(); ++k)
      if (!(s.shells ? c.shell_exists(s.elements[k]) : c.solid_exists(s.elements[k])))
        throw InputError(where[k], fmt::format("{} {}: {} element {} is not defined", kw, s.id,
                                               s.shells ? "shell" : "solid", s.elements[k]));
  });
}

void read_set_segment(const KeywordBlock& b, KeywordContext& ctx) {
  auto& st = mesh_state(ctx);
  CardCursor cur(b);
  const SetHeader h = read_set_header(b, cur);
  for (const auto& s : ctx.model.segment_sets)
    if (s.id == h.id)
      throw InputError(h.where,
                       fmt::format("{}: segment set {} is defined twice", b.keyword, h.id));
  PendingIds p;
  p.set = ctx.model.segment_sets.size();
  while (cur.more()) {
    const auto f = cur.next_data("a segment card (N1 N2 N3 N4)").fields(10, 8);
    std::array<int64_t, 8> ids{};
    std::array<int16_t, 8> col{};
    for (int k = 0; k < 4; ++k) {
      ids[k] = f.integer(k);
      col[k] = static_cast<int16_t>(f.where(k).column);
    }
    fill_degenerate(ids, col, 4, 3, f, 0, "*SET_SEGMENT");
    for (int k = 0; k < 4; ++k) {
      p.ids.push_back(ids[k]);
      p.where.push_back(f.where(k));
    }
  }
  ctx.model.segment_sets.push_back(SegmentSet{h.id, h.name, {}});
  st.segment_sets.push_back(std::move(p));
}

}  // namespace

HourglassControl keyword_hourglass(const KeywordFields& f, int ihq_field, int q_field,
                                   KeywordContext& ctx) {
  HourglassControl hg;
  const int64_t ihq = f.integer(ihq_field, 1);
  // LS-DYNA IHQ: 0/1 standard viscous, 2 and 3 Flanagan-Belytschko viscous (3 with exact volume
  // integration), 4 and 5 the corresponding stiffness forms.
  if (ihq >= 0 && ihq <= 3) {
    hg.form = HourglassForm::viscous;
  } else if (ihq == 4 || ihq == 5) {
    hg.form = HourglassForm::stiffness;
  } else if (ihq == 6) {
    ctx.unsupported(f.where(ihq_field),
                    "IHQ=6 (Belytschko-Bindeman assumed strain) is treated as IHQ=5 stiffness");
    hg.form = HourglassForm::stiffness;
  } else {
    throw InputError(f.where(ihq_field),
                     fmt::format("{}: expected IHQ 1-6, got {}", f.card_keyword(), ihq));
  }
  hg.coefficient = f.real(q_field, constants::default_hourglass_coefficient);
  if (hg.coefficient == 0) hg.coefficient = constants::default_hourglass_coefficient;
  if (hg.coefficient < 0)
    throw InputError(f.where(q_field),
                     fmt::format("{}: expected a hourglass coefficient >= 0", f.card_keyword()));
  return hg;
}

namespace {

// *HOURGLASS lives with *PART, which refers to it by HGID.
void read_hourglass(const KeywordBlock& b, KeywordContext& ctx) {
  CardCursor cur(b);
  auto& defs = ctx.state<HourglassDefs>("hourglass").by_id;
  while (cur.more()) {
    if (b.title) cur.next("the title card");
    const auto f = cur.next("card 1 (HGID IHQ QM IBQ Q1 Q2 QB QW)").fields(10, 8);
    const int64_t hgid = f.integer(0);
    if (!defs.emplace(hgid, keyword_hourglass(f, 1, 2, ctx)).second)
      throw InputError(f.where(0), fmt::format("{}: HGID {} is defined twice", b.keyword, hgid));
  }
}

}  // namespace

void register_mesh_keywords() {
  register_keyword_handler("*NODE", read_node);
  register_keyword_handler("*ELEMENT_SOLID", read_element_solid);
  register_keyword_handler("*ELEMENT_SHELL", [](const KeywordBlock& b, KeywordContext& c) {
    read_element_shell(b, c, false);
  });
  register_keyword_handler(
      "*ELEMENT_SHELL_THICKNESS",
      [](const KeywordBlock& b, KeywordContext& c) { read_element_shell(b, c, true); });
  register_keyword_handler("*PART", read_part);
  register_keyword_handler("*HOURGLASS", read_hourglass);
  register_keyword_handler("*SECTION_SOLID", read_section_solid);
  register_keyword_handler("*SECTION_SHELL", read_section_shell);
  for (const char* k : {"*SET_NODE", "*SET_NODE_LIST"}) register_keyword_handler(k, read_set_node);
  for (const char* k : {"*SET_PART", "*SET_PART_LIST"}) register_keyword_handler(k, read_set_part);
  for (const char* k : {"*SET_SOLID", "*SET_SOLID_LIST"})
    register_keyword_handler(
        k, [](const KeywordBlock& b, KeywordContext& c) { read_set_elements(b, c, false); });
  for (const char* k : {"*SET_SHELL", "*SET_SHELL_LIST"})
    register_keyword_handler(
        k, [](const KeywordBlock& b, KeywordContext& c) { read_set_elements(b, c, true); });
  register_keyword_handler("*SET_SEGMENT", read_set_segment);
}

}  // namespace legsim
