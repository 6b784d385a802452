// Inputs and outputs for real rotors: pitch-link geometry, delta-3, controls conventions and
// swashplate phase, airfoils along the span, the lag-damper table, harmonics and the energy
// balance of the aerodynamic work on the torsion modes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "core/error.hpp"
#include "core/units.hpp"
#include "io/blade_deck.hpp"
#include "io/channels.hpp"
#include "io/rotor_deck.hpp"
#include "io/run_output.hpp"
#include "rotor/control_convention.hpp"
#include "rotor/energy.hpp"
#include "rotor/harmonics.hpp"
#include "rotor/lag_damper.hpp"
#include "rotor/section_loads.hpp"
#include "rotor/solve.hpp"
#include "rotor/station_aero.hpp"

using namespace stallflutter;
using namespace stallflutter::rotor;
using units::deg;

namespace {
const std::string kDir = std::string(STALLFLUTTER_SOURCE_DIR) + "/examples/tr70-2";
const std::string kRef = kDir + "/reference_blade.yaml";

YAML::Node deck() { return io::read_yaml_file(kRef); }
RotorConfig config(const YAML::Node& d) { return io::rotor_config_from_yaml(d, kDir); }

RunSummary run(const RotorModel& m) {
  RotorData d;
  return solve_rotor(m, d);
}
void short_run(YAML::Node d, int revs = 2) {
  d["solution"]["max_revolutions"] = revs;
  d["solution"]["min_revolutions"] = revs;
}
const std::vector<double>& column(const io::ChannelTable& t, const std::string& name) {
  const int i = t.index(name);
  if (i < 0) throw std::runtime_error("no channel " + name);
  return t.columns[static_cast<std::size_t>(i)];
}
}  // namespace

// The pitch link (stiffness k_l at horn arm a) is the control spring k_c = k_l a^2, and its axial
// load is the root pitching moment over the arm: load x arm = root moment. Independently of that
// definition, the load equals the link's stiffness times its stretch, k_l a theta_e(root).
TEST(PitchLink, LoadTimesArmIsTheRootPitchingMoment) {
  YAML::Node d = deck();
  short_run(d);
  const auto base = build_rotor_model(config(d));
  d["rotor"].remove("control_stiffness");
  d["rotor"]["pitch_horn_arm"] = 0.5;              // ft
  d["rotor"]["pitch_link_stiffness"] = 1.0e5 / 0.25;  // lbf/ft: k_l a^2 = the deck's 1e5 ft lbf/rad
  const auto m = build_rotor_model(config(d));
  EXPECT_NEAR(m->k_control / base->k_control, 1.0, 1e-12);
  EXPECT_NEAR(m->modes.torsion.front().per_rev / base->modes.torsion.front().per_rev, 1.0, 1e-12);

  const RunSummary r = run(*m);
  const io::ChannelTable t = io::run_channel_table(*m, r);
  const double arm = 0.5 * units::ft, kl = m->k_control / (arm * arm);
  const auto& load = column(t, "pitch_link_load_N");
  const auto& M = column(t, "root_moment_Nm");
  const auto rec = io::kept_records(r);
  ASSERT_EQ(load.size(), rec.size());
  double scale = 0;
  for (double x : M) scale = std::max(scale, std::abs(x));
  ASSERT_GT(scale, 100.0);
  for (std::size_t i = 0; i < load.size(); ++i) {
    EXPECT_NEAR(load[i] * arm, M[i], 1e-12 * scale);
    // stretch of the link: the horn's end moves a theta_e(root) (rad), theta_e(root) = sum gamma_k(e) q_k
    const double th_root = m->torsion_root.dot(rec[i]->q);
    // The step's outputs are evaluated at its last iterate, the record's q after the final
    // correction: they differ by the iteration tolerance (1e-5 of the moment seen), 1e-4 here.
    EXPECT_NEAR(load[i], kl * arm * th_root, 1e-4 * scale / arm);
  }
  // Blade 1 has its own column, and a trailing horn reverses the sign.
  EXPECT_GE(t.index("pitch_link_load_N_b1"), 0);
  d["rotor"]["pitch_horn_side"] = "trailing";
  const auto mt = build_rotor_model(config(d));
  const auto tt = io::run_channel_table(*mt, run(*mt));
  EXPECT_NEAR(column(tt, "pitch_link_load_N")[10], -load[10], 1e-9 * std::abs(load[10]));
  // Without a horn arm there is no such column.
  EXPECT_LT(io::run_channel_table(*base, run(*base)).index("pitch_link_load_N"), 0);
}

