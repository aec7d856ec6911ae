// SPDX-License-Identifier: MIT
#pragma once
#include <span>
#include <string>
#include <vector>

#include "sim/drivetrain_spec.h"
#include "sim/flank_table.h"
#include "sim/gearbox_spec.h"
#include "sim/mesh_stiffness.h"
#include "sim/power_law.h"

/// The assembled drivetrain: immutable Model, Workspace, the one right-hand side and the
/// output/energy functions (STYLE.md §3.4–3.6). Conventions: sim/conventions.h.
namespace gearsim::sim {

/// Per-tooth deviations of one gear; an empty vector means zero (or 1 for scales).
/// Sizes, when given, equal the gear's tooth count.
struct ToothDeviations {
  std::vector<double> pitch_m;          ///< Cumulative pitch deviation along the LOA [m].
  std::vector<double> profile_slope_m;  ///< Profile slope f_Hα: e = f (u_own/2), u_own ∈ [−1, 1]
                                        ///< root → tip of this gear (sim/flank_table.h).
  std::vector<double> lead_slope_m;     ///< Lead deviation f_Hβ: e = f (y/b − 1/2).
  std::vector<double> wear_m;           ///< Uniform wear depth [m].
  std::vector<double> stiffness_scale;  ///< Multiplies the pair stiffness [-], >= 0.
  std::vector<double> width_loss;       ///< Fraction of face width without contact [-].
  /// Runout e of the gear centre, a vector of length e turning with the gear: its component
  /// along the LOA, e sin(θ + φ), enters as a deviation; the centre-distance change it causes,
  /// Δa = e cos(θ + φ − α_w), moves the start of contact (the mating tip) by Δa / sin α_w along
  /// the LOA, so the contact ratio and the double-contact share vary once per revolution, and
  /// widens the backlash along the LOA by 2 Δa sin α_w.
  double eccentricity_m{0.0};           ///< e [m].
  double eccentricity_phase_rad{0.0};   ///< φ [rad].
  /// Mass unbalance U = m r [kg m]: the rotating force U ω² (cos(θ + φ_u), sin(θ + φ_u)) on the
  /// gear body's lateral DOFs (x, y); the gear's body needs a bearing.
  double unbalance_kg_m{0.0};
  double unbalance_phase_rad{0.0};      ///< φ_u [rad].
  FlankTables flank;                    ///< Per-tooth roll × face tables (sim/flank_table.h).
};
/// What the fault layer fills for one mesh (zero by default = no fault).
struct MeshPerturbation {
  ToothDeviations pinion, wheel;
};

inline constexpr double kSignSmoothingRadS = 0.1;   ///< ω_ε of tanh(ω/ω_ε) [rad/s].
inline constexpr double kSlideSmoothingMS = 1e-2;   ///< v_ε for friction sign [m/s] (docs/model.md).

struct BodyElement {
  std::string name;
  double inertia_kg_m2{}, mass_kg{}, drag{};
  int lateral{-1};        ///< Index of x in q (y = lateral + 1); −1 = none.
  double speed_ratio{};   ///< Rigid-limit ω_body / ω_reference [-].
  double unbalance_kg_m{}, unbalance_phase_rad{};   ///< From MeshPerturbation (0 = none).
  int tilt{-1};           ///< Index of β_x in q (β_y = tilt + 1); −1 = no tilt DOFs.
  double tilt_inertia{};  ///< J_t [kg m²] of the tilts.
};
struct ShaftElement {
  std::string name;
  int from{}, to{};
  double k{}, c{}, preload_rad{};
};
struct MeshElement {
  std::string name;
  int pinion{}, wheel{};
  PairStiffnessCurve curve;
  std::vector<MeshSlice> slices;
  std::vector<double> slice_y_frac;   ///< Slice centre y/b [-].
  double rb1{}, rb2{}, rw1{}, rw2{}, pbt{}, proj{}, s_a{}, s_c{}, s_e{}, t1t2{};
  double backlash_loa_m{}, face_width_m{};
  int z1{}, z2{}, max_pairs{};
  double constant_k{}, k_mean{}, m_e{}, mu{};
  double damping_poly[4]{};
  double churn_coeff{}, churn_p{1.0};
  double sense{1.0};                  ///< +1, or −1 for a mirrored mesh (θ → −θ).
  std::vector<double> dev_p, dev_w, prof_p, prof_w, lead_p, lead_w, scale_p, scale_w, loss_p,
      loss_w;   ///< Per tooth, filled (zeros / ones) from MeshPerturbation.
  double ecc_p{}, ecc_p_phase{}, ecc_w{}, ecc_w_phase{};
  double alpha_w{}, inv_sin_alpha_w{};   ///< Working transverse pressure angle α_w, 1/sin α_w.
  double inv_pbt{}, inv_path{};           ///< 1/p_bt, 1/(s_E − s_A) [1/m].
  double damping_per_kz{};                ///< 2 √(k̄ m_e)/k̄: c/k per unit k_z of eq. (2) [s].
  /// Flank tables (sim/flank_table.h) resampled per slice: a tooth's table starts at offset
  /// flank_p[t] / flank_w[t] (−1 = none) in flank_dev / flank_contact, slice j at
  /// + j·flank_points; all empty and has_flank false when no tooth has a table.
  bool has_flank{false};
  int flank_points{};
  std::vector<int> flank_p, flank_w;
  std::vector<double> flank_dev, flank_contact;
};
struct BearingElement {
  std::string name;
  int body{}, lateral{};
  double coeff_um{}, exponent{};   ///< δ_r [µm] = coeff · R^exponent.
  PowerLaw force_law;              ///< R = (δ_r/coeff)^(1/exponent).
  double inv_coeff_m{};            ///< 1/(coeff · 1 µm) [1/m].
  double energy_factor{};          ///< 1/(1/exponent + 1): stored energy = R δ_r · this.
  double c{}, mu{}, d_m{};
  int tilt{-1};                    ///< The body's tilt index (−1 = none).
  double z{};                      ///< Axial position from the gear plane [m]: the bearing
                                   ///< moves by (x + z β_y, y − z β_x).
};
struct MotorElement {
  int body{-1};
  MotorModel model{MotorModel::kNone};
  double breakdown_torque_n_m{}, breakdown_slip_speed_rad_s{}, sync_rated_rad_s{}, torque_n_m{};
  std::vector<TablePoint> table;   ///< SI: x rad/s, y N m.
  SpeedProfileSpec speed;
};
struct LoadElement {
  int body{-1};
  LoadSpec spec;
};
/// A recorded channel's name and unit.
struct ChannelInfo {
  std::string name, unit;
};

/// Everything the RHS needs, fixed after Assemble(). Safe to share read-only.
struct Model {
  std::vector<BodyElement> bodies;
  std::vector<ShaftElement> shafts;
  std::vector<MeshElement> meshes;
  std::vector<BearingElement> bearings;
  MotorElement motor;
  LoadElement load;
  int num_q{};                        ///< Positions; the state has 2 num_q entries.
  int reference_body{};               ///< Motor body, else body 0.
  int test_mesh{};                    ///< Mesh whose shafts get markers.
  std::vector<int> recorded_bearings;
  std::vector<ChannelInfo> channels;  ///< EvalOutputs order.
  std::vector<double> x0;             ///< Static equilibrium at the t = 0 set point.
  double preload_pinion_torque_n_m{}; ///< Target T1 of the preload (0 = none).
  RigSpec spec;
  std::vector<std::string> warnings;
  int num_states() const { return 2 * num_q; }
};

/// Scratch for the RHS; made once by MakeWorkspace, not shared between threads.
struct Workspace {
  std::vector<double> force;      ///< Generalised forces (num_q).
  std::vector<double> xdot;       ///< For EvalOutputs.
  std::vector<double> pair_force; ///< Σ over meshes of max_pairs.
  std::vector<double> mesh_totals;    ///< Per mesh: force, δ, k, potential, dissipated.
  std::vector<double> bearing_totals; ///< Per bearing: radial force, potential, dissipated.
};

/// Validates the rig against the gearbox (messages carry `rigs[i]` paths), builds the
/// stiffness tables, resolves names to indices, solves the preload twist and the static
/// state. `perturbations` is empty or one per mesh. @throws InvalidInput.
Model Assemble(const GearboxSpec& gearbox, const RigSpec& rig,
               const std::vector<MeshPerturbation>& perturbations, const std::string& path);
Workspace MakeWorkspace(const Model& model);

/// ẋ = f(t, x): Lagrange's equations (8) for every element, eqs. (9)–(13). No allocation.
void EvalDerivatives(const Model& model, double t, std::span<const double> x,
                     std::span<double> xdot, Workspace& ws);

/// Diagnostic channels (model.channels order) at (t, x). Calls EvalDerivatives once.
void EvalOutputs(const Model& model, double t, std::span<const double> x, Workspace& ws,
                 std::span<double> out);

/// Energy accounting at (t, x) [J, W]; input = motor power, dissipated includes the brake.
struct EnergyRates {
  double stored_j{}, input_w{}, dissipated_w{};
};
EnergyRates EvalEnergy(const Model& model, double t, std::span<const double> x, Workspace& ws);

/// Static state at reference speed ω_ref (rigid kinematic speeds, zero accelerations); when
/// the motor torque depends on speed, the speed is solved instead. @throws SimulationError.
std::vector<double> StaticState(const Model& model, double reference_speed_rad_s);

/// Motor set point n_set(t) [rad/s] and the motor torque at (t, ω) [N m].
double SpeedSetPoint(const SpeedProfileSpec& p, double t_s);
double MotorTorque(const MotorElement& m, double t_s, double omega_rad_s);

}  // namespace gearsim::sim
