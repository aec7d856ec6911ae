// SPDX-License-Identifier: MIT
#include "sim/drivetrain_model.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

#include "common/check.h"
#include "sim/gear_geometry.h"

namespace gearsim::sim {
namespace {

// tanh(x), the smoothed sign of friction laws; for |x| >= 20 tanh(x) rounds to ±1 exactly
// (1 − tanh 20 = 8.5e-18 < half an ulp of 1), so the shortcut changes no result
inline double SmoothSign(double x) {
  return std::abs(x) >= 20.0 ? std::copysign(1.0, x) : std::tanh(x);
}

double Interp(const std::vector<TablePoint>& t, double x) {
  if (x <= t.front().x) return t.front().y;
  if (x >= t.back().x) return t.back().y;
  const auto it = std::upper_bound(t.begin(), t.end(), x,
                                   [](double v, const TablePoint& p) { return v < p.x; });
  const TablePoint& b = *it;
  const TablePoint& a = *(it - 1);
  return a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x);
}

double LoadTorque(const LoadSpec& l, double omega) {
  const double n = std::abs(omega) / units::kRpm.factor;
  switch (l.law) {
    case LoadLaw::kNone: return 0.0;
    case LoadLaw::kConstant: return l.torque_n_m;
    case LoadLaw::kLinear: return l.torque_n_m + l.linear_n_m_per_rpm * n;
    case LoadLaw::kQuadratic: return l.torque_n_m + l.quadratic_n_m_per_rpm2 * n * n;
    case LoadLaw::kTable: return Interp(l.table, n);
  }
  return 0.0;
}

// per-tooth table of `n` entries from `v` (empty = fill)
std::vector<double> PerTooth(const std::vector<double>& v, int n, double fill,
                             const std::string& path, const char* key) {
  if (v.empty()) return std::vector<double>(n, fill);
  GEARSIM_CHECK_FIELD(static_cast<int>(v.size()) == n, path, key, static_cast<int>(v.size()), "",
                      StrCat("needs one value per tooth (", n, ")"));
  return v;
}

// copies one gear's flank tables into the mesh, one row per slice (the face cell that holds
// the slice centre), shared tables once; `offsets` gets each tooth's start (−1 = none)
void AssembleFlank(const FlankTables& t, int teeth, const std::string& path, MeshElement& m,
                   std::vector<int>& offsets) {
  Validate(t, teeth, path);
  offsets.assign(teeth, -1);
  if (t.empty()) return;
  GEARSIM_CHECK_FIELD(!m.has_flank || t.profile_points == m.flank_points, path,
                      "profile_points", t.profile_points, "",
                      StrCat("must equal the mating gear's (", m.flank_points, ")"));
  m.has_flank = true;
  m.flank_points = t.profile_points;
  const int nu = t.profile_points, ny = t.face_cells;
  std::vector<int> start(t.num_tables(), -1);
  for (int i = 0; i < teeth; ++i) {
    const int k = t.tooth_table[i];
    if (k < 0) continue;
    if (start[k] < 0) {
      start[k] = static_cast<int>(m.flank_dev.size());
      for (double yf : m.slice_y_frac) {
        const int cell = std::clamp(static_cast<int>(yf * ny), 0, ny - 1);
        const auto from = static_cast<std::ptrdiff_t>(k * ny + cell) * nu;
        m.flank_dev.insert(m.flank_dev.end(), t.deviation_m.begin() + from,
                           t.deviation_m.begin() + from + nu);
        m.flank_contact.insert(m.flank_contact.end(), t.contact.begin() + from,
                               t.contact.begin() + from + nu);
      }
    }
    offsets[i] = start[k];
  }
}

// the mesh kernel: adds generalised forces to `f` (may be null), returns totals
struct MeshTotals {
  double force{}, delta{}, stiffness{}, potential{}, dissipated{};
};

MeshTotals EvalMesh(const MeshElement& m, const Model& model, const double* q, const double* v,
                    double* f, double* pair_force) {
  const BodyElement& bp = model.bodies[m.pinion];
  const BodyElement& bw = model.bodies[m.wheel];
  // a mirrored mesh sees both angles reversed; its generalised torques are reversed back
  const double sg = m.sense;
  const double th1 = sg * q[m.pinion], th2 = sg * q[m.wheel];
  const double w1 = sg * v[m.pinion], w2 = sg * v[m.wheel];
  double x1 = 0, y1 = 0, vx1 = 0, vy1 = 0, x2 = 0, y2 = 0, vx2 = 0, vy2 = 0;
  if (bp.lateral >= 0) {
    x1 = q[bp.lateral]; y1 = q[bp.lateral + 1]; vx1 = v[bp.lateral]; vy1 = v[bp.lateral + 1];
  }
  if (bw.lateral >= 0) {
    x2 = q[bw.lateral]; y2 = q[bw.lateral + 1]; vx2 = v[bw.lateral]; vy2 = v[bw.lateral + 1];
  }
  (void)y1;
  (void)y2;
  MeshTotals r;
  r.delta = m.rb1 * th1 + m.rb2 * th2 + x1 - x2;
  const double ddelta = m.rb1 * w1 + m.rb2 * w2 + vx1 - vx2;
  const double ecc = (m.ecc_p != 0.0 ? m.ecc_p * std::sin(th1 + m.ecc_p_phase) : 0.0) +
                     (m.ecc_w != 0.0 ? m.ecc_w * std::sin(th2 + m.ecc_w_phase) : 0.0);
  // runout changes the centre distance by Δa; the mating tip, where contact starts, moves by
  // Δa / sin α_w along the LOA (T1T2 = √(a² − (rb1 + rb2)²), ∂T1T2/∂a = 1/sin α_w). A path
  // lengthened at its start (Δa < 0) lets the next pair in early: slot −1, stiffness c(s_A).
  // The backlash along the LOA grows by 2 Δa sin α_w (both flanks open by Δa sin α_w), kept
  // >= 0: the runout does not jam the mesh in this model.
  double s_start = m.s_a, backlash = m.backlash_loa_m;
  if (m.ecc_p != 0.0 || m.ecc_w != 0.0) {
    const double da = m.ecc_p * std::cos(th1 + m.ecc_p_phase - m.alpha_w) +
                      m.ecc_w * std::cos(th2 + m.ecc_w_phase - m.alpha_w);
    // (a constant-stiffness mesh has one pair always in contact: no window to move)
    if (m.constant_k <= 0.0) s_start = m.s_a + da * m.inv_sin_alpha_w;
    backlash = std::max(m.backlash_loa_m + 2.0 * da / m.inv_sin_alpha_w, 0.0);
  }

  // damping, eq. (2): k_z(v) floored at 0.1; c = 2 k_z sqrt(k̄ m_e), shared in proportion to
  // each pair's stiffness (c_pair = c k_pair / k̄)
  const double vp = std::abs(w1) * m.rw1;
  const double* a = m.damping_poly;
  const double kz = std::max(a[0] + vp * (a[1] + vp * (a[2] + vp * a[3])), 0.1);
  const double c_per_k = kz * m.damping_per_kz;

  double fn = 0.0, fy = 0.0, t1 = 0.0, t2 = 0.0;
  const double roll = m.rb1 * th1;
  const int nslices = static_cast<int>(m.slices.size());
  for (int j = 0; j < nslices; ++j) {
    const double arg = roll - m.slices[j].offset_m;
    const double cyc = std::floor(arg * m.inv_pbt);
    // bounded even for a diverged (huge) angle: the pair loop below ends, no index overflows
    const double phase = std::clamp(arg - cyc * m.pbt, 0.0, m.pbt);
    const long n = std::abs(cyc) < 1e15 ? static_cast<long>(cyc) : 0;
    int slot = s_start < m.s_a ? -1 : 0;
    for (double s = m.s_a + phase + slot * m.pbt; s <= m.s_e; s += m.pbt, ++slot) {
      if (s < s_start) continue;
      const long id = n - slot;
      const int ip = static_cast<int>(((id % m.z1) + m.z1) % m.z1);
      const int iw = static_cast<int>(((id % m.z2) + m.z2) % m.z2);
      const double yf = m.slice_y_frac[j];
      if (yf < m.loss_p[ip] || yf < m.loss_w[iw]) continue;
      double k = m.constant_k > 0.0 ? m.constant_k
                                    : m.proj * m.curve.Eval(std::max(s, m.s_a)) * m.slices[j].width_m;
      k *= m.scale_p[ip] * m.scale_w[iw];
      const double u = (2.0 * s - m.s_a - m.s_e) * m.inv_path;
      double e = m.dev_p[ip] + m.dev_w[iw] + 0.5 * u * (m.prof_p[ip] - m.prof_w[iw]) +
                 (yf - 0.5) * (m.lead_p[ip] + m.lead_w[iw]) + ecc;
      if (m.has_flank) {
        // flank tables in each gear's own profile coordinate: u for the pinion, −u for the
        // wheel (sim/flank_table.h); deviations add, contact factors scale the stiffness
        const int tp = m.flank_p[ip], tw = m.flank_w[iw];
        if (tp >= 0 || tw >= 0) {
          const int np = m.flank_points;
          double c = 1.0;
          if (tp >= 0) {
            const int o = tp + j * np;
            e += InterpolateProfile(m.flank_dev.data() + o, np, u);
            c *= InterpolateProfile(m.flank_contact.data() + o, np, u);
          }
          if (tw >= 0) {
            const int o = tw + j * np;
            e += InterpolateProfile(m.flank_dev.data() + o, np, -u);
            c *= InterpolateProfile(m.flank_contact.data() + o, np, -u);
          }
          if (c <= 0.0) continue;
          k *= c;
        }
      }
      const double d = r.delta - e;
      double fp = 0.0, del = 0.0;
      if (d > 0.0) {
        del = d;
        fp = std::max(k * d + c_per_k * k * ddelta, 0.0);
      } else if (d < -backlash) {
        del = d + backlash;
        fp = std::min(k * del + c_per_k * k * ddelta, 0.0);
      }
      if (fp == 0.0 && del == 0.0) continue;
      r.potential += 0.5 * k * del * del;
      r.dissipated += (fp - k * del) * ddelta;
      r.stiffness += k;
      // friction μ|F| against the sliding velocity v_g = v1y − v2y (sign change at C)
      const double vslide = (s * w1 + vy1) - ((s - m.t1t2) * w2 + vy2);
      const double fr = -m.mu * std::abs(fp) * SmoothSign(vslide * (1.0 / kSlideSmoothingMS));
      r.dissipated -= fr * vslide;
      fn += fp;
      fy += fr;
      t1 += s * fr;
      t2 += (m.t1t2 - s) * fr;
      if (pair_force != nullptr && slot >= 0 && slot < m.max_pairs) pair_force[slot] += fp;
    }
  }
  r.force = fn;
  if (f != nullptr) {
    f[m.pinion] += sg * (-m.rb1 * fn + t1);
    f[m.wheel] += sg * (-m.rb2 * fn + t2);
    if (bp.lateral >= 0) {
      f[bp.lateral] -= fn;
      f[bp.lateral + 1] += fy;
    }
    if (bw.lateral >= 0) {
      f[bw.lateral] += fn;
      f[bw.lateral + 1] -= fy;
    }
  }
  // churning, eq. (3), on the wheel: P = C v^p, T = −C r_w^p |ω|^(p−1) tanh(ω/ω_ε)
  if (m.churn_coeff > 0.0) {
    const double tc = m.churn_coeff * std::pow(m.rw2, m.churn_p) *
                      std::pow(std::abs(w2), m.churn_p - 1.0) * SmoothSign(w2 * (1.0 / kSignSmoothingRadS));
    if (f != nullptr) f[m.wheel] -= sg * tc;
    r.dissipated += tc * w2;
  }
  return r;
}

struct BearingTotals {
  double radial_n{}, potential{}, dissipated{};
};

// displacement and velocity of a bearing's seat: (x + z β_y, y − z β_x) on a tilting body
struct BearingMotion {
  double x, y, vx, vy;
};
BearingMotion MotionAt(const BearingElement& b, const double* q, const double* v) {
  BearingMotion m{q[b.lateral], q[b.lateral + 1], v[b.lateral], v[b.lateral + 1]};
  if (b.tilt >= 0) {
    m.x += b.z * q[b.tilt + 1];
    m.y -= b.z * q[b.tilt];
    m.vx += b.z * v[b.tilt + 1];
    m.vy -= b.z * v[b.tilt];
  }
  return m;
}

BearingTotals EvalBearing(const BearingElement& b, const double* q, const double* v, double* f) {
  const auto [x, y, vx, vy] = MotionAt(b, q, v);
  const double w = v[b.body];
  BearingTotals r;
  const double dr = std::sqrt(x * x + y * y);
  double fx = -b.c * vx, fy = -b.c * vy;
  if (dr > 0.0) {
    // δ_r [µm] = A R^n  →  R = (δ_r/A)^(1/n); stored energy ∫R dδ = R δ_r / (1/n + 1)
    const double u = dr * b.inv_coeff_m;
    r.radial_n = b.exponent == 2.0 / 3.0 ? u * std::sqrt(u) : b.force_law(u);
    const double per_m = r.radial_n / dr;
    fx -= per_m * x;
    fy -= per_m * y;
    r.potential = r.radial_n * dr * b.energy_factor;
  }
  // friction torque, eq. (7): M = 0.5 μ P d_m
  const double tf = 0.5 * b.mu * r.radial_n * b.d_m * SmoothSign(w * (1.0 / kSignSmoothingRadS));
  r.dissipated = b.c * (vx * vx + vy * vy) + tf * w;
  if (f != nullptr) {
    f[b.lateral] += fx;
    f[b.lateral + 1] += fy;
    if (b.tilt >= 0) {  // generalised forces of the tilts: ∂x_b/∂β_y = z, ∂y_b/∂β_x = −z
      f[b.tilt + 1] += b.z * fx;
      f[b.tilt] -= b.z * fy;
    }
    f[b.body] -= tf;
  }
  return r;
}

}  // namespace

