// SPDX-License-Identifier: MIT
#include "faults/perturbation.h"

#include <cmath>
#include <set>

#include "common/check.h"
#include "faults/flank_faults.h"
#include "faults/iso1328.h"
#include "sim/gear_geometry.h"
#include "sim/tooth_stiffness.h"

namespace gearsim::faults {
namespace {

using units::kDeg;
using units::kMm;
using units::kUm;

struct GearRef {
  std::size_t pair{};
  bool pinion{true};
};

// "<pair>.pinion" / "<pair>.wheel" → pair index and member
GearRef ResolveGear(const std::string& gear, const sim::GearboxSpec& box, const std::string& path) {
  const std::size_t dot = gear.rfind('.');
  const std::string pair = dot == std::string::npos ? gear : gear.substr(0, dot);
  const std::string member = dot == std::string::npos ? "" : gear.substr(dot + 1);
  GEARSIM_CHECK_FIELD(member == "pinion" || member == "wheel", path, "gear", gear, "",
                      "must be '<pair>.pinion' or '<pair>.wheel'");
  std::string names;
  for (std::size_t i = 0; i < box.pairs.size(); ++i) {
    if (box.pairs[i].name == pair) return {i, member == "pinion"};
    names += (i ? ", " : "") + box.pairs[i].name;
  }
  throw InvalidInput(JoinPath(path, "gear"), ValueText(gear), "",
                     StrCat("unknown gear pair '", pair, "'; pairs: ", names));
}

const sim::GearSpec& GearOf(const sim::GearboxSpec& box, GearRef g) {
  return g.pinion ? box.pairs[g.pair].pinion : box.pairs[g.pair].wheel;
}

bool UsesTeeth(FaultType t) {
  return t != FaultType::kPitch && t != FaultType::kEccentricity && t != FaultType::kUnbalance;
}
bool NeedsTeeth(FaultType t) {
  return t == FaultType::kCrack || t == FaultType::kChip || t == FaultType::kBrokenTooth ||
         t == FaultType::kSpall;
}
bool IsRelief(FaultType t) { return t == FaultType::kTipRelief || t == FaultType::kRootRelief; }

std::string_view ShapeName(FaultShape s) {
  return NameOf(s, std::span<const EnumName<FaultShape>>(kFaultShapeNames));
}

// diameter [m] of the point at u_own on the gear's active flank
double DiameterAt(const FlankFrame& frame, double u_own) { return 2.0 * frame.RadiusAt(u_own); }

// a field the fault type does not use must keep its default
template <class T>
void Unused(bool used, const T& value, const T& fallback, const std::string& path, const char* key,
            const std::string& value_text, const char* unit, FaultType type) {
  if (!used && !(value == fallback)) {
    throw InvalidInput(JoinPath(path, key), value_text, unit,
                       StrCat("is not a parameter of the fault type '",
                              NameOf(type, std::span<const EnumName<FaultType>>(kFaultTypeNames)),
                              "'"));
  }
}

void ValidateFault(const FaultSpec& f, const sim::GearboxSpec& box, const std::string& path) {
  const GearRef ref = ResolveGear(f.gear, box, path);
  const sim::GearSpec& gear = GearOf(box, ref);
  const int z = gear.teeth;
  std::set<int> seen;
  for (std::size_t i = 0; i < f.teeth.size(); ++i) {
    const std::string tpath = StrCat(path, ".teeth[", i, "]");
    GEARSIM_CHECK_FIELD(f.teeth[i] >= 0 && f.teeth[i] < z, "", tpath.c_str(), f.teeth[i], "",
                        StrCat("tooth numbers of ", f.gear, " are 0…", z - 1));
    GEARSIM_CHECK_FIELD(seen.insert(f.teeth[i]).second, "", tpath.c_str(), f.teeth[i], "",
                        "listed twice");
  }
  if (NeedsTeeth(f.type)) {
    GEARSIM_CHECK_FIELD(!f.teeth.empty(), path, "teeth", std::string("[]"), "",
                        "name the damaged tooth or teeth");
  }
  const FaultType t = f.type;
  const FaultSpec d{};
  Unused(UsesTeeth(t), f.teeth, d.teeth, path, "teeth", "(a list)", "", t);
  Unused(t == FaultType::kPitch, f.grade, d.grade, path, "grade", ValueText(f.grade), "", t);
  Unused(t == FaultType::kPitch, f.edition, d.edition, path, "edition", "(set)", "", t);
  Unused(t == FaultType::kPitch, f.seed, d.seed, path, "seed", ValueText(f.seed), "", t);
  Unused(t == FaultType::kPitch, f.single_utilisation, d.single_utilisation, path,
         "single_utilisation", ValueText(f.single_utilisation), "", t);
  Unused(t == FaultType::kPitch, f.total_utilisation, d.total_utilisation, path,
         "total_utilisation", ValueText(f.total_utilisation), "", t);
  Unused(t == FaultType::kPitch, f.single_pitch_m, d.single_pitch_m, path, "single_pitch_um",
         "(a list)", "um", t);
  const bool amount = t == FaultType::kProfileSlope || t == FaultType::kLeadSlope ||
                      t == FaultType::kWear || t == FaultType::kEccentricity ||
                      t == FaultType::kProfileForm || IsRelief(t) || t == FaultType::kCrowning;
  Unused(amount, f.amount_m, d.amount_m, path, "amount_um", ValueText(f.amount_m / kUm), "um", t);
  Unused(t == FaultType::kEccentricity || t == FaultType::kProfileForm ||
             t == FaultType::kUnbalance,
         f.phase_rad, d.phase_rad,
         path, "phase_deg", ValueText(f.phase_rad / kDeg), "deg", t);
  Unused(t == FaultType::kWear || IsRelief(t), f.shape, d.shape, path, "shape",
         ValueText(std::string(ShapeName(f.shape))), "", t);
  const bool spall = t == FaultType::kSpall;
  Unused(spall, f.center_diameter_m, d.center_diameter_m, path, "center_diameter_mm",
         ValueText(f.center_diameter_m / kMm), "mm", t);
  Unused(spall, f.face_center_fraction, d.face_center_fraction, path, "face_center_fraction",
         ValueText(f.face_center_fraction), "", t);
  Unused(spall, f.length_m, d.length_m, path, "length_mm", ValueText(f.length_m / kMm), "mm", t);
  Unused(spall, f.width_m, d.width_m, path, "width_mm", ValueText(f.width_m / kMm), "mm", t);
  Unused(spall, f.pit_depth_m, d.pit_depth_m, path, "depth_um", ValueText(f.pit_depth_m / kUm),
         "um", t);
  Unused(t == FaultType::kChip, f.height_fraction, d.height_fraction, path, "height_fraction",
         ValueText(f.height_fraction), "", t);
  Unused(IsRelief(t), f.roll_length_m, d.roll_length_m, path, "roll_length_mm",
         ValueText(f.roll_length_m / kMm), "mm", t);
  Unused(t == FaultType::kProfileForm, f.waviness_m, d.waviness_m, path, "waviness_um",
         ValueText(f.waviness_m / kUm), "um", t);
  Unused(t == FaultType::kProfileForm, f.waves, d.waves, path, "waves", ValueText(f.waves), "", t);
  Unused(t == FaultType::kCrack, f.depth_m, d.depth_m, path, "depth_mm",
         ValueText(f.depth_m / kMm), "mm", t);
  Unused(t == FaultType::kCrack, f.angle_rad, d.angle_rad, path, "angle_deg",
         ValueText(f.angle_rad / kDeg), "deg", t);
  Unused(t == FaultType::kCrack, f.extent, d.extent, path, "extent", ValueText(f.extent), "", t);
  Unused(t == FaultType::kChip, f.width_fraction, d.width_fraction, path, "width_fraction",
         ValueText(f.width_fraction), "", t);
  Unused(t == FaultType::kUnbalance, f.unbalance_kg_m, d.unbalance_kg_m, path, "unbalance_g_mm",
         ValueText(f.unbalance_kg_m / kGMm.factor), "g mm", t);

  switch (t) {
    case FaultType::kPitch:
      if (f.single_pitch_m.empty()) {
        GEARSIM_CHECK_FIELD(f.grade >= 1 && f.grade <= 12, path, "grade", f.grade, "",
                            "an ISO 1328 grade 1…12 (or an explicit single_pitch_um list)");
      } else {
        GEARSIM_CHECK_FIELD(f.grade == 0, path, "grade", f.grade, "",
                            "give either a grade or single_pitch_um, not both");
        GEARSIM_CHECK_FIELD(static_cast<int>(f.single_pitch_m.size()) == z, path,
                            "single_pitch_um", static_cast<int>(f.single_pitch_m.size()), "values",
                            StrCat("needs one value per tooth (", z, ")"));
      }
      GEARSIM_CHECK_FIELD(f.seed >= 0, path, "seed", f.seed, "", "must be >= 0");
      break;
    case FaultType::kUnbalance:
      GEARSIM_CHECK_FIELD(f.unbalance_kg_m >= 0.0, path, "unbalance_g_mm",
                          f.unbalance_kg_m / kGMm.factor, "g mm",
                          "must be >= 0 (use phase_deg for the direction)");
      break;
    case FaultType::kWear:
      GEARSIM_CHECK_FIELD(f.amount_m >= 0.0, path, "amount_um", f.amount_m / kUm, "um",
                          "wear depth must be >= 0");
      GEARSIM_CHECK_FIELD(f.shape == FaultShape::kUniform || f.shape == FaultShape::kArchard, path,
                          "shape", std::string(ShapeName(f.shape)), "",
                          "a wear shape is uniform or archard");
      break;
    case FaultType::kSpall: {
      GEARSIM_CHECK_FIELD(f.pit_depth_m >= 0.0, path, "depth_um", f.pit_depth_m / kUm, "um",
                          "must be >= 0");
      GEARSIM_CHECK_FIELD(f.length_m >= 0.0, path, "length_mm", f.length_m / kMm, "mm",
                          "must be >= 0");
      GEARSIM_CHECK_FIELD(f.width_m >= 0.0, path, "width_mm", f.width_m / kMm, "mm",
                          "must be >= 0");
      GEARSIM_CHECK_FIELD(f.face_center_fraction >= 0.0 && f.face_center_fraction <= 1.0, path,
                          "face_center_fraction", f.face_center_fraction, "",
                          "the pit centre must lie on the face: y/b in [0, 1]");
      const FlankFrame frame = MakeFlankFrame(box.pairs[ref.pair], ref.pinion);
      const double d_lo = DiameterAt(frame, -1.0), d_hi = DiameterAt(frame, 1.0);
      GEARSIM_CHECK_FIELD(f.center_diameter_m >= d_lo && f.center_diameter_m <= d_hi, path,
                          "center_diameter_mm", f.center_diameter_m / kMm, "mm",
                          StrCat("the pit centre must lie on the active flank of ", f.gear, ": ",
                                 FormatNumber(d_lo / kMm), "…", FormatNumber(d_hi / kMm),
                                 " mm"));
      break;
    }
    case FaultType::kProfileForm:
      GEARSIM_CHECK_FIELD(f.waviness_m >= 0.0, path, "waviness_um", f.waviness_m / kUm, "um",
                          "must be >= 0 (phase_deg sets the sign)");
      GEARSIM_CHECK_FIELD(f.waves >= 0.0, path, "waves", f.waves, "", "must be >= 0");
      GEARSIM_CHECK_FIELD(f.waviness_m == 0.0 || f.waves > 0.0, path, "waves", f.waves, "",
                          "waviness needs the number of waves over the active profile (> 0)");
      break;
    case FaultType::kTipRelief:
    case FaultType::kRootRelief: {
      GEARSIM_CHECK_FIELD(f.amount_m >= 0.0, path, "amount_um", f.amount_m / kUm, "um",
                          "relief amount must be >= 0");
      GEARSIM_CHECK_FIELD(f.shape == FaultShape::kLinear || f.shape == FaultShape::kParabolic,
                          path, "shape", std::string(ShapeName(f.shape)), "",
                          "a relief shape is linear or parabolic");
      const double g_alpha = sim::ComputeGeometry(box.pairs[ref.pair], "").path_of_contact_m;
      GEARSIM_CHECK_FIELD(f.roll_length_m > 0.0 || f.amount_m == 0.0, path, "roll_length_mm",
                          f.roll_length_m / kMm, "mm", "must be > 0");
      GEARSIM_CHECK_FIELD(f.roll_length_m <= g_alpha, path, "roll_length_mm",
                          f.roll_length_m / kMm, "mm",
                          StrCat("longer than the path of contact (", FormatNumber(g_alpha / kMm),
                                 " mm)"));
      break;
    }
    case FaultType::kCrowning:
      GEARSIM_CHECK_FIELD(f.amount_m >= 0.0, path, "amount_um", f.amount_m / kUm, "um",
                          "crowning amount must be >= 0");
      break;
    case FaultType::kEccentricity:
      GEARSIM_CHECK_FIELD(f.amount_m >= 0.0, path, "amount_um", f.amount_m / kUm, "um",
                          "runout amplitude must be >= 0 (use phase_deg for the direction)");
      break;
    case FaultType::kCrack: {
      GEARSIM_CHECK_FIELD(f.depth_m >= 0.0, path, "depth_mm", f.depth_m / kMm, "mm",
                          "must be >= 0");
      GEARSIM_CHECK_FIELD(f.angle_rad > 0.0 && f.angle_rad < 90.0 * kDeg, path, "angle_deg",
                          f.angle_rad / kDeg, "deg", "must be in (0, 90) deg");
      GEARSIM_CHECK_FIELD(f.extent > 0.0 && f.extent <= 1.0, path, "extent", f.extent, "",
                          "must be in (0, 1]");
      const sim::PairGeometry g = sim::ComputeGeometry(box.pairs[ref.pair], "");
      const double limit = sim::MaxCrackDepth(ref.pinion ? g.pinion : g.wheel, f.angle_rad);
      GEARSIM_CHECK_FIELD(f.depth_m < limit, path, "depth_mm", f.depth_m / kMm, "mm",
                          StrCat("crack deeper than the tooth allows: its tip passes the centre "
                                 "line at ", FormatNumber(limit / kMm), " mm for this angle"));
      break;
    }
    case FaultType::kChip:
      GEARSIM_CHECK_FIELD(f.width_fraction >= 0.0 && f.width_fraction <= 1.0, path,
                          "width_fraction", f.width_fraction, "", "must be in [0, 1]");
      GEARSIM_CHECK_FIELD(f.height_fraction >= 0.0 && f.height_fraction <= 1.0, path,
                          "height_fraction", f.height_fraction, "", "must be in [0, 1]");
      break;
    case FaultType::kProfileSlope:
    case FaultType::kLeadSlope:
    case FaultType::kBrokenTooth:
      break;
  }
}

// the teeth a fault applies to: the list, or every tooth
std::vector<int> TeethOf(const FaultSpec& f, int z) {
  if (!f.teeth.empty()) return f.teeth;
  std::vector<int> all(z);
  for (int i = 0; i < z; ++i) all[i] = i;
  return all;
}

std::vector<double>& Sized(std::vector<double>& v, int z, double fill) {
  if (v.empty()) v.assign(z, fill);
  return v;
}

// one gear's flank tables while faults are added: teeth that shared a table before a fault
// share the new one too, so a modification on every tooth stays one table
struct GearFlank {
  FlankFrame frame;
  std::vector<FlankGrid> grids;
  std::vector<int> tooth;  // grid per tooth, −1 = none
};

void AddToTeeth(GearFlank& gf, const std::vector<int>& teeth, const FaultSpec& f) {
  std::map<int, int> made;  // grid before → grid after this fault
  for (int t : teeth) {
    const int before = gf.tooth[t];
    auto it = made.find(before);
    if (it == made.end()) {
      FlankGrid g = before >= 0 ? gf.grids[before] : NeutralGrid(gf.frame.face_cells);
      AddFlankFault(f, gf.frame, g);
      gf.grids.push_back(std::move(g));
      it = made.emplace(before, static_cast<int>(gf.grids.size()) - 1).first;
    }
    gf.tooth[t] = it->second;
  }
}

// the grids still in use, numbered in tooth order
sim::FlankTables Finish(const GearFlank& gf) {
  sim::FlankTables t{.profile_points = kFlankProfilePoints,
                     .face_cells = gf.frame.face_cells,
                     .tooth_table = std::vector<int>(gf.tooth.size(), -1)};
  std::map<int, int> index;
  for (std::size_t i = 0; i < gf.tooth.size(); ++i) {
    const int g = gf.tooth[i];
    if (g < 0) continue;
    auto it = index.find(g);
    if (it == index.end()) {
      it = index.emplace(g, static_cast<int>(index.size())).first;
      const FlankGrid& grid = gf.grids[g];
      t.deviation_m.insert(t.deviation_m.end(), grid.deviation_m.begin(), grid.deviation_m.end());
      t.contact.insert(t.contact.end(), grid.contact.begin(), grid.contact.end());
    }
    t.tooth_table[i] = it->second;
  }
  return t;
}

}  // namespace

void Validate(const FaultList& list, const sim::GearboxSpec& gearbox) {
  GEARSIM_CHECK_FIELD(list.schema == kFaultsSchema, "", "schema", list.schema, "",
                      StrCat("unsupported schema; expected '", kFaultsSchema, "'"));
  for (std::size_t i = 0; i < list.faults.size(); ++i) {
    ValidateFault(list.faults[i], gearbox, StrCat("faults[", i, "]"));
  }
}

FaultedPairs ToPerturbations(const FaultList& list, const sim::GearboxSpec& gearbox) {
  Validate(list, gearbox);
  FaultedPairs out;
  std::map<std::pair<std::size_t, bool>, GearFlank> flanks;  // (pair, pinion) → tables
  for (const FaultSpec& f : list.faults) {
    const GearRef ref = ResolveGear(f.gear, gearbox, "");
    const sim::GearPairSpec& pair = gearbox.pairs[ref.pair];
    const sim::GearSpec& gear = GearOf(gearbox, ref);
    const int z = gear.teeth;
    sim::MeshPerturbation& mp = out.by_pair[pair.name];
    sim::ToothDeviations& dev = ref.pinion ? mp.pinion : mp.wheel;
    out.labels.push_back(Label(f));
    if (IsFlankFault(f)) {
      auto it = flanks.find({ref.pair, ref.pinion});
      if (it == flanks.end()) {
        GearFlank gf{MakeFlankFrame(pair, ref.pinion), {}, std::vector<int>(z, -1)};
        it = flanks.emplace(std::make_pair(ref.pair, ref.pinion), std::move(gf)).first;
      }
      AddToTeeth(it->second, TeethOf(f, z), f);
      continue;
    }
    switch (f.type) {
      case FaultType::kPitch: {
        const sim::PairGeometry g = sim::ComputeGeometry(pair, "");
        PitchDeviations p;
        if (f.single_pitch_m.empty()) {
          const double d = (ref.pinion ? g.pinion : g.wheel).reference_diameter_m;
          const Iso1328Tolerances tol =
              Iso1328(f.grade, d, pair.module_m, gear.face_width_m,
                      f.edition == Iso1328EditionName::k1995 ? Iso1328Edition::k1995
                                                             : Iso1328Edition::k2013);
          p = GeneratePitchDeviations(z, tol, static_cast<std::uint64_t>(f.seed),
                                      f.single_utilisation, f.total_utilisation);
        } else {
          p = PitchDeviationsFromSingles(f.single_pitch_m, "faults");
        }
        // tooth 0 is the reference tooth: its cumulative deviation is F_p,0 = f_p,0 relative
        // to the marker, the others follow; projected on the line of action with cos αt
        auto& pitch = Sized(dev.pitch_m, z, 0.0);
        for (int k = 0; k < z; ++k) {
          pitch[k] += p.cumulative_m[k] * std::cos(g.transverse_pressure_angle_rad);
        }
        break;
      }
      case FaultType::kProfileSlope:
        for (int k : TeethOf(f, z)) Sized(dev.profile_slope_m, z, 0.0)[k] += f.amount_m;
        break;
      case FaultType::kLeadSlope:
        for (int k : TeethOf(f, z)) Sized(dev.lead_slope_m, z, 0.0)[k] += f.amount_m;
        break;
      case FaultType::kWear:  // uniform (archard: a flank table)
        for (int k : TeethOf(f, z)) Sized(dev.wear_m, z, 0.0)[k] += f.amount_m;
        break;
      case FaultType::kChip:  // zero severity (otherwise a flank table)
      case FaultType::kCrack:
      case FaultType::kSpall:
      case FaultType::kProfileForm:
      case FaultType::kTipRelief:
      case FaultType::kRootRelief:
      case FaultType::kCrowning:
        break;
      case FaultType::kBrokenTooth:
        for (int k : f.teeth) Sized(dev.width_loss, z, 0.0)[k] = 1.0;
        break;
      case FaultType::kEccentricity:
        dev.eccentricity_m = f.amount_m;
        dev.eccentricity_phase_rad = f.phase_rad;
        break;
      case FaultType::kUnbalance:
        dev.unbalance_kg_m = f.unbalance_kg_m;
        dev.unbalance_phase_rad = f.phase_rad;
        break;
    }
  }
  for (const auto& [key, gf] : flanks) {
    sim::MeshPerturbation& mp = out.by_pair[gearbox.pairs[key.first].name];
    (key.second ? mp.pinion : mp.wheel).flank = Finish(gf);
  }
  if (out.labels.empty()) out.labels.push_back("healthy");
  return out;
}

std::string Label(const FaultSpec& f) {
  std::string s(NameOf(f.type, std::span<const EnumName<FaultType>>(kFaultTypeNames)));
  s += " gear=" + f.gear;
  if (!f.teeth.empty()) {
    s += " teeth=[";
    for (std::size_t i = 0; i < f.teeth.size(); ++i) {
      if (i > 0) s += ',';
      s += std::to_string(f.teeth[i]);
    }
    s += "]";
  }
  auto num = [&](const char* key, double v) { s += StrCat(" ", key, "=", FormatNumber(v)); };
  switch (f.type) {
    case FaultType::kPitch:
      if (f.single_pitch_m.empty()) {
        s += StrCat(" grade=", f.grade, " edition=",
                    NameOf(f.edition, std::span<const EnumName<Iso1328EditionName>>(kEditionNames)),
                    " seed=", f.seed);
        num("single_utilisation", f.single_utilisation);
        num("total_utilisation", f.total_utilisation);
      } else {
        s += " single_pitch_um=[";
        for (std::size_t i = 0; i < f.single_pitch_m.size(); ++i) {
          if (i > 0) s += ',';
          s += FormatNumber(f.single_pitch_m[i] / kUm);
        }
        s += "]";
      }
      break;
    case FaultType::kProfileSlope:
    case FaultType::kLeadSlope:
    case FaultType::kCrowning:
      num("amount_um", f.amount_m / kUm);
      break;
    case FaultType::kWear:
      num("amount_um", f.amount_m / kUm);
      if (f.shape != FaultShape::kUniform) s += StrCat(" shape=", ShapeName(f.shape));
      break;
    case FaultType::kSpall:
      num("center_diameter_mm", f.center_diameter_m / kMm);
      num("face_center_fraction", f.face_center_fraction);
      num("length_mm", f.length_m / kMm);
      num("width_mm", f.width_m / kMm);
      num("depth_um", f.pit_depth_m / kUm);
      break;
    case FaultType::kProfileForm:
      num("amount_um", f.amount_m / kUm);
      num("waviness_um", f.waviness_m / kUm);
      num("waves", f.waves);
      num("phase_deg", f.phase_rad / kDeg);
      break;
    case FaultType::kTipRelief:
    case FaultType::kRootRelief:
      num("amount_um", f.amount_m / kUm);
      num("roll_length_mm", f.roll_length_m / kMm);
      s += StrCat(" shape=", ShapeName(f.shape));
      break;
    case FaultType::kEccentricity:
      num("amount_um", f.amount_m / kUm);
      num("phase_deg", f.phase_rad / kDeg);
      break;
    case FaultType::kUnbalance:
      num("unbalance_g_mm", f.unbalance_kg_m / kGMm.factor);
      num("phase_deg", f.phase_rad / kDeg);
      break;
    case FaultType::kCrack:
      num("depth_mm", f.depth_m / kMm);
      num("angle_deg", f.angle_rad / kDeg);
      num("extent", f.extent);
      break;
    case FaultType::kChip:
      num("width_fraction", f.width_fraction);
      if (f.height_fraction != 1.0) num("height_fraction", f.height_fraction);
      break;
    case FaultType::kBrokenTooth:
      break;
  }
  return s;
}

std::vector<sim::MeshPerturbation> ForRig(const FaultedPairs& faulted, const sim::RigSpec& rig) {
  std::vector<sim::MeshPerturbation> out(rig.meshes.size());
  for (std::size_t i = 0; i < rig.meshes.size(); ++i) {
    if (auto it = faulted.by_pair.find(rig.meshes[i].pair); it != faulted.by_pair.end()) {
      out[i] = it->second;
    }
  }
  return out;
}

}  // namespace gearsim::faults
