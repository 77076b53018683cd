#pragma once
// Shell cells in the result .vtu files and summary.json (docs/output-format.md): the shells'
// stress measures at the outer, middle and inner through-thickness points, their thickness, the
// effective plastic strain (the largest through the thickness), erosion counts and added mass.
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/model.hpp"
#include "engine/state.hpp"
#include "io/vtu_writer.hpp"

namespace legsim {

// The stress tensor (xx yy zz xy yz zx, shell-local frame: invariants only are meaningful) at
// point k of shell element e.
void shell_point_stress(const ShellBlock& b, size_t e, int k, double s[6]);
// The point with the largest von Mises stress, its tensor, and the largest plastic strain.
void shell_element_peak(const ShellBlock& b, size_t e, double s[6], double& plastic_strain);
size_t shell_cell_count(const State& s);

// The generic per-cell arrays, filled for the shells after the solids.
struct CellArrays {
  std::vector<int64_t>& element_id;
  std::vector<int32_t>& part_id;
  std::vector<int32_t>& region_id;
  std::vector<uint8_t>& alive;
  std::vector<double>& von_mises;
  std::vector<double>& pressure;
  std::vector<double>& plastic_strain;
  std::vector<double>& principal;  // 3 per cell
  std::vector<double>& hourglass_energy;
};

// Appends the shell cells (VTK 9 quad, 5 triangle) and their generic values; then, for every
// cell, `thickness` (solids 0) and von_mises / pressure / principal_stress at _outer, _middle and
// _inner (a solid's one value for all three).
void append_shell_cells(const Model& m, const State& s, vtu::Grid& g, CellArrays c);
void add_shell_surface_arrays(const State& s, vtu::Grid& g);

// summary.json: "eroded" counts and "added_mass" per part.
void add_shell_summary(const Model& m, const State& s, nlohmann::json& j);

}  // namespace legsim