TEST(PitchLink, Delta3IsTheAngleOfThePitchFlapCoupling) {
  YAML::Node d = deck();
  d["rotor"].remove("pitch_flap_coupling");
  d["rotor"]["delta3_deg"] = std::atan(0.17) / deg;
  EXPECT_NEAR(config(d).blade.rotor.pitch_flap_coupling, 0.17, 1e-14);
  d["rotor"]["pitch_flap_coupling"] = 0.17;  // both: an error naming both keys
  try {
    config(d);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rotor.pitch_flap_coupling"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rotor.delta3_deg"), std::string::npos) << e.what();
  }
}

// theta0 + theta1c cos psi + theta1s sin psi (CAMRAD II / RCAS) is the report's theta75 - A1s cos
// psi - B1s sin psi with theta1c = -A1s, theta1s = -B1s (theta0 at 0.75R); a swashplate phase D
// gives the blade at psi the swashplate's cyclic at psi + D.
TEST(Controls, HarmonicFormAndSwashplatePhase) {
  YAML::Node d = deck();
  const Controls rep = config(d).controls;
  d["controls"] = YAML::Node(YAML::NodeType::Map);
  d["controls"]["theta0_deg"] = 14.2;
  d["controls"]["theta1c_deg"] = 2.0;
  d["controls"]["theta1s_deg"] = -9.0;
  const RotorConfig h = config(d);
  EXPECT_NEAR(h.controls.theta75, rep.theta75, 1e-15);
  EXPECT_NEAR(h.controls.A1s, rep.A1s, 1e-15);
  EXPECT_NEAR(h.controls.B1s, rep.B1s, 1e-15);
  EXPECT_TRUE(h.control_convention.harmonic);
  // theta0 at another radius: the collective there, theta75 = theta0 - twist(r_ref) with the
  // deck's linear twist -4 deg per radius, +1 deg at 0.5R.
  d["controls"]["theta0_reference_R"] = 0.5;
  EXPECT_NEAR(config(d).controls.theta75, rep.theta75 - 1.0 * deg, 1e-12);

  ControlConvention cv;
  cv.swashplate_phase = 90 * deg;
  const Controls b = blade_controls(cv, {10 * deg, -2 * deg, 9 * deg});
  for (double psi = 0; psi < 6.3; psi += 0.5) {
    const double blade = b.theta75 - b.A1s * std::cos(psi) - b.B1s * std::sin(psi);
    const double plate = 10 * deg + 2 * deg * std::cos(psi + cv.swashplate_phase) - 9 * deg * std::sin(psi + cv.swashplate_phase);
    EXPECT_NEAR(blade, plate, 1e-15);
  }
  cv.harmonic = true;
  cv.twist_at_reference = 0.3 * deg;
  const auto back = deck_controls(cv, blade_controls(cv, {10 * deg, 1 * deg, -3 * deg}));
  EXPECT_NEAR(back[0], 10 * deg, 1e-15);
  EXPECT_NEAR(back[1], 1 * deg, 1e-15);
  EXPECT_NEAR(back[2], -3 * deg, 1e-15);
  // Both forms at once: an error naming both keys.
  d["controls"]["A1s_deg"] = 1.0;
  EXPECT_THROW(config(d), InputError);
}

