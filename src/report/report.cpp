#include "report/report.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "injury/assess.hpp"
#include "injury/result_reader.hpp"
#include "report/report_data.hpp"
#include "report/table.hpp"

namespace legsim::report {

// The page script (report_script.cpp): builds the charts and 3-D views from the data blob.
extern const char* const page_script;

using nlohmann::json;
namespace fs = std::filesystem;

LibraryPaths default_library_paths() {
  return {LEGSIM_CHARTJS_PATH, LEGSIM_THREEJS_PATH};
}

namespace {

std::string read_library(const std::string& path, const char* package) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(SourceLocation{path, 0, 0},
                     std::string("JavaScript library missing: install the Debian package ") +
                         package + " (apt-get install " + package + ")");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  // A literal "</script" would end the inline element early.
  for (size_t p = 0; (p = s.find("</script", p)) != std::string::npos; p += 2)
    s.replace(p, 2, "<\\/");
  return s;
}

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string num(double v, int prec = 3) {
  if (!std::isfinite(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof(b), "%.*g", prec, v);
  return b;
}

// Value of a JSON number scaled, or "-" when absent.
std::string jnum(const json& j, const char* key, double scale = 1.0, int prec = 3) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return "-";
  return num(j[key].get<double>() * scale, prec);
}

std::string jstr(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key)) return "-";
  return j[key].is_string() ? j[key].get<std::string>() : j[key].dump();
}

std::string row(std::initializer_list<std::string> cells, bool head = false) {
  std::string r = "<tr>";
  for (const auto& c : cells) r += (head ? "<th>" : "<td>") + c + (head ? "</th>" : "</td>");
  return r + "</tr>\n";
}

struct Run {
  std::string dir, name;
  json summary, injury;
  bool injury_computed = false;
  json data;  // for the page script
};

Run load_run(const std::string& dir) {
  Run r;
  r.dir = dir;
  r.name = run_name(dir);
  r.summary = injury::read_json_file((fs::path(dir) / "summary.json").string());
  if (r.summary.contains("injury") && r.summary["injury"].is_object()) {
    r.injury = r.summary["injury"];
  } else {
    r.injury = injury::assess_result_dir(dir, {});
    r.injury_computed = true;
  }
  const auto& crit = injury::default_criteria();
  r.data = {{"name", r.name}, {"title", r.summary.value("title", r.name)}};
  injury::ChannelTable ch;
  const fs::path csv = fs::path(dir) / "channels.csv";
  const bool have_ch = fs::exists(csv);
  if (have_ch) ch = injury::read_channel_csv(csv.string());
  r.data["channels"] = have_ch ? channels_json(ch) : json::array();
  r.data["experiment"] = experiment_json(r.summary, have_ch ? &ch : nullptr);
  r.data["tolerances"] = tolerance_lines(crit);
  const fs::path en = fs::path(dir) / "energy.csv";
  r.data["energy"] =
      fs::exists(en) ? channels_json(injury::read_channel_csv(en.string())) : json::array();
  const fs::path pvd = fs::path(dir) / "fields" / "result.pvd";
  if (fs::exists(pvd)) {
    const auto states = injury::read_pvd(pvd.string());
    if (!states.empty()) {
      const injury::VtuState last = injury::read_vtu(states.back().file);
      r.data["mesh"] = surface_json(last, r.summary, crit);
      r.data["mesh"]["time"] = states.back().time * 1e3;
      // Load paths are drawn at the state with the largest total external force.
      double best = -1;
      size_t best_k = states.size() - 1;
      json arrows;
      for (size_t k = 0; k < states.size(); ++k) {
        const injury::VtuState s = k + 1 == states.size() ? last : injury::read_vtu(states[k].file);
        const auto* f = s.point("external_force");
        if (!f) continue;
        double total = 0;
        for (size_t i = 0; i < f->tuples(); ++i)
          total += std::sqrt(f->at(i, 0) * f->at(i, 0) + f->at(i, 1) * f->at(i, 1) +
                             f->at(i, 2) * f->at(i, 2));
        if (total > best) best = total, best_k = k, arrows = arrows_json(s);
      }
      r.data["mesh"]["arrows"] = arrows.is_null() ? json::array() : arrows;
      r.data["mesh"]["arrow_time"] = states[best_k].time * 1e3;
    }
  }
  return r;
}

