#include "io/run_output.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>

#include <fmt/format.h>

#include "core/display.hpp"
#include "core/units.hpp"
#include "io/atomic_file.hpp"
#include "io/channels.hpp"
#include "io/number_text.hpp"
#include "rotor/energy.hpp"
#include "rotor/station_aero.hpp"
#include "io/plausibility.hpp"
#include "structure/blade_properties.hpp"

namespace stallflutter::io {

namespace {

using rotor::RotorModel;
using units::deg;

// Linear interpolation of a station quantity at radius r.
template <class F>
double at_radius(const RotorModel& m, const std::vector<rotor::StationState>& st, double r, F get) {
  const auto& s = m.stations;
  if (r <= s.front().r) return get(st.front());
  for (std::size_t j = 1; j < s.size(); ++j)
    if (r <= s[j].r) {
      const double t = (r - s[j - 1].r) / (s[j].r - s[j - 1].r);
      return (1 - t) * get(st[j - 1]) + t * get(st[j]);
    }
  return get(st.back());
}

nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }
// Display quantities off a grid (core/display.hpp): 10 significant digits.
nlohmann::json opt_display(const std::optional<double>& v) { return opt(v ? std::optional(round_significant(*v)) : v); }

}  // namespace

rotor::TorsionAeroWork torsion_work_of(const RotorModel& m, const rotor::RunSummary& run) {
  const auto rec = kept_records(run);
  // The step into the first kept record: from the revolution before when it was kept, else the
  // periodic wrap (the last record).
  return rotor::torsion_aero_work(m, rec, nullptr);
}

std::string stations_csv(const RotorModel& m) {
  std::string s = "# units: -,-,m,deg,-,-,-,-\nr_R,dr_R,chord_m,twist_deg,elastic_axis_c,airfoil,airfoil_b,weight_b\n";
  for (int j = 0; j < m.n_stations(); ++j) {
    const auto& a = m.stations[j];
    s += fmt::format("{:.6f},{:.6f},{:.6g},{:.6g},{:.6g},{},{},{:.6g}\n", a.r / m.radius, a.dr / m.radius, a.chord,
                     a.twist / deg, a.x_ea, m.airfoil_names[a.airfoil], a.airfoil_b >= 0 ? m.airfoil_names[a.airfoil_b] : "",
                     a.blend);
  }
  return s;
}

namespace {

struct ImperialSuffix {
  const char* si;
  const char* imperial;
  double scale;  // imperial value = SI value x scale
};

// Longest first, so that _Nm_per_rad is not read as _rad and _m_s not as _s.
constexpr double ftlbf = units::ft * units::lbf;
const ImperialSuffix kImperialSuffixes[] = {
    {"_Nm_per_rad", "_ftlbf_per_rad", 1.0 / ftlbf},
    {"_m_s", "_ft_s", 1.0 / units::ft},
    {"_Nm", "_ftlbf", 1.0 / ftlbf},
    {"_J", "_ftlbf", 1.0 / ftlbf},
    {"_N", "_lbf", 1.0 / units::lbf},
    {"_m", "_ft", 1.0 / units::ft},
};

const ImperialSuffix* imperial_suffix_of(const std::string& key) {
  for (const auto& s : kImperialSuffixes) {
    const std::string si = s.si;
    if (key.size() > si.size() && key.compare(key.size() - si.size(), si.size(), si) == 0) return &s;
  }
  return nullptr;
}

// The value in imperial units: numbers scaled by `scale` (0: a number without a unit of its own
// stays as it is), objects member by member, suffixed members by their own unit.
nlohmann::json to_imperial(const nlohmann::json& v, double scale) {
  if (v.is_number()) return scale != 0.0 ? nlohmann::json(v.get<double>() * scale) : v;
  if (v.is_array()) {
    nlohmann::json a = nlohmann::json::array();
    for (const auto& e : v) a.push_back(to_imperial(e, scale));
    return a;
  }
  if (v.is_object()) {
    nlohmann::json o = nlohmann::json::object();
    for (const auto& [k, e] : v.items()) {
      if (const auto* s = imperial_suffix_of(k)) {
        o[k.substr(0, k.size() - std::string(s->si).size()) + s->imperial] = to_imperial(e, s->scale);
      } else {
        o[k] = to_imperial(e, scale);
      }
    }
    return o;
  }
  return v;  // strings, booleans, null
}

}  // namespace

