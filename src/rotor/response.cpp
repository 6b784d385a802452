#include "rotor/response.hpp"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>

#include <fmt/format.h>

#include "blade/kernels.hpp"
#include "core/error.hpp"
#include "airfoil/polar_lookup.hpp"
#include "core/fast_math.hpp"
#include "core/units.hpp"
#include "inflow/momentum.hpp"
#include "rotor/metrics.hpp"
#include "rotor/lag_damper.hpp"    // [rotors]
#include "rotor/station_aero.hpp"  // [rotors]

namespace stallflutter::rotor {

RotorInputs inputs_from_config(const RotorConfig& c) { return {c.controls, c.flight.mu, c.flight.shaft_angle}; }

const char* termination_name(Termination t) {
  switch (t) {
    case Termination::Converged: return "converged";
    case Termination::Stationary: return "stationary";
    case Termination::NotConverged: return "not_converged";
    case Termination::Failed: return "failed";
  }
  return "?";
}

ControlPitch control_pitch(const RotorModel& m, const RotorData& d, double psi) {
  const double W = m.omega, cs = std::cos(psi), sn = std::sin(psi);
  if (!d.hub) {
    const auto& c = d.in.controls;
    return {c.theta75 - c.A1s * cs - c.B1s * sn, W * (c.A1s * sn - c.B1s * cs), W * W * (c.A1s * cs + c.B1s * sn)};
  }
  // Manoeuvres: the rates of the control histories add to the 1P terms.
  const HubState& h = *d.hub;
  return {h.theta75 - h.A1s * cs - h.B1s * sn,
          h.theta75_d - h.A1s_d * cs - h.B1s_d * sn + W * (h.A1s * sn - h.B1s * cs),
          h.theta75_dd - h.A1s_dd * cs - h.B1s_dd * sn + 2 * W * (h.A1s_d * sn - h.B1s_d * cs) +
              W * W * (h.A1s * cs + h.B1s * sn)};
}

namespace {

using Eigen::ArrayXd;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using units::pi;

/// sin and cos of psi and 2 psi, once per azimuth (the stations share them).
struct AzimuthTrig {
  double s1, c1, s2, c2;
  explicit AzimuthTrig(double psi) : s1(std::sin(psi)), c1(std::cos(psi)), s2(std::sin(2 * psi)), c2(std::cos(2 * psi)) {}
};

/// Total inflow ratio lambda(r, psi) (positive down) and its time derivative: the variable
/// inflow map when the Circulation Program has supplied one, else the uniform value; plus the
/// prescribed harmonic increment.
std::pair<double, double> inflow(const RotorModel& m, const RotorData& d, double r, double psi, const AzimuthTrig& tr) {
  const auto& h = m.config.inflow.harmonic_cos;
  double lam = h[0] + h[1] * tr.c1 + h[2] * tr.c2;
  double lam_d = -m.omega * (h[1] * tr.s1 + 2 * h[2] * tr.s2);
  if (d.inflow_map) {
    lam += d.inflow_map->at(r / m.radius, psi);
    lam_d += m.omega * d.inflow_map->dpsi(r / m.radius, psi);
  } else {
    const double x = r / m.radius;
    lam += d.lambda_total + x * (d.lambda_1s * tr.s1 + d.lambda_1c * tr.c1);
    lam_d += m.omega * x * (d.lambda_1s * tr.c1 - d.lambda_1c * tr.s1);
  }
  return {lam, lam_d};
}

double rigid_flap_scale(const RotorModel& m) { return 1.0 / (m.radius - m.hinge); }

std::string where(const RotorModel& m, const RotorData& d, double r) {
  // The azimuth of the evaluation that failed -- the workspace's (prepare_azimuth): a step's new
  // azimuth or one of the quasi-static start's -- not the last committed one.
  const double psi0 = d.ws.psi - d.psi_offset;  // blade 0's azimuth at the evaluation
  double psi_deg = std::fmod(d.ws.psi / units::deg, 360.0);
  if (psi_deg < 0) psi_deg += 360.0;
  const int blade = static_cast<int>(std::lround(d.psi_offset / (2 * pi) * m.config.blade.rotor.blades));
  if (d.ws.quasi_static_start)
    return fmt::format("blade {}, r/R = {:.3f}, psi = {:.1f} deg, in the quasi-static start (the mean loads over "
                       "the azimuth before the first step)",
                       blade, r / m.radius, psi_deg);
  return fmt::format("blade {}, r/R = {:.3f}, psi = {:.1f} deg, revolution {}, t = {:.4f} s", blade, r / m.radius,
                     psi_deg, static_cast<int>(std::floor(psi0 / (2 * pi))) + 1,
                     d.step * m.dt + (psi0 - d.psi) / m.omega);
}

/// Coriolis force of the radial foreshortening (flap-lag): a gyroscopic pair G(q) qd with G
/// skew (no work in continuous time), added to F.
void add_coriolis(const RotorModel& m, const VectorXd& q, const VectorXd& qd, VectorXd& F) {
  const int nf = static_cast<int>(m.flap.size());
  if (nf == 0) return;
  for (std::size_t j = 0; j < m.lag.size(); ++j) {
    const MatrixXd& C = m.coriolis[j];
    double fj = 0;
    for (int a = 0; a < nf; ++a)
      for (int b = 0; b < nf; ++b) fj += C(a, b) * q[m.flap[a]] * qd[m.flap[b]];
    F[m.lag[j]] += fj;
    const double vd = qd[m.lag[j]];
    for (int b = 0; b < nf; ++b) {
      double s = 0;
      for (int a = 0; a < nf; ++a) s += C(a, b) * q[m.flap[a]];
      F[m.flap[b]] -= s * vd;
    }
  }
}

/// Per-family modal sums A.middleCols(c0, nc) x.segment(c0, nc) (zero for an empty family).
ArrayXd family(const MatrixXd& A, int c0, int nc, const VectorXd& x) {
  if (nc == 0) return ArrayXd::Zero(A.rows());
  return (A.middleCols(c0, nc) * x.segment(c0, nc)).array();
}

/// The coordinate families as (first, count) pairs (contiguous: flap, lag, torsion).
struct Families {
  int f0, nf, l0, nl, t0, nt;
  explicit Families(const RotorModel& m)
      : f0(m.flap_begin()), nf(static_cast<int>(m.flap.size())), l0(m.lag_begin()),
        nl(static_cast<int>(m.lag.size())), t0(m.torsion_begin()), nt(static_cast<int>(m.torsion.size())) {}
};

/// out = the modal sum of one family of a table at the points or stations (blade/kernels.hpp).
inline void msum(const MatrixXd& A, int c0, int nc, const VectorXd& x, std::vector<double>& out) {
  blade::modal_sum(A.data(), A.rows(), A.rows(), c0, nc, x.data(), out.data());
}
/// The modal sums of two or three vectors (q, qd, qdd) over one family, in one pass.
inline void msum2(const MatrixXd& A, int c0, int nc, const VectorXd& x1, const VectorXd& x2, std::vector<double>& o1,
                  std::vector<double>& o2) {
  blade::modal_sum2(A.data(), A.rows(), A.rows(), c0, nc, x1.data(), x2.data(), o1.data(), o2.data());
}
inline void msum3(const MatrixXd& A, int c0, int nc, const VectorXd& x1, const VectorXd& x2, const VectorXd& x3,
                  std::vector<double>& o1, std::vector<double>& o2, std::vector<double>& o3) {
  blade::modal_sum3(A.data(), A.rows(), A.rows(), c0, nc, x1.data(), x2.data(), x3.data(), o1.data(), o2.data(),
                    o3.data());
}
/// F += the projection of g onto one family of a table's shapes.
inline void proj(const MatrixXd& A, int c0, int nc, const std::vector<double>& g, VectorXd& F) {
  blade::project(A.data(), A.rows(), A.rows(), c0, nc, g.data(), F.data());
}

/// sin and cos of (base angle with sin sA, cos cA) + e, e small: angle addition with the series
/// for e (|e| <= 0.5 rad everywhere: truncation below 3e-17; larger e uses the library).
void add_angle(std::size_t n, const double* sA, const double* cA, const double* e, double* s, double* c) {
  double emax = 0.0;
  for (std::size_t i = 0; i < n; ++i) emax = std::max(emax, std::abs(e[i]));
  if (emax <= 0.5) {
    for (std::size_t i = 0; i < n; ++i) {
      double sd, cd;
      fastmath::sin_cos_series(e[i], sd, cd);
      s[i] = sA[i] * cd + cA[i] * sd;
      c[i] = cA[i] * cd - sA[i] * sd;
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const double sd = std::sin(e[i]), cd = std::cos(e[i]);
      s[i] = sA[i] * cd + cA[i] * sd;
      c[i] = cA[i] * cd - sA[i] * sd;
    }
  }
}

// How one step is organised (docs/performance.md), for those adding terms:
//  - prepare_workspace: sizes RotorData::ws once; a step allocates nothing (new per-station or
//    per-point quantities belong in blade::StationArrays / blade::PointArrays, sized there).
//  - prepare_azimuth: everything that depends on psi and the inputs alone (control pitch,
//    sin/cos of theta_c + twist, inflow, the psi-only generalized forces ws.F0), once a step.
//  - forces = ws.F0 + structural_terms (points) + Coriolis + station_kinematics ->
//    section_coefficients (one batched call per airfoil group) -> station_loads (stations);
//    called once per iteration of step(), reading and writing only the workspace.
//  - after convergence: rotor_outputs (StepOutput from the last evaluation), commit_stations
//    (ws.st -> d.stations), root_loads (force summation at the committed state).
struct ForceOptions {
  bool first_step = false;    ///< section models initialised (settled) at this state
  bool with_coriolis = true;  ///< flap-lag Coriolis pair (off in the start-up equilibrium)
  bool b_lagged = false;      ///< consistent B: use the previous step's alpha_ddot (inertia rule)
  bool aero = true;           ///< false: structural terms only (verification)
  bool slopes = false;        ///< consistent/filtered B: the B-slopes of every station (ws.st.dcl, ...)
};

/// Sizes the workspace for the model (once; a no-op when it already fits).
void prepare_workspace(const RotorModel& m, RotorData& d) {
  StepWorkspace& w = d.ws;
  const std::size_t ns = m.stations.size(), np = m.points.size();
  if (w.n_dof == m.n_dof && w.st.n == ns && w.pt.n == np && w.state.size() == m.airfoil_state_size &&
      w.scratch.size() == m.airfoil_state_max && w.fore_ku.size() == static_cast<std::size_t>(m.pt_G.cols()))
    return;
  const int n = m.n_dof;
  w.n_dof = n;
  w.st.resize(ns);
  w.pt.resize(np);
  w.state.assign(m.airfoil_state_size, 0.0);
  w.scratch.assign(m.airfoil_state_max, 0.0);
  for (std::vector<double>* v : {&w.fore_ku, &w.fore_kud, &w.fore_kudd}) v->assign(m.pt_G.cols(), 0.0);
  w.bj_g.assign(ns * static_cast<std::size_t>(m.torsion.size() + 1), 0.0);
  w.bj_kfa.assign(ns * static_cast<std::size_t>(n), 0.0);
  for (VectorXd* v : {&w.qp, &w.qdp, &w.rhs_lin, &w.qdd, &w.q1, &w.qd1, &w.F, &w.rhs, &w.next, &w.F0, &w.Cw, &w.Sw,
                      &w.Jq, &w.tol_q})
    v->setZero(n);
  for (MatrixXd* a : {&w.J, &w.A, &w.M_live, &w.K_live, &w.Jmax, &w.Mp}) a->setZero(n, n);
  w.llt.compute(MatrixXd::Identity(n, n));
  w.lu_newton.compute(MatrixXd::Identity(n, n));
  w.lu_live.compute(MatrixXd::Identity(n, n));
}

/// What depends on this blade's azimuth psi (and the run's inputs) alone, once per step: the
/// control pitch, sin/cos of theta_c + twist at the points, the inflow at the stations, and the
/// generalized forces that are known functions of psi and theta_c (control-pitch inertia and
/// cg-offset centripetal terms, the hub's inertial loads), from the model's modal integrals.
void prepare_azimuth(const RotorModel& m, RotorData& d, double psi) {
  StepWorkspace& w = d.ws;
  blade::PointArrays& pt = w.pt;
  const Families fam(m);
  const ControlPitch cp = control_pitch(m, d, psi);
  const AzimuthTrig tr(psi);
  w.psi = psi;
  w.sin_psi = tr.s1;
  w.cos_psi = tr.c1;
  w.th_c = cp.th;
  w.th_c_d = cp.th_d;
  w.th_c_dd = cp.th_dd;
  const double sc0 = std::sin(cp.th), cc0 = std::cos(cp.th);
  for (std::size_t p = 0; p < pt.n; ++p) {
    const double s0 = sc0 * m.pt_cos_tw[p] + cc0 * m.pt_sin_tw[p], c0 = cc0 * m.pt_cos_tw[p] - sc0 * m.pt_sin_tw[p];
    pt.s0[p] = s0;
    pt.c0[p] = c0;
    pt.s0c0[p] = s0 * c0;
    pt.s0sq[p] = s0 * s0;
  }
  // int m y_cg phi cos(theta_c + twist) and ... sin(...), by the angle addition.
  w.Cw = cc0 * m.mi_mycg_cos - sc0 * m.mi_mycg_sin;
  w.Sw = sc0 * m.mi_mycg_cos + cc0 * m.mi_mycg_sin;
  // Control-pitch inertia on torsion (-I theta_c_ddot), and the cg's control-pitch inertia and
  // centripetal terms on flap (m y_cg (-cos theta_0 theta_c_ddot + sin theta_0 theta_c_dot^2))
  // and lag (m y_cg (sin theta_0 theta_c_ddot + cos theta_0 theta_c_dot^2)).
  const double thd2 = cp.th_d * cp.th_d;
  VectorXd& F0 = w.F0;
  F0.setZero();
  if (fam.nf) F0.segment(fam.f0, fam.nf) = -cp.th_dd * w.Cw.segment(fam.f0, fam.nf) + thd2 * w.Sw.segment(fam.f0, fam.nf);
  if (fam.nl) F0.segment(fam.l0, fam.nl) = cp.th_dd * w.Sw.segment(fam.l0, fam.nl) + thd2 * w.Cw.segment(fam.l0, fam.nl);
  double tq_const = -cp.th_dd;  // the pitching moment per unit I_theta known from psi alone
  w.hub_pitch_rate = 0.0;
  if (d.hub) {
    // Prescribed fuselage motion (report Appendix I, Eqs. 21-25 in our modal form): inertial
    // loads of the hub's specific force, angular acceleration and the Coriolis acceleration of
    // the blade's rotation in the rotating fuselage, on the rigid blade position r e_r; products
    // of fuselage rates with elastic coordinates or cg offsets are neglected (report assumption 13).
    const HubState& hb = *d.hub;
    const double W = m.omega, cps0 = tr.c1, sps0 = tr.s1;
    const Eigen::Vector3d& f = hb.specific_force;
    const Eigen::Vector3d& om = hb.omega;
    const Eigen::Vector3d& wd = hb.omega_dot;
    const double az = f.z(), at = -f.x() * sps0 + f.y() * cps0;
    const double ar = (wd.x() * sps0 - wd.y() * cps0) + 2 * W * (om.x() * cps0 + om.y() * sps0);
    if (fam.nf) F0.segment(fam.f0, fam.nf) -= az * m.mi_mass.segment(fam.f0, fam.nf) + ar * m.mi_mass_r.segment(fam.f0, fam.nf);
    if (fam.nl) F0.segment(fam.l0, fam.nl) -= at * m.mi_mass.segment(fam.l0, fam.nl) + wd.z() * m.mi_mass_r.segment(fam.l0, fam.nl);
    tq_const -= wd.x() * cps0 + wd.y() * sps0;
    w.hub_pitch_rate = W * (om.y() * cps0 - om.x() * sps0);  // times I_theta (1 + cos 2 theta), per point
  }
  if (fam.nt) F0.segment(fam.t0, fam.nt) += tq_const * m.I_theta_gamma.segment(fam.t0, fam.nt);
  if (m.rigid_flap >= 0) F0[m.rigid_flap] += m.gamma_flap * tq_const * m.int_I;  // delta-3 reaction
  w.fs0 = tq_const * m.int_I;

  // Stations: inflow, and the previous step's elastic-torsion acceleration (report B).
  blade::StationArrays& st = w.st;
  for (std::size_t s = 0; s < st.n; ++s) {
    const auto [lam, lam_d] = inflow(m, d, m.st_r[s], psi, tr);
    st.lam[s] = lam;
    st.lam_d[s] = lam_d;
  }
  if (m.config.aero.b_parameter == BParameter::Report) msum(m.st_phi, fam.t0, fam.nt, d.qdd, st.tedd_prev);
}

/// The structural generalized forces that depend on q at (q, qdd) (every conservative term is
/// -dV/dq of one potential, see forces()), added to F, and the force-summation root moment of
/// the structural terms into ws.fs_moment. One pass of modal sums, point loads and
/// projections over the structural points (structure of arrays).
void structural_terms(const RotorModel& m, RotorData& d, const VectorXd& q, const VectorXd& qdd, VectorXd& F) {
  StepWorkspace& w = d.ws;
  blade::PointArrays& pt = w.pt;
  const Families fam(m);
  const double gf = m.gamma_flap;
  const double qb = m.rigid_flap >= 0 ? q[m.rigid_flap] : 0.0;
  const double qb_dd = m.rigid_flap >= 0 ? qdd[m.rigid_flap] : 0.0;
  msum(m.pt_phi, fam.t0, fam.nt, q, pt.th_e);  // elastic twist
  msum(m.pt_dphi, fam.f0, fam.nf, q, pt.wp);
  msum(m.pt_ddphi, fam.f0, fam.nf, q, pt.wpp);
  msum(m.pt_phi, fam.l0, fam.nl, q, pt.v);
  msum(m.pt_dphi, fam.l0, fam.nl, q, pt.vp);
  msum(m.pt_ddphi, fam.l0, fam.nl, q, pt.vpp);
  const std::size_t np = pt.n;
  for (std::size_t p = 0; p < np; ++p) pt.pel[p] = pt.th_e[p] + gf * qb;  // pitch beyond theta_c + twist
  add_angle(np, pt.s0.data(), pt.c0.data(), pt.pel.data(), pt.sn.data(), pt.cs.data());
  const double hub = w.hub_pitch_rate;
  const double* r = m.pt_r.data();
  const double *kI = m.pt_kI.data(), *kmy = m.pt_kmy.data(), *krmy = m.pt_krmy.data(), *kEI = m.pt_kEI.data();
  const double* wI = m.pt_wI.data();
  for (std::size_t p = 0; p < np; ++p) {
    const double sn = pt.sn[p], cs = pt.cs[p], snc = sn * cs;
    const double wp = pt.wp[p], wpp = pt.wpp[p], v = pt.v[p], vp = pt.vp[p], vpp = pt.vpp[p];
    // Pitching moment about the feathering axis beyond the control-pitch inertia: propeller
    // moment, centrifugal force at the offset cg, bending-torsion (Houbolt-Brooks
    // -(EI_e - EI_f) kappa_f kappa_e); manoeuvres: the fuselage-rate gyroscopic term.
    double tq = -kI[p] * snc - kmy[p] * (r[p] * (wp * cs - vp * sn) + v * sn) -
                kEI[p] * (snc * (wpp * wpp - vpp * vpp) + (cs * cs - sn * sn) * wpp * vpp);
    if (hub != 0.0) tq -= wI[p] * hub * (2.0 * cs * cs);  // 1 + cos 2 theta
    pt.g_tq[p] = tq;
    pt.g_t[p] = tq + kI[p] * pt.th_e[p];  // the FE holds +Omega^2 I theta_e
    // Flap and lag: cg centrifugal terms and bending beyond the implicit K(theta_c).
    const double dsq = sn * sn - pt.s0sq[p], dsc = snc - pt.s0c0[p];
    pt.g_wp[p] = -krmy[p] * sn;
    pt.g_wpp[p] = -kEI[p] * (dsq * wpp + dsc * vpp);
    pt.g_v[p] = kmy[p] * cs;
    pt.g_vp[p] = -krmy[p] * cs;
    pt.g_vpp[p] = -kEI[p] * (-dsq * vpp + dsc * wpp);
  }
  proj(m.pt_phi, fam.t0, fam.nt, pt.g_t, F);
  const double sum_tq = blade::sum(pt.g_tq.data(), static_cast<long>(np));
  if (m.rigid_flap >= 0) F[m.rigid_flap] += gf * sum_tq;  // delta-3 reaction
  proj(m.pt_dphi, fam.f0, fam.nf, pt.g_wp, F);
  proj(m.pt_ddphi, fam.f0, fam.nf, pt.g_wpp, F);
  proj(m.pt_phi, fam.l0, fam.nl, pt.g_v, F);
  proj(m.pt_dphi, fam.l0, fam.nl, pt.g_vp, F);
  proj(m.pt_ddphi, fam.l0, fam.nl, pt.g_vpp, F);
  // Force-summation root moment about the feathering axis: the distributed pitching moments
  // and the pitch inertia of the total motion (-I theta_el_ddot and the cg-offset coupling with
  // the bending accelerations), the inertia terms by the modal integrals.
  double lin = -gf * qb_dd * m.int_I;
  for (int k = fam.t0; k < fam.t0 + fam.nt; ++k) lin -= m.I_theta_gamma[k] * qdd[k];
  for (int k = fam.f0; k < fam.f0 + fam.nf; ++k) lin -= w.Cw[k] * qdd[k];
  for (int k = fam.l0; k < fam.l0 + fam.nl; ++k) lin += w.Sw[k] * qdd[k];
  w.fs_moment = w.fs0 + sum_tq + lin;
}

/// Section kinematics at every station (structure of arrays): velocities, inflow angle and its
/// rate, the quarter- and three-quarter-chord angles of attack, the rates the section models
/// take, and the B parameter of the option in force. Throws NonPhysicalError for NaN or M >= 1.
void station_kinematics(const RotorModel& m, RotorData& d, const VectorXd& q, const VectorXd& qd, const VectorXd& qdd,
                        const ForceOptions& fo) {
  StepWorkspace& w = d.ws;
  blade::StationArrays& st = w.st;
  const Families fam(m);
  msum2(m.st_phi, fam.f0, fam.nf, qd, qdd, st.wd, st.wdd);
  msum2(m.st_dphi, fam.f0, fam.nf, q, qd, st.wp, st.wpd);
  msum2(m.st_phi, fam.l0, fam.nl, qd, qdd, st.vd, st.vdd);
  // lag angle: the free stream is resolved through the deflected blade
  msum2(m.st_dphi, fam.l0, fam.nl, q, qd, st.zeta, st.zeta_d);
  msum3(m.st_phi, fam.t0, fam.nt, q, qd, qdd, st.te, st.ted, st.tedd);
  const double W = m.omega, WR = W * m.radius, gf = m.gamma_flap;
  double qb = 0, qb_d = 0, qb_dd = 0;
  if (m.rigid_flap >= 0) {
    qb = q[m.rigid_flap];
    qb_d = qd[m.rigid_flap];
    qb_dd = qdd[m.rigid_flap];
  }
  const double Vip = d.in.mu * W * m.radius;
  const auto& aero = m.config.aero;
  const double a_sound = m.config.flight.speed_of_sound, h = m.dt;
  for (std::size_t s = 0; s < st.n; ++s) {
    const double r = m.st_r[s];
    const double w_d = st.wd[s], w_dd = st.wdd[s], wps = st.wp[s], wp_d = st.wpd[s];
    const double v_d = st.vd[s], v_dd = st.vdd[s], zeta = st.zeta[s], zeta_d = st.zeta_d[s];
    const double lam = st.lam[s], lam_d = st.lam_d[s];
    const double th = w.th_c + m.st_twist[s] + st.te[s] + gf * qb;
    const double th_d = w.th_c_d + st.ted[s] + gf * qb_d;
    const double th_dd = w.th_c_dd + st.tedd[s] + gf * qb_dd;
    // Velocities relative to the section, v positive in the lead direction. Steady flight: the
    // free stream is mu Omega R along x, seen at the section's azimuth psi + zeta, and enters
    // lambda through -mu tan(a_s). Manoeuvres: the air velocity in hub axes V (tangential
    // -V.e_t, radial V.e_r, through the disc -V_z) and the fuselage rates (yaw adds to Omega;
    // roll/pitch rates move the section normal to the disc by r (p sin psi - q cos psi));
    // lambda is then the induced part only.
    double sps, cps;  // sin and cos of psi + zeta, zeta the small lag slope
    fastmath::add_angle(w.sin_psi, w.cos_psi, zeta, sps, cps);
    double uT, uP, uT_d, uP_d;
    if (d.hub) {
      const Eigen::Vector3d& V = d.hub->air_velocity;
      const Eigen::Vector3d& om = d.hub->omega;
      const double Vt = -V.x() * sps + V.y() * cps, Vr = V.x() * cps + V.y() * sps;
      uT = (W + om.z()) * r - Vt + v_d;
      uP = lam * WR - V.z() + r * (om.x() * w.sin_psi - om.y() * w.cos_psi) + w_d + Vr * wps;
      uT_d = (W + zeta_d) * Vr + v_dd;
      uP_d = lam_d * WR + w_dd + ((W + zeta_d) * Vt) * wps + Vr * wp_d + r * W * (om.x() * w.cos_psi + om.y() * w.sin_psi);
    } else {
      uT = W * r + Vip * sps + v_d;
      uP = lam * WR + w_d + Vip * cps * wps;
      uT_d = (W + zeta_d) * Vip * cps + v_dd;
      uP_d = lam_d * WR + w_dd + Vip * (-(W + zeta_d) * sps * wps + cps * wp_d);
    }
    const double U2 = uT * uT + uP * uP, U = std::sqrt(U2);
    const double phidot = (uP_d * uT - uP * uT_d) / U2;
    const double alpha_dot = th_d - phidot;
    const double mach = U / a_sound;
    const double chord = m.st_chord[s];
    const double hc2 = (chord / (2 * U)) * (chord / (2 * U));
    double alpha_ddot = 0.0;
    switch (aero.b_parameter) {
      case BParameter::Report:
        alpha_ddot = st.tedd_prev[s];  // report: B ~ (c/2U)^2 sum gamma_j qdd_theta_j of the previous step
        break;
      case BParameter::Consistent: {
        // theta_ddot of the accelerations being solved for (the tables' aerodynamic inertia,
        // resolved by Newton in step()); phi_ddot, which holds the jerk of the flapping, from a
        // first-order filter of phi_dot with tau_B (a plain difference of phi_dot feeds back a
        // 1/dt-amplified acceleration and diverges as dpsi -> 0). The inertia rule's fallback
        // keeps the previous step's B.
        const double tau = aero.b_filter_time * chord / (2 * U);
        if (fo.first_step) {
          st.phi_filter_next[s] = phidot;
        } else {
          const double g = 0.5 * h / tau;
          const StationState& c = d.stations[s];  // committed step
          st.phi_filter_next[s] = (c.phi_filter * (1 - g) + g * (c.phidot + phidot)) / (1 + g);
        }
        const double phidd = (phidot - st.phi_filter_next[s]) / tau;
        alpha_ddot = fo.b_lagged ? d.stations[s].B / hc2 : th_dd - phidd;
        break;
      }
      case BParameter::Filtered: {
        // tau dz/dt = alpha_dot - z (trapezoidal), alpha_ddot = (alpha_dot - z)/tau.
        const double tau = aero.b_filter_time * chord / (2 * U);
        if (fo.first_step) {
          st.b_filter_next[s] = alpha_dot;
        } else {
          const double g = 0.5 * h / tau;
          const StationState& c = d.stations[s];  // committed step
          st.b_filter_next[s] = (c.b_filter * (1 - g) + g * (c.alpha_dot + alpha_dot)) / (1 + g);
        }
        alpha_ddot = (alpha_dot - st.b_filter_next[s]) / tau;
        break;
      }
    }
    if (!std::isfinite(alpha_dot) || !std::isfinite(alpha_ddot) || !std::isfinite(U))
      throw NonPhysicalError("section angle of attack or its rates (NaN)", where(m, d, r), alpha_dot);
    if (mach >= 1.0) throw NonPhysicalError("section Mach number (>= 1)", where(m, d, r), mach);
    st.th[s] = th;
    st.th_d[s] = th_d;
    st.th_dd[s] = th_dd;
    st.uT[s] = uT;
    st.uP[s] = uP;
    st.U2[s] = U2;
    st.U[s] = U;
    st.phidot[s] = phidot;
    st.alpha_dot[s] = alpha_dot;
    st.alpha_ddot[s] = alpha_ddot;
    st.mach[s] = mach;
    st.hc2[s] = hc2;
  }
  // The angles of attack in a pass of their own: the stations' atan2 are independent, so the
  // processor overlaps them (inside the loop above each waited on its own divisions).
  for (std::size_t s = 0; s < st.n; ++s) {
    const double th = st.th[s], th_d = st.th_d[s], uP = st.uP[s], uT = st.uT[s];
    // Pitch rate moves the chord points: u_P(x) = u_P - theta_dot x (x aft of the elastic axis).
    // Quasi-steady theory takes the circulatory angle at the 3/4-chord point of the flow: the
    // geometric 3/4 chord, or the geometric 1/4 chord in reversed flow (Appendix I).
    const double alpha = airfoil::wrap_angle_fast(th - fastmath::atan2(uP - th_d * m.st_x4[s], uT));
    const double alpha34 =
        std::abs(alpha) > 0.5 * pi ? alpha : airfoil::wrap_angle_fast(th - fastmath::atan2(uP - th_d * m.st_x34[s], uT));
    if (!std::isfinite(alpha)) throw NonPhysicalError("section angle of attack or its rates (NaN)", where(m, d, m.st_r[s]), alpha);
    st.alpha[s] = alpha;
    st.alpha34[s] = alpha34;
  }
}

/// Section coefficients at every station, one batched call per group of stations that share
/// a section model (the state `af_state` is advanced); with fo.slopes also the coefficients at
/// B +- dB from the committed (pre-step) states, for the B-slopes.
void section_coefficients(const RotorModel& m, RotorData& d, std::span<double> af_state, const ForceOptions& fo) {
  blade::StationArrays& st = d.ws.st;
  const double dt = fo.first_step ? 0.0 : m.dt;
  if (m.blended_stations) {
    // Airfoils blended across a transition: one station at a time, each model of a blend with
    // its own state slot (rotor/station_aero.hpp).
    const airfoil::SectionBatch in = st.inputs(0, st.n, m.st_chord.data(), dt);
    const airfoil::CoeffBatch co = st.co.batch(0);
    const std::size_t ss = m.station_state;
    for (std::size_t s = 0; s < st.n; ++s)
      co.set(s, station_coefficients(m, static_cast<int>(s), in.input(s), af_state.subspan(s * ss, ss), fo.first_step));
  } else {
    for (const AirfoilGroup& g : m.airfoil_groups) {
      const airfoil::SectionBatch in = st.inputs(g.first, g.count, m.st_chord.data(), dt);
      const std::span<double> state = af_state.subspan(g.state_offset, g.count * g.state_size);
      if (fo.first_step) g.model->init_batch(in, state);
      g.model->step_batch(in, state, st.co.batch(g.first));
    }
  }
  if (!fo.slopes) return;
  // Central differences in B from the same pre-step state (piecewise-linear tables: the two
  // one-sided slopes differ at a B column; the inertia rule takes the larger).
  const double dB = 1e-4;
  for (std::size_t s = 0; s < st.n; ++s) st.d_alpha_ddot[s] = dB / st.hc2[s];
  if (m.blended_stations) {
    const airfoil::SectionBatch in = st.inputs(0, st.n, m.st_chord.data(), dt);
    const airfoil::CoeffBatch plus = st.plus.batch(0), minus = st.minus.batch(0);
    const std::size_t ss = m.station_state;
    // The workspace's scratch state (airfoil_state_max = station_state with blends): no allocation.
    const std::span<double> tmp(d.ws.scratch.data(), ss);
    for (std::size_t s = 0; s < st.n; ++s) {
      const double* committed = d.airfoil_state.data() + s * ss;
      for (const double sign : {+1.0, -1.0}) {
        airfoil::SectionInput ip = in.input(s);
        ip.alpha_ddot += sign * st.d_alpha_ddot[s];
        std::copy(committed, committed + ss, tmp.begin());
        (sign > 0 ? plus : minus).set(s, station_coefficients(m, static_cast<int>(s), ip, tmp, false));
      }
    }
  } else for (const AirfoilGroup& g : m.airfoil_groups) {
    const airfoil::SectionBatch in = st.inputs(g.first, g.count, m.st_chord.data(), dt);
    const std::span<const double> state(d.airfoil_state.data() + g.state_offset, g.count * g.state_size);
    g.model->step_batch_perturbed_b(in, state, st.d_alpha_ddot.data() + g.first, st.plus.batch(g.first),
                                    st.minus.batch(g.first), d.ws.scratch);
  }
  const auto& aero = m.config.aero;
  const double h = m.dt;
  for (std::size_t s = 0; s < st.n; ++s) {
    st.dcl[s] = (st.plus.cl[s] - st.minus.cl[s]) / (2 * dB);
    st.dcn[s] = (st.plus.cn[s] - st.minus.cn[s]) / (2 * dB);
    st.dcm[s] = (st.plus.cm[s] - st.minus.cm[s]) / (2 * dB);
    const double chord = m.st_chord[s], xe = m.st_x_ea[s] - 0.25;
    const double mp = chord * (st.plus.cm[s] + xe * st.plus.cn[s]);
    const double m0 = chord * (st.co.cm[s] + xe * st.co.cn[s]);
    const double mm = chord * (st.minus.cm[s] + xe * st.minus.cn[s]);
    st.dm_max[s] = std::max((mp - m0) / dB, (m0 - mm) / dB);
    // dB / d(theta_ddot): (c/2U)^2 for the consistent B; for the filtered B the pitch
    // acceleration acts through qd = qdp + h/2 qdd on alpha_dot, d alpha_ddot / d alpha_dot
    // = 1/(tau (1 + h/2tau)): (c/2U)^2 h / (2 tau + h).
    const double tauB = aero.b_filter_time * chord / (2 * st.U[s]);
    st.scale[s] = aero.b_parameter == BParameter::Filtered ? st.hc2[s] * h / (2 * tauB + h) : st.hc2[s];
  }
}

/// Section loads at every station (lift and drag resolved through the inflow angle, moment about
/// the elastic axis), projected onto the modes and added to F.
void station_loads(const RotorModel& m, RotorData& d, VectorXd& F) {
  blade::StationArrays& st = d.ws.st;
  const Families fam(m);
  const double rho = m.config.flight.density;
  for (std::size_t s = 0; s < st.n; ++s) {
    const double chord = m.st_chord[s], dr = m.st_dr[s];
    const double qdyn = 0.5 * rho * st.U2[s] * chord;
    const double L = qdyn * st.co.cl[s], D = qdyn * st.co.cd[s];
    // cos and sin of the inflow angle phi = atan2(u_P, u_T) from the velocities.
    const double cphi = st.uT[s] / st.U[s], sphi = st.uP[s] / st.U[s];
    const double fz = L * cphi - D * sphi, fx = L * sphi + D * cphi;
    const double m_ea = qdyn * chord * st.co.cm[s] + (m.st_x_ea[s] - 0.25) * chord * qdyn * st.co.cn[s];
    st.qdyn[s] = qdyn;
    st.fz[s] = fz;
    st.fx[s] = fx;
    st.m_ea[s] = m_ea;
    st.gz[s] = fz * dr;
    st.gx[s] = -fx * dr;
    st.gm[s] = m_ea * dr;
  }
  proj(m.st_phi, fam.f0, fam.nf, st.gz, F);
  proj(m.st_phi, fam.l0, fam.nl, st.gx, F);
  proj(m.st_phi, fam.t0, fam.nt, st.gm, F);
  if (m.rigid_flap >= 0) F[m.rigid_flap] += m.gamma_flap * blade::sum(st.gm.data(), static_cast<long>(st.n));  // delta-3 reaction of the airload
}

/// Generalized forces other than -K(theta_c) q - C qd at (q, qd, qdd) and the azimuth of the
/// last prepare_azimuth(), into F; the stations' quantities into the workspace (ws.st).
/// `af_state` is advanced by the section models (the caller restores it between iterations).
/// Every conservative structural term is -dV/dq of one potential (docs/blade_response.md,
/// section 3; verified by finite differences in tests/rotor): V = int [1/2 Omega^2 I_theta
/// sin^2 theta + Omega^2 m y_cg (r (w' sin theta + v' cos theta) - v cos theta) + 1/2 dEI
/// (sin^2 theta (w''^2 - v''^2) + 2 sin theta cos theta w'' v'')] dr, theta = theta_c + twist
/// + Gamma q the total pitch, less the parts the linear K(theta_c) already holds.
void forces(const RotorModel& m, RotorData& d, const VectorXd& q, const VectorXd& qd, const VectorXd& qdd,
            std::span<double> af_state, VectorXd& F, const ForceOptions& fo) {
  F = d.ws.F0;
  structural_terms(m, d, q, qdd, F);
  if (fo.with_coriolis) add_coriolis(m, q, qd, F);
  if (m.rigid_lag >= 0) F[m.rigid_lag] += lag_damper_remainder(m, qd[m.rigid_lag]);  // nonlinear lag damper (rotor/lag_damper.hpp)
  if (!fo.aero) return;
  station_kinematics(m, d, q, qd, qdd, fo);
  if (!m.config.aero.enabled) return;  // in vacuo: kinematics only (A and B reported)
  section_coefficients(m, d, af_state, fo);
  station_loads(m, d, F);
}

/// The rotor quantities of the evaluation just made at (q, qdd) (its stations in ws.st).
void rotor_outputs(const RotorModel& m, RotorData& d, const VectorXd& q, const VectorXd& qdd, StepOutput& out) {
  const blade::StationArrays& st = d.ws.st;
  const Families fam(m);
  const double psi = d.ws.psi;
  out = StepOutput{};
  out.psi = psi;
  if (m.rigid_flap >= 0) {
    const double sc = rigid_flap_scale(m);
    out.flap = q[m.rigid_flap] * sc;
    out.flap_accel = qdd[m.rigid_flap] * sc;
  }
  if (m.rigid_lag >= 0) out.lag = q[m.rigid_lag] / (m.radius - m.hinge);
  double aero_moment = 0.0;
  if (m.config.aero.enabled) {
    // Rotor forces: the section force in the lagged blade frame (drag along -e_t', lift tilted
    // inboard by the flap slope) resolved into shaft axes at the blade azimuth.
    const double cpsi = d.ws.cos_psi, spsi = d.ws.sin_psi;  // psi = d.ws.psi
    for (std::size_t s = 0; s < st.n; ++s) {
      const double dr = m.st_dr[s], fz = st.fz[s], fx = st.fx[s];
      aero_moment += st.m_ea[s] * dr;
      double sz, cz;
      fastmath::sin_cos_small(st.zeta[s], sz, cz);
      const double f_r = fx * sz - fz * st.wp[s], f_t = -fx * cz;
      out.thrust += fz * dr;
      out.h_force += (f_r * cpsi - f_t * spsi) * dr;
      out.y_force += (f_r * spsi + f_t * cpsi) * dr;
      double v_s = 0.0;
      for (int k = fam.l0; k < fam.l0 + fam.nl; ++k) v_s += m.st_phi(static_cast<Eigen::Index>(s), k) * q[k];
      out.torque += -(m.st_r[s] * f_t - v_s * f_r) * dr;
    }
  }
  double root = 0;
  for (int k : m.torsion) root += m.torsion_root[k] * q[k];
  out.root_moment = m.k_control * root;
  out.root_moment_fs = aero_moment + d.ws.fs_moment;
}

/// Commits the stations of the last evaluation into d.stations (the quantities a step reports
/// and the committed filter inputs of the next step): only the fields that evaluation sets.
void commit_stations(const RotorModel& m, RotorData& d) {
  const blade::StationArrays& st = d.ws.st;
  const auto& aero = m.config.aero;
  for (std::size_t s = 0; s < st.n; ++s) {
    StationState& x = d.stations[s];
    x.lambda = st.lam[s];
    x.phidot_next = st.phidot[s];
    x.theta = st.th[s];
    x.theta_e = st.te[s];
    x.lag_slope = st.zeta[s];
    x.phi = fastmath::atan2(st.uP[s], st.uT[s]);
    x.U = st.U[s];
    x.mach = st.mach[s];
    x.alpha = st.alpha[s];
    x.alpha34 = st.alpha34[s];
    x.alpha_dot = st.alpha_dot[s];  // the filtered B's input, committed with the step
    if (aero.b_parameter == BParameter::Consistent) x.phi_filter_next = st.phi_filter_next[s];
    if (aero.b_parameter == BParameter::Filtered) x.b_filter_next = st.b_filter_next[s];
    if (!aero.enabled) {  // in vacuo: the parameters the section would have seen
      const double c = m.st_chord[s], U = st.U[s], hc = c / (2.0 * U);
      x.A = c * st.alpha_dot[s] / (2.0 * U);
      x.B = hc * hc * st.alpha_ddot[s];
      continue;
    }
    x.A = st.co.A[s];
    x.B = st.co.B[s];
    x.cn = st.co.cn[s];
    x.cm = st.co.cm[s];
    x.cl = st.co.cl[s];
    x.cd = st.co.cd[s];
    x.region_cn = st.co.region_cn[s];
    x.region_cm = st.co.region_cm[s];
    x.fz = st.fz[s];
    x.fx = st.fx[s];
    x.m_ea = st.m_ea[s];
  }
}

/// The B-inertia Jacobian dF/dqdd through B = (c/2U)^2 (theta_ddot - phi_ddot) at the stations:
/// J_ab = sum_s dr qdyn [(W_a cos phi - V_a sin phi) dC_l/dB + Gamma_a c (c dC_m/dB + (x_ea - c/4)
/// dC_n/dB)] (c/2U)^2 Gamma_b, into ws.J (only the pitch columns b, where Gamma_b != 0, are
/// nonzero). Returns false (inertia rule) when the larger one-sided slopes would leave the pitch
/// block of M - J below `margin` of M's.
bool b_jacobian(const RotorModel& m, RotorData& d, const MatrixXd& M, double margin) {
  StepWorkspace& w = d.ws;
  const blade::StationArrays& st = w.st;
  const Families fam(m);
  MatrixXd& J = w.J;
  J.setZero();
  // The pitch coordinates: torsion, then the rigid flap through delta-3.
  const bool flap_pitch = m.rigid_flap >= 0 && m.gamma_flap != 0.0;
  const int np = fam.nt + (flap_pitch ? 1 : 0);
  if (np == 0) return true;
  auto pitch = [&](int p) { return p < fam.nt ? fam.t0 + p : m.rigid_flap; };
  MatrixXd& Jmax = w.Jmax;
  Jmax.setZero(np, np);
  // Per active station: its pitch shapes G (np) and its load shapes times k (n_dof), in the
  // workspace; then each entry of J sums the stations in order (the same sums as station by
  // station accumulation), four rows at a time in registers.
  const long nst = static_cast<long>(st.n);
  const double* phi = m.st_phi.data();  // column-major stations x n_dof
  const int n = m.n_dof;
  double* gs = w.bj_g.data();    // active stations x np
  double* kfa = w.bj_kfa.data();  // active stations x n
  int na = 0;
  for (std::size_t s = 0; s < st.n; ++s) {
    if (st.scale[s] == 0.0) continue;
    double* G = gs + na * np;
    double* Fa = kfa + na * n;
    for (int p = 0; p < np; ++p) G[p] = p < fam.nt ? phi[pitch(p) * nst + s] : m.gamma_flap;
    const double cphi = st.uT[s] / st.U[s], sphi = st.uP[s] / st.U[s];
    const double k = m.st_dr[s] * st.qdyn[s] * st.scale[s];
    const double chord = m.st_chord[s];
    const double cg = chord * chord * (st.dcm[s] + (m.st_x_ea[s] - 0.25) * st.dcn[s]);
    const double dcl = st.dcl[s];
    // The load shapes of this station's B-slopes: lift on flap and lag, moment on the pitch.
    for (int i = 0; i < n; ++i) Fa[i] = 0.0;
    for (int i = fam.f0; i < fam.f0 + fam.nf; ++i) Fa[i] = phi[i * nst + s] * cphi * dcl;
    for (int j = fam.l0; j < fam.l0 + fam.nl; ++j) Fa[j] = -phi[j * nst + s] * sphi * dcl;
    for (int p = 0; p < np; ++p) Fa[pitch(p)] += G[p] * cg;
    for (int i = 0; i < n; ++i) Fa[i] *= k;  // k Fa, as each entry of J takes it
    const double mm = k * chord * st.dm_max[s];
    for (int p = 0; p < np; ++p)
      for (int r = 0; r < np; ++r) Jmax(p, r) += mm * G[p] * G[r];
    ++na;
  }
  double* Jd = J.data();  // column-major n_dof x n_dof
  for (int p = 0; p < np; ++p) {
    double* Jb = Jd + static_cast<long>(pitch(p)) * n;
    int i0 = 0;
    for (; i0 + 4 <= n; i0 += 4) {
      double acc[4] = {0.0, 0.0, 0.0, 0.0};
      for (int a = 0; a < na; ++a) {
        const double g = gs[a * np + p];
        const double* f = kfa + a * n + i0;
        for (int l = 0; l < 4; ++l) acc[l] += g * f[l];
      }
      for (int l = 0; l < 4; ++l) Jb[i0 + l] = acc[l];
    }
    for (; i0 < n; ++i0) {
      double acc = 0.0;
      for (int a = 0; a < na; ++a) acc += gs[a * np + p] * kfa[a * n + i0];
      Jb[i0] = acc;
    }
  }
  MatrixXd& Mp = w.Mp;
  Mp.resize(np, np);
  for (int p = 0; p < np; ++p)
    for (int r = 0; r < np; ++r) Mp(p, r) = (1.0 - margin) * (0.5 * (M(pitch(p), pitch(r)) + M(pitch(r), pitch(p)))) - Jmax(p, r);
  w.llt.compute(Mp);
  return w.llt.info() == Eigen::Success;
}

void check_state(const RotorModel& m, const RotorData& d) {
  for (int i = 0; i < m.n_dof; ++i) {
    if (!std::isfinite(d.q[i]) || !std::isfinite(d.qd[i]) || !std::isfinite(d.qdd[i]))
      throw NonPhysicalError(fmt::format("modal coordinate {} (NaN)", m.dof_modes[i]->name), where(m, d, m.radius),
                             d.q[i]);
    // Divergence: a tip deflection beyond the radius or an elastic twist beyond 1 rad.
    const double lim = m.dof_kind[i] == DofKind::Torsion ? 1.0 : m.radius;
    if (std::abs(d.q[i]) > lim)
      throw NonPhysicalError(fmt::format("divergence of mode {} (tip value beyond {} {})", m.dof_modes[i]->name, lim,
                                         m.dof_kind[i] == DofKind::Torsion ? "rad" : "m"),
                             where(m, d, m.radius), d.q[i]);
  }
}

void update_momentum_inflow(const RotorModel& m, RotorData& d, double CT, double relax) {
  const double mu = d.in.mu;
  if (m.config.inflow.model == InflowModel::Prescribed) {
    d.lambda_total = m.config.inflow.lambda_prescribed;
    d.lambda_i = d.lambda_total + mu * std::tan(d.in.shaft_angle);
    return;
  }
  // Glauert momentum inflow with the free stream -mu tan(alpha_s) through the disc.
  const double mt = mu * std::tan(d.in.shaft_angle);
  const double li = inflow::momentum_induced_inflow(CT, mu, -mt, d.lambda_i);
  d.lambda_i = (1 - relax) * d.lambda_i + relax * li;
  d.lambda_total = d.lambda_i - mt;
}

/// Steady-flight matrices at the run's controls, per azimuth step.
void prepare_matrices(const RotorModel& m, RotorData& d) {
  StepMatrices& c = d.matrices;
  if (c.valid && c.built_for == d.in.controls && static_cast<int>(c.lu.size()) == m.steps_per_rev) return;
  const int N = m.steps_per_rev;
  c.M.resize(N);
  c.K.resize(N);
  c.lu.resize(N);
  for (int k = 0; k < N; ++k) {
    mass_stiffness_at_pitch(m, control_pitch_at(d.in.controls, 2.0 * pi * k / N), c.M[k], c.K[k]);
    MatrixXd Meff = c.M[k] + 0.25 * m.dt * m.dt * c.K[k];
    Meff.diagonal() += 0.5 * m.dt * m.modal_damping;
    c.lu[k].compute(Meff);
  }
  c.built_for = d.in.controls;
  c.valid = true;
}

/// Root shears and moments of the blade at the hinge by force summation, after a committed
/// step: aerodynamic loads at the stations and inertial (including centrifugal and Coriolis)
/// loads at the structural points, cg offset and pitch included (RootLoads); and the blade's
/// loads on the hub in shaft axes. `psi` is the azimuth of the step's last evaluation.
void root_loads(const RotorModel& m, RotorData& d, double psi) {
  if (psi != d.ws.psi) prepare_azimuth(m, d, psi);
  StepWorkspace& ws = d.ws;
  blade::PointArrays& pt = ws.pt;
  const Families fam(m);
  const VectorXd &q = d.q, &qd = d.qd, &qdd = d.qdd;
  const double W = m.omega, W2 = W * W, e = m.hinge, gf = m.gamma_flap;
  const double qb = m.rigid_flap >= 0 ? q[m.rigid_flap] : 0, qbd = m.rigid_flap >= 0 ? qd[m.rigid_flap] : 0;
  const double qbdd = m.rigid_flap >= 0 ? qdd[m.rigid_flap] : 0;
  msum3(m.pt_phi, fam.t0, fam.nt, q, qd, qdd, pt.th_e, pt.thd, pt.thdd);
  msum3(m.pt_phi, fam.f0, fam.nf, q, qd, qdd, pt.w, pt.wd, pt.wdd);
  msum3(m.pt_phi, fam.l0, fam.nl, q, qd, qdd, pt.v, pt.vd, pt.vdd);
  const std::size_t np = pt.n;
  for (std::size_t p = 0; p < np; ++p) pt.pel[p] = pt.th_e[p] + gf * qb;
  add_angle(np, pt.s0.data(), pt.c0.data(), pt.pel.data(), pt.sn.data(), pt.cs.data());
  // Radial position X = r - u with the foreshortening u = 1/2 int (w'^2 + v'^2) dr, its rate and
  // acceleration: consistent kinematics, so that over a periodic revolution the fixed-frame
  // inertial loads average to zero exactly (their mean is that of a second time derivative).
  // u = 1/2 sum_ab G_ab q_a q_b over the flap and the lag coordinates, G symmetric: each pair
  // a < b once with both orders' factors, then one modal sum over the pairs (model.pt_G).
  double *ku = ws.fore_ku.data(), *kud = ws.fore_kud.data(), *kudd = ws.fore_kudd.data();
  int pairs = blade::foreshortening_factors(m.flap, q.data(), qd.data(), qdd.data(), 0, ku, kud, kudd);
  pairs = blade::foreshortening_factors(m.lag, q.data(), qd.data(), qdd.data(), pairs, ku, kud, kudd);
  blade::modal_sum3(m.pt_G.data(), m.pt_G.rows(), m.pt_G.rows(), 0, pairs, ku, kud, kudd, pt.u.data(), pt.ud.data(),
                    pt.udd.data());
  double hz = 0, hc = 0, hs = 0, ha = 0, ht = 0;  // hub terms of the manoeuvres
  if (d.hub) {
    const HubState& hb = *d.hub;
    const double cps0 = ws.cos_psi, sps0 = ws.sin_psi;  // psi = ws.psi (prepared above)
    const Eigen::Vector3d& f = hb.specific_force;
    const Eigen::Vector3d& om = hb.omega;
    const Eigen::Vector3d& omd = hb.omega_dot;
    hz = f.z();
    hc = omd.x() * sps0 - omd.y() * cps0;
    hs = 2 * W * (om.x() * cps0 + om.y() * sps0);
    ha = -f.x() * sps0 + f.y() * cps0;
    ht = omd.z();
  }
  double Fr = 0, Ft = 0, Fz = 0, Mr = 0, Mf = 0, Mz = 0, Mi = 0;  // Mf: about t (flap)
  const double th_d0 = ws.th_c_d + gf * qbd, th_dd0 = ws.th_c_dd + gf * qbdd;
  for (std::size_t p = 0; p < np; ++p) {
    const double s = pt.sn[p], c = pt.cs[p], ycg = m.pt_ycg[p], r = m.pt_r[p], mw = m.pt_mw[p];
    const double th_d = th_d0 + pt.thd[p], th_dd = th_dd0 + pt.thdd[p];
    // cg position, velocity, acceleration in the hub-rotating frame (r, t, z).
    const double Y = pt.v[p] + ycg * c, Z = pt.w[p] + ycg * s;
    const double Yd = pt.vd[p] - ycg * s * th_d;
    const double Ydd = pt.vdd[p] - ycg * (s * th_dd + c * th_d * th_d);
    const double Zdd = pt.wdd[p] + ycg * (c * th_dd - s * th_d * th_d);
    const double X = r - pt.u[p];
    const double fr = mw * (W2 * X + 2 * W * Yd + pt.udd[p]);
    double ft = -mw * (Ydd - W2 * Y - 2 * W * pt.ud[p]);
    double fz = -mw * Zdd;
    if (d.hub) {
      fz -= mw * (hz + r * hc + hs * r);
      ft -= mw * (ha + r * ht);
    }
    const double xr = X - e;
    Fr += fr;
    Ft += ft;
    Fz += fz;
    Mr += Y * fz - Z * ft;
    // Pitch moment of the sections' own inertia about their cg (I_theta about the EA less m y_cg^2).
    Mi += m.pt_Icg_w[p] * (th_dd + W2 * s * c);
    Mf += Z * fr - xr * fz;
    Mz += xr * ft - Y * fr;
  }
  RootLoads L;
  L.force = Eigen::Vector3d(Fr, Ft, Fz);
  L.moment = Eigen::Vector3d(Mr - Mi, Mf, Mz);
  const blade::StationArrays& st = ws.st;
  for (std::size_t j = 0; j < st.n; ++j) {
    const Eigen::Index ji = static_cast<Eigen::Index>(j);
    const StationState& x = d.stations[j];
    const double zeta = x.lag_slope, dr = m.st_dr[j];
    double wps = 0, ws_ = 0, vs = 0;
    for (int k = fam.f0; k < fam.f0 + fam.nf; ++k) {
      wps += m.st_dphi(ji, k) * q[k];
      ws_ += m.st_phi(ji, k) * q[k];
    }
    for (int k = fam.l0; k < fam.l0 + fam.nl; ++k) vs += m.st_phi(ji, k) * q[k];
    double sz, cz;
    fastmath::sin_cos_small(zeta, sz, cz);
    const Eigen::Vector3d f(x.fx * sz - x.fz * wps, -x.fx * cz, x.fz);
    const Eigen::Vector3d P(m.st_r[j] - e, vs, ws_);
    L.force += f * dr;
    L.moment += P.cross(f) * dr;
    L.moment.x() += x.m_ea * dr;
  }
  // Hinge moments by force summation about the blade's own axes: feathering about the lagged
  // blade axis e_r' = cos(zeta) e_r + sin(zeta) e_t, flap about e_t' = -sin(zeta) e_r + cos(zeta)
  // e_t (coincident hinges), lag about z. Articulated: flap ~ 0 and lag = the damper moment
  // (both the modal truncation's residue otherwise), feathering = the pitch-link moment.
  const double zeta = m.rigid_lag >= 0 ? q[m.rigid_lag] / (m.radius - m.hinge) : 0.0;
  const double cz = std::cos(zeta), sz = std::sin(zeta);
  L.hinge_moment = Eigen::Vector3d(cz * L.moment.x() + sz * L.moment.y(), -sz * L.moment.x() + cz * L.moment.y(),
                                   L.moment.z());
  d.out.root = L;
  // On the hub about its centre: the hinge at e e_r carries the shear and the moments the root
  // cannot release: none about a flap hinge, the lag damper's about a lag hinge, the bending
  // moments of a hingeless root; the feathering moment goes through the pitch link to the
  // swashplate.
  Eigen::Vector3d Mt = Eigen::Vector3d::Zero();
  if (m.rigid_flap < 0) Mt += L.hinge_moment.y() * Eigen::Vector3d(-sz, cz, 0.0);
  if (m.rigid_lag < 0) {
    Mt.z() += L.hinge_moment.z();
  } else {
    Mt.z() += lag_damper_moment(m, qd[m.rigid_lag] / (m.radius - m.hinge));  // [rotors] linear or table
  }
  const Eigen::Vector3d Mh = Mt + Eigen::Vector3d(0.0, -e * L.force.z(), e * L.force.y());
  const double cb = ws.cos_psi, sb = ws.sin_psi;
  auto to_shaft = [&](const Eigen::Vector3d& r) {
    return Eigen::Vector3d(r.x() * cb - r.y() * sb, r.x() * sb + r.y() * cb, r.z());
  };
  d.out.hub_force = to_shaft(L.force);
  d.out.hub_moment = to_shaft(Mh);
}

[[noreturn]] void startup_failure(const RotorModel& m, const RotorData& d, const MatrixXd& Kmean, const VectorXd& q,
                                  const std::string& what) {
  // The error's value is the number that failed: a mode's mean stiffness when it has none, else
  // the mean tip value of the mode furthest beyond its limit (1 rad in torsion, R in bending).
  const std::string at = fmt::format("blade 0 before the first step, theta75 = {:.2f} deg, mu = {:.3f}",
                                     d.in.controls.theta75 / units::deg, d.in.mu);
  for (int i = 0; i < m.n_dof; ++i)
    if (!(Kmean(i, i) > 0.0))
      throw NonPhysicalError(fmt::format("mean stiffness of mode {} (the start-up equilibrium of the mean loads "
                                         "failed: {})",
                                         m.dof_modes[i]->name, what),
                             at + ": the mode has no stiffness; check its frequency, the control-system stiffness "
                                  "(torsion) or the lag/flap hinge data",
                             Kmean(i, i));
  int worst = 0;
  double ratio = -1;
  for (int i = 0; i < m.n_dof; ++i) {
    const double lim = m.dof_kind[i] == DofKind::Torsion ? 1.0 : m.radius;
    const double r = std::isfinite(q[i]) ? std::abs(q[i]) / lim : 1e300;
    if (r > ratio) {
      ratio = r;
      worst = i;
    }
  }
  const DofKind k = m.dof_kind[worst];
  const std::string cause =
      k == DofKind::Torsion
          ? "the mean nose-up aerodynamic and centrifugal pitching moments exceed the torsional stiffness (torsional "
            "divergence: collective beyond stall, elastic axis far aft of the aerodynamic centre, or a soft control "
            "system)"
      : k == DofKind::Lag ? "the mean in-plane loads (drag, cg-offset centrifugal force) exceed the lag stiffness"
                          : "the mean thrust exceeds the flap stiffness (collective far beyond the operating range?)";
  throw NonPhysicalError(fmt::format("mean tip {} of mode {}, {} (the start-up equilibrium of the mean loads failed: {})",
                                     k == DofKind::Torsion ? "twist" : "deflection", m.dof_modes[worst]->name,
                                     k == DofKind::Torsion ? "rad" : "m", what),
                         at + "; likely cause: " + cause, q[worst]);
}

}  // namespace

double structural_potential(const RotorModel& m, const RotorInputs& in, double psi, const VectorXd& q) {
  const double W2 = m.omega * m.omega, gf = m.gamma_flap;
  const int f0 = m.flap_begin(), nfl = static_cast<int>(m.flap.size());
  const int l0 = m.lag_begin(), nl = static_cast<int>(m.lag.size());
  const int t0 = m.torsion_begin(), nt = static_cast<int>(m.torsion.size());
  const double qb = m.rigid_flap >= 0 ? q[m.rigid_flap] : 0.0;
  const ArrayXd th_e = family(m.pt_phi, t0, nt, q);
  const ArrayXd th = control_pitch_at(in.controls, psi) + m.pt_twist + th_e + gf * qb;
  const ArrayXd s = th.sin(), c = th.cos();
  const ArrayXd wp = family(m.pt_dphi, f0, nfl, q), wpp = family(m.pt_ddphi, f0, nfl, q);
  const ArrayXd v = family(m.pt_phi, l0, nl, q), vp = family(m.pt_dphi, l0, nl, q), vpp = family(m.pt_ddphi, l0, nl, q);
  const double V_fe = 0.5 * q.dot(m.modal_stiffness.cwiseProduct(q));
  const ArrayXd dens = 0.5 * W2 * m.pt_I * (s * s - th_e * th_e) +
                       W2 * m.pt_mycg * (m.pt_r * (wp * s + vp * c) - v * c) +
                       0.5 * m.pt_dEI * (s * s * (wpp * wpp - vpp * vpp) + 2.0 * s * c * wpp * vpp);
  return V_fe + (m.pt_w * dens).sum();
}


VectorXd structural_forces(const RotorModel& m, const RotorInputs& in, double psi, const VectorXd& q) {
  if (in.controls.A1s != 0.0 || in.controls.B1s != 0.0)
    throw std::invalid_argument("structural_forces: constant controls only (A1s = B1s = 0)");
  RotorData d;
  d.in = in;
  d.q = q;
  d.qd.setZero(m.n_dof);
  d.qdd.setZero(m.n_dof);
  d.stations.assign(m.stations.size(), StationState{});
  d.airfoil_state.assign(m.airfoil_state_size, 0.0);
  prepare_workspace(m, d);
  prepare_azimuth(m, d, psi);
  VectorXd F(m.n_dof);
  ForceOptions fo;
  fo.aero = false;
  fo.with_coriolis = false;
  forces(m, d, q, d.qd, d.qdd, d.ws.state, F, fo);
  MatrixXd M, K;
  mass_stiffness_at_pitch(m, control_pitch_at(in.controls, psi), M, K);
  return F - K * q;
}

void set_inputs(RotorData& d, const RotorInputs& in) {
  d.in = in;
  if (!(d.matrices.built_for == in.controls)) d.matrices.valid = false;
}

void initialize(const RotorModel& m, RotorData& d) { initialize(m, d, inputs_from_config(m.config)); }

void initialize(const RotorModel& m, RotorData& d, const RotorInputs& inputs) {
  const int n = m.n_dof;
  StepMatrices keep = std::move(d.matrices);
  StepWorkspace keep_ws = std::move(d.ws);
  d = RotorData{};
  d.matrices = std::move(keep);
  d.ws = std::move(keep_ws);
  set_inputs(d, inputs);
  d.q.setZero(n);
  d.qd.setZero(n);
  d.qdd.setZero(n);
  d.qdd_prev.setZero(n);
  d.F_prev.setZero(n);
  d.F_prev2.setZero(n);
  d.F_history = 0;
  d.q_peak.setZero(n);
  d.q_peak_prev.setZero(n);
  d.airfoil_state.assign(m.airfoil_state_size, 0.0);
  d.stations.assign(m.stations.size(), StationState{});
  prepare_workspace(m, d);
  // Inflow guess from blade-element momentum with a lift slope of 5.7 and the collective.
  const double mu = d.in.mu;
  const double CT_guess = m.solidity * 5.7 / 2 * (d.in.controls.theta75 / 3 * (1 + 1.5 * mu * mu) - 0.02 / 2);
  d.lambda_i = 0.02;
  update_momentum_inflow(m, d, std::max(CT_guess, 0.0), 1.0);
  // Quasi-static start: q = K^-1 <F(q, 0, 0, psi)> over the azimuth, a few passes, so that the
  // lightly damped lag and torsion modes start near their mean deflections.
  MatrixXd M, K, Kmean = MatrixXd::Zero(n, n);
  VectorXd F(n), Fmean(n), zero = VectorXd::Zero(n);
  const int na = 24;
  for (int a = 0; a < na; ++a) {
    mass_stiffness_at_pitch(m, control_pitch_at(d.in.controls, 2 * pi * a / na), M, K);
    Kmean += K / na;
  }
  ForceOptions settle;
  settle.first_step = true;
  settle.with_coriolis = false;
  const Eigen::LDLT<MatrixXd> ldlt(Kmean);
  {
    // Error locations (where()) name the start while it runs; reset on leaving, by an exception too.
    struct StartFlag {
      bool& f;
      explicit StartFlag(bool& flag) : f(flag) { f = true; }
      ~StartFlag() { f = false; }
    } start_flag(d.ws.quasi_static_start);
    for (int pass = 0; pass < 4; ++pass) {
      Fmean.setZero();
      try {
        for (int a = 0; a < na; ++a) {
          prepare_azimuth(m, d, 2 * pi * a / na);
          forces(m, d, d.q, zero, zero, d.ws.state, F, settle);  // the settled states are scratch here
          Fmean += F / na;
        }
      } catch (const NonPhysicalError& e) {
        if (pass == 0) throw;
        startup_failure(m, d, Kmean, d.q, e.what());
      }
      const VectorXd qn = ldlt.solve(Fmean);
      bool ok = qn.allFinite() && ldlt.info() == Eigen::Success;
      for (int i = 0; ok && i < n; ++i)
        ok = std::abs(qn[i]) <= (m.dof_kind[i] == DofKind::Torsion ? 1.0 : m.radius);
      if (!ok) startup_failure(m, d, Kmean, qn, fmt::format("pass {} of the mean-load iteration", pass + 1));
      d.q = qn;
    }
  }
  // Accelerations at psi = 0 and the section states.
  mass_stiffness_at_pitch(m, control_pitch_at(d.in.controls, 0.0), M, K);
  prepare_azimuth(m, d, 0.0);
  forces(m, d, d.q, d.qd, d.qdd, d.airfoil_state, F, settle);
  commit_stations(m, d);
  rotor_outputs(m, d, d.q, d.qdd, d.out);
  d.qdd = M.partialPivLu().solve(F - K * d.q - m.modal_damping.cwiseProduct(d.qd));
  for (auto& s : d.stations) {
    s.phidot = s.phidot_next;
    s.b_filter = s.b_filter_next;
    s.phi_filter = s.phi_filter_next;
  }
  try {
    check_state(m, d);
  } catch (const NonPhysicalError& e) {
    startup_failure(m, d, Kmean, d.q, e.what());
  }
  root_loads(m, d, d.psi_offset);
}

void step(const RotorModel& m, RotorData& d) {
  const double h = m.dt;
  const double psi1 = d.psi + m.omega * h;
  const double psi_b = psi1 + d.psi_offset;  // this blade's azimuth
  const int N = m.steps_per_rev;
  const int k1 = static_cast<int>((d.step + 1) % N);  // psi1 = (step + 1) dpsi: the tabulated matrices
  const VectorXd& C = m.modal_damping;
  prepare_workspace(m, d);
  StepWorkspace& w = d.ws;
  const bool cached = !d.hub && d.psi_offset == 0.0;
  if (cached) {
    prepare_matrices(m, d);
  } else {  // manoeuvre: controls change with time, matrices at this blade's pitch
    mass_stiffness_at_pitch(m, control_pitch(m, d, psi_b).th, w.M_live, w.K_live);
    w.A = w.M_live + 0.25 * h * h * w.K_live;
    w.A.diagonal() += 0.5 * h * C;
    w.lu_live.compute(w.A);
  }
  const MatrixXd& Mk = cached ? d.matrices.M[k1] : w.M_live;
  const MatrixXd& K = cached ? d.matrices.K[k1] : w.K_live;
  const Eigen::PartialPivLU<MatrixXd>& lu = cached ? d.matrices.lu[k1] : w.lu_live;
  // Newmark average acceleration: q1 = qp + h^2/4 qdd1, qd1 = qdp + h/2 qdd1.
  w.qp = d.q + h * d.qd + 0.25 * h * h * d.qdd;
  w.qdp = d.qd + 0.5 * h * d.qdd;
  w.rhs_lin.noalias() = -K * w.qp;
  w.rhs_lin -= C.cwiseProduct(w.qdp);
  const auto& sol = m.config.solution;
  VectorXd& qdd = w.qdd;
  if (sol.predictor == StepPredictor::Force && d.F_history >= 2) {
    // Force predictor: F extrapolated linearly from the last two steps, and the accelerations
    // of the step's linear equations (M + h/2 C + h^2/4 K) qdd = F + rhs_lin for it.
    w.rhs = 2 * d.F_prev - d.F_prev2 + w.rhs_lin;
    qdd = lu.solve(w.rhs);
  } else if (d.step > 0 && d.qdd_prev.size() == d.qdd.size()) {
    // Accelerations extrapolated linearly from the last two steps.
    qdd = 2 * d.qdd - d.qdd_prev;
  } else {
    qdd = d.qdd;
  }
  prepare_azimuth(m, d, psi_b);
  const auto& aero = m.config.aero;
  // Newton on the tables' B-dependence (consistent B: an aerodynamic inertia; filtered B: the
  // same through the filter's h/(2 tau + h)); the report's lagged B has no loop.
  const bool newton = aero.enabled && aero.b_parameter != BParameter::Report;
  const bool inertia_rule = aero.b_parameter == BParameter::Consistent;
  ForceOptions fo;
  bool have_j = false;
  int it = 0;
  double scale = 1e-6;
  for (int i = 0; i < m.n_dof; ++i) scale = std::max(scale, std::abs(d.q[i]));
  // Per-mode test: each coordinate's amplitude (largest |q_i| this and the previous revolution),
  // floored at 1e-3 of the largest so that a mode the response hardly excites does not hold
  // the step to the rounding level of its own tiny size.
  const bool per_mode = sol.iteration_test == IterationTest::PerMode;
  if (per_mode) {
    double top = 1e-6;
    for (int i = 0; i < m.n_dof; ++i) top = std::max(top, std::max({d.q_peak[i], d.q_peak_prev[i], std::abs(d.q[i])}));
    for (int i = 0; i < m.n_dof; ++i)
      w.tol_q[i] = sol.iteration_tolerance * std::max({d.q_peak[i], d.q_peak_prev[i], std::abs(d.q[i]), 1e-3 * top});
  }
  int evaluations = 0;
  const std::vector<double>& state0 = d.airfoil_state;  // the committed section states
  for (; it < sol.max_iterations; ++it) {
    w.q1 = w.qp + 0.25 * h * h * qdd;
    w.qd1 = w.qdp + 0.5 * h * qdd;
    std::copy(state0.begin(), state0.end(), w.state.begin());
    fo.slopes = newton && it == 0 && !fo.b_lagged;
    forces(m, d, w.q1, w.qd1, qdd, w.state, w.F, fo);
    ++evaluations;
    if (fo.slopes) {
      ++d.diag.jacobian_evaluations;
      if (!b_jacobian(m, d, Mk, aero.b_inertia_margin) && inertia_rule) {
        // Inertia rule: the tables' slope would leave no pitch inertia; this step takes the
        // previous step's B (the report's form) and redoes the evaluation.
        fo.b_lagged = true;
        fo.slopes = false;
        ++d.diag.b_lagged_steps;
        std::copy(state0.begin(), state0.end(), w.state.begin());
        forces(m, d, w.q1, w.qd1, qdd, w.state, w.F, fo);
        ++evaluations;
      } else if (w.J.cwiseAbs().maxCoeff() > 0.0) {
        w.A = Mk + 0.25 * h * h * K - w.J;
        w.A.diagonal() += 0.5 * h * C;
        w.lu_newton.compute(w.A);
        have_j = true;
      }
    }
    w.rhs = w.F + w.rhs_lin;
    if (have_j) {
      w.Jq.noalias() = w.J * qdd;
      w.rhs -= w.Jq;
      w.next = w.lu_newton.solve(w.rhs);
    } else {
      w.next = lu.solve(w.rhs);
    }
    bool accept;
    if (per_mode) {
      accept = true;
      for (int i = 0; accept && i < m.n_dof; ++i) accept = std::abs(w.next[i] - qdd[i]) * 0.25 * h * h <= w.tol_q[i];
    } else {
      accept = (w.next - qdd).cwiseAbs().maxCoeff() * 0.25 * h * h <= sol.iteration_tolerance * scale;
    }
    w.qd1.swap(w.next);  // keeps the iterate's qdd for the outputs below
    qdd.swap(w.qd1);
    if (accept) {
      ++it;
      break;
    }
  }
  d.diag.iterations_last = it;
  d.diag.iterations_total += it;
  d.diag.force_evaluations += evaluations;
  ++d.diag.steps;
  if (it >= sol.max_iterations) ++d.diag.max_iterations_hit;
  // The outputs are those of the last evaluation, at (q1, the qdd it was made with), which
  // differs from the committed state by less than the iteration tolerance.
  rotor_outputs(m, d, w.q1, w.qd1, d.out);
  commit_stations(m, d);
  d.qdd_prev = d.qdd;
  d.F_prev2.swap(d.F_prev);
  d.F_prev = w.F;  // the forces of the last evaluation (force predictor)
  d.F_history = std::min(d.F_history + 1, 2);
  d.q = w.qp + 0.25 * h * h * qdd;
  d.qd = w.qdp + 0.5 * h * qdd;
  d.qdd = qdd;
  // Section states are those of the last iterate.
  d.airfoil_state.swap(w.state);
  for (auto& s : d.stations) {
    s.phiddot = (s.phidot_next - s.phidot) / h;
    s.phidot = s.phidot_next;
    s.b_filter = s.b_filter_next;
    s.phi_filter = s.phi_filter_next;
  }
  d.psi = psi1;
  ++d.step;
  if (d.step % N == 0) {  // a revolution ends: its peaks become the previous revolution's
    d.q_peak_prev.swap(d.q_peak);
    d.q_peak.setZero();
  }
  d.q_peak = d.q_peak.cwiseMax(d.q.cwiseAbs());
  d.out.time = d.step * h;
  check_state(m, d);
  root_loads(m, d, psi_b);
}

RunSummary run_to_periodic(const RotorModel& m, RotorData& d,
                           const std::function<void(const RevolutionMetrics&)>& progress, const RunLimits* limits) {
  RunSummary sum;
  sum.inputs = d.in;
  const int N = m.steps_per_rev;
  const auto& sol = m.config.solution;
  const int max_revs = limits ? limits->max_revolutions : sol.max_revolutions;
  const int min_revs = limits ? limits->min_revolutions : sol.min_revolutions;
  const double relax = limits ? limits->relaxation : m.config.inflow.relaxation;
  const int b = m.config.blade.rotor.blades;
  std::vector<double> prev_cbpm;
  std::vector<StepRecord> rec(N);
  double prev_CT = std::numeric_limits<double>::quiet_NaN();
  const long hit0 = d.diag.max_iterations_hit, steps0 = d.diag.steps, lag0 = d.diag.b_lagged_steps;
  const long it0 = d.diag.iterations_total, ev0 = d.diag.force_evaluations;
  const double w1 = m.modes.torsion.empty() ? 8.0 : m.modes.torsion.front().per_rev;
  const int keep = std::max(1, m.config.outputs.revolutions);  // [rotors] last N revolutions in the outputs
  for (int rev = 1; rev <= max_revs; ++rev) {
    if (keep > 1 && rev > 1) {  // [rotors]
      sum.previous_revs.push_back(rec);
      if (static_cast<int>(sum.previous_revs.size()) > keep - 1) sum.previous_revs.erase(sum.previous_revs.begin());
    }
    RevolutionMetrics rm;
    rm.revolution = rev;
    rm.lambda = d.lambda_total;
    std::vector<double> cbpm(N), psi(N);
    double T = 0, H = 0, Y = 0, Q = 0, b0 = 0, b1c = 0, b1s = 0;
    Eigen::Vector3d hf = Eigen::Vector3d::Zero(), hm = Eigen::Vector3d::Zero();
    for (int k = 0; k < N; ++k) {
      step(m, d);
      b0 += d.out.flap;
      b1c += d.out.flap * std::cos(d.out.psi);
      b1s += d.out.flap * std::sin(d.out.psi);
      hf += d.out.hub_force;
      hm += d.out.hub_moment;
      rec[k].out = d.out;
      rec[k].q = d.q;
      rec[k].qd = d.qd;
      rec[k].qdd = d.qdd;
      rec[k].stations = d.stations;
      cbpm[k] = d.out.root_moment / m.norm_moment;
      psi[k] = d.out.psi;
      T += d.out.thrust;
      H += d.out.h_force;
      Y += d.out.y_force;
      Q += d.out.torque;
    }
    rm.beta0 = b0 / N;
    rm.beta1c = -2.0 * b1c / N;
    rm.beta1s = -2.0 * b1s / N;
    rm.hub_force = b * hf / N;
    rm.hub_moment = b * hm / N;
    rm.CT = b * T / N / m.norm_force;
    rm.CH = b * H / N / m.norm_force;
    rm.CY = b * Y / N / m.norm_force;
    rm.CQ = b * Q / N / m.norm_moment;
    const double as = d.in.shaft_angle;
    rm.CL = rm.CT * std::cos(as) - rm.CH * std::sin(as);
    rm.CPF = -(rm.CT * std::sin(as) + rm.CH * std::cos(as));
    const auto [mn, mx] = std::minmax_element(cbpm.begin(), cbpm.end());
    rm.cbpm_half_ptp = 0.5 * (*mx - *mn);
    double mean = 0;
    for (double v : cbpm) mean += v / N;
    rm.cbpm_mean = mean;
    rm.self_excited_half_ptp = self_excited_half_ptp(psi, cbpm, w1);
    rm.change = std::numeric_limits<double>::infinity();
    if (!prev_cbpm.empty()) {
      double dmax = 0;
      for (int k = 0; k < N; ++k) dmax = std::max(dmax, std::abs(cbpm[k] - prev_cbpm[k]));
      // Relative to the PTP, or to the moment's magnitude where the PTP is nil (hover).
      double cmax = 0;
      for (double v : cbpm) cmax = std::max(cmax, std::abs(v));
      rm.change = dmax / std::max({2 * rm.cbpm_half_ptp, cmax, 1e-15});
    }
    const double dCT = std::abs(rm.CT - prev_CT) / std::max(std::abs(rm.CT), 1e-6);
    prev_cbpm = cbpm;
    prev_CT = rm.CT;
    sum.history.push_back(rm);
    sum.revolutions = rev;
    bool done = false;
    if (rev >= min_revs && rm.change < sol.tolerance && dCT < sol.tolerance) {
      sum.termination = Termination::Converged;
      done = true;
    } else if (rev >= min_revs && stationary(sum.history, sol.stationary_revolutions, sol.stationary_band)) {
      sum.termination = Termination::Stationary;
      sum.stationary_window = sol.stationary_revolutions;
      done = true;
    }
    // The inflow for the next revolution is updated before the callback, so that a callback
    // deriving a map from it (Drees) is consistent with the revolution it will be used in.
    if (!done && (m.config.inflow.model == InflowModel::Momentum || m.config.inflow.model == InflowModel::Prescribed))
      update_momentum_inflow(m, d, rm.CT, relax);
    if (progress) progress(rm);
    if (done) break;
  }
  sum.steps = d.diag.steps - steps0;
  sum.steps_at_iteration_limit = d.diag.max_iterations_hit - hit0;
  sum.b_lagged_steps = d.diag.b_lagged_steps - lag0;
  sum.iterations = d.diag.iterations_total - it0;
  sum.force_evaluations = d.diag.force_evaluations - ev0;
  const double frac = sum.steps > 0 ? static_cast<double>(sum.steps_at_iteration_limit) / sum.steps : 0.0;
  switch (sum.termination) {
    case Termination::Converged: sum.stop_reason = "converged"; break;
    case Termination::Stationary:
      sum.stop_reason = fmt::format("stationary: the last {} revolutions within +-{:.1f} %", sum.stationary_window,
                                    100 * sol.stationary_band);
      break;
    default: sum.stop_reason = "revolution limit"; break;
  }
  if (frac > sol.max_iteration_limit_fraction && sum.termination != Termination::NotConverged) {
    sum.termination = Termination::NotConverged;
    sum.stop_reason = fmt::format("the step iteration did not converge on {:.2f} % of the steps (limit {:.2f} %)",
                                  100 * frac, 100 * sol.max_iteration_limit_fraction);
  }
  sum.converged = sum.termination == Termination::Converged || sum.termination == Termination::Stationary;
  sum.last_rev = std::move(rec);
  return sum;
}

}  // namespace stallflutter::rotor