std::string scenario_section(const std::vector<Run>& runs) {
  std::string h = "<section id=\"scenario\"><h2>Scenario</h2><table>\n";
  h += "<tr><th></th>";
  for (const auto& r : runs) h += "<th>" + esc(r.name) + "</th>";
  h += "</tr>\n";
  const auto line = [&](const char* label, auto f) {
    h += "<tr><th>" + std::string(label) + "</th>";
    for (const auto& r : runs) h += "<td>" + f(r) + "</td>";
    h += "</tr>\n";
  };
  line("title", [](const Run& r) { return esc(jstr(r.summary, "title")); });
  line("input", [](const Run& r) { return esc(jstr(r.summary, "input")); });
  line("status", [](const Run& r) {
    std::string s = esc(jstr(r.summary, "status"));
    if (r.summary.contains("failure")) s += ": " + esc(jstr(r.summary["failure"], "reason"));
    return s;
  });
  line("end time [ms]", [](const Run& r) { return jnum(r.summary, "end_time", 1e3, 4); });
  line("experiment", [](const Run& r) {
    return r.summary.contains("experiment") ? esc(jstr(r.summary["experiment"], "name"))
                                            : std::string("none given");
  });
  line("legsim version", [](const Run& r) { return esc(jstr(r.summary, "legsim_version")); });
  line("folder", [](const Run& r) { return esc(r.dir); });
  return h + "</table></section>\n";
}

std::string model_section(const std::vector<Run>& runs) {
  std::string h = "<section id=\"model\"><h2>Model</h2><table>\n<tr><th></th>";
  for (const auto& r : runs) h += "<th>" + esc(r.name) + "</th>";
  h += "</tr>\n";
  const auto line = [&](const std::string& label, auto f) {
    h += "<tr><th>" + esc(label) + "</th>";
    for (const auto& r : runs) h += "<td>" + f(r) + "</td>";
    h += "</tr>\n";
  };
  line("occupant size", [](const Run& r) {
    return r.summary.contains("model") ? esc(jstr(r.summary["model"], "size"))
                                       : esc(jstr(r.injury, "occupant"));
  });
  line("mesh level", [](const Run& r) {
    return r.summary.contains("model") ? esc(jstr(r.summary["model"], "level")) : std::string("-");
  });
  line("nodes", [](const Run& r) {
    return r.summary.contains("counts") ? jstr(r.summary["counts"], "nodes") : "-";
  });
  for (const char* kind : {"hex", "shell", "discrete"})
    line(std::string(kind) + " elements", [kind](const Run& r) {
      const json& c = r.summary.value("counts", json::object());
      return c.contains("elements") ? jstr(c["elements"], kind) : std::string("-");
    });
  line("parts", [](const Run& r) {
    std::string s;
    for (const auto& p : r.summary.value("parts", json::array()))
      s += esc(jstr(p, "name")) + " (" + jstr(p, "elements") + ")<br>";
    return s.empty() ? std::string("-") : s;
  });
  line("time step initial / minimum [us]", [](const Run& r) {
    const json& t = r.summary.value("timestep", json::object());
    return jnum(t, "initial", 1e6) + " / " + jnum(t, "minimum", 1e6);
  });
  line("added mass [g]", [](const Run& r) {
    return jnum(r.summary.value("added_mass", json::object()), "total", 1e3);
  });
  line("cycles, wall time [s], threads", [](const Run& r) {
    return jstr(r.summary, "cycles") + ", " + jnum(r.summary, "wall_time_s") + ", " +
           jstr(r.summary, "threads");
  });
  return h + "</table></section>\n";
}

