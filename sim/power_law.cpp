// SPDX-License-Identifier: MIT
#include "sim/power_law.h"

#include <cmath>

namespace gearsim::sim {

PowerLaw::PowerLaw(double p) : p_(p) {
  double c = 1.0;
  for (int k = 0; k < static_cast<int>(c_.size()); ++k) {
    c_[k] = c;
    c *= (p - k) / (k + 1);
  }
  for (int k = 0; k < kCells; ++k) {
    const double mk = 1.0 + (k + 0.5) / kCells;
    cell_pow_[k] = std::pow(mk, p);
    cell_inv_[k] = 1.0 / mk;
  }
  for (int e = -kMaxExp; e <= kMaxExp; ++e) exp_pow_[e + kMaxExp] = std::exp2(e * p);
}

}  // namespace gearsim::sim