void add_imperial_figures(nlohmann::json& summary) {
  if (summary.is_array()) {
    for (auto& e : summary) add_imperial_figures(e);
    return;
  }
  if (!summary.is_object()) return;
  std::vector<std::pair<std::string, nlohmann::json>> added;
  for (auto& [k, v] : summary.items()) {
    if (const auto* s = imperial_suffix_of(k)) {
      added.emplace_back(k.substr(0, k.size() - std::string(s->si).size()) + s->imperial, to_imperial(v, s->scale));
    } else {
      add_imperial_figures(v);
    }
  }
  for (auto& [k, v] : added) summary[k] = std::move(v);
}

nlohmann::json run_summary_json(const RotorModel& m, const rotor::RunSummary& run, const rotor::RunMetrics& r,
                                const rotor::TorsionAeroWork* work_in) {
  nlohmann::json j;
  j["case"] = m.config.name;
  j["CL_over_sigma"] = r.CL_over_sigma;
  j["CPF_over_sigma"] = r.CPF_over_sigma;
  j["CT_over_sigma"] = r.CT_over_sigma;
  j["CT"] = r.CT;
  j["CL"] = r.CL;
  j["CPF"] = r.CPF;
  j["CH"] = r.CH;
  j["CQ"] = r.CQ;
  j["cbpm_half_ptp"] = r.cbpm_half_ptp;
  j["cbpm_mean"] = r.cbpm_mean;
  j["self_excited_half_ptp"] = r.self_excited_half_ptp;
  j["self_excited_freq_per_rev"] = opt_display(r.self_excited_freq_per_rev);
  j["onset_psi_deg"] = opt_display(r.onset_psi_deg);
  j["self_excited_filter"] = fmt::format(
      "C_BPM band-passed around the first torsion frequency ({:.2f}-{:.2f} per rev, zero phase), 1/2 PTP over "
      "180-360 deg",
      r.band_low_per_rev, r.band_high_per_rev);
  j["growth_and_decay"] = r.growth_and_decay;
  j["self_excited_freq_std_per_rev"] = r.self_excited_freq_per_rev ? nlohmann::json(r.self_excited_freq_std_per_rev)
                                                                   : nlohmann::json(nullptr);
  j["self_excited_cycles"] = r.self_excited_cycles;
  j["envelope_peak_psi_deg"] = r.envelope_peak_psi_deg;
  j["envelope_peak_to_baseline"] = r.peak_to_baseline;
  j["root_moment_method"] = "deflection: k_c x root elastic twist";
  j["force_summation_rms_difference_over_ptp"] = r.fs_vs_deflection;
  j["converged"] = run.converged;
  j["termination"] = rotor::termination_name(run.termination);
  j["stop_reason"] = run.stop_reason;
  j["revolutions"] = run.revolutions;
  j["steps"] = run.steps;
  j["steps_at_iteration_limit"] = run.steps_at_iteration_limit;
  j["iterations_per_step"] = run.steps > 0 ? static_cast<double>(run.iterations) / run.steps : 0.0;
  j["force_evaluations_per_step"] = run.steps > 0 ? static_cast<double>(run.force_evaluations) / run.steps : 0.0;
  j["b_lagged_steps"] = run.b_lagged_steps;
  if (r.stationary_window > 0) {
    auto band = [](const rotor::Band& b) { return nlohmann::json{{"mean", b.mean}, {"min", b.min}, {"max", b.max}}; };
    j["stationary"] = {{"revolutions", r.stationary_window},
                       {"CT_over_sigma", band({r.CT_band.mean / m.solidity, r.CT_band.min / m.solidity,
                                               r.CT_band.max / m.solidity})},
                       {"CL_over_sigma", band({r.CL_band.mean / m.solidity, r.CL_band.min / m.solidity,
                                               r.CL_band.max / m.solidity})},
                       {"cbpm_half_ptp", band(r.cbpm_half_ptp_band)},
                       {"self_excited_half_ptp", band(r.self_excited_band)}};
  } else {
    j["stationary"] = nullptr;
  }
  {
    auto vec = [](const Eigen::Vector3d& f, const char* u) {
      return nlohmann::json{{fmt::format("Fx_{}", u), f.x()}, {fmt::format("Fy_{}", u), f.y()},
                            {fmt::format("Fz_{}", u), f.z()}};
    };
    auto obj = [&](const Eigen::Vector3d& f, const Eigen::Vector3d& mo) {
      nlohmann::json o = vec(f, "N");
      o["Mx_Nm"] = mo.x();
      o["My_Nm"] = mo.y();
      o["Mz_Nm"] = mo.z();
      return o;
    };
    j["hub_loads"] = {{"mean", obj(r.hub.force_mean, r.hub.moment_mean)},
                      {"NbP", obj(r.hub.force_NbP, r.hub.moment_NbP)},
                      {"axes", "shaft: x downstream, y advancing side, z up the shaft; moments about the hub centre"}};
  }
  j["lambda"] = r.lambda;
  j["solidity"] = m.solidity;
  j["aero_model"] = std::string(m.airfoil->name());
  {
    const auto& in = m.config.inflow;
    j["inflow_model"] = in.variable == rotor::VariableInflow::PrescribedWake ? "prescribed_wake"
                        : in.variable == rotor::VariableInflow::Drees       ? "drees"
                        : in.model == rotor::InflowModel::Prescribed        ? "prescribed"
                                                                            : "uniform";
  }
  j["b_parameter"] = m.config.aero.b_parameter == rotor::BParameter::Report     ? "report"
                     : m.config.aero.b_parameter == rotor::BParameter::Filtered ? "filtered"
                                                                                : "consistent";
  j["theta75_deg"] = run.inputs.controls.theta75 / deg;
  j["A1s_deg"] = run.inputs.controls.A1s / deg;
  j["B1s_deg"] = run.inputs.controls.B1s / deg;
  j["shaft_angle_deg"] = run.inputs.shaft_angle / deg;
  j["mu"] = run.inputs.mu;
  j["torsion1_per_rev"] = m.modes.torsion.empty() ? 0.0 : m.modes.torsion.front().per_rev;
  // Implausible settings (io/plausibility.hpp), then the run's own (non-convergence, steps at
  // the iteration limit, lagged B).
  std::vector<std::string> warnings = plausibility_warnings(m.config);
  warnings.insert(warnings.end(), run.warnings.begin(), run.warnings.end());
  j["warnings"] = warnings;
  add_rotor_summary(j, m, run, r, work_in);
  if (m.config.outputs.imperial) {
    add_imperial_figures(j);
    j["units"] = "SI entries (_N, _Nm, _J, _m, _m_s) with imperial copies (_lbf, _ftlbf, _ft, _ft_s): outputs.units imperial";
  }
  return j;
}