double SpeedSetPoint(const SpeedProfileSpec& p, double t) {
  switch (p.kind) {
    case ProfileKind::kConstant: return p.speed_rad_s;
    case ProfileKind::kRamp:
      if (t <= p.start_s) return p.speed_rad_s;
      if (t >= p.end_s) return p.end_speed_rad_s;
      return p.speed_rad_s + (p.end_speed_rad_s - p.speed_rad_s) * (t - p.start_s) /
                                 (p.end_s - p.start_s);
    case ProfileKind::kTable: return Interp(p.table, t) * units::kRpm.factor;
  }
  return 0.0;
}

double MotorTorque(const MotorElement& m, double t, double omega) {
  switch (m.model) {
    case MotorModel::kNone: return 0.0;
    case MotorModel::kConstantTorque: return m.torque_n_m;
    case MotorModel::kKloss: {
      const double dw = SpeedSetPoint(m.speed, t) - omega;
      const double wk = m.breakdown_slip_speed_rad_s;
      return 2.0 * m.breakdown_torque_n_m * dw * wk / (dw * dw + wk * wk);
    }
    case MotorModel::kTable:
      return Interp(m.table, omega + m.sync_rated_rad_s - SpeedSetPoint(m.speed, t));
  }
  return 0.0;
}

Workspace MakeWorkspace(const Model& model) {
  Workspace ws;
  ws.force.assign(model.num_q, 0.0);
  ws.xdot.assign(model.num_states(), 0.0);
  int slots = 0;
  for (const auto& m : model.meshes) slots += m.max_pairs;
  ws.pair_force.assign(slots, 0.0);
  ws.mesh_totals.assign(5 * model.meshes.size(), 0.0);
  ws.bearing_totals.assign(3 * model.bearings.size(), 0.0);
  return ws;
}

