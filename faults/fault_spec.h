// SPDX-License-Identifier: MIT
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "common/serialize.h"
#include "common/units.h"

/// Physical fault descriptions in user units (a fault list in YAML, `schema: gearsim.faults/1`).
/// Each fault names its gear as `<pair>.pinion` or `<pair>.wheel` and the teeth it affects
/// (tooth 0 is the tooth at the gear's once-per-revolution marker). faults/perturbation.h turns
/// them into sim::MeshPerturbation data; nothing here touches the solver.
namespace gearsim::faults {

enum class FaultType {
  kPitch,         ///< per-tooth pitch deviations: ISO 1328 grade (seeded) or an explicit list
  kProfileSlope,  ///< profile slope deviation f_Hα on the listed teeth (all when none listed)
  kLeadSlope,     ///< lead slope deviation f_Hβ / misalignment across the face
  kCrack,         ///< root crack: depth, angle, extent across the face
  kChip,          ///< chipped tooth: fraction of the face width lost
  kBrokenTooth,   ///< the whole tooth lost: no contact
  kWear,          ///< wear depth: uniform, or following sliding × load (Archard)
  kEccentricity,  ///< gear runout: the centre moves with rotation (once-per-rev modulation)
  kSpall,         ///< pit on the flank: centre, length along the profile, width, depth
  kProfileForm,   ///< profile form deviation f_fα (convex) and/or waviness along the profile
  kTipRelief,     ///< tip relief C_α over a roll length from the tip (linear or parabolic)
  kRootRelief,    ///< root relief from the start of the active profile
  kCrowning,      ///< lead crowning C_β, parabolic across the face
  kUnbalance,     ///< mass unbalance U = m r of the gear: a force U ω² turning with it
};
inline constexpr EnumName<FaultType> kFaultTypeNames[] = {
    {FaultType::kPitch, "pitch"},          {FaultType::kProfileSlope, "profile_slope"},
    {FaultType::kLeadSlope, "lead_slope"}, {FaultType::kCrack, "crack"},
    {FaultType::kChip, "chip"},            {FaultType::kBrokenTooth, "broken_tooth"},
    {FaultType::kWear, "wear"},            {FaultType::kEccentricity, "eccentricity"},
    {FaultType::kSpall, "spall"},          {FaultType::kProfileForm, "profile_form"},
    {FaultType::kTipRelief, "tip_relief"}, {FaultType::kRootRelief, "root_relief"},
    {FaultType::kCrowning, "crowning"},    {FaultType::kUnbalance, "unbalance"}};

/// Shape of wear (uniform | archard) and of a relief (linear | parabolic).
enum class FaultShape { kUniform, kArchard, kLinear, kParabolic };
inline constexpr EnumName<FaultShape> kFaultShapeNames[] = {
    {FaultShape::kUniform, "uniform"}, {FaultShape::kArchard, "archard"},
    {FaultShape::kLinear, "linear"},   {FaultShape::kParabolic, "parabolic"}};

enum class Iso1328EditionName { k1995, k2013 };
inline constexpr EnumName<Iso1328EditionName> kEditionNames[] = {
    {Iso1328EditionName::k1995, "iso1328-1995"}, {Iso1328EditionName::k2013, "iso1328-2013"}};

/// Gram-millimetre, the unit of residual unbalance in ISO 1940-1 → kg m.
inline constexpr units::Unit kGMm{1e-6, "g mm"};

/// One fault. Which fields a type uses is listed per field; the others must stay at their
/// defaults (Validate says so by name).
struct FaultSpec {
  FaultType type{FaultType::kPitch};
  std::string gear{};               ///< "<pair>.pinion" or "<pair>.wheel".
  std::vector<int> teeth{};         ///< Affected teeth, 0…z−1 (crack, chip, broken, spall:
                                    ///< required; the others: all teeth when empty).

  // pitch
  int grade{0};                     ///< ISO 1328 grade; 0 with `single_pitch_um` = explicit.
  Iso1328EditionName edition{Iso1328EditionName::k1995};
  int seed{1};                      ///< RNG seed of the pitch draw (recorded in the label).
  double single_utilisation{1.0};   ///< max |f_p| / f_pt [-], (0, 1].
  double total_utilisation{1.0};    ///< F_p / F_p,tol [-], (0, 1].
  std::vector<double> single_pitch_m{};///< Explicit single pitch deviations, one per tooth [m].

