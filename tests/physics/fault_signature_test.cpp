// SPDX-License-Identifier: MIT
// Fault signatures in simulated records of the single-stage preset (configs/single-stage.yaml):
// faults enter only as MeshPerturbation data (faults/perturbation.h).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "datasets/config.h"
#include "faults/perturbation.h"
#include "sim/drivetrain_model.h"
#include "sim/gear_geometry.h"
#include "sim/simulate.h"

namespace gearsim::faults {
namespace {

using sim::Record;
using gearsim::Signal;
constexpr double kPi = std::numbers::pi;
constexpr int kPinionTeeth = 17;

const sim::GearboxSpec& Box() {
  static const sim::GearboxSpec box = datasets::LoadGearboxPreset("single-stage");
  return box;
}

Record Simulated(const FaultList& faults, double duration_s, double fs_hz = 20000.0) {
  const sim::RigSpec& rig = Box().rigs.at(0);
  const FaultedPairs faulted = ToPerturbations(faults, Box());
  const sim::Model model = sim::Assemble(Box(), rig, ForRig(faulted, rig), "rigs[0]");
  sim::SimulateOptions o;
  o.settle_s = 0.05;
  o.duration_s = duration_s;
  o.sample_rate_hz = fs_hz;
  return sim::Simulate(model, o);
}

const Signal& Channel(const Record& r, const std::string& name) {
  const Signal* s = r.Find(name);
  if (s == nullptr) throw std::runtime_error("no channel " + name);
  return *s;
}

// pinion tooth k carries load while θ1 mod 2π ∈ [k, k + εα]·2π/z1 (the kernel's numbering:
// the pair that entered at θ1 = n·2π/z1 is tooth n mod z1; sim/conventions.h)
bool ToothInMesh(double theta1, int tooth, double eps_alpha, double margin_rad) {
  const double pitch = 2.0 * kPi / kPinionTeeth;
  double rel = std::fmod(theta1 - tooth * pitch, 2.0 * kPi);
  if (rel < 0) rel += 2.0 * kPi;
  return rel <= eps_alpha * pitch + margin_rad || rel >= 2.0 * kPi - margin_rad;
}

double EpsAlpha() { return sim::ComputeGeometry(Box().pairs.at(0), "").eps_alpha; }

TEST(FaultSignatureTest, ZeroSeverityOfEveryTypeIsBitIdenticalToHealthy) {
  FaultList zero{kFaultsSchema,
                 {{.type = FaultType::kPitch, .gear = "stage.pinion",
                   .single_pitch_m = std::vector<double>(17, 0.0)},
                  {.type = FaultType::kProfileSlope, .gear = "stage.wheel"},
                  {.type = FaultType::kLeadSlope, .gear = "stage.pinion"},
                  {.type = FaultType::kCrack, .gear = "stage.pinion", .teeth = {3}},
                  {.type = FaultType::kChip, .gear = "stage.pinion", .teeth = {3}},
                  {.type = FaultType::kWear, .gear = "stage.wheel"},
                  {.type = FaultType::kEccentricity, .gear = "stage.wheel"}}};
  const Record healthy = Simulated({}, 0.02);
  const Record faulted = Simulated(zero, 0.02);
  ASSERT_EQ(healthy.channels.size(), faulted.channels.size());
  for (std::size_t i = 0; i < healthy.channels.size(); ++i) {
    EXPECT_EQ(healthy.channels[i].samples, faulted.channels[i].samples)
        << healthy.channels[i].name;
  }
}

TEST(FaultSignatureTest, CrackChangesMeshStiffnessOnlyWhileTheCrackedToothIsLoaded) {
  const sim::GearPairSpec& pair = Box().pairs.at(0);
  FaultSpec crack{.type = FaultType::kCrack, .gear = "stage.pinion", .teeth = {3},
                  .depth_m = 1.5e-3};
  const Record r = Simulated({kFaultsSchema, {crack}}, 0.07);
  const sim::StiffnessReport healthy = sim::BuildStiffness(pair, "pairs[0]");
  const Signal& k = Channel(r, "mesh.stiffness");
  const Signal& theta = Channel(r, "pinion.angle");
  const double eps = EpsAlpha();
  // a 0.2 mrad margin: the pinion turns ~0.05 rad per sample interval at 1000 rpm / 20 kHz
  const double margin = 2e-4;
  int inside = 0, reduced = 0;
  for (std::size_t i = 0; i < k.samples.size(); ++i) {
    const double expected = healthy.model.Stiffness(theta.samples[i]);
    const bool in_mesh = ToothInMesh(theta.samples[i], 3, eps, margin);
    if (!in_mesh) {
      // identical stiffness function away from tooth 3 (same curve, same angle)
      EXPECT_NEAR(k.samples[i], expected, 1e-9 * expected) << "t index " << i;
    } else if (ToothInMesh(theta.samples[i], 3, eps, -margin)) {
      ++inside;
      reduced += k.samples[i] < expected * (1.0 - 1e-6);
    }
  }
  ASSERT_GT(inside, 10);
  EXPECT_EQ(reduced, inside);  // and always softer while tooth 3 carries load
}

TEST(FaultSignatureTest, BrokenToothGivesOneImpulsePerPinionRevolutionAtItsAngle) {
  FaultSpec broken{.type = FaultType::kBrokenTooth, .gear = "stage.pinion", .teeth = {5}};
  const double duration = 0.25;  // ~4 pinion revolutions at ~1000 rpm
  const Record healthy = Simulated({}, duration);
  const Record faulted = Simulated({kFaultsSchema, {broken}}, duration);
  const Signal& f0 = Channel(healthy, "mesh.force");
  const Signal& f1 = Channel(faulted, "mesh.force");
  const Signal& theta = Channel(faulted, "pinion.angle");
  double mean = 0.0, healthy_min = 1e300;
  for (double v : f0.samples) {
    mean += v / f0.samples.size();
    healthy_min = std::min(healthy_min, v);
  }
  // the healthy force never drops below 60 % of its mean: a drop below half is the fault
  ASSERT_GT(healthy_min, 0.6 * mean);
  const double pitch = 2.0 * kPi / kPinionTeeth;
  // the impact rings on (repeated contact loss for a few mesh periods): an event is a drop
  // that starts more than half a revolution after the previous event began
  std::vector<double> onset_angles;
  bool below = false;
  double last_event = -1e300;
  for (std::size_t i = 0; i < f1.samples.size(); ++i) {
    const bool now = f1.samples[i] < 0.5 * mean;
    if (now && !below && theta.samples[i] - last_event > kPi) {
      onset_angles.push_back(std::fmod(theta.samples[i], 2.0 * kPi));
      last_event = theta.samples[i];
    }
    below = now;
  }
  const double revolutions = (theta.samples.back() - theta.samples.front()) / (2.0 * kPi);
  // one force drop per pinion revolution (±1 for the record's ends)
  EXPECT_NEAR(static_cast<double>(onset_angles.size()), revolutions, 1.0);
  EXPECT_GE(onset_angles.size(), 3u);
  // each begins while tooth 5 should be carrying load: when tooth 4 leaves at (4 + εα) pitch,
  // tooth 5 would be alone and there is nothing to carry the load (the record may start in
  // the middle of a ringing event: skip the first)
  for (std::size_t e = 1; e < onset_angles.size(); ++e) {
    const double a = onset_angles[e];
    EXPECT_GE(a, 5 * pitch);
    EXPECT_LE(a, (5 + EpsAlpha()) * pitch);
  }
}

// |DFT| of a signal at frequency f (mean removed), 2/N-normalised: a sinusoid's amplitude
double AmplitudeAt(const Signal& s, double f) {
  double mean = 0.0;
  for (double v : s.samples) mean += v / s.samples.size();
  std::complex<double> acc = 0.0;
  for (std::size_t i = 0; i < s.samples.size(); ++i) {
    acc += (s.samples[i] - mean) * std::polar(1.0, -2.0 * kPi * f * i / s.sample_rate_hz);
  }
  return 2.0 * std::abs(acc) / s.samples.size();
}

// Runout of the pinion: its centre distance varies as e cos(θ1 + φ − α_w), so the start of
// contact, the contact ratio and with them the mesh stiffness are modulated once per pinion
// revolution: sidebands at f_z ± f_1 in the bearing velocity, growing with e (issue #4).
// Records span a whole number of pinion revolutions (16) so the DFT bins sit on f_1 multiples.
TEST(FaultSignatureTest, EccentricityRaisesSidebandsAtMeshFrequencyPlusMinusShaftFrequency) {
  std::vector<double> lower, upper, mesh_line;
  for (const double e_um : {0.0, 20.0, 40.0}) {
    FaultList list{kFaultsSchema, {}};
    if (e_um > 0.0) {
      list.faults.push_back(
          {.type = FaultType::kEccentricity, .gear = "stage.pinion", .amount_m = e_um * 1e-6});
    }
    const Record r = Simulated(list, 1.0);
    const Signal& theta = Channel(r, "pinion.angle");
    const double f1 = (theta.samples.back() - theta.samples.front()) /
                      ((theta.samples.size() - 1) / theta.sample_rate_hz) / (2.0 * kPi);
    // trim to 16 whole revolutions
    Signal v = Channel(r, "A.velocity");
    v.samples.resize(static_cast<std::size_t>(std::floor(16.0 / f1 * v.sample_rate_hz)));
    const double fz = kPinionTeeth * f1;
    lower.push_back(AmplitudeAt(v, fz - f1));
    upper.push_back(AmplitudeAt(v, fz + f1));
    mesh_line.push_back(AmplitudeAt(v, fz));
  }
  // measured (A.velocity, m/s): lower + upper 2.2e-7 (healthy), 4.1e-6 (20 µm), 7.5e-6 (40 µm);
  // with the runout only along the LOA (no centre-distance term) 8.5e-7 and 1.4e-6 instead
  for (int i = 1; i < 3; ++i) {
    EXPECT_GT(lower[i] + upper[i], 1.5 * (lower[i - 1] + upper[i - 1]))
        << "step " << i << ": " << lower[i] << " + " << upper[i];
  }
  EXPECT_GT(lower[1] + upper[1], 5.0 * (lower[0] + upper[0]));
  // the mesh line itself stays (within 2 %): the runout modulates it, it does not replace it
  EXPECT_NEAR(mesh_line[2], mesh_line[0], 0.02 * mesh_line[0]);
}

}  // namespace
}  // namespace gearsim::faults
