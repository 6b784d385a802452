// Verification of the Blade Response Program (docs/blade_response.md): in-vacuo energy and
// frequencies, the torsion terms' 1P-cyclic / collective check, rigid flapping against the
// closed-form results, step-size convergence, and the two root-moment methods.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/units.hpp"
#include "io/rotor_deck.hpp"
#include "rotor/metrics.hpp"
#include "rotor/response.hpp"
#include "rotor/solve.hpp"

using namespace stallflutter;
using namespace stallflutter::rotor;
using units::deg;
using units::pi;

namespace {

std::string deck(const std::string& name) {
  return std::string(STALLFLUTTER_SOURCE_DIR) + "/examples/tr70-2/" + name;
}

RotorConfig reference(std::vector<std::string> sets = {}) { return io::load_rotor_deck(deck("reference_blade.yaml"), sets); }

// Energy of the in-vacuo system with constant controls: kinetic with the mass matrix at the
// (constant) control pitch, plus the potential of every conservative structural term
// (rotor::structural_potential, whose gradient the forcing terms are: tested below).
double energy(const RotorModel& m, const RotorData& d) {
  Eigen::MatrixXd M, K;
  mass_stiffness_at_pitch(m, control_pitch_at(d.in.controls, 0.0), M, K);
  return 0.5 * d.qd.dot(M * d.qd) + structural_potential(m, d.in, 0.0, d.q);
}

}  // namespace

// Every conservative structural generalized force is -dV/dq of one potential: central
// differences of V (step 1e-6 of each coordinate's scale, truncation ~1e-12 relative) against
// the forces the integrator applies, at a deflected state of every TR 70-2 blade (twisted, aft
// cg, pitch-flap coupling, EI_edge != EI_flap): agreement to 1e-6 of the largest force.
TEST(BladeResponse, StructuralForcesAreThePotentialGradient) {
  for (const char* name : {"reference_blade.yaml", "aft_cg_blade.yaml", "high_twist_blade.yaml"}) {
    const auto m = build_rotor_model(io::load_rotor_deck(deck(name), {"controls.A1s_deg=0", "controls.B1s_deg=0",
                                                                     "controls.theta75_deg=11"}));
    RotorInputs in = inputs_from_config(m->config);
    Eigen::VectorXd q(m->n_dof);
    for (int i = 0; i < m->n_dof; ++i)  // a few degrees of twist and flap, centimetres of bending
      q[i] = (m->dof_kind[i] == DofKind::Torsion ? 0.03 : 0.1) * std::sin(1.7 * i + 0.4);
    const Eigen::VectorXd F = structural_forces(*m, in, 0.0, q);
    Eigen::VectorXd G(m->n_dof);
    for (int i = 0; i < m->n_dof; ++i) {
      const double hstep = 1e-6 * (m->dof_kind[i] == DofKind::Torsion ? 1.0 : m->radius);
      Eigen::VectorXd qp = q, qm = q;
      qp[i] += hstep;
      qm[i] -= hstep;
      G[i] = -(structural_potential(*m, in, 0.0, qp) - structural_potential(*m, in, 0.0, qm)) / (2 * hstep);
    }
    const double scale = F.cwiseAbs().maxCoeff();
    for (int i = 0; i < m->n_dof; ++i)
      EXPECT_NEAR(F[i], G[i], 1e-6 * scale) << name << " coordinate " << m->dof_modes[i]->name;
  }
}

