#include "io/channels.hpp"

#include <fnmatch.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <memory>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/units.hpp"
#include "io/number_text.hpp"
#include "rotor/harmonics.hpp"
#include "rotor/lag_damper.hpp"

namespace stallflutter::io {

using rotor::BladeState;
using rotor::RotorModel;
using rotor::StationState;
using units::deg;

namespace {

struct UnitDef {
  const char* si_unit;
  const char* si_suffix;
  const char* imp_unit;
  const char* imp_suffix;
  double imp_scale;  // imperial value = SI value x imp_scale
};

const UnitDef& unit_def(Quantity q) {
  static const UnitDef defs[] = {
      {"-", "", "-", "", 1.0},                                                              // None
      {"deg", "deg", "deg", "deg", 1.0},                                                    // Angle (values in deg)
      {"s", "s", "s", "s", 1.0},                                                            // Time
      {"m", "m", "ft", "ft", 1.0 / units::ft},                                              // Length
      {"N", "N", "lbf", "lbf", 1.0 / units::lbf},                                           // Force
      {"N m", "Nm", "ft lbf", "ftlbf", 1.0 / (units::ft * units::lbf)},                     // Moment
      {"N^2 m^2", "", "ft^2 lbf^2", "", 1.0 / std::pow(units::ft * units::lbf, 2)},         // MomentSquared
      {"rad/s^2", "", "rad/s^2", "", 1.0},                                                  // AngularAcceleration
  };
  return defs[static_cast<int>(q)];
}

struct Spec {
  std::string base;  // name without unit suffix
  Quantity q;
  std::string description;
  bool periodic = true;
  const char* unit = nullptr;  // unit text when not the quantity's (raw modal coordinates), SI only
  int digits = 7;              // significant digits in the CSV (the report's columns keep their old ones)
  int decimals = -1;           // fixed decimals instead, when >= 0
};

std::string join_name(const std::string& base, const char* suffix) {
  return *suffix ? base + "_" + suffix : base;
}

// Linear interpolation between the aerodynamic stations at a radius (held beyond the ends).
struct StationWeight {
  int j0 = 0, j1 = 0;
  double t = 0;
  int nearest = 0;
  double operator()(const std::vector<StationState>& st, double StationState::*f) const {
    return (1 - t) * (st[j0].*f) + t * (st[j1].*f);
  }
};

StationWeight station_weight(const RotorModel& m, double r) {
  StationWeight w;
  const auto& s = m.stations;
  const int n = static_cast<int>(s.size());
  if (r <= s.front().r) return w;
  if (r >= s.back().r) {
    w.j0 = w.j1 = w.nearest = n - 1;
    return w;
  }
  for (int j = 1; j < n; ++j)
    if (r <= s[j].r) {
      w.j0 = j - 1;
      w.j1 = j;
      w.t = (r - s[j - 1].r) / (s[j].r - s[j - 1].r);
      w.nearest = w.t < 0.5 ? j - 1 : j;
      break;
    }
  return w;
}

std::string station_tag(double rR) { return fmt::format("{:.2f}R", rR); }

}  // namespace

struct ChannelRegistry::Group {
  std::vector<Spec> specs;
  int blade = -1;
  std::vector<std::string> files;
  std::function<void(const OutputSample&, double*)> eval;
};

ChannelRegistry::~ChannelRegistry() = default;
ChannelRegistry::ChannelRegistry(ChannelRegistry&&) noexcept = default;

ChannelRegistry::ChannelRegistry(const RotorModel& m, const std::vector<std::string>& default_selection) : m_(&m) {
  const auto& cfg = m.config;
  const auto& out = cfg.outputs;
  const int nb = cfg.blade.rotor.blades;
  const double arm = cfg.blade.rotor.pitch_horn_arm, sgn_arm = cfg.blade.rotor.pitch_horn_trailing ? -1.0 : 1.0;
  const bool has_damper = m.rigid_lag >= 0 && (cfg.blade.rotor.lag_damper > 0 || !cfg.blade.rotor.lag_damper_table.empty());
  const StationWeight w75 = station_weight(m, 0.75 * m.radius);
  const double L = m.radius - m.hinge;
  std::vector<int> blades = out.blades;
  if (blades.empty())
    for (int k = 0; k < nb; ++k) blades.push_back(k);
  auto add = [&](std::vector<Spec> specs, int blade, std::vector<std::string> files,
                 std::function<void(const OutputSample&, double*)> eval) {
    auto g = std::make_unique<Group>();
    g->specs = std::move(specs);
    g->blade = blade;
    g->files = std::move(files);
    g->eval = std::move(eval);
    groups_.push_back(std::move(g));
  };
  const std::vector<std::string> BH{"blade_history"}, HL{"hub_loads"}, BOTH{"blade_history", "hub_loads"};

  // Azimuth and time (both files).
  add({{"psi", Quantity::Angle, "azimuth of blade 0 (0 downstream, in the direction of rotation)", false}}, -1, BOTH,
      [](const OutputSample& s, double* v) { v[0] = std::fmod(s.psi / deg, 360.0); });
  add({{"time", Quantity::Time, "time since the start of the run", false}}, -1, BH,
      [](const OutputSample& s, double* v) { v[0] = s.time; });

  // Bending stations: precomputed quadratures (shared by the blades).
  std::vector<std::shared_ptr<rotor::SectionLoadPoint>> bend;
  for (double rR : out.bending_stations_R) bend.push_back(std::make_shared<rotor::SectionLoadPoint>(m, rR * m.radius));
  std::vector<StationWeight> aw;
  for (double rR : out.airload_stations_R) aw.push_back(station_weight(m, rR * m.radius));

  // --- Hub loads of the rotor (all blades), fixed frame.
  add({{"Fx", Quantity::Force, "rotor hub force, shaft axes, x downstream (all blades, force summation)"},
       {"Fy", Quantity::Force, "rotor hub force, y to the advancing side"},
       {"Fz", Quantity::Force, "rotor hub force, z up the shaft (thrust)"},
       {"Mx", Quantity::Moment, "rotor hub moment about x (roll, advancing side up positive)"},
       {"My", Quantity::Moment, "rotor hub moment about y (pitch)"},
       {"Mz", Quantity::Moment, "rotor hub moment about z"}},
      -1, HL, [](const OutputSample& s, double* v) {
        Eigen::Vector3d f = Eigen::Vector3d::Zero(), mo = Eigen::Vector3d::Zero();
        for (const auto* o : s.outputs) {
          f += o->hub_force;
          mo += o->hub_moment;
        }
        for (int i = 0; i < 3; ++i) {
          v[i] = f[i];
          v[3 + i] = mo[i];
        }
      });

  for (int k : blades) {
    // --- The report's outputs (blade_history.csv's original columns).
    add({{"cbpm", Quantity::None, "blade root pitching moment coefficient C_BPM = M / (rho pi R^3 (Omega R)^2), "
                                  "deflection method, nose up (the report's normalisation, with pi)"},
         {"root_moment", Quantity::Moment, "blade root pitching moment, deflection method k_c theta_e(root), nose up"},
         {"root_moment_fs", Quantity::Moment, "blade root pitching moment by force summation over the span, nose up"},
         {"alpha75", Quantity::Angle, "quarter-chord angle of attack at 0.75R", true, nullptr, 6},
         {"A75", Quantity::None, "A = c alpha_dot / 2U at 0.75R", true, nullptr, 6},
         {"B75", Quantity::None, "B = (c/2U)^2 alpha_ddot at 0.75R", true, nullptr, 6},
         {"mach75", Quantity::None, "section Mach number at 0.75R", true, nullptr, 7, 5},
         {"cn75", Quantity::None, "normal-force coefficient at 0.75R", true, nullptr, 6},
         {"cm75", Quantity::None, "quarter-chord moment coefficient at 0.75R, nose up", true, nullptr, 6},
         {"cl75", Quantity::None, "lift coefficient at 0.75R", true, nullptr, 6},
         {"twist75", Quantity::Angle, "elastic twist at 0.75R, nose up", true, nullptr, 6},
         {"flap", Quantity::Angle, "rigid flap angle beta, up", true, nullptr, 6},
         {"flap_accel", Quantity::AngularAcceleration, "rigid flap acceleration beta_ddot", true, nullptr, 6},
         {"thrust", Quantity::Force, "this blade's aerodynamic force along the shaft", true, nullptr, 6},
         {"h_force", Quantity::Force, "this blade's aerodynamic in-plane force, downstream", true, nullptr, 6}},
        k, BH, [&m, k, w75](const OutputSample& s, double* v) {
          const auto& o = *s.outputs[k];
          const auto& st = *s.blades[k].stations;
          v[0] = o.root_moment / m.norm_moment;
          v[1] = o.root_moment;
          v[2] = o.root_moment_fs;
          v[3] = w75(st, &StationState::alpha) / deg;
          v[4] = w75(st, &StationState::A);
          v[5] = w75(st, &StationState::B);
          v[6] = w75(st, &StationState::mach);
          v[7] = w75(st, &StationState::cn);
          v[8] = w75(st, &StationState::cm);
          v[9] = w75(st, &StationState::cl);
          v[10] = w75(st, &StationState::theta_e) / deg;
          v[11] = o.flap / deg;
          v[12] = o.flap_accel;
          v[13] = o.thrust;
          v[14] = o.h_force;
        });
    // --- Modal coordinates as the solver holds them (m of tip deflection, rad of tip twist; the
    // report's columns), in engineering units further on.
    {
      std::vector<Spec> sp;
      for (int i = 0; i < m.n_dof; ++i) {
        const auto* md = m.dof_modes[i];
        const bool tor = m.dof_kind[i] == rotor::DofKind::Torsion;
        sp.push_back({"q_" + md->name, Quantity::None,
                      fmt::format("modal coordinate {} as solved: {}", md->name, tor ? "rad of tip twist" : "m of tip deflection"),
                      true, tor ? "rad" : "m"});
      }
      add(sp, k, BH, [&m, k](const OutputSample& s, double* v) {
        const auto& q = *s.blades[k].q;
        for (int i = 0; i < m.n_dof; ++i) v[i] = q[i];
      });
    }
    // --- Bending moments by the deflection method (the report's Figure 57 stations).
    for (std::size_t b = 0; b < bend.size(); ++b) {
      const std::string t = station_tag(out.bending_stations_R[b]);
      auto p = bend[b];
      add({{"Mflat_" + t, Quantity::Moment, "flatwise bending moment at " + t + ", deflection method, principal axes of the total pitch", true, nullptr, 6},
           {"Medge_" + t, Quantity::Moment, "edgewise bending moment at " + t + ", deflection method, principal axes", true, nullptr, 6},
           {"Mflat_x_Medge_" + t, Quantity::MomentSquared, "product of the flatwise and edgewise moments at " + t + " (Figure 57)", true, nullptr, 6}},
          k, BH, [p, k](const OutputSample& s, double* v) {
            const Eigen::Vector3d d = p->moments_deflection(s.blades[k]);
            v[0] = d[0];
            v[1] = d[1];
            v[2] = d[0] * d[1];
          });
    }
    // --- Beyond the report.
    {
      std::vector<Spec> sp{{"cbpm_nopi", Quantity::None, "M / (rho R^3 (Omega R)^2): the root pitching moment coefficient without pi (= pi cbpm)"},
                           {"y_force", Quantity::Force, "this blade's aerodynamic in-plane force, to the advancing side"},
                           {"torque", Quantity::Moment, "this blade's aerodynamic torque about the shaft (drag direction)"}};
      if (m.rigid_lag >= 0) sp.push_back({"lag", Quantity::Angle, "rigid lag angle zeta, lead positive"});
      if (arm > 0)
        sp.push_back({"pitch_link_load", Quantity::Force,
                      fmt::format("pitch-link axial load = root pitching moment / horn arm ({}), positive in compression "
                                  "for a horn ahead of the feathering axis",
                                  cfg.blade.rotor.pitch_horn_trailing ? "horn aft: sign reversed" : "horn ahead")});
      const bool lag = m.rigid_lag >= 0;
      add(sp, k, BH, [&m, k, lag, arm, sgn_arm](const OutputSample& s, double* v) {
        const auto& o = *s.outputs[k];
        int i = 0;
        v[i++] = o.root_moment / (m.norm_moment / units::pi);
        v[i++] = o.y_force;
        v[i++] = o.torque;
        if (lag) v[i++] = o.lag / deg;
        if (arm > 0) v[i++] = sgn_arm * o.root_moment / arm;
      });
    }
    // --- Modal coordinates in engineering units: rigid flap and lag as hinge angles, torsion
    // modes as tip twist in degrees (elastic bending modes stay in m of tip deflection: q_<mode>).
    {
      std::vector<Spec> sp;
      std::vector<int> idx;
      for (int i = 0; i < m.n_dof; ++i) {
        const auto* md = m.dof_modes[i];
        if (i == m.rigid_flap || i == m.rigid_lag)
          sp.push_back({"q_" + md->name, Quantity::Angle,
                        fmt::format("modal coordinate {}: the rigid {} hinge angle", md->name, i == m.rigid_flap ? "flap" : "lag")});
        else if (m.dof_kind[i] == rotor::DofKind::Torsion)
          sp.push_back({"q_" + md->name, Quantity::Angle, fmt::format("modal coordinate {}: its tip twist", md->name)});
        else
          continue;
        idx.push_back(i);
      }
      add(sp, k, BH, [&m, k, L, idx](const OutputSample& s, double* v) {
        const auto& q = *s.blades[k].q;
        for (std::size_t j = 0; j < idx.size(); ++j) {
          const int i = idx[j];
          v[j] = (i == m.rigid_flap || i == m.rigid_lag) ? q[i] / L / deg : q[i] / deg;
        }
      });
    }
    for (std::size_t b = 0; b < bend.size(); ++b) {
      const std::string t = station_tag(out.bending_stations_R[b]);
      auto p = bend[b];
      add({{"Mtor_" + t, Quantity::Moment, "torsion moment at " + t + ", deflection method GJ theta_e', nose up"},
           {"Mflat_fs_" + t, Quantity::Moment, "flatwise bending moment at " + t + " by force summation, principal axes"},
           {"Medge_fs_" + t, Quantity::Moment, "edgewise bending moment at " + t + " by force summation, principal axes"},
           {"Mtor_fs_" + t, Quantity::Moment, "torsion moment at " + t + " by force summation, about the deflected elastic axis"}},
          k, BH, [p, k, b](const OutputSample& s, double* v) {
            // Every blade passes through the same kept records: a record's moments are computed
            // once, for the first blade that reaches it (RecordMemo).
            RecordMemo::Entry* e = nullptr;
            if (s.memo && k < static_cast<int>(s.record.size()) && s.record[k] >= 0) {
              const auto r = static_cast<std::size_t>(s.record[k]);
              auto& stations = s.memo->bend;
              if (stations.size() <= b) stations.resize(b + 1);
              if (stations[b].size() <= r) stations[b].resize(r + 1);
              e = &stations[b][r];
              if (e->done) {
                std::copy(e->v.begin(), e->v.end(), v);
                return;
              }
            }
            const Eigen::Vector3d d = p->moments_deflection(s.blades[k]);
            const Eigen::Vector3d f = p->moments_force_summation(s.blades[k]);
            v[0] = d[2];
            v[1] = f[0];
            v[2] = f[1];
            v[3] = f[2];
            if (e) {
              std::copy(v, v + 4, e->v.begin());
              e->done = true;
            }
          });
    }
    // Root shears at the hinge, rotating frame, and moments about the blade's hinge axes (blade 0
    // also in hub_loads.csv).
    add({{"root_Fr", Quantity::Force, "root shear at the hinge, radial (outward), blade on hub, rotating frame"},
         {"root_Ft", Quantity::Force, "root shear at the hinge, in the direction of rotation (lead)"},
         {"root_Fz", Quantity::Force, "root shear at the hinge, along the shaft (up)"},
         {"root_Mfeather", Quantity::Moment, "root moment about the lagged feathering axis (force summation)"},
         {"root_Mflap", Quantity::Moment, "root moment about the flap hinge axis (lagged)"},
         {"root_Mlag", Quantity::Moment, "root moment about the lag hinge axis (shaft direction)"}},
        k, k == 0 ? BOTH : BH, [k](const OutputSample& s, double* v) {
          const auto& r = s.outputs[k]->root;
          for (int i = 0; i < 3; ++i) {
            v[i] = r.force[i];
            v[3 + i] = r.hinge_moment[i];
          }
        });
    // Section airloads at the airload stations.
    for (std::size_t a = 0; a < aw.size(); ++a) {
      const std::string t = station_tag(out.airload_stations_R[a]);
      const StationWeight sw = aw[a];
      add({{"alpha_" + t, Quantity::Angle, "quarter-chord angle of attack at " + t},
           {"A_" + t, Quantity::None, "A = c alpha_dot / 2U at " + t},
           {"B_" + t, Quantity::None, "B = (c/2U)^2 alpha_ddot at " + t},
           {"mach_" + t, Quantity::None, "section Mach number at " + t},
           {"M2cn_" + t, Quantity::None, "M^2 c_n (normal force, per rho a^2 c / 2) at " + t},
           {"M2cm_" + t, Quantity::None, "M^2 c_m (quarter-chord moment, nose up) at " + t},
           {"M2cc_" + t, Quantity::None, "M^2 c_c (chord force c_l sin(alpha) - c_d cos(alpha), toward the leading edge) at " + t},
           {"region_cn_" + t, Quantity::None, "data region of c_n at the nearest station: 0 unsteady, 1 steady, 2 reversed", false},
           {"region_cm_" + t, Quantity::None, "data region of c_m at the nearest station", false}},
          k, BH, [sw, k](const OutputSample& s, double* v) {
            const auto& st = *s.blades[k].stations;
            const double M = sw(st, &StationState::mach), al = sw(st, &StationState::alpha);
            const double cn = sw(st, &StationState::cn), cm = sw(st, &StationState::cm);
            const double cc = sw(st, &StationState::cl) * std::sin(al) - sw(st, &StationState::cd) * std::cos(al);
            v[0] = al / deg;
            v[1] = sw(st, &StationState::A);
            v[2] = sw(st, &StationState::B);
            v[3] = M;
            v[4] = M * M * cn;
            v[5] = M * M * cm;
            v[6] = M * M * cc;
            v[7] = static_cast<double>(static_cast<int>(st[sw.nearest].region_cn));
            v[8] = static_cast<double>(static_cast<int>(st[sw.nearest].region_cm));
          });
    }
    if (has_damper) {
      std::vector<Spec> sp{{"lag_damper_moment", Quantity::Moment, "lag damper moment on the blade about the lag hinge, lead positive"}};
      const bool table = !cfg.blade.rotor.lag_damper_table.empty();
      if (table) sp.push_back({"lag_damper_force", Quantity::Force, "lag damper axial force (table), opposing the stroke"});
      add(sp, k, BH, [&m, k, L, table](const OutputSample& s, double* v) {
        const double zd = (*s.blades[k].qd)[m.rigid_lag] / L;
        v[0] = rotor::lag_damper_moment(m, zd);
        if (table) v[1] = rotor::lag_damper_force(m, zd);
      });
    }
  }
  // Infos and the selection.
  const bool imp = out.imperial;
  for (int g = 0; g < static_cast<int>(groups_.size()); ++g)
    for (const auto& sp : groups_[g]->specs) {
      const UnitDef& u = unit_def(sp.q);
      ChannelInfo c;
      c.si_name = join_name(sp.base, u.si_suffix);
      c.name = join_name(sp.base, imp ? u.imp_suffix : u.si_suffix);
      if (groups_[g]->blade > 0) c.name += fmt::format("_b{}", groups_[g]->blade);
      c.unit = sp.unit ? sp.unit : imp ? u.imp_unit : u.si_unit;
      c.description = sp.description;
      if (groups_[g]->blade >= 0) c.description = fmt::format("blade {}: {}", groups_[g]->blade, c.description);
      c.quantity = sp.q;
      c.blade = groups_[g]->blade;
      c.files = groups_[g]->files;
      c.periodic = sp.periodic;
      c.digits = sp.digits;
      c.decimals = sp.decimals;
      c.scale = imp ? u.imp_scale : 1.0;
      all_.push_back(c);
    }
  const bool from_deck = !out.channels.empty();
  const std::vector<std::string>& patterns = from_deck ? out.channels : default_selection;
  std::vector<bool> used(patterns.size(), false);
  int idx = 0;
  for (int g = 0; g < static_cast<int>(groups_.size()); ++g)
    for (int i = 0; i < static_cast<int>(groups_[g]->specs.size()); ++i, ++idx) {
      const ChannelInfo& c = all_[idx];
      std::string plain = c.name;  // without the blade suffix
      if (c.blade > 0) plain = plain.substr(0, plain.size() - fmt::format("_b{}", c.blade).size());
      bool keep = patterns.empty() || c.si_name == "psi_deg" || c.si_name == "time_s";
      for (std::size_t p = 0; p < patterns.size(); ++p) {
        const char* pat = patterns[p].c_str();
        if (fnmatch(pat, c.si_name.c_str(), 0) == 0 || fnmatch(pat, plain.c_str(), 0) == 0 ||
            fnmatch(pat, c.name.c_str(), 0) == 0) {
          keep = true;
          used[p] = true;
        }
      }
      if (keep) {
        selected_.push_back(c);
        pick_.emplace_back(g, i);
      }
    }
  for (std::size_t p = 0; p < patterns.size(); ++p)
    if (from_deck && !used[p]) {
      // The nearest names by edit distance, for the message.
      auto dist = [](const std::string& a, const std::string& b) {
        std::vector<std::size_t> d(b.size() + 1);
        for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
        for (std::size_t i = 1; i <= a.size(); ++i) {
          std::size_t prev = d[0];
          d[0] = i;
          for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t t = d[j];
            d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
            prev = t;
          }
        }
        return d[b.size()];
      };
      std::string best;
      std::size_t bd = 1000;
      for (const auto& c : all_)
        if (c.blade <= 0 && dist(out.channels[p], c.si_name) < bd) {
          bd = dist(out.channels[p], c.si_name);
          best = c.si_name;
        }
      throw InputError(fmt::format("outputs.channels[{}]", p), out.channels[p],
                       fmt::format("a channel name or glob pattern (nearest: {}; the list: docs/outputs.md or channels.csv of a run)", best));
    }
}