std::string injury_block(const Run& r) {
  const json& inj = r.injury;
  std::string h = "<h3>" + esc(r.name) + "</h3>\n";
  if (r.injury_computed)
    h += "<p class=\"note\">summary.json had no injury assessment: computed for this report with "
         "default options.</p>\n";
  h += "<h4>Predicted fractures</h4>\n";
  const json fr = inj.value("fractures", json::array());
  if (fr.empty()) {
    h += "<p class=\"ok\">No fracture predicted.</p>\n";
  } else {
    h += "<table class=\"fractures\">" +
         row({"bone", "region", "criterion", "time [ms]", "first element [ms]", "value [MPa]",
              "threshold [MPa]", "element", "solids past [%]", "shells past [%]"},
             true);
    for (const auto& f : fr) {
      const json past = f.value("past", json::object());
      h += row({esc(jstr(f, "bone")), esc(jstr(f, "region")), esc(jstr(f, "criterion")),
                jnum(f, "time", 1e3, 4), jnum(f, "first_element_time", 1e3, 4),
                jnum(f, "value", 1e-6, 4), jnum(f, "threshold", 1e-6, 4), jstr(f, "element"),
                jnum(past, "volume_fraction", 100, 3), jnum(past, "area_fraction", 100, 3)});
    }
    h += "</table>\n";
    if (inj.contains("fracture_extent"))
      h += "<p class=\"note\">A region counts as fractured once the elements past its criterion "
           "make up " +
           jnum(inj["fracture_extent"], "solid_volume_fraction", 100, 3) +
           " % of its solids' volume or " +
           jnum(inj["fracture_extent"], "shell_area_fraction", 100, 3) +
           " % of its shells' area; time is when that share was reached.</p>\n";
    if (inj.contains("first_fracture") && inj["first_fracture"]["tibia_compression"].is_number())
      h += "<p>Tibia compression at the first predicted fracture (" +
           esc(jstr(inj["first_fracture"], "bone")) + ", " +
           esc(jstr(inj["first_fracture"], "region")) +
           "): " + jnum(inj["first_fracture"], "tibia_compression", 1e-3) +
           " kN. Responses after it are not valid where the model has no post-failure law.</p>\n";
  }
  if (inj.contains("global")) {
    const json& g = inj["global"];
    h += "<h4>Global criteria (" + esc(jstr(g, "occupant")) + ")</h4><table>" +
         row({"criterion", "peak", "time [ms]", "critical / band", "risk AIS2+"}, true);
    if (g.contains("tibia_compression")) {
      const json& c = g["tibia_compression"];
      h += row({"tibia compression [kN]", jnum(c, "peak", 1e-3), jnum(c, "time", 1e3, 4),
                "Euro NCAP " + esc(jstr(c["euro_ncap"], "band")) + " (" +
                    jnum(c["euro_ncap"], "score") + " pts)",
                g.contains("ankle_foot_risk_ais2")
                    ? "ankle/foot " + jnum(g["ankle_foot_risk_ais2"], "probability", 100) + " %"
                    : "-"});
    }
    if (g.contains("tibia_index")) {
      const json& c = g["tibia_index"];
      h += row({"tibia index", jnum(c, "peak"), jnum(c, "time", 1e3, 4),
                "F_c " + jnum(c, "F_c", 1e-3) + " kN, M_c " + jnum(c, "M_c") + " N m; Euro NCAP " +
                    esc(jstr(c["euro_ncap"], "band")),
                "-"});
    }
    if (g.contains("revised_tibia_index")) {
      const json& c = g["revised_tibia_index"];
      h += row({"revised tibia index", jnum(c, "peak"), jnum(c, "time", 1e3, 4),
                "F_c " + jnum(c, "F_c", 1e-3) + " kN, M_c " + jnum(c, "M_c") + " N m",
                "leg " + jnum(c, "leg_risk_ais2", 100) + " %"});
    }
    h += "</table>\n<p class=\"note\">" +
         esc(g.contains("filter") && g["filter"].value("applied", false)
                 ? "Forces and moments filtered at CFC " + jstr(g["filter"], "cfc") +
                       " (SAE J211-1)."
                 : (g.contains("filter") ? jstr(g["filter"], "note") : "")) +
         "</p>\n";
    h += "<h4>Tolerances</h4><table class=\"tolerances\">" +
         row({"tolerance", "channel", "limit", "peak", "exceeded", "from [ms]", "for [ms]"}, true);
    for (const auto& t : g.value("tolerances", json::array())) {
      const bool ex = t.value("exceeded", false);
      h += "<tr class=\"" + std::string(ex ? "exceeded" : "") + "\"><td>" + esc(jstr(t, "name")) +
           "</td><td>" + esc(jstr(t, "channel")) + "</td><td>" + jnum(t, "limit", 1.0, 4) +
           "</td><td>" + jnum(t, "peak", 1.0, 4) + "</td><td>" + (ex ? "yes" : "no") + "</td><td>" +
           jnum(t, "time", 1e3, 4) + "</td><td>" + jnum(t, "duration", 1e3, 4) + "</td></tr>\n";
    }
    h += "</table><p class=\"note\">Tolerance limits and peaks in SI (N, N m, rad).</p>\n";
  }
  if (!inj.value("regions", json::array()).empty()) {
    h += "<h4>Regions</h4><table class=\"regions\">" +
         row({"bone", "region", "mode", "elements", "peak von Mises [MPa]", "at [ms]",
              "peak s1 [MPa]", "peak -s3 [MPa]", "peak pressure [MPa]", "past yield",
              "volume / area fraction", "first yield [ms]", "worst criterion (ratio)",
              "fracture from"},
             true);
    for (const auto& g : inj["regions"]) {
      std::string worst = "-";
      double wr = -1;
      for (const auto& c : g.value("criteria", json::array()))
        if (c.value("ratio", 0.0) > wr)
          wr = c["ratio"].get<double>(), worst = esc(jstr(c, "criterion")) + " (" + num(wr) + ")";
      const json& py = g.value("past_yield", json::object());
      std::string from;
      for (const auto& w : g.value("fracture_from", json::array()))
        from += (from.empty() ? "" : ", ") + esc(w.get<std::string>());
      h += row({esc(jstr(g, "bone")), esc(jstr(g, "name")), esc(jstr(g, "mode")),
                jstr(g, "elements"), jnum(g.value("peak_von_mises", json::object()), "value", 1e-6),
                jnum(g.value("peak_von_mises", json::object()), "time", 1e3, 4),
                jnum(g.value("peak_principal1", json::object()), "value", 1e-6),
                jnum(g.value("peak_compression_principal3", json::object()), "value", 1e-6),
                jnum(g.value("peak_pressure", json::object()), "value", 1e-6), jstr(py, "count"),
                jnum(py, "volume_fraction") + " / " + jnum(py, "area_fraction"),
                jnum(py, "first_time", 1e3, 4), worst,
                g.contains("fracture_from") ? (from.empty() ? "not judged" : from) : "-"});
    }
    h += "</table>\n";
  }
  if (inj.contains("load_paths") && inj["load_paths"].contains("surfaces")) {
    h += "<h4>Load paths</h4><table>" +
         row({"surface", "bone", "nodes", "peak |F| [kN]", "at [ms]"}, true);
    for (const auto& [name, s] : inj["load_paths"]["surfaces"].items())
      h += row({esc(name), esc(jstr(s, "bone")), jstr(s, "nodes"),
                jnum(s.value("peak", json::object()), "magnitude", 1e-3),
                jnum(s.value("peak", json::object()), "time", 1e3, 4)});
    h += "</table>\n";
    if (inj["load_paths"].contains("axial_share") &&
        inj["load_paths"]["axial_share"].contains("at_peak")) {
      const json& a = inj["load_paths"]["axial_share"]["at_peak"];
      h += "<p>Axial load share at its peak (" + jnum(a, "time", 1e3, 4) + " ms): tibia " +
           jnum(a, "tibia_fraction", 100) + " %, fibula " + jnum(a, "fibula_fraction", 100) +
           " %.</p>\n";
    }
  }
  const json sk = inj.value("skipped", json::array());
  if (!sk.empty()) {
    h += "<h4>Not assessed</h4><ul class=\"skipped\">";
    for (const auto& s : sk) h += "<li>" + esc(s.get<std::string>()) + "</li>";
    h += "</ul>\n";
  }
  return h;
}

