#include "rotor/section_loads.hpp"

#include <algorithm>
#include <cmath>

#include "blade/kernels.hpp"
#include "core/fast_math.hpp"
#include "structure/blade_properties.hpp"

namespace stallflutter::rotor {

using Eigen::ArrayXd;
using Eigen::MatrixXd;
using Eigen::VectorXd;

BladeState blade_state(const StepRecord& rec, const Controls& c, double psi, double W) {
  BladeState s;
  s.psi = psi;
  const double cs = std::cos(psi), sn = std::sin(psi);
  s.theta_c = c.theta75 - c.A1s * cs - c.B1s * sn;
  s.theta_c_d = W * (c.A1s * sn - c.B1s * cs);
  s.theta_c_dd = W * W * (c.A1s * cs + c.B1s * sn);
  s.q = &rec.q;
  s.qd = &rec.qd;
  s.qdd = &rec.qdd;
  s.stations = &rec.stations;
  return s;
}

BladeState blade_state(const RotorModel& m, const RotorData& d) {
  BladeState s;
  s.psi = d.psi + d.psi_offset;
  const ControlPitch cp = control_pitch(m, d, s.psi);
  s.theta_c = cp.th;
  s.theta_c_d = cp.th_d;
  s.theta_c_dd = cp.th_dd;
  s.q = &d.q;
  s.qd = &d.qd;
  s.qdd = &d.qdd;
  s.stations = &d.stations;
  s.hub = d.hub ? &*d.hub : nullptr;
  return s;
}

SectionLoadPoint::SectionLoadPoint(const RotorModel& m, double r0) : m_(&m), r0_(std::clamp(r0, m.hinge, m.radius)) {
  const int n = m.n_dof;
  const auto& blade = m.config.blade;
  struct P {
    double r, w, mass, I, mycg, twist;
  };
  std::vector<P> pts;
  // 3-point Gauss on every FE element outboard of r0, the element containing r0 cut there (the
  // model's own points when r0 is a node, e.g. the hinge).
  const double gx[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const auto& nodes = m.modes.nodes;
  for (std::size_t e = 0; e + 1 < nodes.size(); ++e) {
    const double a = std::max(nodes[e], r0_), b = nodes[e + 1];
    if (!(b > a)) continue;
    for (int g = 0; g < 3; ++g) {
      const double r = 0.5 * (a + b) + 0.5 * (b - a) * gx[g];
      const structure::Section sec = structure::section_at(blade, r);
      pts.push_back({r, 0.5 * (b - a) * gw[g], sec.mass_per_length, sec.torsional_inertia,
                     sec.mass_per_length * sec.cg_offset, sec.twist});
    }
  }
  for (const auto& cm : blade.masses)
    if (cm.r > r0_ || (cm.r >= r0_ && r0_ <= m.hinge))
      pts.push_back({cm.r, 1.0, cm.mass, cm.torsional_inertia + cm.mass * cm.chordwise_offset * cm.chordwise_offset,
                     cm.mass * cm.chordwise_offset, structure::section_at(blade, cm.r).twist});
  const int np = static_cast<int>(pts.size());
  phi_.resize(np, n);
  dphi_.resize(np, n);
  w_.resize(np);
  r_.resize(np);
  mass_.resize(np);
  I_.resize(np);
  mycg_.resize(np);
  sin_tw_.resize(np);
  cos_tw_.resize(np);
  std::vector<double> radii;
  for (int p = 0; p < np; ++p) {
    for (int i = 0; i < n; ++i) {
      const structure::ShapePoint sp = structure::evaluate(m.modes, *m.dof_modes[i], std::clamp(pts[p].r, m.hinge, m.radius));
      phi_(p, i) = sp.value;
      dphi_(p, i) = sp.slope;
    }
    w_[p] = pts[p].w;
    r_[p] = pts[p].r;
    mass_[p] = pts[p].mass;
    I_[p] = pts[p].I;
    mycg_[p] = pts[p].mycg;
    sin_tw_[p] = std::sin(pts[p].twist);
    cos_tw_[p] = std::cos(pts[p].twist);
    radii.push_back(pts[p].r);
  }
  // Per point, the same in every call: cg offset, weighted mass and weighted pitch inertia
  // about the cg.
  ycg_ = mycg_ / mass_.max(1e-300);
  mw_ = w_ * mass_;
  Icg_ = w_ * (I_ - mycg_ * ycg_);
  G_ = foreshortening_pair_columns(foreshortening_integrals(m, m.flap, radii), foreshortening_integrals(m, m.lag, radii));
  // Aerodynamic strips: the part of each strip outboard of r0, its load at the part's midpoint.
  for (int s = 0; s < m.n_stations(); ++s) {
    const auto& a = m.stations[s];
    const double hi = a.r + 0.5 * a.dr, lo = std::max(a.r - 0.5 * a.dr, r0_);
    if (!(hi > lo)) continue;
    st_.push_back(s);
    st_len_.push_back(hi - lo);
    st_r_.push_back(hi - lo >= a.dr * (1 - 1e-12) ? a.r : 0.5 * (lo + hi));
  }
  // The section at r0.
  phi0_.setZero(n);
  dphi0_.setZero(n);
  ddphi0_.setZero(n);
  gamma0_.setZero(n);
  for (int i = 0; i < n; ++i) {
    const structure::ShapePoint sp = structure::evaluate(m.modes, *m.dof_modes[i], r0_);
    phi0_[i] = sp.value;
    dphi0_[i] = sp.slope;
    ddphi0_[i] = sp.curvature;
    if (m.dof_kind[i] == DofKind::Torsion) gamma0_[i] = sp.value;
  }
  if (m.rigid_flap >= 0) gamma0_[m.rigid_flap] = m.gamma_flap;
  const structure::Section s0 = structure::section_at(blade, r0_);
  twist0_ = s0.twist;
  EIf0_ = s0.EI_flap;
  EIe0_ = s0.EI_edge;
  GJ0_ = s0.GJ;
}

double SectionLoadPoint::pitch(const BladeState& s) const { return s.theta_c + twist0_ + gamma0_.dot(*s.q); }

namespace {
// force_summation's per-point arrays, kept between calls: one set per thread (the loads of one
// point may be evaluated from several threads at once), so that a call allocates nothing once
// they have grown to the largest point set.
struct LoadScratch {
  VectorXd th, th_d, th_dd, w, wdd, v, vd, vdd;  // modal sums of the families at the points
  std::vector<double> ku, kud, kudd;             // foreshortening factors of the pairs of G_
  std::vector<double> u, ud, udd;                // foreshortening and its rates at the points
  ArrayXd th_dd_tot, sn, cs, fr, ft, fz, xr, Yr, Zr;  // per point (below)
};
LoadScratch& load_scratch() {
  thread_local LoadScratch scratch;
  return scratch;
}
// family() into a vector kept by the caller (the same product, evaluated in place).
void family_into(VectorXd& out, const MatrixXd& A, const std::vector<int>& fam, const VectorXd& x) {
  if (fam.empty()) {
    out.setZero(A.rows());
    return;
  }
  out.resize(A.rows());
  out.noalias() = A.middleCols(fam.front(), static_cast<int>(fam.size())) * x.segment(fam.front(), static_cast<int>(fam.size()));
}
}  // namespace

SectionLoadPoint::Loads SectionLoadPoint::force_summation(const BladeState& s) const {
  const RotorModel& m = *m_;
  const VectorXd &q = *s.q, &qd = *s.qd, &qdd = *s.qdd;
  const double W = m.omega, W2 = W * W, gf = m.gamma_flap;
  const double qb = m.rigid_flap >= 0 ? q[m.rigid_flap] : 0, qbd = m.rigid_flap >= 0 ? qd[m.rigid_flap] : 0;
  const double qbdd = m.rigid_flap >= 0 ? qdd[m.rigid_flap] : 0;
  // Motion of the sections' cg outboard of r0 (as response.cpp, root_loads): the families'
  // modal sums, then one pass over the points.
  LoadScratch& k = load_scratch();
  family_into(k.th, phi_, m.torsion, q);
  family_into(k.th_d, phi_, m.torsion, qd);
  family_into(k.th_dd, phi_, m.torsion, qdd);
  family_into(k.w, phi_, m.flap, q);
  family_into(k.wdd, phi_, m.flap, qdd);
  family_into(k.v, phi_, m.lag, q);
  family_into(k.vd, phi_, m.lag, qd);
  family_into(k.vdd, phi_, m.lag, qdd);
  const double sc0 = std::sin(s.theta_c), cc0 = std::cos(s.theta_c);
  const Eigen::Index np = w_.size();
  for (ArrayXd* a : {&k.th_dd_tot, &k.sn, &k.cs, &k.fr, &k.ft, &k.fz, &k.xr, &k.Yr, &k.Zr}) a->resize(np);
  // The prescribed hub motion's terms (manoeuvres), per unit mass: fz -= mw (hz + r hc + (2 W r) hs),
  // ft -= mw (ha + r ht).
  double hz = 0, hc = 0, hs = 0, ha = 0, ht = 0;
  if (s.hub) {
    const HubState& hb = *s.hub;
    const double cps = std::cos(s.psi), sps = std::sin(s.psi);
    const Eigen::Vector3d& f = hb.specific_force;
    const Eigen::Vector3d& om = hb.omega;
    const Eigen::Vector3d& omd = hb.omega_dot;
    hz = f.z();
    hc = omd.x() * sps - omd.y() * cps;
    hs = om.x() * cps + om.y() * sps;
    ha = -f.x() * sps + f.y() * cps;
    ht = omd.z();
  }
  // The elastic axis point at r0.
  const int nf = static_cast<int>(m.flap.size());
  const double v0 = m.lag.empty() ? 0.0 : phi0_.segment(m.lag.front(), m.lag.size()).dot(q.segment(m.lag.front(), m.lag.size()));
  const double w0 = m.flap.empty() ? 0.0 : phi0_.segment(m.flap.front(), nf).dot(q.segment(m.flap.front(), nf));
  const int nl = static_cast<int>(m.lag.size());
  const double th_d0 = gf * qbd, th_dd0 = gf * qbdd;
  // Radial position X = r - u with the foreshortening u = 1/2 int_e^r (w'^2 + v'^2), its rate and
  // acceleration (as response.cpp, root_loads: consistent kinematics): the pair factors of the
  // flap and then the lag coordinates, one modal sum over G_'s pair columns.
  const std::size_t npairs = static_cast<std::size_t>(G_.cols());
  for (std::vector<double>* a : {&k.ku, &k.kud, &k.kudd}) a->resize(npairs);
  for (std::vector<double>* a : {&k.u, &k.ud, &k.udd}) a->resize(static_cast<std::size_t>(np));
  int pairs = blade::foreshortening_factors(m.flap, q.data(), qd.data(), qdd.data(), 0, k.ku.data(), k.kud.data(),
                                            k.kudd.data());
  pairs = blade::foreshortening_factors(m.lag, q.data(), qd.data(), qdd.data(), pairs, k.ku.data(), k.kud.data(),
                                        k.kudd.data());
  blade::modal_sum3(G_.data(), np, np, 0, pairs, k.ku.data(), k.kud.data(), k.kudd.data(), k.u.data(), k.ud.data(),
                    k.udd.data());
  for (Eigen::Index p = 0; p < np; ++p) {
    const double pel = k.th[p] + gf * qb;
    const double th_d = s.theta_c_d + k.th_d[p] + th_d0;
    const double th_dd = s.theta_c_dd + k.th_dd[p] + th_dd0;
    const double s0 = sc0 * cos_tw_[p] + cc0 * sin_tw_[p], c0 = cc0 * cos_tw_[p] - sc0 * sin_tw_[p];
    double sp, cp;
    fastmath::sin_cos_small(pel, sp, cp);  // the elastic twist: the series (as root_loads)
    const double sn = s0 * cp + c0 * sp, cs = c0 * cp - s0 * sp;
    const double ycg = ycg_[p];
    const double Y = k.v[p] + ycg * cs, Z = k.w[p] + ycg * sn;
    const double Yd = k.vd[p] - ycg * sn * th_d;
    const double Ydd = k.vdd[p] - ycg * (sn * th_dd + cs * th_d * th_d);
    const double Zdd = k.wdd[p] + ycg * (cs * th_dd - sn * th_d * th_d);
    const double X = r_[p] - k.u[p];
    const double mw = mw_[p];
    double ft = -mw * (Ydd - W2 * Y - 2 * W * k.ud[p]);
    double fz = -mw * Zdd;
    if (s.hub) {
      fz -= mw * (hz + r_[p] * hc + 2 * W * r_[p] * hs);
      ft -= mw * (ha + r_[p] * ht);
    }
    k.th_dd_tot[p] = th_dd;
    k.sn[p] = sn;
    k.cs[p] = cs;
    k.fr[p] = mw * (W2 * X + 2 * W * Yd + k.udd[p]);
    k.ft[p] = ft;
    k.fz[p] = fz;
    // (the radial lever from r0 neglects r0's own foreshortening: exact at the hinge, second
    // order in the slopes elsewhere)
    k.xr[p] = X - r0_;
    k.Yr[p] = Y - v0;
    k.Zr[p] = Z - w0;
  }
  Loads L;
  L.force = Eigen::Vector3d(k.fr.sum(), k.ft.sum(), k.fz.sum());
  L.moment = Eigen::Vector3d((k.Yr * k.fz - k.Zr * k.ft).sum() - (Icg_ * (k.th_dd_tot + W2 * k.sn * k.cs)).sum(),
                             (k.Zr * k.fr - k.xr * k.fz).sum(), (k.xr * k.ft - k.Yr * k.fr).sum());
  const int f0 = m.flap_begin(), l0 = m.lag_begin();
  for (std::size_t i = 0; i < st_.size(); ++i) {
    const int j = st_[i];
    const StationState& x = (*s.stations)[j];
    const double zeta = x.lag_slope;
    const double wps = m.st_dphi.row(j).segment(f0, nf).dot(q.segment(f0, nf));
    const double ws = m.st_phi.row(j).segment(f0, nf).dot(q.segment(f0, nf));
    const double vs = m.st_phi.row(j).segment(l0, nl).dot(q.segment(l0, nl));
    // The section force through the deflected blade: drag along the lagged tangent, lift tilted
    // inboard by the flap slope (as response.cpp, root_loads).
    double sz, cz;
    fastmath::sin_cos_small(zeta, sz, cz);
    const Eigen::Vector3d f(x.fx * sz - x.fz * wps, -x.fx * cz, x.fz);
    const Eigen::Vector3d P(st_r_[i] - r0_, vs - v0, ws - w0);
    L.force += f * st_len_[i];
    L.moment += P.cross(f) * st_len_[i];
    L.moment.x() += x.m_ea * st_len_[i];
  }
  return L;
}

Eigen::Vector3d SectionLoadPoint::moments_force_summation(const BladeState& s) const {
  const RotorModel& m = *m_;
  const Loads L = force_summation(s);
  const VectorXd& q = *s.q;
  const double vp = m.lag.empty() ? 0.0 : dphi0_.segment(m.lag.front(), m.lag.size()).dot(q.segment(m.lag.front(), m.lag.size()));
  const double wp = m.flap.empty() ? 0.0 : dphi0_.segment(m.flap.front(), m.flap.size()).dot(q.segment(m.flap.front(), m.flap.size()));
  // The moment in the frame of the deflected blade at r0: its axis a, the lead direction t'
  // normal to it in the disc plane, and z' = a x t'.
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, vp, wp).normalized();
  const Eigen::Vector3d lead = Eigen::Vector3d(-vp, 1.0, 0.0).normalized();
  const Eigen::Vector3d up = axis.cross(lead);
  const double th = pitch(s), c = std::cos(th), sn = std::sin(th);
  const double Mt = L.moment.dot(lead), Mz = L.moment.dot(up);
  return Eigen::Vector3d(-Mt * c - Mz * sn, -Mt * sn + Mz * c, L.moment.dot(axis));
}

Eigen::Vector3d SectionLoadPoint::moments_deflection(const BladeState& s) const {
  const RotorModel& m = *m_;
  const VectorXd& q = *s.q;
  double wf = 0, we = 0, tp = 0;
  for (int i : m.flap) wf += ddphi0_[i] * q[i];
  for (int j : m.lag) we += ddphi0_[j] * q[j];
  for (int k : m.torsion) tp += dphi0_[k] * q[k];
  const double th = pitch(s), c = std::cos(th), sn = std::sin(th);
  return Eigen::Vector3d(EIf0_ * (wf * c - we * sn), EIe0_ * (wf * sn + we * c), GJ0_ * tp);
}

}  // namespace stallflutter::rotor
