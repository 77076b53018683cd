#include "anatomy/anatomy_command.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include "anatomy/mesh.hpp"
#include "anatomy/params.hpp"
#include "anatomy/report.hpp"
#include "anatomy/writers.hpp"
#include "core/error.hpp"

namespace legsim::anatomy {

namespace {

struct Options {
  std::string preset = "male50", side = "right", out;
  int level = 1;
  std::vector<std::string> sets;
};

std::vector<std::pair<std::string, double>> parse_sets(const std::vector<std::string>& sets) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set " + s + ": expected NAME=VALUE");
    const std::string name = s.substr(0, eq), value = s.substr(eq + 1);
    std::size_t used = 0;
    double v = 0;
    try {
      v = std::stod(value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != value.size() || value.empty())
      throw InputError("--set " + s + ": '" + value + "' is not a number");
    out.emplace_back(name, v);
  }
  return out;
}

}  // namespace

void add_anatomy_command(CLI::App& app, int& exit_status) {
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("anatomy", "Generate the parametric lower-leg mesh");
  sub->add_option("--preset", opt->preset, "female05, male50 or male95")->capture_default_str();
  sub->add_option("--side", opt->side, "right or left")
      ->check(CLI::IsMember({"right", "left"}))
      ->capture_default_str();
  sub->add_option("--level", opt->level, "refinement level (0 = thesis resolution)")
      ->check(CLI::Range(0, 4))
      ->capture_default_str();
  sub->add_option("--set", opt->sets,
                  "override NAME=VALUE (data-file units: mm, deg), or PART.thickness (mm) or "
                  "PART.density (kg/m3)");
  sub->add_option("--out", opt->out, "output folder")->required();
  sub->callback([opt, &exit_status]() {
    try {
      const AnatomyParams p = load_anatomy_params(opt->preset, parse_sets(opt->sets));
      const LegMesh m = generate_leg(p, opt->side == "left" ? Side::left : Side::right, opt->level);
      std::filesystem::create_directories(opt->out);
      write_keyword(m, opt->out + "/leg.k");
      write_vtu(m, opt->out + "/leg.vtu");
      nlohmann::json r = mesh_report(m, p);
      r["side"] = opt->side;
      r["level"] = opt->level;
      std::ofstream(opt->out + "/report.json") << r.dump(2) << '\n';
      std::ofstream(opt->out + "/report.txt") << report_text(r);
      std::cout << "anatomy: " << m.num_nodes() << " nodes, " << m.shells.size() << " shells, "
                << m.hexes.size() << " hexes written to " << opt->out << '\n';
      exit_status = exit_code::ok;
    } catch (const InputError& e) {
      std::cerr << "error: " << e.what() << '\n';
      exit_status = exit_code::bad_input;
    }
  });
}

}  // namespace legsim::anatomy