namespace {

// Generalised forces of every element into ws.force; when `totals` is set, also each mesh's
// and bearing's totals (ws.mesh_totals, ws.bearing_totals) and the per-pair forces.
void AccumulateForces(const Model& model, double t, const double* q, const double* v,
                      Workspace& ws, bool totals) {
  double* f = ws.force.data();
  std::fill(ws.force.begin(), ws.force.end(), 0.0);

  // shafts and couplings: T = k(φ + φ_pre) + c φ̇, −T on `from`, +T on `to`
  for (const ShaftElement& s : model.shafts) {
    const double tq = s.k * (q[s.from] - q[s.to] + s.preload_rad) + s.c * (v[s.from] - v[s.to]);
    f[s.from] -= tq;
    f[s.to] += tq;
  }
  if (totals) std::fill(ws.pair_force.begin(), ws.pair_force.end(), 0.0);
  int slot0 = 0;
  for (std::size_t i = 0; i < model.meshes.size(); ++i) {
    const MeshElement& m = model.meshes[i];
    const MeshTotals r =
        EvalMesh(m, model, q, v, f, totals ? ws.pair_force.data() + slot0 : nullptr);
    if (totals) {
      double* o = ws.mesh_totals.data() + 5 * i;
      o[0] = r.force;
      o[1] = r.delta;
      o[2] = r.stiffness;
      o[3] = r.potential;
      o[4] = r.dissipated;
    }
    slot0 += m.max_pairs;
  }
  for (std::size_t i = 0; i < model.bearings.size(); ++i) {
    const BearingTotals r = EvalBearing(model.bearings[i], q, v, f);
    if (totals) {
      double* o = ws.bearing_totals.data() + 3 * i;
      o[0] = r.radial_n;
      o[1] = r.potential;
      o[2] = r.dissipated;
    }
  }
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const BodyElement& b = model.bodies[i];
    f[i] -= b.drag * v[i];
    if (b.unbalance_kg_m != 0.0) {
      // rotating force of a mass unbalance, U ω² along the unbalance direction θ + φ_u
      const double fu = b.unbalance_kg_m * v[i] * v[i];
      f[b.lateral] += fu * std::cos(q[i] + b.unbalance_phase_rad);
      f[b.lateral + 1] += fu * std::sin(q[i] + b.unbalance_phase_rad);
    }
  }
  if (model.motor.body >= 0) f[model.motor.body] += MotorTorque(model.motor, t, v[model.motor.body]);
  if (model.load.body >= 0) {
    const double w = v[model.load.body];
    f[model.load.body] -= LoadTorque(model.load.spec, w) * SmoothSign(w * (1.0 / kSignSmoothingRadS));
  }
}

// Lagrange (8) with a diagonal mass matrix: q̇ = v, M v̇ = Q
void Accelerations(const Model& model, const double* v, const double* f, double* xdot) {
  const int nq = model.num_q;
  for (int i = 0; i < nq; ++i) xdot[i] = v[i];
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const BodyElement& b = model.bodies[i];
    xdot[nq + i] = f[i] / b.inertia_kg_m2;
    if (b.lateral >= 0) {
      xdot[nq + b.lateral] = f[b.lateral] / b.mass_kg;
      xdot[nq + b.lateral + 1] = f[b.lateral + 1] / b.mass_kg;
    }
    if (b.tilt >= 0) {
      xdot[nq + b.tilt] = f[b.tilt] / b.tilt_inertia;
      xdot[nq + b.tilt + 1] = f[b.tilt + 1] / b.tilt_inertia;
    }
  }
}

}  // namespace

void EvalDerivatives(const Model& model, double t, std::span<const double> x,
                     std::span<double> xdot, Workspace& ws) {
  const double* v = x.data() + model.num_q;
  AccumulateForces(model, t, x.data(), v, ws, false);
  Accelerations(model, v, ws.force.data(), xdot.data());
}