  // profile_slope, lead_slope, wear, eccentricity, profile_form, reliefs, crowning
  double amount_m{0.0};             ///< f_Hα, f_Hβ, wear depth (max for archard), runout, f_fα,
                                    ///< C_α or C_β [m].
  double phase_rad{0.0};            ///< eccentricity, waviness or unbalance phase φ [rad].
  FaultShape shape{FaultShape::kUniform};  ///< wear: uniform|archard; relief: linear|parabolic.

  // crack
  double depth_m{0.0};              ///< Crack depth q [m].
  double angle_rad{45.0 * units::kDeg};  ///< Crack angle υ [rad].
  double extent{1.0};               ///< Fraction of the face width cracked [-], (0, 1].

  // chip
  double width_fraction{0.0};       ///< Fraction of the face width lost [-], [0, 1].
  double height_fraction{1.0};      ///< Fraction of the tooth height lost from the tip [-].

  // spall (pit)
  double center_diameter_m{0.0};    ///< Diameter of the pit centre on the flank [m].
  double face_center_fraction{0.5}; ///< Pit centre across the face, y/b [-], [0, 1].
  double length_m{0.0};             ///< Pit length along the profile (flank arc) [m].
  double width_m{0.0};              ///< Pit width across the face [m].
  double pit_depth_m{0.0};          ///< Pit depth [m].

  // tip_relief, root_relief
  double roll_length_m{0.0};        ///< Relief length along the line of action [m].

  // profile_form
  double waviness_m{0.0};           ///< Waviness amplitude [m], >= 0.
  double waves{0.0};                ///< Waves over the active profile [-].

  // unbalance
  double unbalance_kg_m{0.0};       ///< U = m r [kg m] (YAML in g mm, the unit of ISO 1940-1).

  bool operator==(const FaultSpec&) const = default;

  template <class A>
  void Serialize(A& a) {
    a.Visit("type", type, kFaultTypeNames);
    a.Visit("gear", gear);
    a.Optional("teeth", teeth);
    a.Optional("grade", grade);
    a.Optional("edition", edition, kEditionNames);
    a.Optional("seed", seed);
    a.Optional("single_utilisation", single_utilisation);
    a.Optional("total_utilisation", total_utilisation);
    a.Optional("single_pitch_um", single_pitch_m, units::kUm);
    a.Optional("amount_um", amount_m, units::kUm);
    a.Optional("phase_deg", phase_rad, units::kDeg);
    a.Optional("depth_mm", depth_m, units::kMm);
    a.Optional("angle_deg", angle_rad, units::kDeg);
    a.Optional("extent", extent);
    a.Optional("width_fraction", width_fraction);
    a.Optional("height_fraction", height_fraction);
    a.Optional("shape", shape, kFaultShapeNames);
    a.Optional("center_diameter_mm", center_diameter_m, units::kMm);
    a.Optional("face_center_fraction", face_center_fraction);
    a.Optional("length_mm", length_m, units::kMm);
    a.Optional("width_mm", width_m, units::kMm);
    a.Optional("depth_um", pit_depth_m, units::kUm);
    a.Optional("roll_length_mm", roll_length_m, units::kMm);
    a.Optional("waviness_um", waviness_m, units::kUm);
    a.Optional("waves", waves);
    a.Optional("unbalance_g_mm", unbalance_kg_m, kGMm);
  }
};

/// The schema key of a fault file.
inline constexpr const char* kFaultsSchema = "gearsim.faults/1";

/// A fault list: a separate file, or the `faults:` of a simulation file.
struct FaultList {
  std::string schema{kFaultsSchema};
  std::vector<FaultSpec> faults{};

  bool operator==(const FaultList&) const = default;

  template <class A>
  void Serialize(A& a) {
    a.Visit("schema", schema);
    a.Optional("faults", faults);
  }
};

}  // namespace gearsim::faults
