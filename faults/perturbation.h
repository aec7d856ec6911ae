// SPDX-License-Identifier: MIT
#pragma once
#include <map>
#include <string>
#include <vector>

#include "faults/fault_spec.h"
#include "sim/drivetrain_model.h"
#include "sim/gearbox_spec.h"

namespace gearsim::faults {

/// Perturbations per gear pair name, plus the canonical labels of the faults that made them.
struct FaultedPairs {
  std::map<std::string, sim::MeshPerturbation> by_pair;  ///< Only pairs with a fault.
  std::vector<std::string> labels;                       ///< One per fault; {"healthy"} if none.
};

/// Checks every fault against the gearbox: known type, gear `<pair>.pinion|wheel` of an
/// existing pair, teeth in 0…z−1, sizes >= 0, crack inside the model's range, fields that the
/// type does not use left at their defaults. Paths read `faults[i].<key>`.
/// @throws InvalidInput.
void Validate(const FaultList& list, const sim::GearboxSpec& gearbox);

/// Turns the faults into per-tooth perturbation data (pure; no solver involved):
///  - pitch: ISO 1328 draw (GeneratePitchDeviations) or the explicit list; the cumulative
///    deviation F_p,k on the reference circle becomes e_k = F_p,k cos αt along the line of
///    action (physics.md §3.4); positive = the tooth lags = material missing on the drive flank.
///  - profile_slope / lead_slope: f_Hα, f_Hβ on the listed teeth (all when none listed).
///  - crack: a flank table (faults/flank_faults.h) whose contact factor on the cracked face
///    fraction y/b ∈ [0, extent] is c_cracked/c of the potential-energy pair stiffness with
///    Tian's cracked section (ToothCrack), at each roll position (lower towards the tip).
///  - chip: a flank table without contact above the chipped tip diameter on the chipped face
///    fraction; broken_tooth: contact-width loss 1 (no contact).
///  - wear: uniform depth on the listed teeth, or (shape: archard) a flank table ∝ |ζ|·load;
///    eccentricity: runout amplitude and phase.
///  - spall, profile_form, tip_relief, root_relief, crowning: flank tables
///    (faults/flank_faults.h; docs/faults.md). Teeth that share the same faults share a table.
/// A fault of zero severity yields exactly the healthy values (0 deviations, scale 1, loss 0).
FaultedPairs ToPerturbations(const FaultList& list, const sim::GearboxSpec& gearbox);

/// The canonical label of one fault: type, gear, teeth and its severity parameters in user
/// units, e.g. "crack gear=test.pinion teeth=[3] depth_mm=1.5 angle_deg=45 extent=1".
std::string Label(const FaultSpec& fault);

/// The perturbations in the order of the rig's meshes (empty MeshPerturbation where none).
std::vector<sim::MeshPerturbation> ForRig(const FaultedPairs& faulted, const sim::RigSpec& rig);

}  // namespace gearsim::faults