namespace {

// kinetic energy (rotation, translation, tilt) and drag dissipation of body i
void AddBodyEnergy(const BodyElement& b, std::size_t i, const double* v, EnergyRates& e) {
  e.stored_j += 0.5 * b.inertia_kg_m2 * v[i] * v[i];
  e.dissipated_w += b.drag * v[i] * v[i];
  if (b.lateral >= 0) {
    e.stored_j += 0.5 * b.mass_kg * (v[b.lateral] * v[b.lateral] +
                                     v[b.lateral + 1] * v[b.lateral + 1]);
  }
  if (b.tilt >= 0) {
    e.stored_j += 0.5 * b.tilt_inertia * (v[b.tilt] * v[b.tilt] + v[b.tilt + 1] * v[b.tilt + 1]);
  }
}

// elastic energy and damping dissipation of a shaft or coupling
void AddShaftEnergy(const ShaftElement& s, const double* q, const double* v, EnergyRates& e) {
  const double phi = q[s.from] - q[s.to] + s.preload_rad;
  const double dphi = v[s.from] - v[s.to];
  e.stored_j += 0.5 * s.k * phi * phi;
  e.dissipated_w += s.c * dphi * dphi;
}

// power of the unbalance forces (prescribed rotating forces, counted as input): Σ F · v_lateral
double UnbalancePower(const Model& model, const double* q, const double* v) {
  double p = 0.0;
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const BodyElement& b = model.bodies[i];
    if (b.unbalance_kg_m == 0.0) continue;
    const double fu = b.unbalance_kg_m * v[i] * v[i];
    p += fu * (std::cos(q[i] + b.unbalance_phase_rad) * v[b.lateral] +
               std::sin(q[i] + b.unbalance_phase_rad) * v[b.lateral + 1]);
  }
  return p;
}

}  // namespace

EnergyRates EvalEnergy(const Model& model, double t, std::span<const double> x, Workspace& ws) {
  const int nq = model.num_q;
  const double* q = x.data();
  const double* v = x.data() + nq;
  EnergyRates e;
  for (std::size_t i = 0; i < model.bodies.size(); ++i) AddBodyEnergy(model.bodies[i], i, v, e);
  for (const ShaftElement& s : model.shafts) AddShaftEnergy(s, q, v, e);
  std::fill(ws.pair_force.begin(), ws.pair_force.end(), 0.0);
  for (const MeshElement& m : model.meshes) {
    const MeshTotals r = EvalMesh(m, model, q, v, nullptr, nullptr);
    e.stored_j += r.potential;
    e.dissipated_w += r.dissipated;
  }
  for (const BearingElement& b : model.bearings) {
    const BearingTotals r = EvalBearing(b, q, v, nullptr);
    e.stored_j += r.potential;
    e.dissipated_w += r.dissipated;
  }
  if (model.motor.body >= 0) {
    e.input_w = MotorTorque(model.motor, t, v[model.motor.body]) * v[model.motor.body];
  }
  e.input_w += UnbalancePower(model, q, v);
  if (model.load.body >= 0) {
    const double w = v[model.load.body];
    e.dissipated_w += LoadTorque(model.load.spec, w) * SmoothSign(w * (1.0 / kSignSmoothingRadS)) * w;
  }
  return e;
}

void EvalOutputs(const Model& model, double t, std::span<const double> x, Workspace& ws,
                 std::span<double> out) {
  // one pass over the elements (forces, per-element totals), then the channels and the energy
  // rates from those totals: the same numbers as EvalDerivatives + EvalEnergy
  const int nq = model.num_q;
  const double* q = x.data();
  const double* v = x.data() + nq;
  AccumulateForces(model, t, q, v, ws, true);
  Accelerations(model, v, ws.force.data(), ws.xdot.data());
  EnergyRates e;
  std::size_t k = 0;
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const BodyElement& b = model.bodies[i];
    out[k++] = v[i];
    out[k++] = q[i];
    AddBodyEnergy(b, i, v, e);
  }
  for (const ShaftElement& s : model.shafts) {
    out[k++] = s.k * (q[s.from] - q[s.to] + s.preload_rad) + s.c * (v[s.from] - v[s.to]);
    AddShaftEnergy(s, q, v, e);
  }
  int slot0 = 0;
  for (std::size_t i = 0; i < model.meshes.size(); ++i) {
    const MeshElement& m = model.meshes[i];
    const double* r = ws.mesh_totals.data() + 5 * i;
    out[k++] = r[0];
    out[k++] = r[1];
    out[k++] = r[2];
    for (int p = 0; p < m.max_pairs; ++p) out[k++] = ws.pair_force[slot0 + p];
    slot0 += m.max_pairs;
    e.stored_j += r[3];
    e.dissipated_w += r[4];
  }
  for (std::size_t i = 0; i < model.bearings.size(); ++i) {
    e.stored_j += ws.bearing_totals[3 * i + 1];
    e.dissipated_w += ws.bearing_totals[3 * i + 2];
  }
  for (int bi : model.recorded_bearings) {
    const BearingElement& b = model.bearings[bi];
    // at the bearing's seat (x + z β_y on a tilting body), in the mesh-force direction
    const BearingMotion mo = MotionAt(b, q, v);
    out[k++] = mo.x;
    out[k++] = mo.vx;
    out[k++] = ws.xdot[nq + b.lateral] + (b.tilt >= 0 ? b.z * ws.xdot[nq + b.tilt + 1] : 0.0);
    out[k++] = ws.bearing_totals[3 * bi];
  }
  if (model.motor.body >= 0) {
    const double tm = MotorTorque(model.motor, t, v[model.motor.body]);
    out[k++] = tm;
    e.input_w = tm * v[model.motor.body];
  }
  e.input_w += UnbalancePower(model, q, v);
  if (model.load.body >= 0) {
    const double w = v[model.load.body];
    const double tl = LoadTorque(model.load.spec, w) * SmoothSign(w * (1.0 / kSignSmoothingRadS));
    out[k++] = tl;
    e.dissipated_w += tl * w;
  }
  out[k++] = e.input_w;
  out[k++] = e.dissipated_w;
  out[k++] = e.stored_j;
}