void add_rotor_summary(nlohmann::json& j, const RotorModel& m, const rotor::RunSummary& run, const rotor::RunMetrics& r,
                       const rotor::TorsionAeroWork* work_in) {
  const auto& ro = m.config.blade.rotor;
  // Energy maps: the net aerodynamic work per revolution on each torsion mode.
  const rotor::TorsionAeroWork work = work_in ? *work_in : torsion_work_of(m, run);
  j["torsion_aero_work_J"] = work.net_J;
  j["torsion_aero_work_modes"] = work.modes;
  j["torsion_aero_work_per_revolution_J"] = work.per_revolution_J;
  j["output_revolutions"] = static_cast<int>(run.previous_revs.size()) + (run.last_rev.empty() ? 0 : 1);
  // Rotor speed in every form.
  j["rotor_speed_rad_s"] = m.omega;
  j["rotor_speed_rpm"] = m.omega * 60.0 / (2 * units::pi);
  j["tip_speed_m_s"] = m.omega * m.radius;
  // The root pitching moment coefficient with and without pi in its normalisation.
  j["cbpm_normalisation"] = "cbpm = M / (rho pi R^3 (Omega R)^2) (the report's C_BPM); *_nopi = M / (rho R^3 (Omega R)^2) = pi cbpm";
  j["cbpm_half_ptp_nopi"] = units::pi * r.cbpm_half_ptp;
  j["cbpm_mean_nopi"] = units::pi * r.cbpm_mean;
  // Controls side by side: the blade's in the report's and the harmonic form, and the deck's.
  {
    const auto& c = run.inputs.controls;
    const auto& cv = m.config.control_convention;
    nlohmann::json ct;
    ct["blade_report"] = {{"theta75_deg", c.theta75 / deg}, {"A1s_deg", c.A1s / deg}, {"B1s_deg", c.B1s / deg},
                          {"convention", "theta = theta75 + twist - A1s cos(psi) - B1s sin(psi), blade axes"}};
    ct["blade_harmonic"] = {{"theta0_deg", c.theta75 / deg}, {"theta1c_deg", -c.A1s / deg}, {"theta1s_deg", -c.B1s / deg},
                            {"convention", "theta = theta0 + twist + theta1c cos(psi) + theta1s sin(psi), blade axes, theta0 at 0.75R"}};
    const auto dv = rotor::deck_controls(cv, c);
    const auto keys = rotor::control_keys(cv);
    nlohmann::json deck;
    for (int i = 0; i < 3; ++i) deck[keys[i]] = dv[i] / deg;
    deck["form"] = cv.harmonic ? "harmonic" : "report";
    if (cv.harmonic) deck["theta0_reference_R"] = cv.reference_R;
    deck["swashplate_phase_deg"] = cv.swashplate_phase / deg;
    ct["deck"] = deck;
    j["controls"] = ct;
  }
  // Flapping in both sign conventions.
  if (!run.history.empty()) {
    const auto& h = run.history.back();
    j["flapping_deg"] = {
        {"report", {{"beta0", h.beta0 / deg}, {"beta1c", h.beta1c / deg}, {"beta1s", h.beta1s / deg},
                    {"convention", "beta = beta0 - beta1c cos(psi) - beta1s sin(psi) (the report's, as A1s, B1s)"}}},
        {"harmonic", {{"beta0", h.beta0 / deg}, {"beta1c", -h.beta1c / deg}, {"beta1s", -h.beta1s / deg},
                      {"convention", "beta = beta0 + beta1c cos(psi) + beta1s sin(psi) (CAMRAD II, RCAS)"}}}};
  }
  // Control system.
  j["control_stiffness_Nm_per_rad"] = m.k_control;
  j["pitch_flap_coupling"] = ro.pitch_flap_coupling;
  j["delta3_deg"] = std::atan(ro.pitch_flap_coupling) / deg;
  if (ro.pitch_horn_arm > 0 && !run.last_rev.empty()) {
    double mn = 1e300, mx = -1e300, mean = 0;
    const double sg = ro.pitch_horn_trailing ? -1.0 : 1.0;
    for (const auto& rec : run.last_rev) {
      const double p = sg * rec.out.root_moment / ro.pitch_horn_arm;
      mn = std::min(mn, p);
      mx = std::max(mx, p);
      mean += p / static_cast<double>(run.last_rev.size());
    }
    j["pitch_link_load_N"] = {{"mean", mean}, {"half_ptp", 0.5 * (mx - mn)}, {"min", mn}, {"max", mx},
                              {"horn_arm_m", ro.pitch_horn_arm}, {"horn", ro.pitch_horn_trailing ? "trailing" : "leading"},
                              {"sign", "positive in compression for a horn ahead of the feathering axis"}};
  } else {
    j["pitch_link_load_N"] = nullptr;
  }
  // Airfoils along the span.
  {
    nlohmann::json af = nlohmann::json::array();
    const auto& list = m.config.aero.airfoils;
    if (list.empty()) {
      af.push_back({{"name", m.airfoil_names.front()}, {"r_R", {m.stations.front().r / m.radius - 0.5 * m.stations.front().dr / m.radius, 1.0}},
                    {"model", std::string(m.airfoil->name())}});
    } else {
      for (const auto& a : list)
        af.push_back({{"name", a.name}, {"r_R", {a.r_begin_R, a.r_end_R}}, {"model", a.airfoil.model},
                      {"steady", a.steady_source}, {"unsteady", a.unsteady_source}});
    }
    j["airfoils"] = af;
    j["airfoil_transition_R"] = m.config.aero.airfoil_transition_R;
  }
  j["twist_reference_R"] = m.config.blade.twist_reference_R;
}