void ChannelRegistry::evaluate(const OutputSample& s, std::vector<double>& row) const {
  std::vector<std::vector<double>> vals(groups_.size());
  std::vector<bool> need(groups_.size(), false);
  for (const auto& [g, i] : pick_) need[g] = true;
  for (std::size_t g = 0; g < groups_.size(); ++g)
    if (need[g]) {
      vals[g].assign(groups_[g]->specs.size(), 0.0);
      groups_[g]->eval(s, vals[g].data());
    }
  row.resize(pick_.size());
  for (std::size_t c = 0; c < pick_.size(); ++c) row[c] = vals[pick_[c].first][pick_[c].second] * selected_[c].scale;
}

int ChannelTable::index(const std::string& name) const {
  for (std::size_t i = 0; i < info.size(); ++i)
    if (info[i].name == name) return static_cast<int>(i);
  return -1;
}

std::vector<const rotor::StepRecord*> kept_records(const rotor::RunSummary& run) {
  std::vector<const rotor::StepRecord*> r;
  for (const auto& rev : run.previous_revs)
    for (const auto& x : rev) r.push_back(&x);
  for (const auto& x : run.last_rev) r.push_back(&x);
  return r;
}

ChannelTable run_channel_table(const RotorModel& m, const rotor::RunSummary& run) {
  const ChannelRegistry reg(m);
  ChannelTable t;
  t.info = reg.channels();
  t.columns.assign(t.info.size(), {});
  const auto rec = kept_records(run);
  const int M = static_cast<int>(rec.size()), N = m.steps_per_rev, b = m.config.blade.rotor.blades;
  OutputSample s;
  s.blades.resize(b);
  s.outputs.resize(b);
  s.record.resize(b);
  RecordMemo memo;  // this table's shared per-record work
  s.memo = &memo;
  std::vector<double> row;
  for (int i = 0; i < M; ++i) {
    s.psi = rec[i]->out.psi;
    s.time = rec[i]->out.time;
    for (int k = 0; k < b; ++k) {
      s.record[k] = (i + static_cast<int>(std::lround(static_cast<double>(k) * N / b))) % M;
      const auto& r = *rec[s.record[k]];
      s.blades[k] = rotor::blade_state(r, run.inputs.controls, r.out.psi, m.omega);
      s.outputs[k] = &r.out;
    }
    reg.evaluate(s, row);
    for (std::size_t c = 0; c < row.size(); ++c) t.columns[c].push_back(row[c]);
    t.psi.push_back(s.psi);
  }
  return t;
}