namespace {

// Levenberg–Marquardt on the static residual: unknowns are the positions except the
// reference angle, plus the reference speed (speed-dependent motor) and the preload twist.
// One Levenberg–Marquardt solve with the train turned so that the first mesh's pinion sits
// `roll_fraction` of its path of contact past a pair entry. Returns false (x and the preload
// left at the best point, `residual` set) when it does not converge.
bool SolveStaticAt(Model& model, double speed, bool solve_speed, int preload_shaft,
                   double target_t1, double roll_fraction, std::vector<double>& x_out,
                   double& residual_out) {
  const int nq = model.num_q, ref = model.reference_body;
  const int nz = nq - 1 + (solve_speed ? 1 : 0) + (preload_shaft >= 0 ? 1 : 0);
  const int nr = nq - 1 + (solve_speed ? 1 : 0) + (preload_shaft >= 0 ? 1 : 0);
  Workspace ws = MakeWorkspace(model);
  std::vector<double> x(model.num_states(), 0.0), xd(model.num_states(), 0.0);
  Eigen::VectorXd z = Eigen::VectorXd::Zero(nz);
  if (solve_speed) z(nq - 1) = speed;
  if (preload_shaft >= 0) {
    z(nz - 1) = target_t1 / model.shafts[preload_shaft].k;
  }
  // start the gear bodies displaced along the force they will carry (bearing law is stiff-less
  // at zero load): pinion towards −e, wheel towards +e
  {
    const auto zindex = [&](int qi) { return qi < ref ? qi : qi - 1; };
    for (const MeshElement& m : model.meshes) {
      if (model.bodies[m.pinion].lateral >= 0) z(zindex(model.bodies[m.pinion].lateral)) = -1e-6;
      if (model.bodies[m.wheel].lateral >= 0) z(zindex(model.bodies[m.wheel].lateral)) = 1e-6;
      // and wind the pinion so the mesh starts in contact (δ = +2 µm)
      if (m.pinion != ref) z(zindex(m.pinion)) = m.sense * 4e-6 / m.rb1;
    }
  }
  const MeshElement* pm = nullptr;
  if (preload_shaft >= 0) pm = &model.meshes[model.test_mesh];
  // rigid-body phase of the solve: at θ = 0 a tooth pair enters the mesh, where k(θ) jumps and
  // the residual is discontinuous; turn the whole train so the first mesh's pinion sits
  // roll_fraction · εα pbt of roll past an entry (1/2: the middle of the single-contact zone)
  std::vector<double> base(nq, 0.0);
  if (!model.meshes.empty()) {
    const MeshElement& m0 = model.meshes[model.test_mesh >= 0 ? model.test_mesh : 0];
    const double ratio = model.bodies[m0.pinion].speed_ratio;
    if (ratio != 0.0) {
      const double eps = (m0.s_e - m0.s_a) / m0.pbt;
      const double theta_ref = roll_fraction * eps * m0.pbt / m0.rb1 / ratio;
      for (std::size_t i = 0; i < model.bodies.size(); ++i) {
        base[i] = model.bodies[i].speed_ratio * theta_ref;
      }
    }
  }
  // deviations (wear, runout, flank tables) can hold the flanks apart at the start guess, where
  // the residual is flat in the mesh's twist and the solve cannot move: wind each mesh (its
  // pinion, or its wheel when the pinion is the reference) further, doubling, until it touches
  {
    const auto zindex = [&](int qi) { return qi < ref ? qi : qi - 1; };
    std::vector<double> xs(model.num_states(), 0.0);
    for (const MeshElement& m : model.meshes) {
      const bool wind_pinion = m.pinion != ref;
      const int body = wind_pinion ? m.pinion : m.wheel;
      if (body == ref) continue;
      const double r = wind_pinion ? m.rb1 : m.rb2;
      double wind = 4e-6;
      for (int tries = 0; tries < 20; ++tries) {
        int k = 0;
        for (int i = 0; i < nq; ++i) xs[i] = base[i] + ((i == ref) ? 0.0 : z(k++));
        if (EvalMesh(m, model, xs.data(), xs.data() + nq, nullptr, nullptr).force > 0.0) break;
        z(zindex(body)) += m.sense * wind / r;
        wind *= 2.0;
      }
    }
  }
  auto residual = [&](const Eigen::VectorXd& zz) {
    int k = 0;
    for (int i = 0; i < nq; ++i) x[i] = base[i] + ((i == ref) ? 0.0 : zz(k++));
    const double w = solve_speed ? zz(k++) : speed;
    if (preload_shaft >= 0) model.shafts[preload_shaft].preload_rad = zz(k++);
    for (int i = 0; i < nq; ++i) x[nq + i] = 0.0;
    for (std::size_t i = 0; i < model.bodies.size(); ++i) {
      x[nq + i] = model.bodies[i].speed_ratio * w;
    }
    EvalDerivatives(model, 0.0, x, xd, ws);
    Eigen::VectorXd r(nr);
    int j = 0;
    for (int i = 0; i < nq; ++i) {
      if (i != ref || solve_speed) r(j++) = ws.force[i];
    }
    if (pm != nullptr) {
      const MeshTotals mt = EvalMesh(*pm, model, x.data(), x.data() + nq, nullptr, nullptr);
      r(j++) = mt.force * pm->rb1 - target_t1;
    }
    return r;
  };
  // column scales: angles 1e-3 rad, lateral 1e-6 m, speed 1 rad/s
  Eigen::VectorXd h(nz);
  {
    int k = 0;
    for (int i = 0; i < nq; ++i) {
      if (i == ref) continue;
      h(k++) = i < static_cast<int>(model.bodies.size()) ? 1e-8 : 1e-10;
    }
    if (solve_speed) h(k++) = 1e-6;
    if (preload_shaft >= 0) h(k++) = 1e-9;
  }
  Eigen::VectorXd r = residual(z);
  double lambda = 1e-6;
  for (int it = 0; it < 200 && r.norm() > 1e-9 * (1.0 + std::abs(target_t1)); ++it) {
    Eigen::MatrixXd jac(nr, nz);
    for (int c = 0; c < nz; ++c) {
      Eigen::VectorXd zp = z;
      zp(c) += h(c);
      jac.col(c) = (residual(zp) - r) / h(c);
    }
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    const Eigen::VectorXd jtr = jac.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 30 && !improved; ++tries) {
      Eigen::MatrixXd a = jtj;
      for (int c = 0; c < nz; ++c) a(c, c) += lambda * std::max(jtj(c, c), 1e-30);
      const Eigen::VectorXd dz = a.ldlt().solve(-jtr);
      const Eigen::VectorXd rn = residual(z + dz);
      if (rn.norm() < r.norm()) {
        z += dz;
        r = rn;
        lambda = std::max(lambda / 10.0, 1e-12);
        improved = true;
      } else {
        lambda *= 10.0;
      }
    }
    if (!improved) break;
  }
  residual(z);  // leaves x and the preload at the solution
  double scale = 1.0;
  for (int i = 0; i < nq; ++i) scale = std::max(scale, std::abs(ws.force[i]));
  x_out = x;
  residual_out = r.norm();
  return r.norm() <= 1e-6 * scale + 1e-6 * std::abs(target_t1) + 1e-6;
}

