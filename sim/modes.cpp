// SPDX-License-Identifier: MIT
#include "sim/modes.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/check.h"

namespace gearsim::sim {
namespace {

// ∂δ/∂q of a mesh (sim/conventions.h)
Eigen::VectorXd MeshGradient(const Model& model, const MeshElement& m) {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(model.num_q);
  g(m.pinion) += m.sense * m.rb1;
  g(m.wheel) += m.sense * m.rb2;
  const int lp = model.bodies[m.pinion].lateral, lw = model.bodies[m.wheel].lateral;
  if (lp >= 0) g(lp) += 1.0;
  if (lw >= 0) g(lw) -= 1.0;
  return g;
}

// secant stiffness c_b = R/δ_r at the static displacement (eq. 4); at zero load the limit of
// the power law (δ → 0) is infinite for n < 1, so a tiny displacement floor is used
double BearingSecant(const BearingElement& b, const std::vector<double>& x0) {
  double x = x0[b.lateral], y = x0[b.lateral + 1];
  if (b.tilt >= 0) {  // the seat of a tilting body: (x + z β_y, y − z β_x)
    x += b.z * x0[b.tilt + 1];
    y -= b.z * x0[b.tilt];
  }
  const double dr = std::max(std::sqrt(x * x + y * y), 1e-9);
  const double r = std::pow(dr / units::kUm.factor / b.coeff_um, 1.0 / b.exponent);
  return r / dr;
}

}  // namespace

void LinearisedMatrices(const Model& model, std::vector<double>& mass,
                        std::vector<double>& stiffness) {
  const int n = model.num_q;
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n), k = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const BodyElement& b = model.bodies[i];
    m(i, i) = b.inertia_kg_m2;
    if (b.lateral >= 0) {
      m(b.lateral, b.lateral) = b.mass_kg;
      m(b.lateral + 1, b.lateral + 1) = b.mass_kg;
    }
    if (b.tilt >= 0) {
      m(b.tilt, b.tilt) = b.tilt_inertia;
      m(b.tilt + 1, b.tilt + 1) = b.tilt_inertia;
    }
  }
  for (const ShaftElement& s : model.shafts) {
    k(s.from, s.from) += s.k;
    k(s.to, s.to) += s.k;
    k(s.from, s.to) -= s.k;
    k(s.to, s.from) -= s.k;
  }
  for (const MeshElement& me : model.meshes) {
    const Eigen::VectorXd g = MeshGradient(model, me);
    k += me.k_mean * g * g.transpose();
  }
  for (const BearingElement& b : model.bearings) {
    const double c = BearingSecant(b, model.x0);
    // c (g_x g_xᵀ + g_y g_yᵀ), g_x = ∂x_seat/∂q (1 on x, z on β_y), g_y (1 on y, −z on β_x)
    Eigen::VectorXd gx = Eigen::VectorXd::Zero(n), gy = Eigen::VectorXd::Zero(n);
    gx(b.lateral) = 1.0;
    gy(b.lateral + 1) = 1.0;
    if (b.tilt >= 0) {
      gx(b.tilt + 1) = b.z;
      gy(b.tilt) = -b.z;
    }
    k += c * (gx * gx.transpose() + gy * gy.transpose());
  }
  mass.assign(m.data(), m.data() + n * n);
  stiffness.assign(k.data(), k.data() + n * n);  // symmetric: column- = row-major
}

ModesReport ComputeModes(const Model& model, int harmonics) {
  GEARSIM_CHECK_FIELD(harmonics >= 1, "modes", "harmonics", harmonics, "", "must be >= 1");
  const int n = model.num_q;
  std::vector<double> mv, kv;
  LinearisedMatrices(model, mv, kv);
  const Eigen::Map<const Eigen::MatrixXd> m(mv.data(), n, n), k(kv.data(), n, n);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(k, m);
  if (es.info() != Eigen::Success) {
    throw SimulationError(0.0, model.spec.name, "eigen", "generalized eigenproblem K φ = ω² M φ failed");
  }
  ModesReport rep;
  rep.dof_names.resize(n);
  for (const BodyElement& b : model.bodies) {
    rep.dof_names[&b - model.bodies.data()] = b.name + ".theta";
    if (b.lateral >= 0) {
      rep.dof_names[b.lateral] = b.name + ".x";
      rep.dof_names[b.lateral + 1] = b.name + ".y";
    }
    if (b.tilt >= 0) {
      rep.dof_names[b.tilt] = b.name + ".tilt_x";
      rep.dof_names[b.tilt + 1] = b.name + ".tilt_y";
    }
  }
  const Eigen::VectorXd& w2 = es.eigenvalues();  // ascending
  const double w2max = std::max(w2.maxCoeff(), 0.0);
  std::vector<Eigen::VectorXd> grads;
  for (const MeshElement& me : model.meshes) grads.push_back(MeshGradient(model, me));
  for (int i = 0; i < n; ++i) {
    NaturalMode mode;
    mode.rigid = w2(i) <= 1e-9 * w2max;
    mode.frequency_hz = mode.rigid ? 0.0 : std::sqrt(w2(i)) / (2.0 * std::numbers::pi);
    const Eigen::VectorXd phi = es.eigenvectors().col(i);  // φᵀ M φ = 1 (Eigen's normalisation)
    mode.shape.assign(phi.data(), phi.data() + n);
    const double total = phi.dot(k * phi);
    for (std::size_t j = 0; j < model.meshes.size(); ++j) {
      const double d = grads[j].dot(phi);
      mode.mesh_energy.push_back(mode.rigid || total <= 0.0 ? 0.0
                                                            : model.meshes[j].k_mean * d * d / total);
    }
    rep.modes.push_back(std::move(mode));
  }
  for (std::size_t j = 0; j < model.meshes.size(); ++j) {
    const MeshElement& me = model.meshes[j];
    const double ratio = std::abs(model.bodies[me.pinion].speed_ratio);
    for (int h = 1; h <= harmonics; ++h) {
      for (int i = 0; i < n; ++i) {
        const NaturalMode& mode = rep.modes[i];
        if (mode.rigid) continue;
        CriticalSpeed c;
        c.mesh = me.name;
        c.harmonic = h;
        c.mode = i;
        c.frequency_hz = mode.frequency_hz;
        c.pinion_rpm = 60.0 * mode.frequency_hz / (h * me.z1);
        c.reference_rpm = ratio > 0.0 ? c.pinion_rpm / ratio : 0.0;
        c.mesh_energy = mode.mesh_energy[j];
        rep.critical.push_back(c);
      }
    }
  }
  std::sort(rep.critical.begin(), rep.critical.end(),
            [](const CriticalSpeed& a, const CriticalSpeed& b) { return a.reference_rpm < b.reference_rpm; });
  return rep;
}

}  // namespace gearsim::sim