namespace {
bool in_file(const ChannelInfo& c, const std::string& f) { return std::find(c.files.begin(), c.files.end(), f) != c.files.end(); }

// How a column's values are written: psi with 4 decimals, time with 6, a channel's own fixed
// decimals, or its significant digits.
struct ColumnFormat {
  bool fixed = false;  // {:.Nf} (else {:.Ng})
  int n = 7;
};
ColumnFormat column_format(const ChannelInfo& c) {
  if (c.si_name == "psi_deg") return {true, 4};
  if (c.si_name == "time_s") return {true, 6};
  if (c.decimals >= 0) return {true, c.decimals};
  return {false, c.digits};
}
}  // namespace

std::string channel_csv(const ChannelTable& t, const std::string& file) {
  std::vector<std::size_t> cols;
  for (std::size_t c = 0; c < t.info.size(); ++c)
    if (in_file(t.info[c], file)) cols.push_back(c);
  std::string units = "# units:", head;
  std::vector<ColumnFormat> form;
  for (std::size_t k = 0; k < cols.size(); ++k) {
    units += (k ? "," : " ") + t.info[cols[k]].unit;
    head += (k ? "," : "") + t.info[cols[k]].name;
    form.push_back(column_format(t.info[cols[k]]));
  }
  std::string s = units + "\n" + head + "\n";
  const std::size_t n = t.psi.size();
  s.reserve(s.size() + n * cols.size() * 14);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < cols.size(); ++k) {
      if (k) s += ',';
      append_number(s, t.columns[cols[k]][i], form[k].fixed, form[k].n);
    }
    s += '\n';
  }
  return s;
}