// The static state. With sliced (helical) meshes a slice enters the contact every pbt/slices
// of roll, and the residual steps there; when the elastic wind-up puts the equilibrium on such a
// step, none exists at that phase, so the solve is repeated at other phases of the train (the
// static state is needed at some angle, not at a given one).
std::vector<double> SolveStatic(Model& model, double speed, bool solve_speed, int preload_shaft,
                                double target_t1) {
  static constexpr double kFractions[] = {0.5, 0.4, 0.6, 0.3, 0.7, 0.45, 0.55, 0.35, 0.65, 0.25,
                                          0.75, 0.2, 0.8};
  std::vector<double> x;
  double best = std::numeric_limits<double>::infinity();
  for (const double f : kFractions) {
    double res = 0.0;
    if (SolveStaticAt(model, speed, solve_speed, preload_shaft, target_t1, f, x, res)) return x;
    best = std::min(best, res);
  }
  throw SimulationError(0.0, model.spec.name, "static",
                        StrCat("no static equilibrium found (smallest residual ",
                               FormatNumber(best), " at ", std::size(kFractions),
                               " phases of the train); check that the load can be carried "
                               "(motor torque, preload) and every body is restrained"));
}

}  // namespace

std::vector<double> StaticState(const Model& model, double reference_speed_rad_s) {
  Model copy = model;
  const bool solve_speed =
      model.motor.model == MotorModel::kKloss || model.motor.model == MotorModel::kTable;
  return SolveStatic(copy, reference_speed_rad_s, solve_speed, -1, 0.0);
}