// Two airfoils along the span blend linearly over the transition width centred on their
// boundary: c = (1 - w) c_inner + w c_outer with w rising from 0 to 1 across the width.
TEST(SpanAirfoils, TwoAirfoilsBlendAtTheTransition) {
  YAML::Node d = deck();
  d["aero"]["model"] = "steady";
  YAML::Node a(YAML::NodeType::Sequence), in, out;
  in["name"] = "inner";
  in["r_R"] = std::vector<double>{0.2, 0.6};
  in["builtin"] = "naca0012";
  out["name"] = "outer";
  out["r_R"] = std::vector<double>{0.6, 1.0};
  out["c81"] = std::string(STALLFLUTTER_SOURCE_DIR) + "/tests/rotor/data/linear_lift.c81";
  a.push_back(in);
  a.push_back(out);
  d["aero"]["airfoils"] = a;
  d["aero"]["airfoil_transition_R"] = 0.1;
  const auto m = build_rotor_model(config(d));
  ASSERT_EQ(m->section_models.size(), 2u);
  int blended = 0;
  for (int s = 0; s < m->n_stations(); ++s) {
    const auto& st = m->stations[s];
    const double x = st.r / m->radius;
    const double w = std::clamp((x - 0.55) / 0.1, 0.0, 1.0);  // expected weight of the outer airfoil
    airfoil::SectionInput i;
    i.alpha = 9 * deg;
    i.U = 180;
    i.mach = 0.5;
    i.chord = st.chord;
    std::vector<double> state(station_state_size(*m));
    const auto c = station_coefficients(*m, s, i, state, true);
    const auto ci = m->section_models[0]->step(i, {}), co = m->section_models[1]->step(i, {});
    EXPECT_NEAR(c.cn, (1 - w) * ci.cn + w * co.cn, 1e-12) << x;
    EXPECT_NEAR(c.cm, (1 - w) * ci.cm + w * co.cm, 1e-12) << x;
    EXPECT_NEAR(c.cd, (1 - w) * ci.cd + w * co.cd, 1e-12) << x;
    if (w > 0 && w < 1) {
      ++blended;
      EXPECT_EQ(station_airfoil_label(*m, s), fmt::format("inner/outer (w = {:.3f})", w));
    } else {
      EXPECT_EQ(station_airfoil_label(*m, s), w == 0 ? "inner" : "outer");
    }
  }
  EXPECT_EQ(blended, 2);  // strips of 0.04R: two stations lie in the 0.1R transition
  airfoil::SectionInput i;
  i.alpha = 9 * deg;
  i.U = 180;
  i.mach = 0.5;
  ASSERT_GT(std::abs(m->section_models[0]->step(i, {}).cn - m->section_models[1]->step(i, {}).cn), 0.01);  // a blend to see
}

// A force-velocity table that is linear is the linear damper arm^2 dF/dv: the same run.
TEST(LagDamper, LinearTableIsTheLinearDamper) {
  YAML::Node d = deck();
  short_run(d);
  d["rotor"]["lag_damper"] = 2.0e4;  // ft lbf s/rad
  const auto lin = build_rotor_model(config(d));
  d["rotor"].remove("lag_damper");
  d["rotor"]["lag_damper_table"]["arm"] = 0.5;  // ft: dF/dv = 2e4 / 0.25 lbf s/ft
  d["rotor"]["lag_damper_table"]["velocity"] = std::vector<double>{0.0, 1.0, 2.0};
  d["rotor"]["lag_damper_table"]["force"] = std::vector<double>{0.0, 8.0e4, 16.0e4};
  const auto tab = build_rotor_model(config(d));
  const RunSummary a = run(*lin), b = run(*tab);
  ASSERT_EQ(a.last_rev.size(), b.last_rev.size());
  double worst = 0, scale = 0;
  for (std::size_t i = 0; i < a.last_rev.size(); ++i) {
    worst = std::max(worst, std::abs(a.last_rev[i].out.root_moment - b.last_rev[i].out.root_moment));
    scale = std::max(scale, std::abs(a.last_rev[i].out.root_moment));
  }
  EXPECT_LT(worst, 1e-6 * scale);  // the table's remainder is zero to round-off, iterated to 1e-7
  // A softening (real) damper: less force at high stroke rates than the linear one.
  d["rotor"]["lag_damper_table"]["force"] = std::vector<double>{0.0, 8.0e4, 10.0e4};
  const auto soft = build_rotor_model(config(d));
  EXPECT_LT(std::abs(lag_damper_moment(*soft, 3.0)), std::abs(lag_damper_moment(*tab, 3.0)));
  EXPECT_NEAR(lag_damper_moment(*soft, -0.5), -lag_damper_moment(*soft, 0.5), 1e-9);
}

