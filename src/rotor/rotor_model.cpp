#include "rotor/rotor_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/units.hpp"
#include "rotor/lag_damper.hpp"
#include "rotor/station_aero.hpp"

namespace stallflutter::rotor {

namespace {

void check_options(const RotorConfig& c) {
  const auto& s = c.solution;
  auto bad = [](const std::string& key, double v, const std::string& what) {
    throw InputError(key, fmt::format("{}", v), what);
  };
  if (!(s.dpsi > 0 && s.dpsi <= 10 * units::deg)) bad("solution.dpsi_deg", s.dpsi / units::deg, "0 < dpsi <= 10 deg");
  if (s.max_revolutions < 1 || s.max_revolutions > 10000) bad("solution.max_revolutions", s.max_revolutions, "1 to 10000");
  if (s.min_revolutions < 1 || s.min_revolutions > s.max_revolutions)
    bad("solution.min_revolutions", s.min_revolutions,
        fmt::format("1 to solution.max_revolutions ({})", s.max_revolutions));
  if (!(s.tolerance > 0)) bad("solution.tolerance", s.tolerance, "a tolerance > 0");
  if (s.max_iterations < 1 || s.max_iterations > 100) bad("solution.max_iterations", s.max_iterations, "1 to 100");
  if (!(s.structural_damping >= 0 && s.structural_damping < 1))
    bad("solution.structural_damping", s.structural_damping, "a fraction of critical in [0, 1)");
  if (c.aero.stations < 4 || c.aero.stations > 400) bad("aero.stations", c.aero.stations, "4 to 400 stations");
  if (!(c.aero.root_cutout_R >= 0 && c.aero.root_cutout_R < 0.9))
    bad("aero.root_cutout_R", c.aero.root_cutout_R, "a fraction of R in [0, 0.9)");
  if (!(c.flight.mu >= 0 && c.flight.mu < 1.5)) bad("flight.mu", c.flight.mu, "an advance ratio in [0, 1.5)");
  if (!(std::abs(c.flight.shaft_angle) < 60 * units::deg))
    bad("flight.shaft_angle_deg", c.flight.shaft_angle / units::deg, "|alpha_s| < 60 deg");
  if (!(c.flight.density > 0)) bad("flight.density", c.flight.density, "a density > 0");
  if (!(c.flight.speed_of_sound > 0)) bad("flight.speed_of_sound", c.flight.speed_of_sound, "a speed of sound > 0");
  if (!(c.inflow.relaxation > 0 && c.inflow.relaxation <= 1))
    bad("inflow.relaxation", c.inflow.relaxation, "a relaxation factor in (0, 1]");
}

// The pitch-dependent parts of the mass and stiffness matrices, split into control-free
// matrices (docs/blade_response.md, section 3). With theta0 = theta_c + twist at a point and
// the pitch-like virtual rotation Gamma of each coordinate (torsion shapes; gamma_flap for
// the rigid flap):
//   M_ab += int m y_cg [cos(theta0) (W_a G_b + G_a W_b) - sin(theta0) (V_a G_b + G_a V_b)]
//           + int I_theta G_a G_b (pairs with the rigid flap; torsion pairs are in the FE),
//   K_ab += int dEI [sin^2(theta0) (W''_a W''_b - V''_a V''_b) + sin cos (W''_a V''_b + V''_a W''_b)]
// (W, V flap and lag shapes). cos/sin(theta0) and sin^2, sin cos are expanded with the angle
// addition formulas so that theta_c enters only through cos/sin(theta_c) and cos/sin(2 theta_c).
void build_pitch_decomposition(RotorModel& m) {
  const int n = m.n_dof;
  m.M0 = m.modal_mass.asDiagonal();
  m.K0 = m.modal_stiffness.asDiagonal();
  m.Mc.setZero(n, n);
  m.Ms.setZero(n, n);
  m.Kc.setZero(n, n);
  m.Ks.setZero(n, n);
  auto kind = [&](int a) { return m.dof_kind[a]; };
  for (const auto& p : m.points) {
    const double ct = std::cos(p.twist), st = std::sin(p.twist);
    const double c2 = std::cos(2 * p.twist), s2 = std::sin(2 * p.twist);
    Eigen::VectorXd W = Eigen::VectorXd::Zero(n), V = Eigen::VectorXd::Zero(n), G = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd Wpp = Eigen::VectorXd::Zero(n), Vpp = Eigen::VectorXd::Zero(n);
    for (int a = 0; a < n; ++a) {
      if (kind(a) == DofKind::Flap) {
        W[a] = p.phi[a];
        Wpp[a] = p.ddphi[a];
      } else if (kind(a) == DofKind::Lag) {
        V[a] = p.phi[a];
        Vpp[a] = p.ddphi[a];
      } else {
        G[a] = p.phi[a];
      }
    }
    if (m.rigid_flap >= 0) G[m.rigid_flap] = m.gamma_flap;
    if (p.m_ycg != 0.0) {
      const Eigen::MatrixXd A = p.w * p.m_ycg * (W * G.transpose() + G * W.transpose());
      const Eigen::MatrixXd B = p.w * p.m_ycg * (V * G.transpose() + G * V.transpose());
      m.Mc += ct * A - st * B;
      m.Ms += -st * A - ct * B;
    }
    if (m.rigid_flap >= 0 && m.gamma_flap != 0.0) {
      // I_theta G G^T beyond the FE's torsion block: the pairs that involve the rigid flap.
      Eigen::MatrixXd I = p.w * p.I_theta * (G * G.transpose());
      for (int a = 0; a < n; ++a)
        for (int b = 0; b < n; ++b)
          if (a != m.rigid_flap && b != m.rigid_flap) I(a, b) = 0.0;
      m.M0 += I;
    }
    if (p.dEI != 0.0) {
      const Eigen::MatrixXd X = p.w * p.dEI * (Wpp * Wpp.transpose() - Vpp * Vpp.transpose());
      const Eigen::MatrixXd Y = p.w * p.dEI * (Wpp * Vpp.transpose() + Vpp * Wpp.transpose());
      // sin^2 = (1 - cos 2 theta0)/2, sin cos = sin(2 theta0)/2.
      m.K0 += 0.5 * X;
      m.Kc += -0.5 * c2 * X + 0.5 * s2 * Y;
      m.Ks += 0.5 * s2 * X + 0.5 * c2 * Y;
    }
  }
}

}  // namespace

double control_pitch_at(const Controls& c, double psi) {
  return c.theta75 - c.A1s * std::cos(psi) - c.B1s * std::sin(psi);
}

void mass_stiffness_at_pitch(const RotorModel& m, double thc, Eigen::MatrixXd& M, Eigen::MatrixXd& K) {
  const double c = std::cos(thc), s = std::sin(thc), c2 = std::cos(2 * thc), s2 = std::sin(2 * thc);
  M = m.M0 + c * m.Mc + s * m.Ms;
  K = m.K0 + c2 * m.Kc + s2 * m.Ks;
}

void group_stations_by_airfoil(RotorModel& m) {
  m.airfoil_groups.clear();
  m.airfoil_state_size = 0;
  m.airfoil_state_max = 0;
  const int ns = m.n_stations();
  if (static_cast<int>(m.station_airfoil.size()) != ns)
    throw std::logic_error("rotor model: one section model per station expected");
  for (int s = 0; s < ns; ++s) {
    const airfoil::SectionModel* a = m.station_airfoil[s];
    if (!a) throw std::logic_error("rotor model: station without a section model");
    if (m.airfoil_groups.empty() || m.airfoil_groups.back().model != a) {
      AirfoilGroup g;
      g.first = s;
      g.model = a;
      g.state_offset = m.airfoil_state_size;
      g.state_size = a->state_size();
      m.airfoil_groups.push_back(g);
    }
    ++m.airfoil_groups.back().count;
    m.airfoil_state_size += a->state_size();
    m.airfoil_state_max = std::max(m.airfoil_state_max, a->state_size());
  }
}

std::vector<Eigen::MatrixXd> foreshortening_integrals(const RotorModel& m, const std::vector<int>& family,
                                                      const std::vector<double>& radii) {
  const int nf = static_cast<int>(family.size());
  if (nf == 0) return std::vector<Eigen::MatrixXd>(radii.size());
  const int ng = 600;  // grid intervals
  std::vector<Eigen::MatrixXd> G(ng + 1, Eigen::MatrixXd::Zero(nf, nf));
  Eigen::VectorXd sf(nf), sprev(nf);
  double rprev = m.hinge;
  for (int g = 0; g <= ng; ++g) {
    const double rg = m.hinge + (m.radius - m.hinge) * g / ng;
    for (int a = 0; a < nf; ++a)
      sf[a] = structure::evaluate(m.modes, *m.dof_modes[family[a]], std::clamp(rg, m.hinge, m.radius)).slope;
    if (g > 0) G[g] = G[g - 1] + 0.5 * (rg - rprev) * (sf * sf.transpose() + sprev * sprev.transpose());
    sprev = sf;
    rprev = rg;
  }
  std::vector<Eigen::MatrixXd> out;
  out.reserve(radii.size());
  for (const double r : radii) {
    const double x = (r - m.hinge) / (m.radius - m.hinge) * ng;
    const int g = std::clamp(static_cast<int>(x), 0, ng - 1);
    const double t = std::clamp(x - g, 0.0, 1.0);
    out.push_back((1 - t) * G[g] + t * G[g + 1]);
  }
  return out;
}

Eigen::MatrixXd foreshortening_pair_columns(const std::vector<Eigen::MatrixXd>& flap,
                                            const std::vector<Eigen::MatrixXd>& lag) {
  auto pairs = [](const std::vector<Eigen::MatrixXd>& G) {
    const Eigen::Index n = G.empty() ? 0 : G.front().rows();
    return static_cast<int>(n * (n + 1) / 2);
  };
  const int np = static_cast<int>(flap.size());
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(np, pairs(flap) + pairs(lag));
  for (int p = 0; p < np; ++p) {
    int c = 0;
    for (const Eigen::MatrixXd* G : {&flap[p], &lag[p]})
      for (Eigen::Index a = 0; a < G->rows(); ++a)
        for (Eigen::Index b = a; b < G->cols(); ++b) out(p, c++) = (*G)(a, b);
  }
  return out;
}

std::shared_ptr<const RotorModel> build_rotor_model(const RotorConfig& config) {
  check_options(config);
  auto mp = std::make_shared<RotorModel>();
  RotorModel& m = *mp;
  m.config = config;
  const auto& blade = config.blade;
  const auto& sol = config.solution;
  structure::ModesOptions mo;
  mo.flatwise_modes = sol.flatwise_modes;
  mo.edgewise_modes = sol.edgewise_modes;
  mo.torsion_modes = sol.torsion_modes;
  m.modes = structure::compute_modes(blade, mo);
  m.omega = blade.rotor.omega;
  m.radius = blade.rotor.radius;
  m.hinge = blade.rotor.hinge_offset;
  m.k_control = blade.rotor.control_stiffness;

  auto add = [&](const structure::Mode* mode, DofKind kind) {
    const int i = static_cast<int>(m.dof_modes.size());
    m.dof_modes.push_back(mode);
    m.dof_kind.push_back(kind);
    (kind == DofKind::Flap ? m.flap : kind == DofKind::Lag ? m.lag : m.torsion).push_back(i);
    return i;
  };
  if (sol.rigid_flap && m.modes.rigid_flap) m.rigid_flap = add(&*m.modes.rigid_flap, DofKind::Flap);
  for (const auto& md : m.modes.flatwise) add(&md, DofKind::Flap);
  if (sol.rigid_lag && m.modes.rigid_lag) m.rigid_lag = add(&*m.modes.rigid_lag, DofKind::Lag);
  for (const auto& md : m.modes.edgewise) add(&md, DofKind::Lag);
  for (const auto& md : m.modes.torsion) add(&md, DofKind::Torsion);
  const int n = m.n_dof = static_cast<int>(m.dof_modes.size());
  // The inner loop relies on contiguous family blocks (flap, then lag, then torsion).
  for (const auto* fam : {&m.flap, &m.lag, &m.torsion})
    for (std::size_t a = 1; a < fam->size(); ++a)
      if ((*fam)[a] != (*fam)[a - 1] + 1) throw std::logic_error("rotor model: mode families not contiguous");
  if (n == 0) throw InputError("solution", "no modes", "at least one mode kept");

  m.modal_mass.resize(n);
  m.modal_stiffness.resize(n);
  m.modal_damping.setZero(n);
  m.torsion_root.setZero(n);
  for (int i = 0; i < n; ++i) {
    const auto* md = m.dof_modes[i];
    m.modal_mass[i] = md->modal_mass;
    m.modal_stiffness[i] = md->modal_mass * md->omega * md->omega;
    if (!md->rigid) m.modal_damping[i] = 2.0 * sol.structural_damping * md->modal_mass * md->omega;
    if (m.dof_kind[i] == DofKind::Torsion) m.torsion_root[i] = structure::evaluate(m.modes, *md, m.hinge).value;
  }
  // Lag damper about the hinge: rigid lag shape (r - e)/(R - e), lag angle q/(R - e).
  // A force-velocity table contributes its slope at zero here, the rest explicitly (rotor/lag_damper.hpp).
  if (m.rigid_lag >= 0) m.modal_damping[m.rigid_lag] += lag_damper_linear_rate(blade.rotor) / std::pow(m.radius - m.hinge, 2);

  auto shapes = [&](double r, Eigen::VectorXd& v, Eigen::VectorXd& s, Eigen::VectorXd* c) {
    v.resize(n);
    s.resize(n);
    if (c) c->resize(n);
    for (int i = 0; i < n; ++i) {
      const structure::ShapePoint p = structure::evaluate(m.modes, *m.dof_modes[i], std::clamp(r, m.hinge, m.radius));
      v[i] = p.value;
      s[i] = p.slope;
      if (c) (*c)[i] = p.curvature;
    }
  };

  // Aerodynamic stations: equal strips from the root cut-out (or the hinge) to the tip.
  const double r0 = std::max(m.hinge, config.aero.root_cutout_R * m.radius);
  const int ns = config.aero.stations;
  const double drs = (m.radius - r0) / ns;
  for (int j = 0; j < ns; ++j) {
    AeroStation st;
    st.r = r0 + (j + 0.5) * drs;
    st.dr = drs;
    const structure::Section sec = structure::section_at(blade, st.r);
    st.chord = sec.chord;
    st.twist = sec.twist;
    st.x_ea = sec.elastic_axis;
    shapes(st.r, st.phi, st.dphi, nullptr);
    m.stations.push_back(std::move(st));
  }

  // Structural quadrature: 3-point Gauss on every FE element, plus the concentrated masses.
  const double gx[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const auto& nodes = m.modes.nodes;
  for (std::size_t e = 0; e + 1 < nodes.size(); ++e) {
    const double a = nodes[e], b = nodes[e + 1];
    for (int g = 0; g < 3; ++g) {
      StructPoint p;
      p.r = 0.5 * (a + b) + 0.5 * (b - a) * gx[g];
      p.w = 0.5 * (b - a) * gw[g];
      const structure::Section sec = structure::section_at(blade, p.r);
      p.m = sec.mass_per_length;
      p.I_theta = sec.torsional_inertia;
      p.m_ycg = sec.mass_per_length * sec.cg_offset;
      p.dEI = sec.EI_edge - sec.EI_flap;
      p.twist = sec.twist;
      shapes(p.r, p.phi, p.dphi, &p.ddphi);
      m.points.push_back(std::move(p));
    }
  }
  for (const auto& cm : blade.masses) {
    StructPoint p;
    p.r = cm.r;
    p.w = 1.0;
    p.m = cm.mass;
    p.I_theta = cm.torsional_inertia + cm.mass * cm.chordwise_offset * cm.chordwise_offset;
    p.m_ycg = cm.mass * cm.chordwise_offset;
    p.dEI = 0.0;
    p.twist = structure::section_at(blade, cm.r).twist;
    shapes(p.r, p.phi, p.dphi, &p.ddphi);
    p.ddphi.setZero();
    m.points.push_back(std::move(p));
  }

  m.I_theta_gamma.setZero(n);
  m.m_ycg_phi.setZero(n);
  for (const auto& p : m.points) {
    for (int k : m.torsion) m.I_theta_gamma[k] += p.w * p.I_theta * p.phi[k];
    for (int i : m.flap) m.m_ycg_phi[i] += p.w * p.m_ycg * p.phi[i];
  }

  // Coriolis tensor of the radial foreshortening u = -1/2 int w'^2: lag force per length
  // 2 m Omega int_e^r w' w_dot' (docs/blade_response.md). G_ik(r) = int_e^r phi_i' phi_k' on
  // a fine grid, interpolated at the quadrature points.
  const int nf = static_cast<int>(m.flap.size());
  m.coriolis.assign(m.lag.size(), Eigen::MatrixXd::Zero(nf, nf));
  // The same integrals over the lag coordinates (the lag's share of the foreshortening, for the
  // radial kinematics of force summation only). pt_G holds both, one column per pair a <= b
  // (flap pairs first), as force summation sums them.
  std::vector<double> radii;
  for (const auto& p : m.points) radii.push_back(p.r);
  const std::vector<Eigen::MatrixXd> G_flap = foreshortening_integrals(m, m.flap, radii);
  m.pt_G = foreshortening_pair_columns(G_flap, foreshortening_integrals(m, m.lag, radii));
  for (std::size_t pi = 0; pi < m.points.size(); ++pi) {
    const auto& p = m.points[pi];
    for (std::size_t j = 0; j < m.lag.size(); ++j)
      m.coriolis[j] += (p.w * 2.0 * p.m * m.omega * p.phi[m.lag[j]]) * G_flap[pi];
  }

  const auto& f = config.flight;
  const double vt = m.omega * m.radius;
  m.norm_force = f.density * units::pi * m.radius * m.radius * vt * vt;
  m.norm_moment = m.norm_force * m.radius;
  m.solidity = blade.rotor.blades * blade.rotor.chord / (units::pi * m.radius);
  m.steps_per_rev = static_cast<int>(std::lround(2.0 * units::pi / sol.dpsi));
  m.dt = 2.0 * units::pi / m.steps_per_rev / m.omega;
  m.airfoil = airfoil::make_section_model(config.aero.airfoil, "aero.model");
  build_station_airfoils(m);  // per-station airfoils along the span (rotor/station_aero.hpp)
  if (m.rigid_flap >= 0) m.gamma_flap = -blade.rotor.pitch_flap_coupling / (m.radius - m.hinge);

  // Dense tables for the inner loop.
  const int np = static_cast<int>(m.points.size());
  m.pt_phi.resize(np, n);
  m.pt_dphi.resize(np, n);
  m.pt_w.resize(np);
  m.pt_r.resize(np);
  m.pt_I.resize(np);
  m.pt_mycg.resize(np);
  m.pt_twist.resize(np);
  for (int p = 0; p < np; ++p) {
    const auto& pt = m.points[p];
    m.pt_phi.row(p) = pt.phi.transpose();
    m.pt_dphi.row(p) = pt.dphi.transpose();
    m.pt_w[p] = pt.w;
    m.pt_r[p] = pt.r;
    m.pt_I[p] = pt.I_theta;
    m.pt_mycg[p] = pt.m_ycg;
    m.pt_twist[p] = pt.twist;
  }
  m.pt_mass.resize(np);
  for (int p = 0; p < np; ++p) m.pt_mass[p] = m.points[p].m;
  m.pt_sin_tw = m.pt_twist.sin();
  m.pt_cos_tw = m.pt_twist.cos();
  m.st_phi.resize(ns, n);
  m.st_dphi.resize(ns, n);
  for (int j = 0; j < ns; ++j) {
    m.st_phi.row(j) = m.stations[j].phi.transpose();
    m.st_dphi.row(j) = m.stations[j].dphi.transpose();
  }
  m.pt_ddphi.resize(np, n);
  m.pt_dEI.resize(np);
  for (int p = 0; p < np; ++p) {
    m.pt_ddphi.row(p) = m.points[p].ddphi.transpose();
    m.pt_dEI[p] = m.points[p].dEI;
  }
  build_pitch_decomposition(m);

  // Tables of the batched inner loop: each station's model (aero.airfoils), grouped; a blend
  // anywhere sends the stations one by one through station_coefficients (rotor/station_aero.hpp)
  // with station_state doubles of state each.
  m.station_airfoil.resize(ns);
  m.blended_stations = false;
  for (int s = 0; s < ns; ++s) {
    m.station_airfoil[s] = m.section_models.at(m.stations[s].airfoil).get();
    if (m.stations[s].airfoil_b >= 0) m.blended_stations = true;
  }
  group_stations_by_airfoil(m);
  if (m.blended_stations) {
    m.airfoil_state_size = static_cast<std::size_t>(ns) * m.station_state;
    m.airfoil_state_max = m.station_state;
  }
  m.st_r.resize(ns);
  m.st_dr.resize(ns);
  m.st_chord.resize(ns);
  m.st_twist.resize(ns);
  m.st_x_ea.resize(ns);
  m.st_x4.resize(ns);
  m.st_x34.resize(ns);
  for (int j = 0; j < ns; ++j) {
    const AeroStation& a = m.stations[j];
    m.st_r[j] = a.r;
    m.st_dr[j] = a.dr;
    m.st_chord[j] = a.chord;
    m.st_twist[j] = a.twist;
    m.st_x_ea[j] = a.x_ea;
    m.st_x4[j] = (0.25 - a.x_ea) * a.chord;
    m.st_x34[j] = (0.75 - a.x_ea) * a.chord;
  }
  const double W2 = m.omega * m.omega;
  m.pt_kI = W2 * m.pt_w * m.pt_I;
  m.pt_kmy = W2 * m.pt_w * m.pt_mycg;
  m.pt_krmy = W2 * m.pt_w * m.pt_r * m.pt_mycg;
  m.pt_kEI = m.pt_w * m.pt_dEI;
  m.pt_wI = m.pt_w * m.pt_I;
  m.pt_ycg = m.pt_mycg / m.pt_mass.max(1e-300);
  m.pt_mw = m.pt_w * m.pt_mass;
  m.pt_Icg_w = m.pt_w * (m.pt_I - m.pt_mycg * m.pt_ycg);
  m.mi_mycg_cos = m.pt_phi.transpose() * (m.pt_w * m.pt_mycg * m.pt_cos_tw).matrix();
  m.mi_mycg_sin = m.pt_phi.transpose() * (m.pt_w * m.pt_mycg * m.pt_sin_tw).matrix();
  m.mi_mass = m.pt_phi.transpose() * m.pt_mw.matrix();
  m.mi_mass_r = m.pt_phi.transpose() * (m.pt_mw * m.pt_r).matrix();
  m.int_I = m.pt_wI.sum();
  return mp;
}

}  // namespace stallflutter::rotor