Model Assemble(const GearboxSpec& gearbox, const RigSpec& rig,
               const std::vector<MeshPerturbation>& perturbations, const std::string& path) {
  std::vector<std::string> pair_names;
  for (const auto& p : gearbox.pairs) pair_names.push_back(p.name);
  Validate(rig, path, pair_names);
  GEARSIM_CHECK_FIELD(perturbations.empty() || perturbations.size() == rig.meshes.size(), path,
                      "meshes", static_cast<int>(rig.meshes.size()), "",
                      StrCat("perturbations must be empty or one per mesh, got ",
                             perturbations.size()));
  Model model;
  model.spec = rig;
  std::map<std::string, int> body_index;
  for (const BodySpec& b : rig.bodies) {
    body_index[b.name] = static_cast<int>(model.bodies.size());
    model.bodies.push_back({b.name, b.inertia_kg_m2, b.mass_kg, b.drag_n_m_s_per_rad, -1, 0.0,
                            0.0, 0.0, -1, b.tilt_inertia_kg_m2});
  }
  int nq = static_cast<int>(model.bodies.size());
  for (const BearingSpec& b : rig.bearings) {
    BodyElement& body = model.bodies[body_index[b.body]];
    if (body.lateral < 0) {
      body.lateral = nq;
      nq += 2;
    }
  }
  // tilts after all lateral DOFs, for bodies that have them and a tilt inertia
  for (BodyElement& body : model.bodies) {
    if (body.lateral >= 0 && body.tilt_inertia > 0.0) {
      body.tilt = nq;
      nq += 2;
    }
  }
  model.num_q = nq;
  for (const ShaftSpec& s : rig.shafts) {
    model.shafts.push_back({s.name, body_index[s.from], body_index[s.to],
                            s.stiffness_n_m_per_rad, s.damping_n_m_s_per_rad, 0.0});
  }
  for (std::size_t i = 0; i < rig.meshes.size(); ++i) {
    const MeshSpec& ms = rig.meshes[i];
    const std::string mp = StrCat(path, ".meshes[", i, "]");
    const GearPairSpec& pair = gearbox.pairs[FindPair(gearbox, ms.pair)];
    const StiffnessReport rep = BuildStiffness(pair, mp + ".pair");
    const PairGeometry& g = rep.geometry;
    MeshElement m;
    m.name = ms.name;
    m.pinion = body_index[ms.pinion];
    m.wheel = body_index[ms.wheel];
    m.curve = rep.model.curve;
    m.slices = rep.model.slices;
    m.rb1 = g.pinion.base_diameter_m / 2;
    m.rb2 = g.wheel.base_diameter_m / 2;
    m.rw1 = g.pinion.working_diameter_m / 2;
    m.rw2 = g.wheel.working_diameter_m / 2;
    m.pbt = g.transverse_base_pitch_m;
    m.proj = rep.model.projection;
    m.s_a = g.s_a_m;
    m.s_c = g.s_c_m;
    m.s_e = g.s_e_m;
    m.t1t2 = g.s_t2_m;
    m.face_width_m = g.face_width_m;
    m.backlash_loa_m = g.backlash_transverse_m * std::cos(g.working_pressure_angle_rad);
    m.z1 = g.pinion.teeth;
    m.z2 = g.wheel.teeth;
    m.constant_k = ms.constant_stiffness_n_per_m;
    if (m.constant_k > 0.0) {
      // one pair always in contact: a single slice whose window spans the whole pitch
      m.slices = {{g.face_width_m, 0.0}};
      m.s_e = m.s_a + m.pbt * (1.0 - 1e-12);
    }
    m.k_mean = m.constant_k > 0.0 ? m.constant_k : rep.mesh_mean_n_per_m;
    const double j1 = model.bodies[m.pinion].inertia_kg_m2, j2 = model.bodies[m.wheel].inertia_kg_m2;
    m.m_e = j1 * j2 / (j1 * m.rb2 * m.rb2 + j2 * m.rb1 * m.rb1);
    m.mu = ms.friction_coefficient;
    m.damping_poly[0] = ms.damping_a;
    m.damping_poly[1] = ms.damping_b;
    m.damping_poly[2] = ms.damping_c;
    m.damping_poly[3] = ms.damping_d;
    // eq. (3): P [kW] = v^p b[mm] H[mm] √ν / (1e5 r) → W
    m.churn_coeff = ms.immersion_m > 0.0
                        ? 1e3 * (g.face_width_m / units::kMm.factor) *
                              (ms.immersion_m / units::kMm.factor) *
                              std::sqrt(ms.oil_viscosity_mm2_s) / (1e5 * ms.churning_r)
                        : 0.0;
    m.churn_p = ms.churning_p;
    m.sense = ms.mirrored ? -1.0 : 1.0;
    const double y_sum = std::accumulate(m.slices.begin(), m.slices.end(), 0.0,
                                         [](double acc, const MeshSlice& s) { return acc + s.width_m; });
    double y0 = 0.0;
    for (const MeshSlice& s : m.slices) {
      m.slice_y_frac.push_back((y0 + 0.5 * s.width_m) / y_sum);
      y0 += s.width_m;
    }
    m.max_pairs = static_cast<int>(std::ceil((m.s_e - m.s_a) / m.pbt)) + 1;
    const MeshPerturbation pert = perturbations.empty() ? MeshPerturbation{} : perturbations[i];
    const std::string pp = StrCat("perturbations[", i, "]");
    m.dev_p = PerTooth(pert.pinion.pitch_m, m.z1, 0.0, pp + ".pinion", "pitch_m");
    m.dev_w = PerTooth(pert.wheel.pitch_m, m.z2, 0.0, pp + ".wheel", "pitch_m");
    const auto wear_p = PerTooth(pert.pinion.wear_m, m.z1, 0.0, pp + ".pinion", "wear_m");
    const auto wear_w = PerTooth(pert.wheel.wear_m, m.z2, 0.0, pp + ".wheel", "wear_m");
    for (int t = 0; t < m.z1; ++t) m.dev_p[t] += wear_p[t];
    for (int t = 0; t < m.z2; ++t) m.dev_w[t] += wear_w[t];
    m.prof_p = PerTooth(pert.pinion.profile_slope_m, m.z1, 0.0, pp + ".pinion", "profile_slope_m");
    m.prof_w = PerTooth(pert.wheel.profile_slope_m, m.z2, 0.0, pp + ".wheel", "profile_slope_m");
    m.lead_p = PerTooth(pert.pinion.lead_slope_m, m.z1, 0.0, pp + ".pinion", "lead_slope_m");
    m.lead_w = PerTooth(pert.wheel.lead_slope_m, m.z2, 0.0, pp + ".wheel", "lead_slope_m");
    m.scale_p = PerTooth(pert.pinion.stiffness_scale, m.z1, 1.0, pp + ".pinion", "stiffness_scale");
    m.scale_w = PerTooth(pert.wheel.stiffness_scale, m.z2, 1.0, pp + ".wheel", "stiffness_scale");
    m.loss_p = PerTooth(pert.pinion.width_loss, m.z1, 0.0, pp + ".pinion", "width_loss");
    m.loss_w = PerTooth(pert.wheel.width_loss, m.z2, 0.0, pp + ".wheel", "width_loss");
    AssembleFlank(pert.pinion.flank, m.z1, pp + ".pinion.flank", m, m.flank_p);
    AssembleFlank(pert.wheel.flank, m.z2, pp + ".wheel.flank", m, m.flank_w);
    m.ecc_p = pert.pinion.eccentricity_m;
    m.ecc_p_phase = pert.pinion.eccentricity_phase_rad;
    m.ecc_w = pert.wheel.eccentricity_m;
    m.ecc_w_phase = pert.wheel.eccentricity_phase_rad;
    m.alpha_w = g.working_pressure_angle_rad;
    m.inv_sin_alpha_w = 1.0 / std::sin(g.working_pressure_angle_rad);
    for (const auto& [gear, body, side] :
         {std::tuple{&pert.pinion, m.pinion, ".pinion"}, std::tuple{&pert.wheel, m.wheel, ".wheel"}}) {
      if (gear->unbalance_kg_m == 0.0) continue;
      BodyElement& be = model.bodies[body];
      GEARSIM_CHECK_FIELD(be.lateral >= 0, mp + side, "unbalance_kg_m", gear->unbalance_kg_m, "kg m",
                          StrCat("body '", be.name, "' has no bearing, so no lateral degrees of "
                                 "freedom to carry the rotating force"));
      GEARSIM_CHECK_FIELD(gear->unbalance_kg_m > 0.0, mp + side, "unbalance_kg_m",
                          gear->unbalance_kg_m, "kg m", "must be >= 0");
      be.unbalance_kg_m = gear->unbalance_kg_m;
      be.unbalance_phase_rad = gear->unbalance_phase_rad;
    }
    m.inv_pbt = 1.0 / m.pbt;
    m.inv_path = 1.0 / (m.s_e - m.s_a);
    m.damping_per_kz = 2.0 * std::sqrt(m.k_mean * m.m_e) / m.k_mean;
    for (const auto& w : g.warnings) model.warnings.push_back(m.name + ": " + w);
    model.meshes.push_back(std::move(m));
  }
  for (const BearingSpec& b : rig.bearings) {
    BearingElement e;
    e.name = b.name;
    e.body = body_index[b.body];
    e.lateral = model.bodies[e.body].lateral;
    const double ca = std::cos(b.contact_angle_rad);
    const double dk_mm = b.rolling_element_diameter_m / units::kMm.factor;
    if (b.type == BearingType::kRoller) {
      // Palmgren line contact: δ = 0.0768 Q^0.9 / l^0.8 µm, Q_max = f_s R / e
      e.exponent = 0.9;
      e.coeff_um = 0.0768 * std::pow(b.load_factor / b.rolling_elements, 0.9) /
                   std::pow(b.roller_length_m / units::kMm.factor, 0.8);
    } else {
      // eq. (5): δ_r = C Q_max^(2/3) / (d_k^(1/3) cos α) µm, Q_max = f_s R / (e cos α)
      const double c5 = b.type == BearingType::kBall ? 0.44 : 0.70;
      e.exponent = 2.0 / 3.0;
      e.coeff_um = c5 * std::pow(b.load_factor / (b.rolling_elements * ca), 2.0 / 3.0) /
                   (std::cbrt(dk_mm) * ca);
    }
    e.force_law = PowerLaw(1.0 / e.exponent);
    e.inv_coeff_m = 1.0 / (units::kUm.factor * e.coeff_um);
    e.energy_factor = 1.0 / (1.0 / e.exponent + 1.0);
    e.tilt = model.bodies[e.body].tilt;
    e.z = b.axial_position_m;
    e.c = b.damping_n_s_per_m;
    e.mu = b.friction_coefficient;
    e.d_m = b.mean_diameter_m;
    model.bearings.push_back(e);
  }
  for (const BodyElement& body : model.bodies) {
    if (body.lateral < 0 || body.tilt >= 0) continue;
    std::vector<double> zs;
    for (const BearingElement& b : model.bearings) {
      if (model.bodies[b.body].name == body.name) zs.push_back(b.z);
    }
    if (std::any_of(zs.begin(), zs.end(), [&](double z) { return z != zs.front(); })) {
      model.warnings.push_back(StrCat("body ", body.name, ": bearings at different axial positions "
                                      "but no tilt_inertia_kg_m2, so they move together with the "
                                      "gear plane (no tilt)"));
    }
  }
  const std::string rec = rig.record_bearings;
  for (std::size_t i = 0; i < model.bearings.size(); ++i) {
    const std::string& n = model.bearings[i].name;
    bool on = rec.empty();
    std::stringstream ss(rec);
    for (std::string item; std::getline(ss, item, ',');) {
      item.erase(0, item.find_first_not_of(' '));
      item.erase(item.find_last_not_of(' ') + 1);
      on = on || item == n;
    }
    if (on) model.recorded_bearings.push_back(static_cast<int>(i));
  }
  {
    std::stringstream ss(rec);
    for (std::string item; std::getline(ss, item, ',');) {
      item.erase(0, item.find_first_not_of(' '));
      item.erase(item.find_last_not_of(' ') + 1);
      const bool known = std::any_of(rig.bearings.begin(), rig.bearings.end(),
                                     [&](const BearingSpec& b) { return b.name == item; });
      GEARSIM_CHECK_FIELD(known, path, "record_bearings", item, "", "no such bearing");
    }
  }
  if (rig.motor.model != MotorModel::kNone) {
    MotorElement& mo = model.motor;
    const MotorSpec& s = rig.motor;
    mo.body = body_index[s.body];
    mo.model = s.model;
    mo.speed = s.speed;
    mo.torque_n_m = s.torque_n_m;
    mo.sync_rated_rad_s = s.synchronous_speed_rad_s;
    if (s.model == MotorModel::kKloss) {
      const double mn = s.rated_power_w / s.rated_speed_rad_s;
      const double sn = (s.synchronous_speed_rad_s - s.rated_speed_rad_s) / s.synchronous_speed_rad_s;
      const double lam = s.breakdown_torque_ratio;
      mo.breakdown_torque_n_m = lam * mn;
      mo.breakdown_slip_speed_rad_s = sn * (lam + std::sqrt(lam * lam - 1.0)) * s.synchronous_speed_rad_s;
    }
    for (const TablePoint& p : s.table) mo.table.push_back({p.x * units::kRpm.factor, p.y});
  }
  if (rig.load.law != LoadLaw::kNone) {
    model.load.body = body_index[rig.load.body];
    model.load.spec = rig.load;
  }
  model.reference_body = model.motor.body >= 0 ? model.motor.body : 0;

  // rigid-limit speed ratios by walking shafts (1) and meshes (−z1/z2) from the reference
  {
    std::vector<bool> seen(model.bodies.size(), false);
    model.bodies[model.reference_body].speed_ratio = 1.0;
    seen[model.reference_body] = true;
    for (bool changed = true; changed;) {
      changed = false;
      auto link = [&](int a, int b, double ratio_b_over_a, const std::string& element) {
        for (int dir = 0; dir < 2; ++dir) {
          const int from = dir ? b : a, to = dir ? a : b;
          const double r = dir ? 1.0 / ratio_b_over_a : ratio_b_over_a;
          if (!seen[from]) continue;
          const double want = model.bodies[from].speed_ratio * r;
          if (!seen[to]) {
            model.bodies[to].speed_ratio = want;
            seen[to] = changed = true;
          } else {
            GEARSIM_CHECK_FIELD(std::abs(model.bodies[to].speed_ratio - want) <= 1e-9 * std::abs(want),
                                path, "meshes", element, "",
                                "closes a loop whose gear ratios differ (the loop would lock)");
          }
        }
      };
      for (const ShaftElement& s : model.shafts) link(s.from, s.to, 1.0, s.name);
      for (const MeshElement& m : model.meshes) {
        link(m.pinion, m.wheel, -static_cast<double>(m.z1) / m.z2, m.name);
      }
    }
  }
  model.test_mesh = static_cast<int>(model.meshes.size()) - 1;
  for (std::size_t i = 0; i < model.meshes.size(); ++i) {
    if (model.meshes[i].name == rig.test_mesh) model.test_mesh = static_cast<int>(i);
  }

  // channels (EvalOutputs order)
  for (const BodyElement& b : model.bodies) {
    model.channels.push_back({b.name + ".speed", "rad/s"});
    model.channels.push_back({b.name + ".angle", "rad"});
  }
  for (const ShaftElement& s : model.shafts) model.channels.push_back({s.name + ".torque", "N m"});
  for (const MeshElement& m : model.meshes) {
    model.channels.push_back({m.name + ".force", "N"});
    model.channels.push_back({m.name + ".dte", "m"});
    model.channels.push_back({m.name + ".stiffness", "N/m"});
    for (int p = 0; p < m.max_pairs; ++p) {
      model.channels.push_back({StrCat(m.name, ".pair", p, ".force"), "N"});
    }
  }
  for (int bi : model.recorded_bearings) {
    const std::string& n = model.bearings[bi].name;
    model.channels.push_back({n + ".displacement", "m"});
    model.channels.push_back({n + ".velocity", "m/s"});
    model.channels.push_back({n + ".acceleration", "m/s^2"});
    model.channels.push_back({n + ".force", "N"});
  }
  if (model.motor.body >= 0) model.channels.push_back({"motor.torque", "N m"});
  if (model.load.body >= 0) model.channels.push_back({"load.torque", "N m"});
  model.channels.push_back({"power.input", "W"});
  model.channels.push_back({"power.dissipated", "W"});
  model.channels.push_back({"energy.stored", "J"});

  // preload twist and static state at the t = 0 set point
  const bool solve_speed =
      model.motor.model == MotorModel::kKloss || model.motor.model == MotorModel::kTable;
  const double w0 = model.motor.body >= 0 ? SpeedSetPoint(model.motor.speed, 0.0) : 0.0;
  int preload_shaft = -1;
  if (!rig.preload.shaft.empty()) {
    for (std::size_t i = 0; i < model.shafts.size(); ++i) {
      if (model.shafts[i].name == rig.preload.shaft) preload_shaft = static_cast<int>(i);
    }
    for (std::size_t i = 0; i < model.meshes.size(); ++i) {
      if (model.meshes[i].name == rig.preload.mesh) model.test_mesh = static_cast<int>(i);
    }
    const MeshElement& pm = model.meshes[model.test_mesh];
    double t1 = rig.preload.pinion_torque_n_m;
    if (t1 == 0.0) t1 = rig.preload.unit_load_pa * pm.face_width_m * 4.0 * pm.rw1 * pm.rw1 / 2.0;
    model.preload_pinion_torque_n_m = t1;
    if (!rig.test_mesh.empty()) {
      for (std::size_t i = 0; i < model.meshes.size(); ++i) {
        if (model.meshes[i].name == rig.test_mesh) model.test_mesh = static_cast<int>(i);
      }
    }
    const int keep = model.test_mesh;
    for (std::size_t i = 0; i < model.meshes.size(); ++i) {
      if (model.meshes[i].name == rig.preload.mesh) model.test_mesh = static_cast<int>(i);
    }
    model.x0 = SolveStatic(model, w0, solve_speed, preload_shaft, t1);
    model.test_mesh = keep;
  } else {
    model.x0 = SolveStatic(model, w0, solve_speed, -1, 0.0);
  }
  return model;
}

}  // namespace gearsim::sim
