// SPDX-License-Identifier: MIT
#pragma once
#include <string>
#include <vector>

/// Per-tooth tables over the flank: roll position × face position (faults local along the
/// profile: pits, chipped tips, wear following sliding, reliefs, crowning, form deviations).
namespace gearsim::sim {

/// Optional flank tables of one gear's teeth. Tooth i with `tooth_table[i] = t >= 0` reads
/// table t; several teeth may share one table (a modification on every tooth is one table);
/// −1 = no table (that tooth costs nothing in the right-hand side).
///
/// Coordinates, each in the gear's *own* sense:
///   profile  u_own ∈ [−1, 1], linear in the gear's roll distance ρ along the line of action,
///            −1 at the start of its active profile (the root side), +1 at its tip contact.
///            In the mesh kernel (sim/drivetrain_model.cpp, EvalMesh) a pair at s has
///              u = (2s − s_A − s_E) / (s_E − s_A),   s from T1 towards T2,
///            which runs root → tip of the *pinion* as s grows: u_own = u for the pinion,
///            u_own = −u for the wheel (A is the wheel's tip contact, E its start of active
///            profile). Nodes u_k = −1 + 2k/(n_u − 1), linear interpolation between them.
///            On a `constant_stiffness` mesh (sim::MeshSpec) the kernel's path is one base
///            pitch from A, so u maps onto that artificial path instead.
///   face     n_y uniform cells across the common face width, cell c covering
///            y/b ∈ [c/n_y, (c+1)/n_y] (y from the front face, as the lead slope and the
///            slices). Assemble gives slice j the cell that contains the slice centre; with
///            n_y equal to the number of slices (what faults/ builds) slice j reads cell j.
///
/// Values per (table, cell, node):
///   deviation_m  e [m] along the line of action, material removed = positive: it adds to
///                the pair's deviation and so reduces the deflection d = δ − e.
///   contact      a factor in [0, 1] on the pair stiffness (and its stiffness-proportional
///                damping) of that slice: the fraction of the slice's contact width that
///                carries load, or a stiffness ratio (1 = full contact; 0 = none).
/// Storage: row-major (table, cell, node); sizes num_tables · n_y · n_u.
struct FlankTables {
  int profile_points{0};              ///< n_u [-], >= 2 when any table exists.
  int face_cells{0};                  ///< n_y [-], >= 1 when any table exists.
  std::vector<int> tooth_table{};     ///< (teeth) table per tooth, −1 = none; empty = none.
  std::vector<double> deviation_m{};  ///< (tables, n_y, n_u) e [m].
  std::vector<double> contact{};      ///< (tables, n_y, n_u) [-], in [0, 1].

  bool operator==(const FlankTables&) const = default;
  bool empty() const { return deviation_m.empty(); }
  int num_tables() const {
    return profile_points * face_cells > 0
               ? static_cast<int>(deviation_m.size()) / (profile_points * face_cells)
               : 0;
  }
};

/// Node k of n_u profile nodes: u_k = −1 + 2k/(n_u − 1).
inline double ProfileNode(int k, int n_u) { return -1.0 + 2.0 * k / (n_u - 1); }

/// Linear interpolation of one row of n_u node values at u_own (clamped to [−1, 1]).
/// Pure, no allocation (called in the right-hand side). @pre n_u >= 2.
inline double InterpolateProfile(const double* row, int n_u, double u_own) {
  double x = 0.5 * (u_own + 1.0) * (n_u - 1);
  x = x < 0.0 ? 0.0 : (x > n_u - 1 ? n_u - 1 : x);
  int i = static_cast<int>(x);
  if (i > n_u - 2) i = n_u - 2;
  const double w = x - i;
  return row[i] + w * (row[i + 1] - row[i]);
}

/// Checks sizes (one table index per tooth, −1…tables−1; both arrays tables · n_y · n_u),
/// finite deviations and contact factors in [0, 1]. Messages name `path`.
/// @throws InvalidInput.
void Validate(const FlankTables& tables, int teeth, const std::string& path);

}  // namespace gearsim::sim