std::vector<BendingMoments> bending_moments(const RotorModel& m, const rotor::RunSummary& run) {
  std::vector<BendingMoments> out;
  for (double rR : m.config.outputs.bending_stations_R) {
    const double rr = std::clamp(rR * m.radius, m.hinge, m.radius);
    const auto sec = structure::section_at(m.config.blade, rr);
    Eigen::VectorXd curv = Eigen::VectorXd::Zero(m.n_dof), gamma = Eigen::VectorXd::Zero(m.n_dof);
    for (int i = 0; i < m.n_dof; ++i) {
      const auto sp = structure::evaluate(m.modes, *m.dof_modes[i], rr);
      curv[i] = sp.curvature;
      if (m.dof_kind[i] == rotor::DofKind::Torsion) gamma[i] = sp.value;
    }
    if (m.rigid_flap >= 0) gamma[m.rigid_flap] = m.gamma_flap;
    BendingMoments b;
    b.r_R = rR;
    for (const auto& rec : run.last_rev) {
      double wf = 0, we = 0;
      for (int i : m.flap) wf += curv[i] * rec.q[i];
      for (int j : m.lag) we += curv[j] * rec.q[j];
      const double th = rotor::control_pitch_at(run.inputs.controls, rec.out.psi) + sec.twist + gamma.dot(rec.q);
      b.flat.push_back(sec.EI_flap * (wf * std::cos(th) - we * std::sin(th)));
      b.edge.push_back(sec.EI_edge * (wf * std::sin(th) + we * std::cos(th)));
    }
    out.push_back(std::move(b));
  }
  return out;
}