// A twist table silently replacing rotor.twist_deg would move the pitch at 0.75R: an error naming both.
TEST(SpanTables, TwistTableAndLinearTwistConflict) {
  YAML::Node d = deck();
  d["blade"]["twist"]["r_R"] = std::vector<double>{0.0, 1.0};
  d["blade"]["twist"]["twist_deg"] = std::vector<double>{8.0, 0.0};
  d["blade"]["twist"]["reference_R"] = 1.0;
  try {
    config(d);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("blade.twist"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rotor.twist_deg"), std::string::npos) << e.what();
  }
  // Without the linear twist: the table, shifted to zero at 0.75R (theta75 stays the pitch there).
  d["rotor"].remove("twist_deg");
  const RotorConfig c = config(d);
  EXPECT_NEAR(structure::section_at(c.blade, 0.75 * c.blade.rotor.radius).twist, 0.0, 1e-14);
  EXPECT_NEAR(structure::section_at(c.blade, 0.0).twist, 6.0 * deg, 1e-14);
}

// harmonics: a signal of known harmonics over two revolutions from any start is recovered, and a
// run's channels are reconstructed from their harmonics up to the Nyquist order.
TEST(Harmonics, AnalysisReconstructsTheSignal) {
  const int N = 720;
  std::vector<double> psi, x;
  for (int i = 0; i < 2 * N; ++i) {
    const double p = 0.3 + 2 * units::pi * i / N;
    psi.push_back(p);
    x.push_back(1.5 + 2.0 * std::cos(p - 0.4) + 0.7 * std::cos(5 * p + 2.0) + 0.1 * std::cos(40 * p - 3.0));
  }
  const auto h = harmonic_analysis(psi, x, 50);
  ASSERT_EQ(h.size(), 51u);
  EXPECT_NEAR(h[0].amplitude, 1.5, 1e-12);
  EXPECT_NEAR(h[1].amplitude, 2.0, 1e-12);
  EXPECT_NEAR(h[1].phase_deg, 0.4 / deg, 1e-9);
  EXPECT_NEAR(h[5].amplitude, 0.7, 1e-12);
  EXPECT_NEAR(h[5].phase_deg, -2.0 / deg, 1e-9);
  EXPECT_NEAR(h[40].amplitude, 0.1, 1e-12);
  EXPECT_NEAR(h[3].amplitude, 0.0, 1e-12);
  for (std::size_t i = 0; i < psi.size(); i += 37) EXPECT_NEAR(harmonic_sum(h, psi[i]), x[i], 1e-12);

  YAML::Node d = deck();
  short_run(d);
  const auto m = build_rotor_model(config(d));
  const io::ChannelTable t = io::run_channel_table(*m, run(*m));
  for (const char* name : {"root_moment_Nm", "Fz_N", "flap_deg"}) {
    const auto& v = column(t, name);
    const auto hh = harmonic_analysis(t.psi, v, 1000);  // to the Nyquist order
    double rms = 0, worst = 0;
    for (double y : v) rms += y * y / v.size();
    for (std::size_t i = 0; i < v.size(); ++i) worst = std::max(worst, std::abs(harmonic_sum(hh, t.psi[i]) - v[i]));
    // All but the Nyquist term: what is left is that term, the step-to-step alternation the
    // step iteration leaves (4e-4 of the RMS for the stalled root moment, 1e-4 for the others).
    EXPECT_LT(worst, 1e-3 * std::sqrt(rms)) << name;
  }
  const std::string csv = io::harmonics_csv(t, 10);
  EXPECT_NE(csv.find("\nchannel,harmonic,amplitude,phase_deg"), std::string::npos);
}

// The output work shared across channels and blades gives exactly the values computed one by
// one: the harmonics of a channel from the shared cos/sin basis equal the plain Fourier sums
// (same terms, same order: bit for bit), and the bending-station moments of every blade, which
// run_channel_table computes once per kept record, equal those of the blade's own state.
TEST(Harmonics, SharedWorkGivesTheValuesComputedOneByOne) {
  YAML::Node d = deck();
  short_run(d);
  d["outputs"]["revolutions"] = 2;
  const auto m = build_rotor_model(config(d));
  const RunSummary r = run(*m);
  const io::ChannelTable t = io::run_channel_table(*m, r);
  const auto& x = column(t, "root_moment_Nm");
  const HarmonicBasis basis = harmonic_basis(t.psi, 10);
  const auto h = harmonic_analysis(basis, t.psi, x, 10);
  ASSERT_EQ(h.size(), 11u);
  const double M = static_cast<double>(x.size());
  for (int n = 0; n <= 10; ++n) {
    double a = 0, b = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      a += x[i] * std::cos(n * t.psi[i]);
      b += x[i] * std::sin(n * t.psi[i]);
    }
    if (n == 0) {
      EXPECT_EQ(h[0].amplitude, a / M);
    } else {
      a *= 2.0 / M;
      b *= 2.0 / M;
      EXPECT_EQ(h[n].amplitude, std::hypot(a, b)) << n;
      EXPECT_EQ(h[n].phase_deg, std::atan2(b, a) / deg) << n;
    }
  }
  // A shorter channel than the basis: its own samples' harmonics, as without a basis.
  const std::vector<double> head(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(x.size() / 2));
  const auto hh = harmonic_analysis(basis, t.psi, head, 10), hd = harmonic_analysis(t.psi, head, 10);
  ASSERT_EQ(hh.size(), hd.size());
  for (std::size_t n = 0; n < hh.size(); ++n) EXPECT_EQ(hh[n].amplitude, hd[n].amplitude);

  const auto rec = io::kept_records(r);
  const int Mr = static_cast<int>(rec.size()), N = m->steps_per_rev, nb = m->config.blade.rotor.blades;
  ASSERT_EQ(Mr, 2 * N);
  const SectionLoadPoint p(*m, 0.46 * m->radius);
  for (int k : {0, 2, 4}) {
    const std::string sfx = k ? fmt::format("_b{}", k) : std::string();
    const auto& flat = column(t, "Mflat_fs_0.46R_Nm" + sfx);
    const auto& tor = column(t, "Mtor_0.46R_Nm" + sfx);
    for (int i = 0; i < Mr; i += 7) {
      const auto& rc = *rec[(i + static_cast<int>(std::lround(static_cast<double>(k) * N / nb))) % Mr];
      const BladeState s = blade_state(rc, r.inputs.controls, rc.out.psi, m->omega);
      EXPECT_EQ(flat[i], p.moments_force_summation(s)[0]) << k << " " << i;
      EXPECT_EQ(tor[i], p.moments_deflection(s)[2]) << k << " " << i;
    }
  }
}