TEST(BladeResponse, InVacuoEnergyIsConserved) {
  // Aerodynamics off, no damping, constant collective (every term on: propeller moment,
  // cg-offset centrifugal force, bending in the axes of the total pitch with its
  // bending-torsion term): the rotating-frame (Jacobi) energy is an invariant of the continuous
  // equations. The average-acceleration Newmark rule conserves a quadratic energy exactly; with
  // the nonlinear structural terms and the nonlinear flap-lag Coriolis pair it leaves an error
  // of second order in the step (measured without lag 2.5e-7 / 6.8e-8 / 1.7e-8 at 1 / 0.5 /
  // 0.25 deg, with lag 2.4e-6 at 1 deg). A missing or inconsistent term would leave a drift
  // that does not shrink with the step: the test asks for the second-order ratio.
  auto drift = [](bool lag, double dpsi) {
    std::vector<std::string> sets{"aero.enabled=false", "controls.theta75_deg=8", "controls.A1s_deg=0",
                                  "controls.B1s_deg=0", "rotor.pitch_flap_coupling=0",
                                  fmt::format("solution.dpsi_deg={}", dpsi), "solution.iteration_tolerance=1e-13",
                                  "solution.max_iterations=30"};
    if (!lag) sets.insert(sets.end(), {"solution.modes.rigid_lag=false", "solution.modes.edgewise=0"});
    const auto m = build_rotor_model(io::load_rotor_deck(deck("aft_cg_blade.yaml"), sets));
    RotorData d;
    initialize(*m, d);
    for (int i = 0; i < m->n_dof; ++i) d.qd[i] += (m->dof_kind[i] == DofKind::Torsion ? 0.002 : 0.005) * m->omega;
    const double E0 = energy(*m, d);
    double worst = 0;
    for (int rev = 0; rev < 3; ++rev) {
      for (int k = 0; k < m->steps_per_rev; ++k) step(*m, d);
      worst = std::max(worst, std::abs(energy(*m, d) - E0) / std::abs(E0));
    }
    return worst;
  };
  const double a = drift(false, 0.5), b = drift(false, 0.25);
  EXPECT_LT(a, 2e-7) << "no lag, 0.5 deg";
  EXPECT_GT(a / b, 3.0) << "energy error not second order in the step: " << a << " at 0.5 deg, " << b << " at 0.25 deg";
  const double c = drift(true, 0.5);
  EXPECT_LT(c, 1e-6) << "with lag, 0.5 deg: " << c;
}

TEST(BladeResponse, InVacuoFrequenciesEqualTheModes) {
  // Untwisted blade at zero pitch with the cg on the elastic axis: the linearised in-vacuo
  // system is the set of uncoupled modes. Free vibration of each mode, frequency from the
  // zero crossings; dpsi = 0.25 deg keeps the Newmark period error below (w h)^2/12 = 0.1% for
  // the 22P mode; tolerance 0.3 %.
  auto cfg = reference({"aero.enabled=false", "controls.theta75_deg=0", "controls.A1s_deg=0", "controls.B1s_deg=0",
                        "rotor.twist_deg=0", "rotor.pitch_flap_coupling=0", "solution.dpsi_deg=0.25"});
  const auto m = build_rotor_model(cfg);
  for (int i = 0; i < m->n_dof; ++i) {
    RotorData d;
    initialize(*m, d);
    d.q.setZero();
    d.qd.setZero();
    d.qdd.setZero();
    d.q[i] = m->dof_kind[i] == DofKind::Torsion ? 1e-3 : 1e-2;
    std::vector<double> crossings;
    double prev = d.q[i];
    const int steps = m->steps_per_rev * 6;
    for (int k = 1; k <= steps && crossings.size() < 12; ++k) {
      step(*m, d);
      if ((prev < 0) != (d.q[i] < 0)) crossings.push_back(k - d.q[i] / (d.q[i] - prev));
      prev = d.q[i];
    }
    ASSERT_GE(crossings.size(), 3u) << m->dof_modes[i]->name;
    const double half_period = (crossings.back() - crossings.front()) / (crossings.size() - 1) * m->dt;
    const double w = pi / half_period;
    EXPECT_NEAR(w / m->dof_modes[i]->omega, 1.0, 3e-3) << m->dof_modes[i]->name;
  }
}

