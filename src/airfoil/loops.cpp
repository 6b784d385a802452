#include "airfoil/loops.hpp"

#include <cmath>
#include <fmt/format.h>

#include "airfoil/theory.hpp"
#include "core/error.hpp"
#include "core/units.hpp"

namespace stallflutter::airfoil {

void LoopSpec::validate() const {
  require_finite(mach, "--mach");
  require_finite(alpha_mean, "--alpha-mean");
  require_finite(alpha_amp, "--alpha-amp");
  require_finite(k, "--k");
  if (!(mach >= 0.0 && mach < 1.0)) throw InputError("--mach", fmt::format("{}", mach), "a Mach number in [0, 1)");
  // alpha_bar > 0: the damping parameter is the cycle's work over pi alpha_bar^2 (loops.hpp), undefined
  // at zero amplitude (a steady point is `airfoil coeffs`).
  if (!(alpha_amp > 0.0 && alpha_amp < units::pi / 2))
    throw InputError("--alpha-amp", fmt::format("{} deg", units::to_deg(alpha_amp)), "an amplitude in (0, 90) deg");
  if (!(std::abs(alpha_mean) < units::pi))
    throw InputError("--alpha-mean", fmt::format("{} deg", units::to_deg(alpha_mean)), "a mean angle in (-180, 180) deg");
  if (!(k > 0.0 && k <= 5.0)) throw InputError("--k", fmt::format("{}", k), "a reduced frequency in (0, 5]");
  if (cycles < 1 || cycles > 1000) throw InputError("--cycles", fmt::format("{}", cycles), "1 to 1000 cycles");
  if (points < 8 || points > 100000) throw InputError("--points", fmt::format("{}", points), "8 to 100000 points per cycle");
  if (!(chord > 0.0)) throw InputError("chord", fmt::format("{}", chord), "a chord > 0 m");
}

double LoopSpec::velocity() const { return std::max(mach, 0.01) * speed_of_sound; }
double LoopSpec::omega() const { return 2.0 * velocity() * k / chord; }

namespace {
SectionInput loop_input(const LoopSpec& s, double phase) {
  SectionInput in;
  const double w = s.omega();
  in.alpha = s.alpha_mean + s.alpha_amp * std::cos(phase);                // Eq. (8)
  in.alpha_dot = -w * s.alpha_amp * std::sin(phase);                      // Eq. (9)
  in.alpha_ddot = -w * w * s.alpha_amp * std::cos(phase);                 // Eq. (10)
  in.U = s.velocity();
  in.mach = s.mach;
  in.chord = s.chord;
  return in;
}
}  // namespace

Loop run_loop(const SectionModel& model, const LoopSpec& spec) {
  spec.validate();
  const int n = spec.points;
  const double dphi = 2.0 * units::pi / n;
  const double dt = dphi / spec.omega();
  std::vector<double> state(model.state_size());
  SectionInput in = loop_input(spec, 0.0);
  model.init(in, state);
  const int cycles = model.state_size() == 0 ? 1 : spec.cycles;
  Loop loop;
  loop.points.reserve(n);
  for (int cyc = 0; cyc < cycles; ++cyc) {
    const bool last = cyc == cycles - 1;
    for (int i = 0; i < n; ++i) {
      const double phase = i * dphi;
      in = loop_input(spec, phase);
      in.dt = (cyc == 0 && i == 0) ? 0.0 : dt;
      const SectionCoeffs c = model.step(in, state);
      if (last) loop.points.push_back({units::to_deg(phase), in.alpha, c});
    }
  }
  std::vector<double> a, cm;
  for (const auto& p : loop.points) {
    a.push_back(p.alpha);
    cm.push_back(p.c.cm);
  }
  loop.damping = damping_parameter(a, cm, spec.alpha_amp);
  return loop;
}

Loop theory_loop(const LoopSpec& spec) {
  spec.validate();
  Loop loop;
  const int n = spec.points;
  std::vector<double> a, cm;
  for (int i = 0; i < n; ++i) {
    const double phase = 2.0 * units::pi * i / n;
    const TheoryCoeffs t = theory_sinusoidal(spec.alpha_mean, spec.alpha_amp, spec.k, phase);
    LoopPoint p;
    p.phase_deg = units::to_deg(phase);
    p.alpha = spec.alpha_mean + spec.alpha_amp * std::cos(phase);
    p.c.cn = t.cn;
    p.c.cm = t.cm;
    p.c.cl = t.cn * std::cos(p.alpha);  // theory has no drag
    p.c.cd = 0.0;
    p.c.A = -spec.k * spec.alpha_amp * std::sin(phase);
    p.c.B = -spec.k * spec.k * spec.alpha_amp * std::cos(phase);
    p.c.region_cn = p.c.region_cm = Region::Unsteady;
    loop.points.push_back(p);
    a.push_back(p.alpha);
    cm.push_back(t.cm);
  }
  loop.damping = damping_parameter(a, cm, spec.alpha_amp);
  return loop;
}

double damping_parameter(const std::vector<double>& alpha, const std::vector<double>& cm, double alpha_bar) {
  const std::size_t n = alpha.size();
  if (n < 3 || cm.size() != n || !(alpha_bar > 0.0)) return 0.0;
  double integral = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    integral += 0.5 * (cm[i] + cm[j]) * (alpha[j] - alpha[i]);
  }
  return -integral / (units::pi * alpha_bar * alpha_bar);
}

}  // namespace stallflutter::airfoil