// The aerodynamic work on a torsion mode (rotor/energy.hpp) equals the change of its modal energy
// (1/2 qd M qd + V(q)) plus the damping dissipation: a torsion-only blade at constant control
// pitch in stalled forward flight, where the air does work on the mode.
TEST(Energy, AeroWorkEqualsModalEnergyChangePlusDissipation) {
  YAML::Node d = deck();
  short_run(d, 3);
  d["controls"]["A1s_deg"] = 0.0;
  d["controls"]["B1s_deg"] = 0.0;
  d["controls"]["theta75_deg"] = 12.0;
  d["solution"]["modes"]["flatwise"] = 0;
  d["solution"]["modes"]["edgewise"] = 0;
  d["solution"]["modes"]["torsion"] = 1;
  d["solution"]["modes"]["rigid_flap"] = false;
  d["solution"]["modes"]["rigid_lag"] = false;
  d["solution"]["structural_damping"] = 0.03;
  d["outputs"]["revolutions"] = 3;
  const auto m = build_rotor_model(config(d));
  const RunSummary r = run(*m);
  const auto rec = io::kept_records(r);
  ASSERT_EQ(static_cast<int>(rec.size()), 3 * m->steps_per_rev);
  Eigen::MatrixXd M, K;
  mass_stiffness_at_pitch(*m, control_pitch_at(r.inputs.controls, 0.0), M, K);
  auto energy = [&](const StepRecord& x) {
    return 0.5 * x.qd.dot(M * x.qd) + structural_potential(*m, r.inputs, x.out.psi, x.q);
  };
  double W = 0, gross = 0, D = 0;
  for (std::size_t i = 1; i < rec.size(); ++i) {
    const double w = aero_step_work(*m, *rec[i - 1], *rec[i]).sum();
    W += w;
    gross += std::abs(w);
    const Eigen::VectorXd v = 0.5 * (rec[i - 1]->qd + rec[i]->qd);
    D += m->dt * v.dot(m->modal_damping.cwiseProduct(v));
  }
  const double dE = energy(*rec.back()) - energy(*rec.front());
  std::printf("work %.6g J (gross %.6g J), energy change %.6g J, dissipation %.6g J, imbalance %.3g J\n", W, gross,
              dE, D, W - dE - D);
  ASSERT_GT(gross, 1.0);
  ASSERT_GT(D, 1e-3 * gross);
  // The average-acceleration rule balances the linear terms exactly; what is left is the step
  // iteration's tolerance (1e-7) and the nonlinear potential's (sin^2 of the pitch) O(h^3) per
  // step: 1e-8 of the gross work seen, bounded at 1e-6.
  EXPECT_NEAR(W, dE + D, 1e-6 * gross);
  // torsion_aero_work over the whole record: the last revolution's net is summary.json's figure.
  const TorsionAeroWork tw = torsion_aero_work(*m, rec, nullptr);
  ASSERT_EQ(tw.net_J.size(), 1u);
  double last = 0;
  for (std::size_t i = rec.size() - m->steps_per_rev; i < rec.size(); ++i) last += aero_step_work(*m, *rec[i - 1], *rec[i]).sum();
  EXPECT_NEAR(tw.net_J[0], last, 1e-9 * gross);
  // The disc map (J per m of span per rad of azimuth) integrates to it.
  double map = 0;
  for (int k = 0; k < tw.density[0].rows(); ++k)
    for (int j = 0; j < tw.density[0].cols(); ++j)
      map += tw.density[0](k, j) * m->stations[j].dr * (2 * units::pi / m->steps_per_rev);
  EXPECT_NEAR(map, tw.net_J[0], 1e-9 * gross);
}