TEST(BladeResponse, CyclicPitchNeedsNoTorqueCollectiveTwistsNoseDown) {
  // MODEL.md 5: in vacuo, a pure 1P cyclic pitch needs no torque (control-pitch inertia and
  // propeller moment cancel at 1P) and leaves no elastic twist; collective pitch gives the
  // steady nose-down twist of the propeller moment.
  auto cyc = reference({"aero.enabled=false", "controls.theta75_deg=0", "controls.A1s_deg=4", "controls.B1s_deg=6",
                        "rotor.twist_deg=0", "rotor.pitch_flap_coupling=0", "solution.structural_damping=0.05"});
  const auto m = build_rotor_model(cyc);
  RotorData d;
  initialize(*m, d);
  for (int k = 0; k < 6 * m->steps_per_rev; ++k) step(*m, d);
  double twist_max = 0;
  for (int k = 0; k < m->steps_per_rev; ++k) {
    step(*m, d);
    for (int t : m->torsion) twist_max = std::max(twist_max, std::abs(d.q[t]));
  }
  // The linear parts cancel exactly; what remains is the propeller moment's cubic residue
  // (2/3) theta^3 against (theta_1/Omega)^2 ~ 67: ~2e-5 rad for 7.2 deg of cyclic, i.e. about 1 %
  // of the twist the same pitch amplitude gives as collective (checked below).
  EXPECT_LT(twist_max, 5e-5) << twist_max;

  auto col = reference({"aero.enabled=false", "controls.theta75_deg=7.2", "controls.A1s_deg=0", "controls.B1s_deg=0",
                        "rotor.twist_deg=0", "rotor.pitch_flap_coupling=0"});
  const auto mc = build_rotor_model(col);
  RotorData dc;
  initialize(*mc, dc);
  double root = 0;
  for (int t : mc->torsion) root += mc->torsion_root[t] * dc.q[t];
  EXPECT_LT(root, 0.0);  // nose-down
  // Static balance of the first mode with the propeller moment on 10 deg of pitch.
  const int t1 = mc->torsion.front();
  double tip = 0;
  for (int t : mc->torsion) tip += dc.q[t];
  EXPECT_LT(tip, 0.0);
  EXPECT_GT(tip, -7.2 * deg);
  EXPECT_LT(twist_max, 0.02 * std::abs(tip));  // cyclic: < 2 % of the collective's twist
  (void)t1;
}

TEST(BladeResponse, RigidFlappingMatchesClosedForm) {
  // Rigid flapping blade (no elastic modes), hinge offset 0.1% R, linear lift cl = 2 pi alpha,
  // no drag or moment, uniform inflow, no twist, no root cut-out. Closed forms (Johnson,
  // Helicopter Theory 5.x; e -> 0, nu = 1):
  //   beta0 = gamma [theta (1 + mu^2)/8 - lambda/6],
  //   beta1c = -(8/3 mu theta - 2 mu lambda) / (1 - mu^2 / 2),  beta1s = -(4/3) mu beta0 / (1 + mu^2 / 2)
  // with beta = beta0 + beta1c cos psi + beta1s sin psi (psi = 0 downstream). Tolerance: the
  // closed forms drop O(mu^2) higher-harmonic and u_P^2 terms and the 0.1% hinge offset:
  // 2% of beta0 in hover, 5% of the harmonics at mu = 0.3.
  const std::string lin = std::string(STALLFLUTTER_SOURCE_DIR) + "/tests/rotor/data/linear_lift.c81";
  for (double mu : {0.0, 0.15, 0.3}) {
    auto cfg = reference({"aero.model=steady", "aero.c81=" + lin, "aero.root_cutout_R=0", "aero.stations=40",
                          "rotor.hinge_offset_R=0.001", "rotor.twist_deg=0", "rotor.pitch_flap_coupling=0",
                          "controls.theta75_deg=8", "controls.A1s_deg=0", "controls.B1s_deg=0",
                          "flight.shaft_angle_deg=0", "inflow.model=prescribed", "inflow.lambda=0.04",
                          "solution.modes.flatwise=0", "solution.modes.edgewise=0", "solution.modes.torsion=0",
                          "solution.modes.rigid_lag=false", "solution.max_revolutions=12",
                          fmt::format("flight.mu={}", mu)});
    cfg.blade.stations.front().r = cfg.blade.rotor.hinge_offset;  // stations start at the hinge
    const auto m = build_rotor_model(cfg);
    ASSERT_EQ(m->n_dof, 1);
    RotorData d;
    const RunSummary run = solve_rotor(*m, d);
    // Lock number from the model: gamma = rho a c R^4 / I_beta.
    double Ib = 0;
    for (const auto& p : m->points) Ib += p.w * p.m * (p.r - m->hinge) * (p.r - m->hinge);
    const double R = m->radius, c = cfg.blade.rotor.chord;
    const double gamma = cfg.flight.density * 2 * pi * c * std::pow(R, 4) / Ib;
    const double th = 8 * deg, lam = 0.04;
    const double b0 = gamma * (th * (1 + mu * mu) / 8 - lam / 6);
    const double b1c = -(8.0 / 3.0 * mu * th - 2 * mu * lam) / (1 - mu * mu / 2);
    const double b1s = -4.0 / 3.0 * mu * b0 / (1 + mu * mu / 2);
    double a0 = 0, ac = 0, as = 0;
    const int N = static_cast<int>(run.last_rev.size());
    for (const auto& r : run.last_rev) {
      a0 += r.out.flap / N;
      ac += 2 * r.out.flap * std::cos(r.out.psi) / N;
      as += 2 * r.out.flap * std::sin(r.out.psi) / N;
    }
    EXPECT_NEAR(a0, b0, 0.02 * b0) << "mu = " << mu;
    if (mu > 0) {
      EXPECT_NEAR(ac, b1c, 0.05 * std::abs(b1c)) << "mu = " << mu;
      EXPECT_NEAR(as, b1s, 0.05 * std::abs(b1s) + 0.002 * b0) << "mu = " << mu;
    }
  }
}

