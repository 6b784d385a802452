#include "io/plausibility.hpp"

#include <cmath>

#include <fmt/format.h>

#include "airfoil/uac_tables.hpp"
#include "core/units.hpp"

namespace stallflutter::io {

std::vector<std::string> plausibility_warnings(const rotor::RotorConfig& c) {
  std::vector<std::string> w;
  const auto& r = c.blade.rotor;
  const double R = r.radius, tip = r.omega * R;
  const double a = c.flight.speed_of_sound, rho = c.flight.density, mu = c.flight.mu;

  // Units: the magnitudes an imperial deck has when read as SI (and the converse).
  if (rho < 0.1 || rho > 2.0)
    w.push_back(fmt::format("flight.density = {:.4g} kg/m^3: air is 0.3-1.3 kg/m^3 at flight altitudes{}", rho,
                            rho < 0.1 ? " (0.0024 is sea level in slug/ft^3: units: imperial?)"
                                      : " (1.225 kg/m^3 read as slug/ft^3: units: SI?)"));
  if (a < 250.0 || a > 400.0)
    w.push_back(fmt::format("flight.speed_of_sound = {:.4g} m/s: air has 290-345 m/s{}", a,
                            a > 400.0 ? " (1116 is sea level in ft/s: units: imperial?)" : ""));
  if (R > 20.0)
    w.push_back(fmt::format("rotor.radius = {:.4g} m: larger than any helicopter rotor (a radius in feet: units: imperial?)", R));
  if (R < 0.3)
    w.push_back(fmt::format("rotor.radius = {:.4g} m: smaller than the analysis is meant for (model rotors are >= 0.5 m)", R));

  // Operating state.
  if (tip < 100.0 || tip > 300.0)
    w.push_back(fmt::format("rotor tip speed Omega R = {:.4g} m/s: helicopter rotors run at 150-250 m/s "
                            "(rotor.tip_speed or rotor.rotor_speed_rpm in the wrong unit?)", tip));
  if (mu > 0.5)
    w.push_back(fmt::format("flight.mu = {:.3g}: beyond the advance ratios (<= 0.5) the analysis and its unsteady "
                            "data were built for; reversed flow covers much of the retreating side", mu));
  if (const double m_at = tip * (1.0 + mu) / a; m_at >= 0.92)
    w.push_back(fmt::format("advancing-tip Mach number (1 + mu) Omega R / a = {:.3f}: transonic tip, outside the "
                            "section data (a section at M >= 1 stops the run)", m_at));
  // The UAC tables' Mach scaling (Table IV, or an airfoil's own) is held at its last row beyond
  // it: say so when the advancing tip of a UAC airfoil's span goes past it (below the transonic
  // warning above, which covers every model).
  {
    auto uac_beyond = [&](const airfoil::AirfoilConfig& af, double r_end_R, const std::string& name) {
      if (af.model != "uac") return;
      const auto& mach = (af.unsteady ? *af.unsteady : airfoil::uac_data()).scaling.mach;
      const double m_end = (r_end_R + mu) * tip / a;  // the airfoil's outboard end on the advancing side
      if (!mach.empty() && m_end > mach.back() && m_end < 0.92)
        w.push_back(fmt::format("{}UAC section Mach number up to {:.3f} on the advancing side, beyond the unsteady "
                                "tables' Mach scaling (last row M = {:.2f}), which is held there",
                                name.empty() ? "" : "airfoil '" + name + "': ", m_end, mach.back()));
    };
    if (c.aero.airfoils.empty())
      uac_beyond(c.aero.airfoil, 1.0, "");
    else
      for (const auto& sa : c.aero.airfoils) uac_beyond(sa.airfoil, sa.r_end_R, sa.name);
  }
  if (c.inflow.model == rotor::InflowModel::Prescribed &&
      (c.inflow.lambda_prescribed < -0.1 || c.inflow.lambda_prescribed > 0.25))
    w.push_back(fmt::format("inflow.lambda = {:.3g}: a total inflow ratio outside -0.1..0.25 (negative is flow up "
                            "through the disc: windmill state)", c.inflow.lambda_prescribed));

  // Blade.
  if (c.solution.rigid_lag && !(r.lag_damper > 0.0) && r.lag_damper_table.empty())
    w.push_back("rotor.lag_damper = 0: the rigid lag mode is undamped but for the air (articulated rotors carry "
                "lag dampers); its slow oscillation can keep the run from settling");
  int bad_ea = 0, first_ea = -1;
  for (std::size_t i = 0; i < c.blade.stations.size(); ++i) {
    const double ea = c.blade.stations[i].elastic_axis;
    if (ea < 0.1 || ea > 0.5) {
      ++bad_ea;
      if (first_ea < 0) first_ea = static_cast<int>(i);
    }
  }
  if (bad_ea > 0)
    w.push_back(fmt::format("blade.stations[{}].elastic_axis = {:.3g} ({} station(s) outside 0.1-0.5 chord): blade "
                            "elastic axes lie near the quarter chord (0.2-0.3)",
                            first_ea, c.blade.stations[static_cast<std::size_t>(first_ea)].elastic_axis, bad_ea));
  int light = 0, first_light = -1;
  for (std::size_t i = 0; i < c.blade.stations.size(); ++i)
    if (c.blade.stations[i].mass_per_length < 1.0 && R >= 3.0) {  // full-scale blades carry > 3 kg/m
      ++light;
      if (first_light < 0) first_light = static_cast<int>(i);
    }
  if (light > 0)
    w.push_back(fmt::format("blade.stations[{}].mass_per_length = {:.3g} kg/m ({} station(s)): very light for a "
                            "{:.3g} m blade (slug/ft read as kg/m: units: imperial?)",
                            first_light, c.blade.stations[static_cast<std::size_t>(first_light)].mass_per_length,
                            light, R));
  return w;
}

}  // namespace stallflutter::io