const char* page_style = R"css(
body{font-family:sans-serif;margin:1.5em;color:#222;max-width:1500px}
table{border-collapse:collapse;margin:0.5em 0;font-size:0.9em}
td,th{border:1px solid #bbb;padding:2px 6px;text-align:left;vertical-align:top}
tr.exceeded td{background:#f6d0d0}
.note{color:#555;font-size:0.85em}.ok{color:#070}
.charts{display:grid;grid-template-columns:repeat(auto-fill,minmax(460px,1fr));gap:12px}
.chart{height:300px;position:relative}
.views{display:grid;grid-template-columns:repeat(5,auto);gap:6px;justify-content:start}
.views figure{margin:0}.views img{display:block;width:260px;height:260px;background:#1e2228}
.views figcaption{font-size:0.8em;color:#333}
)css";

}  // namespace

void write_report(const std::vector<std::string>& dirs, const std::string& out_html) {
  write_report(dirs, out_html, default_library_paths());
}

void write_report(const std::vector<std::string>& dirs, const std::string& out_html,
                  const LibraryPaths& libs) {
  if (dirs.empty()) throw InputError("report: expected at least one result folder");
  const std::string chartjs = read_library(libs.chartjs, "libjs-chart.js");
  const std::string threejs = read_library(libs.threejs, "libjs-three");
  std::vector<Run> runs;
  for (const auto& d : dirs) runs.push_back(load_run(d));
  const bool comparison = runs.size() > 1;
  json data = {{"comparison", comparison}, {"runs", json::array()}};
  for (const auto& r : runs) data["runs"].push_back(r.data);
  std::string blob = data.dump();
  for (size_t p = 0; (p = blob.find("</", p)) != std::string::npos; p += 2)
    blob.replace(p, 2, "<\\/");

  std::string title = comparison ? "legsim comparison of " + std::to_string(runs.size()) + " runs"
                                 : "legsim report: " + runs[0].summary.value("title", runs[0].name);
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << esc(title)
    << "</title>\n<style>" << page_style << "</style></head>\n<body>\n<h1>" << esc(title)
    << "</h1>\n"
    << "<div id=\"legsim-status\" data-state=\"loading\">loading</div>\n";
  h << scenario_section(runs) << model_section(runs);
  h << "<section id=\"channels\"><h2>Channels</h2><p class=\"note\">Field units (mm, ms, kN, deg, "
       "g); "
       "dashed lines: tolerances of injury-criteria.md; points or grey curves: experiment values "
       "from "
       "summary.json.</p><div class=\"charts\" id=\"channel-charts\"></div></section>\n";
  h << "<section id=\"injury\"><h2>Injury assessment</h2>\n";
  for (const auto& r : runs) h << injury_block(r);
  h << "</section>\n";
  h << "<section id=\"views\"><h2>Bones: stress, fracture criterion, load paths</h2>"
       "<p class=\"note\">"
    << (comparison ? "First run: " + esc(runs[0].name) + ". " : std::string())
    << "Rows: peak von Mises stress (blue low, red high); criterion ratio (value / threshold, red "
       "at 1 "
       "and above); external nodal forces (arrows). Views: anterior, medial, lateral, posterior, "
       "distal "
       "(x anterior, y right, z distal).</p><div class=\"views\" "
       "id=\"view-grid\"></div></section>\n";
  h << "<section id=\"energy\"><h2>Energy balance</h2><div class=\"charts\" "
       "id=\"energy-charts\"></div></section>\n";
  h << "<script type=\"application/json\" id=\"legsim-data\">" << blob << "</script>\n";
  h << "<script>/* Chart.js, from Debian libjs-chart.js (MIT) */\n" << chartjs << "\n</script>\n";
  h << "<script>/* three.js, from Debian libjs-three (MIT) */\n" << threejs << "\n</script>\n";
  h << "<script>\n" << page_script << "\n</script>\n</body></html>\n";

  const fs::path out(out_html);
  if (out.has_parent_path()) fs::create_directories(out.parent_path());
  std::ofstream o(out_html, std::ios::binary);
  if (!o) throw InputError(SourceLocation{out_html, 0, 0}, "cannot write report file");
  o << h.str();
  if (!o) throw InputError(SourceLocation{out_html, 0, 0}, "writing the report failed");
}

}  // namespace legsim::report