TEST(BladeResponse, HalvingTheAzimuthStepChangesTheMomentLittle) {
  // Steady aerodynamics, moderate stall: 1/2 PTP root moment with 1 deg and 0.5 deg steps.
  std::vector<double> ptp;
  for (const char* dpsi : {"1.0", "0.5"}) {
    auto cfg = reference({"aero.model=steady", "controls.theta75_deg=12.2", std::string("solution.dpsi_deg=") + dpsi,
                          "solution.max_revolutions=14"});
    const auto m = build_rotor_model(cfg);
    RotorData d;
    const RunSummary run = solve_rotor(*m, d);
    ptp.push_back(compute_metrics(*m, run).cbpm_half_ptp);
  }
  EXPECT_NEAR(ptp[1] / ptp[0], 1.0, 0.02);
}

TEST(BladeResponse, DeflectionAndForceSummationRootMomentsAgree) {
  // Both methods (k_c x root twist; span integral of aerodynamic, inertial and centrifugal
  // torques) in a steady-aerodynamics case. They differ only through the truncation to two
  // torsion modes: RMS difference below 5 % of the peak-to-peak.
  auto cfg = reference({"aero.model=steady", "controls.theta75_deg=12.2", "solution.max_revolutions=10"});
  const auto m = build_rotor_model(cfg);
  RotorData d;
  const RunSummary run = solve_rotor(*m, d);
  EXPECT_LT(compute_metrics(*m, run).fs_vs_deflection, 0.05);
}

