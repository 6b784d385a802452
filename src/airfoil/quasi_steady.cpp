#include "airfoil/quasi_steady.hpp"

#include <cmath>
#include <stdexcept>

#include "airfoil/polar_lookup.hpp"
#include "core/fast_math.hpp"
#include "core/units.hpp"

namespace stallflutter::airfoil {

SectionCoeffs quasi_steady_coeffs(const PolarLookup& t, const SectionInput& in, Region region) {
  SectionCoeffs c;
  c.A = in.A();
  c.B = in.B();
  const double a = wrap_angle_fast(in.alpha);
  const double a34 = wrap_angle_fast(in.alpha_three_quarter());
  // Circulatory force from the 3/4-chord angle, resolved with the geometric (c/4) angle
  // between the chord and the resultant velocity.
  const PolarLookup::Coeffs s = t.at(a34, in.mach);
  c.cl = s.cl;
  c.cd = s.cd;
  // sin and cos by the series below 0.5 rad (core/fast_math.hpp: no rounding-mode switch).
  double sa, ca;
  fastmath::sin_cos_small(a, sa, ca);
  c.cn = c.cl * ca + c.cd * sa;
  // Eq. (49): theoretical moment about c/4 for pitching about c/4 (damping in pitch), with the
  // pitch rate and acceleration of the chord: plunge and inflow changes act through alpha_34.
  const double hc = in.chord / (2.0 * in.U);
  const double Ap = std::isnan(in.pitch_rate) ? c.A : hc * in.pitch_rate;
  const double Bp = std::isnan(in.pitch_accel) ? c.B : hc * hc * in.pitch_accel;
  c.cm = s.cm - 0.5 * units::pi * (Ap + 0.375 * Bp);
  c.region_cn = c.region_cm = region;
  return c;
}

namespace {
const C81Table& non_null(const std::shared_ptr<const C81Table>& t) {
  if (!t) throw std::invalid_argument("steady model: null steady table");
  return *t;
}
}  // namespace

QuasiSteadyModel::QuasiSteadyModel(std::shared_ptr<const C81Table> table)
    : table_(std::move(table)), lookup_(non_null(table_)) {}

SectionCoeffs QuasiSteadyModel::step(const SectionInput& in, std::span<double>) const {
  const bool reversed = std::abs(wrap_angle(in.alpha)) > 0.5 * units::pi;
  return quasi_steady_coeffs(lookup_, in, reversed ? Region::Reversed : Region::Steady);
}

}  // namespace stallflutter::airfoil