std::string harmonics_csv(const ChannelTable& t, int nmax) {
  std::string s = "# units: -,-,(the channel's unit),deg,-\n# x(psi) = A_0 + sum_n A_n cos(n psi - phase_n), psi the "
                  "azimuth of blade 0 (psi_deg), over the kept revolutions\nchannel,harmonic,amplitude,phase_deg,unit\n";
  const rotor::HarmonicBasis basis = rotor::harmonic_basis(t.psi, nmax);  // shared by every channel
  auto out = std::back_inserter(s);
  for (std::size_t c = 0; c < t.info.size(); ++c) {
    if (!t.info[c].periodic) continue;
    for (const auto& h : rotor::harmonic_analysis(basis, t.psi, t.columns[c], nmax))
      fmt::format_to(out, "{},{},{:.7g},{:.4f},{}\n", t.info[c].name, h.n, h.amplitude, h.phase_deg, t.info[c].unit);
  }
  return s;
}

std::string channel_list_csv(const std::vector<ChannelInfo>& ch) {
  std::string s = "name,unit,file,blade,description\n";
  for (const auto& c : ch) {
    std::string files;
    for (const auto& f : c.files) files += (files.empty() ? "" : " ") + f + ".csv";
    std::string d = c.description;
    std::replace(d.begin(), d.end(), '"', '\'');
    s += fmt::format("{},{},{},{},\"{}\"\n", c.name, c.unit, files, c.blade, d);
  }
  return s;
}

}  // namespace stallflutter::io