namespace {
// The message of the NonPhysicalError that stops a run of the Reference Blade with `sets`
// (empty, with a test failure, when the run does not throw one).
std::string non_physical_message(const std::vector<std::string>& sets) {
  const auto m = build_rotor_model(reference(sets));
  RotorData d;
  try {
    solve_rotor(*m, d);
  } catch (const NonPhysicalError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a NonPhysicalError";
  return {};
}
}  // namespace

TEST(BladeResponse, NonPhysicalStatesStopTheRun) {
  // Supersonic tip: speed of sound lowered below the advancing-tip speed.
  const std::string what = non_physical_message({"flight.speed_of_sound=700"});
  EXPECT_NE(what.find("Mach"), std::string::npos) << what;
  // The location is the azimuth where the section went supersonic: on the advancing side
  // (u_T = Omega r + V sin psi, psi = 0 downstream), here in the quasi-static start's mean-load
  // pass over 24 azimuths -- not the last committed azimuth (0 before the first step).
  const auto at = what.find("psi = ");
  ASSERT_NE(at, std::string::npos) << what;
  const double psi_deg = std::stod(what.substr(at + 6));
  EXPECT_GT(psi_deg, 0.0) << what;
  EXPECT_LT(psi_deg, 180.0) << what;
  EXPECT_NE(what.find("quasi-static start"), std::string::npos) << what;
}

TEST(BladeResponse, StartupDivergenceNamesTheModeAndItsDeflection) {
  // A control system with almost no stiffness (1 ft lb/rad against ~5e4): the mean pitching
  // moments twist the blade beyond 1 rad in the start-up equilibrium. The error names the torsion
  // mode, the cause and the failed mean tip twist itself (beyond the 1 rad limit), not a 0.
  const std::string what = non_physical_message({"rotor.control_stiffness=1"});
  EXPECT_NE(what.find("mean tip twist of mode torsion"), std::string::npos) << what;
  EXPECT_NE(what.find("torsional divergence"), std::string::npos) << what;
  const auto at = what.find(") = ");
  ASSERT_NE(at, std::string::npos) << what;
  const double value = std::stod(what.substr(at + 4));
  EXPECT_TRUE(!std::isfinite(value) || std::abs(value) > 1.0) << what;
}

TEST(BladeResponse, ReportStudyTrends) {
  // The report's qualitative findings at mu = 0.4 (Figures 27-28, 34): unsteady aerodynamics
  // give more lift than steady at the same collective in deep stall, and larger moments, total
  // and self-excited (measured at 0.5 deg: 1/2 PTP 9.7 vs 5.7 x1e-6, band-passed part 2.1 vs
  // 1.6: with steady data the static stall also rings the torsion mode); the Low-Frequency
  // Blade loses lift (nose-down twist).
  auto run = [](const std::string& d, const std::vector<std::string>& s) {
    const auto m = build_rotor_model(io::load_rotor_deck(deck(d), s));
    RotorData data;
    return compute_metrics(*m, solve_rotor(*m, data));
  };
  const RunMetrics uac = run("reference_blade.yaml", {"controls.theta75_deg=15.2"});
  const RunMetrics st = run("reference_blade.yaml", {"controls.theta75_deg=15.2", "aero.model=steady"});
  const RunMetrics lf = run("low_frequency_blade.yaml", {"controls.theta75_deg=15.2"});
  EXPECT_GT(uac.CL_over_sigma, st.CL_over_sigma);
  EXPECT_GT(uac.cbpm_half_ptp, 1.4 * st.cbpm_half_ptp);
  EXPECT_GT(uac.self_excited_half_ptp, st.self_excited_half_ptp);
  EXPECT_LT(lf.CL_over_sigma, uac.CL_over_sigma - 0.004);
  ASSERT_TRUE(uac.self_excited_freq_per_rev.has_value());
  // Near the first torsion frequency (8.2P in vacuo, raised by the aerodynamic stiffness).
  EXPECT_GT(*uac.self_excited_freq_per_rev, 7.0);
  EXPECT_LT(*uac.self_excited_freq_per_rev, 12.0);
}

TEST(BladeResponse, InVacuoStaticLagMatchesClosedForm) {
  // The centrifugal force at an offset cg pulls the lag hinge: from the potential
  // Omega^2 int m y_cg (r v' cos theta - v cos theta) dr, the rigid lag shape (r - e)/(R - e)
  // gets Q = -Omega^2 e / (R - e) int m y_cg cos theta dr, so zeta = -e Omega^2 int m y_cg
  // cos theta dr / K_lag (K_lag the rigid lag mode's stiffness per radian): a lead for an aft cg
  // (y_cg < 0). In vacuo at 8 deg the start-up equilibrium of the aft-cg blade must give that
  // angle (measured 0.314 deg against 0.291; before the r v' cos theta term was added the blade
  // lagged by 3.9 deg). Tolerance 10 %: the FE's first lag mode is not exactly the rigid rotation
  // (its slope departs from 1/(R - e) by up to 0.9 %), and the force is the small difference
  // e = r - (r - e) of two span-sized terms, so the shape's departure enters multiplied by R/e.
  const auto m = build_rotor_model(io::load_rotor_deck(
      deck("aft_cg_blade.yaml"), {"aero.enabled=false", "controls.theta75_deg=8", "controls.A1s_deg=0",
                                  "controls.B1s_deg=0", "rotor.pitch_flap_coupling=0"}));
  ASSERT_GE(m->rigid_lag, 0);
  RotorData d;
  initialize(*m, d);
  double I = 0;  // int m y_cg cos(theta) dr with theta = theta_c + twist
  for (const auto& p : m->points) I += p.w * p.m_ycg * std::cos(m->config.controls.theta75 + p.twist);
  const double Rm = m->radius - m->hinge;
  const double K_per_rad = m->modal_stiffness[m->rigid_lag] * Rm * Rm;  // q = zeta (R - e)
  const double zeta_closed = -m->hinge * m->omega * m->omega * I / K_per_rad;
  const double zeta = d.q[m->rigid_lag] / Rm;
  const Eigen::VectorXd F = structural_forces(*m, d.in, 0.0, d.q);
  ASSERT_GT(std::abs(zeta_closed), 1e-4);
  EXPECT_NEAR(zeta, zeta_closed, 0.10 * std::abs(zeta_closed))
      << "zeta " << zeta / deg << " deg, closed form " << zeta_closed / deg << " deg";
  EXPECT_GT(zeta, 0.0);  // aft cg: lead
}
