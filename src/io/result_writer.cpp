#include "io/result_writer.hpp"

#include <fmt/format.h>
#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>

#include "fe/j2.hpp"
#include "io/filtered_channels.hpp"
#include "io/result_shell.hpp"
#include "io/vtu_writer.hpp"

namespace legsim {

namespace fs = std::filesystem;

void principal_stresses(const double s[6], double out[3]) {
  // Closed form for the eigenvalues of a symmetric 3x3 matrix (trigonometric solution of the
  // characteristic cubic; Smith, Comm. ACM 4(4), 1961).
  const double p1 = s[3] * s[3] + s[4] * s[4] + s[5] * s[5];
  const double q = (s[0] + s[1] + s[2]) / 3.0;
  if (p1 <= 1e-30 * (s[0] * s[0] + s[1] * s[1] + s[2] * s[2] + 1e-300)) {
    out[0] = s[0];
    out[1] = s[1];
    out[2] = s[2];
  } else {
    const double a = s[0] - q, b = s[1] - q, c = s[2] - q;
    const double p2 = a * a + b * b + c * c + 2.0 * p1;
    const double p = std::sqrt(p2 / 6.0);
    // det((S - qI) / p) / 2
    const double detb = (a * (b * c - s[4] * s[4]) - s[3] * (s[3] * c - s[4] * s[5]) +
                         s[5] * (s[3] * s[4] - b * s[5])) /
                        (p * p * p);
    const double r = std::clamp(detb / 2.0, -1.0, 1.0);
    const double phi = std::acos(r) / 3.0;
    out[0] = q + 2.0 * p * std::cos(phi);
    out[2] = q + 2.0 * p * std::cos(phi + 2.0 * M_PI / 3.0);
    out[1] = 3.0 * q - out[0] - out[2];
  }
  std::sort(out, out + 3, [](double x, double y) { return x > y; });
}

ResultWriter::ResultWriter(WriterOptions opt) : opt_(std::move(opt)) {
  tty_ = isatty(fileno(stderr));
}

void ResultWriter::on_start(const Model& m, const State& s, const std::vector<Channel>& ch) {
  fs::create_directories(fs::path(opt_.out_dir) / "fields");
  // A previous run's states (and its index, which a run without fields would leave pointing at
  // removed files) would confuse a reader and the post-processing.
  for (const auto& e : fs::directory_iterator(fs::path(opt_.out_dir) / "fields"))
    if (e.path().extension() == ".vtu" || e.path().extension() == ".pvd") fs::remove(e.path());
  channel_defs_ = ch;
  ch_min_.assign(ch.size(), 1e300);
  ch_max_.assign(ch.size(), -1e300);
  ch_tmin_.assign(ch.size(), 0);
  ch_tmax_.assign(ch.size(), 0);
  end_time_ = m.controls.end_time;
  channels_.open(fs::path(opt_.out_dir) / "channels.csv", std::ios::trunc);
  channels_ << "\"time [s]\"";
  for (const auto& c : ch) channels_ << ",\"" << c.name << " [" << c.unit << "]\"";
  channels_ << "\n";
  channels_.flush();
  filtered_.clear();
  for (size_t c = 0; c < ch.size(); ++c)
    if (ch[c].cfc > 0) filtered_.push_back(c);
  filtered_t_.clear();
  filtered_v_.assign(filtered_.size(), {});
  output_rate_ = m.sensors.output_rate;
  energy_.open(fs::path(opt_.out_dir) / "energy.csv", std::ios::trunc);
  energy_ << "\"time [s]\",\"kinetic [J]\",\"internal [J]\",\"hourglass [J]\",\"damping "
             "[J]\",\"contact [J]\","
             "\"rigidwall [J]\",\"external_work [J]\",\"total [J]\",\"energy_ratio "
             "[-]\",\"added_mass [kg]\","
             "\"timestep [s]\"";
  // Mass scaling: the added mass of each part (result_shell.hpp), after the fixed columns.
  if (m.controls.mass_scaling_dt > 0)
    for (const auto& p : m.parts) energy_ << ",\"added_mass_part" << p.id << " [kg]\"";
  energy_ << "\n";
  energy_.flush();
  size_t nh = 0;
  for (const auto& b : s.hex_blocks) nh += b.size();
  nh += shell_cell_count(s);
  for (auto* v :
       {&pk_vm_, &pk_tvm_, &pk_s1_, &pk_ts1_, &pk_s3_, &pk_ts3_, &pk_p_, &pk_tp_, &pk_ep_})
    v->assign(nh, 0.0);
  summary_ = nlohmann::json::object();
  write_summary(m, s, "running", 0.0);
  if (!opt_.quiet) {
    std::cerr << fmt::format(
        "legsim: {} nodes, {} solids, {} shells; initial time step {:.3e} s ({}{}); "
        "end time {:.4g} s\n",
        m.nodes.size(), m.hexes.size(), m.shells.size(), s.dt, step_control_text(s),
        m.controls.mass_scaling_dt > 0 && s.dt == m.controls.mass_scaling_dt
            ? ", held at the mass-scaling target"
            : "",
        m.controls.end_time);
    for (const auto& w : m.warnings) std::cerr << "legsim: warning: " << w << "\n";
  }
}

void ResultWriter::on_history(const Model& m, const State& s, double t,
                              const std::vector<double>& v) {
  channels_ << fmt::format("{:.9e}", t);
  for (size_t c = 0; c < v.size(); ++c) {
    channels_ << fmt::format(",{:.9e}", v[c]);
    if (v[c] < ch_min_[c]) {
      ch_min_[c] = v[c];
      ch_tmin_[c] = t;
    }
    if (v[c] > ch_max_[c]) {
      ch_max_[c] = v[c];
      ch_tmax_[c] = t;
    }
  }
  channels_ << "\n";
  channels_.flush();
  if (!filtered_.empty()) {
    filtered_t_.push_back(t);
    for (size_t i = 0; i < filtered_.size(); ++i) filtered_v_[i].push_back(v[filtered_[i]]);
  }
  update_peaks(m, s);
}

void ResultWriter::track_peaks(size_t k, const double st[6], double ep, double t) {
  const double vm = von_mises(st);
  double ps[3];
  principal_stresses(st, ps);
  const double p = -(st[0] + st[1] + st[2]) / 3.0;
  if (vm > pk_vm_[k]) {
    pk_vm_[k] = vm;
    pk_tvm_[k] = t;
  }
  if (ps[0] > pk_s1_[k]) {
    pk_s1_[k] = ps[0];
    pk_ts1_[k] = t;
  }
  if (ps[2] < pk_s3_[k]) {
    pk_s3_[k] = ps[2];
    pk_ts3_[k] = t;
  }
  if (p > pk_p_[k]) {
    pk_p_[k] = p;
    pk_tp_[k] = t;
  }
  pk_ep_[k] = std::max(pk_ep_[k], ep);
}

void ResultWriter::update_peaks(const Model&, const State& s) {
  size_t k = 0;
  for (const auto& b : s.hex_blocks) {
    for (size_t e = 0; e < b.size(); ++e, ++k) {
      const double st[6] = {b.stress[0][e], b.stress[1][e], b.stress[2][e],
                            b.stress[3][e], b.stress[4][e], b.stress[5][e]};
      track_peaks(k, st, b.plastic_strain[e], s.time);
    }
  }
  // Shells after the solids, as in the .vtu cells: the point with the largest von Mises stress.
  for (const auto& b : s.shell_blocks) {
    for (size_t e = 0; e < b.size(); ++e, ++k) {
      double st[6], ep;
      shell_element_peak(b, e, st, ep);
      track_peaks(k, st, ep, s.time);
    }
  }
}

void ResultWriter::on_energy(const Model& m, const State& s) {
  // Energies refer to the start of the current step (State::energy_time); write each time once.
  if (s.energy_time <= last_energy_time_) return;
  last_energy_time_ = s.energy_time;
  const Energy& e = s.energy;
  energy_ << fmt::format(
      "{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e}",
      s.energy_time, e.kinetic, e.internal, e.hourglass, e.damping, e.contact, e.rigidwall,
      e.external_work, e.total(), e.ratio(), s.added_mass, s.dt);
  if (m.controls.mass_scaling_dt > 0)  // the per-part added mass columns
    for (size_t p = 0; p < m.parts.size(); ++p)
      energy_ << fmt::format(",{:.9e}", p < s.part_added_mass.size() ? s.part_added_mass[p] : 0.0);
  energy_ << "\n";
  energy_.flush();
}

void ResultWriter::on_field(const Model& m, const State& s) {
  if (!opt_.fields) return;
  update_peaks(m, s);
  vtu::Grid g;
  const size_t n = s.nodes();
  g.points.resize(3 * n);
  std::vector<double> disp(3 * n), vel(3 * n), acc(3 * n), fext(3 * n);
  for (size_t i = 0; i < n; ++i) {
    g.points[3 * i] = s.x[i];
    g.points[3 * i + 1] = s.y[i];
    g.points[3 * i + 2] = s.z[i];
    disp[3 * i] = s.x[i] - m.nodes.x[i];
    disp[3 * i + 1] = s.y[i] - m.nodes.y[i];
    disp[3 * i + 2] = s.z[i] - m.nodes.z[i];
    vel[3 * i] = s.vx[i];
    vel[3 * i + 1] = s.vy[i];
    vel[3 * i + 2] = s.vz[i];
    acc[3 * i] = s.ax[i];
    acc[3 * i + 1] = s.ay[i];
    acc[3 * i + 2] = s.az[i];
    // The load path: loads plus the contact and discrete-element forces on the node.
    fext[3 * i] = s.fx[i] + s.cx[i];
    fext[3 * i + 1] = s.fy[i] + s.cy[i];
    fext[3 * i + 2] = s.fz[i] + s.cz[i];
  }
  std::vector<int64_t> node_id(m.nodes.id.begin(), m.nodes.id.end());
  g.point_data.push_back(vtu::make_array("displacement", "Float64", 3, disp));
  g.point_data.push_back(vtu::make_array("velocity", "Float64", 3, vel));
  g.point_data.push_back(vtu::make_array("acceleration", "Float64", 3, acc));
  g.point_data.push_back(vtu::make_array("external_force", "Float64", 3, fext));
  g.point_data.push_back(vtu::make_array("node_id", "Int64", 1, node_id));

  std::vector<int64_t> eid;
  std::vector<int32_t> pid, rid;
  std::vector<uint8_t> alive;
  std::vector<double> vm, pr, ep, ps, hg;
  for (const auto& b : s.hex_blocks) {
    for (size_t e = 0; e < b.size(); ++e) {
      for (int k = 0; k < 8; ++k) g.connectivity.push_back(b.conn[8 * e + k]);
      g.offsets.push_back(static_cast<int64_t>(g.connectivity.size()));
      g.types.push_back(12);
      eid.push_back(b.elem_id[e]);
      pid.push_back(static_cast<int32_t>(m.parts[b.part].id));
      rid.push_back(b.region[e]);
      alive.push_back(b.alive[e]);
      const double st[6] = {b.stress[0][e], b.stress[1][e], b.stress[2][e],
                            b.stress[3][e], b.stress[4][e], b.stress[5][e]};
      vm.push_back(von_mises(st));
      pr.push_back(-(st[0] + st[1] + st[2]) / 3.0);
      ep.push_back(b.plastic_strain[e]);
      double p3[3];
      principal_stresses(st, p3);
      ps.insert(ps.end(), p3, p3 + 3);
      hg.push_back(b.hourglass_energy[e]);
    }
  }
  append_shell_cells(m, s, g, CellArrays{eid, pid, rid, alive, vm, pr, ep, ps, hg});
  g.cell_data.push_back(vtu::make_array("element_id", "Int64", 1, eid));
  g.cell_data.push_back(vtu::make_array("part_id", "Int32", 1, pid));
  g.cell_data.push_back(vtu::make_array("region_id", "Int32", 1, rid));
  g.cell_data.push_back(vtu::make_array("alive", "UInt8", 1, alive));
  g.cell_data.push_back(vtu::make_array("von_mises", "Float64", 1, vm));
  g.cell_data.push_back(vtu::make_array("pressure", "Float64", 1, pr));
  g.cell_data.push_back(vtu::make_array("plastic_strain", "Float64", 1, ep));
  g.cell_data.push_back(vtu::make_array("principal_stress", "Float64", 3, ps));
  g.cell_data.push_back(vtu::make_array("hourglass_energy", "Float64", 1, hg));
  g.cell_data.push_back(vtu::make_array("max_von_mises", "Float64", 1, pk_vm_));
  g.cell_data.push_back(vtu::make_array("t_max_von_mises", "Float64", 1, pk_tvm_));
  g.cell_data.push_back(vtu::make_array("max_principal1", "Float64", 1, pk_s1_));
  g.cell_data.push_back(vtu::make_array("t_max_principal1", "Float64", 1, pk_ts1_));
  g.cell_data.push_back(vtu::make_array("min_principal3", "Float64", 1, pk_s3_));
  g.cell_data.push_back(vtu::make_array("t_min_principal3", "Float64", 1, pk_ts3_));
  g.cell_data.push_back(vtu::make_array("max_pressure", "Float64", 1, pk_p_));
  g.cell_data.push_back(vtu::make_array("t_max_pressure", "Float64", 1, pk_tp_));
  g.cell_data.push_back(vtu::make_array("max_plastic_strain", "Float64", 1, pk_ep_));
  add_shell_surface_arrays(s, g);

  const std::string file = fmt::format("state_{:04d}.vtu", states_.size());
  vtu::write_vtu(g, (fs::path(opt_.out_dir) / "fields" / file).string());
  states_.emplace_back(s.time, file);
  vtu::write_pvd(states_, (fs::path(opt_.out_dir) / "fields" / "result.pvd").string());
  write_summary(m, s, "running", 0.0);
}

void ResultWriter::write_summary(const Model& m, const State& s, const std::string& status,
                                 double wall_s) {
  nlohmann::json& j = summary_;
  j["legsim_version"] = LEGSIM_VERSION;
  j["input"] = opt_.input;
  j["title"] = m.title;
  if (!m.anatomy.size.empty())
    j["model"] = {{"size", m.anatomy.size}, {"side", m.anatomy.side}, {"level", m.anatomy.level}};
  j["status"] = status;
  j["end_time"] = s.time;
  j["cycles"] = s.cycle;
  j["wall_time_s"] = wall_s;
  j["threads"] = opt_.threads;
  j["counts"] = {{"nodes", m.nodes.size()},
                 {"parts", m.parts.size()},
                 {"elements",
                  {{"hex", m.hexes.size()},
                   {"shell", m.shells.size()},
                   {"discrete", m.discrete.elements.size()}}}};
  j["timestep"] = {
      {"initial", s.dt_initial},
      {"minimum", s.dt_min < 1e30 ? s.dt_min : s.dt_initial},
      {"minimum_set_by", {{"what", s.dt_min_control.what}, {"id", s.dt_min_control.id}}},
      {"controlling",
       {{"what", s.dt_control.what}, {"id", s.dt_control.id}, {"part", s.dt_control.part}}}};
  j["added_mass"] = {{"total", s.added_mass}, {"parts", nlohmann::json::object()}};
  add_shell_summary(m, s, j);  // erosion counts, added mass per part
  const Energy& e = s.energy;
  j["energy"] = {{"energy_ratio", e.ratio()},
                 {"max_hourglass_ratio", s.max_hourglass_ratio},
                 {"kinetic", e.kinetic},
                 {"internal", e.internal},
                 {"hourglass", e.hourglass},
                 {"damping", e.damping},
                 {"contact", e.contact},
                 {"rigidwall", e.rigidwall},
                 {"external_work", e.external_work},
                 {"total", e.total()},
                 {"initial_total", e.initial_total}};
  nlohmann::json parts = nlohmann::json::array();
  for (const auto& p : m.parts) {
    size_t ne = 0;
    // The element with the most hourglass energy: where a part's share comes from, without the
    // field states.
    int64_t top_id = -1;
    double top = 0;
    auto scan = [&](const auto& b) {
      if (m.parts[b.part].id != p.id) return;
      ne += b.size();
      for (size_t e = 0; e < b.size(); ++e)
        if (b.hourglass_energy[e] > top) {
          top = b.hourglass_energy[e];
          top_id = b.elem_id[e];
        }
    };
    for (const auto& b : s.hex_blocks) scan(b);
    for (const auto& b : s.shell_blocks) scan(b);
    nlohmann::json pj = {
        {"id", p.id}, {"name", p.name}, {"material", p.material_id}, {"elements", ne}};
    const size_t pi = static_cast<size_t>(&p - m.parts.data());
    if (pi < s.part_internal.size()) {
      const double ie = s.part_internal[pi], he = s.part_hourglass[pi];
      pj["internal_energy_J"] = ie;
      pj["hourglass_energy_J"] = he;
      if (ie > 0) pj["hourglass_ratio"] = he / ie;
    }
    if (top_id >= 0) pj["hourglass_top_element"] = {{"id", top_id}, {"hourglass_energy_J", top}};
    parts.push_back(pj);
  }
  j["parts"] = parts;
  nlohmann::json regions = nlohmann::json::array();
  const auto rnames = region_names(m);
  for (size_t r = 0; r < rnames.size(); ++r) {
    const std::string rest = rnames[r].substr(7);
    const auto colon = rest.find(':');
    regions.push_back(
        {{"id", r + 1},
         {"bone", colon == std::string::npos ? rest : rest.substr(0, colon)},
         {"name", colon == std::string::npos ? std::string() : rest.substr(colon + 1)}});
  }
  j["regions"] = regions;
  // Contact interfaces by id: the keys of their items under "components" (contact<id>_...).
  nlohmann::json contacts = nlohmann::json::array();
  for (const auto& c : m.contacts) contacts.push_back({{"id", c.id}, {"title", c.title}});
  j["contacts"] = contacts;
  // Articular surfaces (segment sets "articular_<a>_<b>_on_<bone>") as node lists, for the
  // load-path analysis: which nodes of which bone carry the joint force.
  if (!j.contains("node_sets")) {
    nlohmann::json ns = nlohmann::json::object();
    for (const auto& set : m.segment_sets) {
      const auto on = set.name.find("_on_");
      if (set.name.rfind("articular_", 0) != 0 || on == std::string::npos) continue;
      std::vector<int64_t> ids;
      for (const auto& seg : set.segments)
        for (int32_t n : seg) ids.push_back(m.nodes.id[n]);
      std::sort(ids.begin(), ids.end());
      ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
      ns[set.name] = {{"bone", set.name.substr(on + 4)}, {"nodes", ids}};
    }
    j["node_sets"] = ns;
  }
  nlohmann::json ch = nlohmann::json::object();
  for (size_t c = 0; c < channel_defs_.size(); ++c) {
    if (ch_min_[c] > ch_max_[c]) continue;
    ch[channel_defs_[c].name] = {
        {"unit", channel_defs_[c].unit}, {"min", ch_min_[c]},
        {"t_min", ch_tmin_[c]},          {"max", ch_max_[c]},
        {"t_max", ch_tmax_[c]},          {"convention", channel_defs_[c].convention}};
  }
  for (size_t i = 0; i < filtered_peaks_.size(); ++i) {
    const std::string& name = channel_defs_[filtered_[i]].name;
    const auto& pk = filtered_peaks_[i];
    if (!ch.contains(name) || std::isnan(pk[2])) continue;
    ch[name]["cfc"] = channel_defs_[filtered_[i]].cfc;
    ch[name]["filtered"] = {{"min", pk[0]}, {"t_min", pk[1]}, {"max", pk[2]}, {"t_max", pk[3]}};
  }
  j["channels"] = ch;
  if (!m.warnings.empty()) j["warnings"] = m.warnings;
  nlohmann::json comp = nlohmann::json::object();
  for (const auto& [k, v] : s.summary_items) comp[k] = v;
  j["components"] = comp;
  nlohmann::json stages = nlohmann::json::array();
  double staged = 0;
  for (const auto& st : s.stage_seconds) staged += st.second;
  for (const auto& [name, sec] : s.stage_seconds)
    stages.push_back(
        {{"stage", name}, {"seconds", sec}, {"share", staged > 0 ? sec / staged : 0.0}});
  j["performance"] = {{"cycles_per_second", wall_s > 0 ? s.cycle / wall_s : 0.0},
                      {"note", "wall time of the whole run, outputs included"},
                      {"stages", stages}};
  vtu::write_file_atomic((fs::path(opt_.out_dir) / "summary.json").string(), j.dump(2) + "\n");
}

void ResultWriter::progress_line(const State& s, double wall_s, bool final) {
  if (opt_.quiet) return;
  const double frac = end_time_ > 0 ? std::min(1.0, s.time / end_time_) : 1.0;
  const double cps = wall_s > 0 ? s.cycle / wall_s : 0.0;
  const double left = frac > 0 ? wall_s * (1 - frac) / frac : 0.0;
  if (tty_) {
    const int width = 30, filled = static_cast<int>(frac * width);
    std::cerr << fmt::format(
        "\r[{}{}] t = {:.4e} s  dt = {:.3e} s  {:.0f} cycles/s  {:.0f} s left   ",
        std::string(filled, '#'), std::string(width - filled, '-'), s.time, s.dt, cps, left);
    if (final) std::cerr << "\n";
  } else if (final || wall_s - last_line_wall_ >= 5.0) {
    std::cerr << fmt::format(
        "legsim: t = {:.4e} s ({:.0f} %), dt = {:.3e} s, cycle {}, {:.0f} cycles/s, {:.0f} s "
        "left\n",
        s.time, 100 * frac, s.dt, s.cycle, cps, left);
    last_line_wall_ = wall_s;
  }
}

void ResultWriter::on_progress(const Model&, const State& s, double wall_s) {
  progress_line(s, wall_s, false);
}

void ResultWriter::on_end(const Model& m, const State& s, double wall_s) {
  finish(m, s, "ok", wall_s);
}

void ResultWriter::on_interrupted(const Model& m, const State& s, double wall_s) {
  finish(m, s, "interrupted", wall_s);
}

void ResultWriter::finish(const Model& m, const State& s, const char* status, double wall_s) {
  if (states_.empty() || states_.back().first < s.time) on_field(m, s);
  on_energy(m, s);
  write_filtered();
  write_summary(m, s, status, wall_s);
  progress_line(s, wall_s, true);
  stage_line(s);
}

void ResultWriter::stage_line(const State& s) const {
  if (opt_.quiet) return;
  double staged = 0;
  for (const auto& st : s.stage_seconds) staged += st.second;
  if (!(staged > 0)) return;
  std::string line = "legsim: time by stage:";
  for (const auto& [name, sec] : s.stage_seconds)
    if (sec >= 0.005 * staged) line += fmt::format(" {} {:.0f} %,", name, 100 * sec / staged);
  line.back() = '\n';
  std::cerr << line;
}

void ResultWriter::on_failure(const Model& m, const State& s, const FailureInfo& f, double wall_s) {
  try {
    on_field(m, s);
  } catch (...) {
    // The failure itself is what matters; the fields of a broken state are best effort.
  }
  on_energy(m, s);
  try {
    write_filtered();
  } catch (...) {
    // As for the fields: the failure is what matters.
  }
  write_summary(m, s, "failed", wall_s);
  summary_["failure"] = {{"what", f.what},   {"reason", f.reason},   {"time", f.time},
                         {"cycle", f.cycle}, {"element", f.element}, {"node", f.node},
                         {"part", f.part}};
  vtu::write_file_atomic((fs::path(opt_.out_dir) / "summary.json").string(),
                         summary_.dump(2) + "\n");
}

void ResultWriter::write_filtered() {
  const FilteredChannels f =
      filter_channels(channel_defs_, filtered_, filtered_t_, filtered_v_, output_rate_);
  filtered_peaks_.clear();
  for (const auto& col : f.columns) {
    if (col.empty()) {  // keeps the order of filtered_; write_summary skips it
      filtered_peaks_.push_back({NAN, NAN, NAN, NAN});
      continue;
    }
    const auto lo = std::min_element(col.begin(), col.end());
    const auto hi = std::max_element(col.begin(), col.end());
    filtered_peaks_.push_back({*lo, f.t[static_cast<size_t>(lo - col.begin())], *hi,
                               f.t[static_cast<size_t>(hi - col.begin())]});
  }
  write_filtered_channels((fs::path(opt_.out_dir) / "channels_filtered.csv").string(),
                          channel_defs_, filtered_, f);
}

}  // namespace legsim