void write_run_outputs(const std::string& dir, const RotorModel& m, const rotor::RunSummary& run,
                       const rotor::RunMetrics& r) {
  namespace fs = std::filesystem;
  fs::create_directories(dir);
  auto put = [&](const char* name, const std::string& text) { write_file_atomic((fs::path(dir) / name).string(), text); };
  // Time histories and harmonics from the channel registry (io/channels.hpp).
  const ChannelTable table = run_channel_table(m, run);
  const rotor::TorsionAeroWork work = torsion_work_of(m, run);
  put("summary.json", run_summary_json(m, run, r, &work).dump(2) + "\n");
  put("blade_history.csv", channel_csv(table, "blade_history"));
  put("hub_loads.csv", channel_csv(table, "hub_loads"));
  put("harmonics.csv", harmonics_csv(table, m.config.outputs.harmonics));
  put("channels.csv", channel_list_csv(table.info));
  put("stations.csv", stations_csv(m));

  std::string rv = "# units: -,-,-,-,-,-,-,-,-,-,-\n"
                   "revolution,CT,CL,CPF,CH,CQ,cbpm_half_ptp,cbpm_mean,self_excited_half_ptp,change,lambda\n";
  for (const auto& h : run.history)
    rv += fmt::format("{},{:.7g},{:.7g},{:.7g},{:.7g},{:.7g},{:.7g},{:.7g},{:.7g},{:.4g},{:.6g}\n", h.revolution, h.CT,
                      h.CL, h.CPF, h.CH, h.CQ, h.cbpm_half_ptp, h.cbpm_mean, h.self_excited_half_ptp, h.change, h.lambda);
  put("revolutions.csv", rv);

  // Torsion work per step of the last revolution (energy maps).
  if (!work.coordinates.empty()) {
    const std::size_t N = run.last_rev.size();
    std::string u = "# units: deg", h = "psi_deg";
    for (const auto& n : work.modes) {
      u += ",J,J";
      h += fmt::format(",work_{0}_J,cumulative_work_{0}_J", n);
    }
    std::string t = u + "\n" + h + "\n";
    std::vector<double> cum(work.modes.size(), 0.0);
    for (std::size_t k = 0; k < N && static_cast<Eigen::Index>(k) < work.step_J.rows(); ++k) {
      fmt::format_to(std::back_inserter(t), "{:.4f}", std::fmod(run.last_rev[k].out.psi / deg, 360.0));
      for (std::size_t i = 0; i < work.modes.size(); ++i) {
        cum[i] += work.step_J(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i));
        fmt::format_to(std::back_inserter(t), ",{:.7g},{:.7g}", work.step_J(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i)), cum[i]);
      }
      t += "\n";
    }
    put("torsion_work.csv", t);
  }

  if (!m.config.outputs.disc_maps) return;
  auto map = [&](const std::string& name, const std::string& unit, auto get) {
    std::string s = "# units: deg";
    for (std::size_t j = 0; j < m.stations.size(); ++j) s += "," + unit;
    s += "\npsi_deg";
    for (const auto& st : m.stations) s += fmt::format(",r{:.4f}", st.r / m.radius);
    s += "\n";
    for (std::size_t k = 0; k < run.last_rev.size(); ++k) {  // formatted in place: no string per value
      const auto& rec = run.last_rev[k];
      append_number(s, std::fmod(rec.out.psi / deg, 360.0), true, 4);
      for (std::size_t j = 0; j < rec.stations.size(); ++j) {
        s += ',';
        append_number(s, get(k, j), false, 6);
      }
      s += "\n";
    }
    put(("disc_" + name + ".csv").c_str(), s);
  };
  auto st = [&](auto f) { return [&, f](std::size_t k, std::size_t j) { return f(run.last_rev[k].stations[j]); }; };
  map("alpha_deg", "deg", st([](const rotor::StationState& s) { return s.alpha / deg; }));
  map("cn", "-", st([](const rotor::StationState& s) { return s.cn; }));
  map("cm", "-", st([](const rotor::StationState& s) { return s.cm; }));
  map("mach", "-", st([](const rotor::StationState& s) { return s.mach; }));
  // 0 unsteady, 1 steady, 2 reversed; the C_n region (C_m's in disc_region_cm.csv).
  map("region_cn", "-", st([](const rotor::StationState& s) { return static_cast<double>(static_cast<int>(s.region_cn)); }));
  map("region_cm", "-", st([](const rotor::StationState& s) { return static_cast<double>(static_cast<int>(s.region_cm)); }));
  // Aerodynamic work on each torsion mode per unit span and per radian of azimuth (its integral
  // over the disc is the mode's net work per revolution, torsion_aero_work_J).
  for (std::size_t i = 0; i < work.modes.size(); ++i)
    if (work.density[i].rows() == static_cast<Eigen::Index>(run.last_rev.size()))
      map("work_" + work.modes[i] + "_J_per_m_rad", "J/(m rad)", [&, i](std::size_t k, std::size_t j) {
        return work.density[i](static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j));
      });
}

}  // namespace stallflutter::io