// Rotor speed in rad/s as well as rpm and tip speed: the same rotor; two of them are an error.
TEST(RotorSpeed, RadPerSecondRpmAndTipSpeed) {
  YAML::Node d = deck();
  const double omega = config(d).blade.rotor.omega;  // tip_speed 662 ft/s, R 31 ft
  d["rotor"].remove("tip_speed");
  d["rotor"]["rotor_speed_rad_s"] = 662.0 / 31.0;
  EXPECT_NEAR(config(d).blade.rotor.omega, omega, 1e-14 * omega);
  d["rotor"].remove("rotor_speed_rad_s");
  d["rotor"]["rotor_speed_rpm"] = 662.0 / 31.0 * 60.0 / (2 * units::pi);
  EXPECT_NEAR(config(d).blade.rotor.omega, omega, 1e-14 * omega);
  d["rotor"]["rotor_speed_rad_s"] = 21.0;
  try {
    config(d);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rotor.rotor_speed_rad_s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("rotor.rotor_speed_rpm"), std::string::npos) << e.what();
  }
}

// The deck selects channels (names or glob patterns) and blades; an unknown name is an error that
// names the entry and the nearest channel; imperial outputs rename and convert.
TEST(Channels, SelectionBladesAndImperialUnits) {
  YAML::Node d = deck();
  short_run(d, 1);
  d["outputs"]["channels"] = std::vector<std::string>{"root_moment_Nm", "Mflat_*"};
  d["outputs"]["blades"] = std::vector<int>{0, 2};
  const auto m = build_rotor_model(config(d));
  const io::ChannelRegistry reg(*m);
  std::vector<std::string> names;
  for (const auto& c : reg.channels()) names.push_back(c.name);
  const std::vector<std::string> want{"psi_deg", "time_s", "root_moment_Nm", "Mflat_0.46R_Nm", "Mflat_x_Medge_0.46R",
                                      "Mflat_0.65R_Nm", "Mflat_x_Medge_0.65R", "root_moment_Nm_b2", "Mflat_0.46R_Nm_b2",
                                      "Mflat_x_Medge_0.46R_b2", "Mflat_0.65R_Nm_b2", "Mflat_x_Medge_0.65R_b2",
                                      "Mflat_fs_0.46R_Nm", "Mflat_fs_0.65R_Nm", "Mflat_fs_0.46R_Nm_b2", "Mflat_fs_0.65R_Nm_b2"};
  std::vector<std::string> sorted = names, sorted_want = want;
  std::sort(sorted.begin(), sorted.end());
  std::sort(sorted_want.begin(), sorted_want.end());
  EXPECT_EQ(sorted, sorted_want);

  d["outputs"]["channels"] = std::vector<std::string>{"root_momnet_Nm"};
  try {
    io::ChannelRegistry bad(*build_rotor_model(config(d)));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("outputs.channels[0]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("root_moment_Nm"), std::string::npos) << e.what();
  }

  d["outputs"].remove("channels");
  d["outputs"].remove("blades");
  const auto si = build_rotor_model(config(d));
  d["outputs"]["units"] = "imperial";
  const auto imp = build_rotor_model(config(d));
  const RunSummary r = run(*si);
  const auto a = io::run_channel_table(*si, r), b = io::run_channel_table(*imp, r);
  const auto& M = column(a, "root_moment_Nm");
  const auto& Mi = column(b, "root_moment_ftlbf");
  const auto& T = column(a, "thrust_N");
  const auto& Ti = column(b, "thrust_lbf");
  for (std::size_t i = 0; i < M.size(); i += 50) {
    EXPECT_NEAR(Mi[i] * units::ft * units::lbf, M[i], 1e-12 * std::abs(M[i]));
    EXPECT_NEAR(Ti[i] * units::lbf, T[i], 1e-12 * std::abs(T[i]));
  }
  EXPECT_EQ(b.info[static_cast<std::size_t>(b.index("root_moment_ftlbf"))].unit, "ft lbf");
}

// outputs.units: imperial gives summary.json an imperial copy of every dimensional figure beside the
// SI one (scripts keep their keys): hub loads, pitch-link load (with its horn arm in ft), control
// stiffness, tip speed and the torsion work. The conversions are exact constants, so 1e-12.
TEST(Summary, ImperialCopiesOfTheDimensionalFigures) {
  YAML::Node d = deck();
  short_run(d, 1);
  d["rotor"].remove("control_stiffness");
  d["rotor"]["pitch_horn_arm"] = 0.5;              // ft
  d["rotor"]["pitch_link_stiffness"] = 1.0e5 / 0.25;  // lbf/ft
  const auto si = build_rotor_model(config(d));
  d["outputs"]["units"] = "imperial";
  const auto imp = build_rotor_model(config(d));
  const RunSummary r = run(*si);
  const auto met = rotor::compute_metrics(*si, r);
  const nlohmann::json a = io::run_summary_json(*si, r, met), b = io::run_summary_json(*imp, r, met);
  EXPECT_FALSE(a.contains("tip_speed_ft_s"));
  const double ftlbf = units::ft * units::lbf;
  auto near = [](double x, double y) { EXPECT_NEAR(x, y, 1e-12 * std::max(1.0, std::abs(y))); };
  near(b["tip_speed_ft_s"].get<double>() * units::ft, b["tip_speed_m_s"].get<double>());
  near(b["control_stiffness_ftlbf_per_rad"].get<double>() * ftlbf, b["control_stiffness_Nm_per_rad"].get<double>());
  for (const char* part : {"mean", "NbP"}) {
    const auto& h = b["hub_loads"][part];
    near(h["Fz_lbf"].get<double>() * units::lbf, h["Fz_N"].get<double>());
    near(h["My_ftlbf"].get<double>() * ftlbf, h["My_Nm"].get<double>());
  }
  ASSERT_TRUE(b["pitch_link_load_lbf"].is_object());
  near(b["pitch_link_load_lbf"]["half_ptp"].get<double>() * units::lbf, b["pitch_link_load_N"]["half_ptp"].get<double>());
  near(b["pitch_link_load_lbf"]["horn_arm_ft"].get<double>(), 0.5);  // the deck's arm, back in ft
  EXPECT_EQ(b["pitch_link_load_lbf"]["horn"], b["pitch_link_load_N"]["horn"]);
  const auto& w = b["torsion_aero_work_J"];
  ASSERT_EQ(b["torsion_aero_work_ftlbf"].size(), w.size());
  for (std::size_t i = 0; i < w.size(); ++i) near(b["torsion_aero_work_ftlbf"][i].get<double>() * ftlbf, w[i].get<double>());
  // Every SI entry is kept unchanged.
  EXPECT_EQ(a["hub_loads"]["mean"]["Fz_N"], b["hub_loads"]["mean"]["Fz_N"]);
  EXPECT_EQ(a["tip_speed_m_s"], b["tip_speed_m_s"]);
}
