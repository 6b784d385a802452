#pragma once
// The attached-flow (indicial) part shared by the Leishman–Beddoes models `lb` and `lb89`
// (and `sgc`, built on lb89): the state layout common to both, the compressible indicial
// recursions for the circulatory and noncirculatory loads, the pressure lag on C_n, the
// boundary-layer lag on the separation point and the Kirchhoff normal force.
//
// "LB89" = Leishman & Beddoes, JAHS 34(3) 1989; "L88" = Leishman, J. Aircraft 25(10) 1988;
// "PHA" = Leishman, Principles of Helicopter Aerodynamics, 2nd ed. The recursions are the
// mid-point rule of LB89 Eq. 4: X_n = X_{n-1} e^{-2h} + A dx e^{-h}, h = half the exponent of
// one step. docs/leishman_beddoes.md lists the equations.
//
// What differs between the models stays in them: how q is formed (lb: c alpha_dot / U; lb89:
// from the 3/4-chord angle), the Mach dependence of the time constants, the separation point
// law, the leading-edge onset, the vortex lift and its centre of pressure, the chord force.
// Everything here is inline: it runs in every step of every section, and the arithmetic is
// written in one order so that both models give the same bits as before the factoring.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>

#include "airfoil/lb_static.hpp"
#include "airfoil/polar_lookup.hpp"
#include "airfoil/section_model.hpp"
#include "core/units.hpp"

namespace stallflutter::airfoil::lbattached {

/// State slots (doubles) common to `lb` and `lb89`; lb89 with an incidence onset law appends
/// D_alpha at kStateSize.
enum Slot : std::size_t {
  kAlpha,    ///< alpha at c/4 at the last step, rad
  kAlpha34,  ///< alpha at 3/4 chord at the last step (drives the circulatory lift), rad
  kQ,        ///< pitch rate q = c theta_dot / U at the last step, [-]
  kDadt,     ///< (alpha_n - alpha_{n-1}) / dt of the last step, rad/s
  kDqdt,     ///< (q_n - q_{n-1}) / dt of the last step, 1/s
  kX1,       ///< first circulatory deficiency (LB89 Eq. 4), rad; alpha_E = alpha34 - X1 - X2
  kX2,       ///< second circulatory deficiency (LB89 Eq. 4), rad
  kZq,       ///< pitch-rate circulatory moment deficiency, [-]; q_E = q - Zq
  kDa,       ///< noncirculatory alpha deficiency (LB89 Eq. 9), rad/s
  kDq,       ///< noncirculatory q deficiency (normal force), 1/s
  kDqm,      ///< noncirculatory q deficiency (moment), 1/s
  kDm3,      ///< noncirculatory alpha deficiency, first pole of the moment response, rad/s
  kDm4,      ///< noncirculatory alpha deficiency, second pole of the moment response, rad/s
  kCnP,      ///< potential (attached) C_n at the last step, [-]
  kDp,       ///< pressure-lag deficiency (LB89 Eq. 16), [-]; C_n' = C_nP - Dp
  kFp,       ///< f' at the last step, [-]
  kDf,       ///< boundary-layer-lag deficiency (LB89 Eq. 18), [-]; f'' = f' - Df
  kCv,       ///< vortex feed C_v = C_nC (1 - K_N) at the last step, [-]
  kCnv,      ///< vortex normal force C_n^v, [-]
  kTauV,     ///< non-dimensional vortex time tau_v, semichords (0 = no vortex under way)
  kXv,       ///< vortex centre of pressure aft of c/4, chord fraction
  kCnI,      ///< noncirculatory normal force at the last step, [-]
  kCmI,      ///< noncirculatory moment at the last step, [-]
  kMode,     ///< 0 = state evolving, 1 = handed over to the static table (held settled)
  kStateSize
};

/// Two-pole noncirculatory alpha moment response (LB89 Eq. 12; L88):
/// C_m^I(s) = -(1/M) [A3 e^{-t/(b3 K_aM T_I)} + A4 e^{-t/(b4 K_aM T_I)}] alpha.
inline constexpr double kA3 = 1.5, kA4 = -0.5, kB3 = 0.25, kB4 = 0.1;

inline double clamp01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }

/// The circulatory indicial constants (Beddoes' two-pole fit, LB89 Eq. 2) and the pitch-rate
/// moment lag (PHA, A5 = 1), as each model's options give them.
struct Indicial {
  double A1;  ///< first pole amplitude, [-]
  double b1;  ///< first pole rate, 1/semichord
  double A2;  ///< second pole amplitude, [-]
  double b2;  ///< second pole rate, 1/semichord
  double b5;  ///< pitch-rate circulatory moment lag rate, 1/semichord
};

/// Noncirculatory time-constant factors (LB89 Eq. 10; the K_qM form of L88, PHA 8.x) and their
/// inverses, which the exponents need (computed without divisions).
struct KFactors {
  double ka;    ///< K_alpha, [-]
  double kq;    ///< K_q, [-]
  double kqm;   ///< K_qM, [-]
  double kam;   ///< K_alphaM, [-]
  double ika;   ///< 1 / K_alpha, [-]
  double ikq;   ///< 1 / K_q, [-]
  double ikqm;  ///< 1 / K_qM, [-]
  double ikam;  ///< 1 / K_alphaM, [-]
};
/// K factors at Mach number M, beta = sqrt(1 - M^2); A1 b1 + A2 b2 enters K_alpha and K_q.
inline KFactors k_factors(double M, double beta, const Indicial& k) {
  const double ab = k.A1 * k.b1 + k.A2 * k.b2;
  const double pbm2 = units::pi * beta * M * M;
  const double da = (1.0 - M) + pbm2 * ab, dq = (1.0 - M) + 2.0 * pbm2 * ab;
  const double dqm = 15.0 * (1.0 - M) + 3.0 * pbm2 * k.b5;
  constexpr double cam = (kA3 * kB4 + kA4 * kB3) / (kB3 * kB4);
  return {0.75 / da, 0.75 / dq, 7.0 / dqm, cam / (1.0 - M),
          da * (1.0 / 0.75), dq * (1.0 / 0.75), dqm * (1.0 / 7.0), (1.0 - M) * (1.0 / cam)};
}

/// Kirchhoff normal-force factor K_N = ((1 + sqrt f) / 2)^2 (LB89 Eq. 17), from sf = sqrt f.
inline double kirchhoff_kn(double sf) { return 0.25 * (1.0 + sf) * (1.0 + sf); }

/// Vortex feed C_v = C_nC (1 - K_N) (LB89 Eq. 21).
inline double vortex_feed(double cnc, double sf) { return cnc * (1.0 - kirchhoff_kn(sf)); }

/// Fills the attached-flow slots of a flow settled at constant rates: the angles and rates,
/// the impulsive loads at their constant-rate values (deficiencies zero, `s` zeroed before)
/// and C_nP. alpha_dot in rad/s, dqdt = dq/dt in 1/s, cu = c/U in s. Returns C_nC, the
/// circulatory normal force C_na (alpha34 - alpha0) (LB89 Eq. 5).
inline double settle_attached(std::span<double> s, double alpha, double a34, double q, double alpha_dot,
                              double dqdt, double cu, const KFactors& kf, double cn_alpha, double alpha0) {
  s[kAlpha] = alpha;
  s[kAlpha34] = a34;
  s[kQ] = q;
  s[kDadt] = alpha_dot;
  s[kDqdt] = dqdt;
  s[kCnI] = 4.0 * kf.ka * cu * alpha_dot + kf.kq * cu * dqdt;
  s[kCmI] = -(kA3 * kB3 + kA4 * kB4) * kf.kam * cu * alpha_dot - (7.0 / 12.0) * kf.kqm * cu * dqdt;
  const double cnc = cn_alpha * (a34 - alpha0);
  s[kCnP] = cnc + s[kCnI];
  return cnc;
}

/// The rates of one step, stored by the caller as s[kDadt], s[kDqdt] at its end.
struct Rates {
  double dadt;  ///< (alpha_n - alpha_{n-1}) / dt, rad/s
  double dqdt;  ///< (q_n - q_{n-1}) / dt, 1/s
};

/// The lag exponentials of one step of the indicial recursions, exp(-h) of the mid-point rule
/// for each pole: circulatory e1, e2, e5 (LB89 Eq. 4, in semichords ds = 2 U dt / c with the
/// compressible rates b_i beta^2) and noncirculatory ea, eq, em, e3, e4 (LB89 Eqs. 8-12, in
/// units of T_I = c/a, s). They depend on the Mach number, c/U and dt only (StepCache).
struct IndicialExp {
  double e1, e2, e5;          ///< circulatory X1, X2, Zq, [-]
  double ea, eq, em, e3, e4;  ///< noncirculatory Da, Dq, Dqm, Dm3, Dm4, [-]
};
inline IndicialExp indicial_exponentials(const Indicial& k, const KFactors& kf, double beta2, double ds, double dt,
                                         double TI) {
  IndicialExp e;
  e.e1 = std::exp(-0.5 * k.b1 * beta2 * ds);
  e.e2 = std::exp(-0.5 * k.b2 * beta2 * ds);
  e.e5 = std::exp(-0.5 * k.b5 * beta2 * ds);
  const double hti = 0.5 * dt / TI;  // half step in units of T_I
  e.ea = std::exp(-hti * kf.ika);
  e.eq = std::exp(-hti * kf.ikq);
  e.em = std::exp(-hti * kf.ikqm);
  e.e3 = std::exp(-hti * kf.ikam * (1.0 / kB3));
  e.e4 = std::exp(-hti * kf.ikam * (1.0 / kB4));
  return e;
}

/// One step of the indicial recursions: the circulatory deficiencies X1, X2, Zq (LB89 Eq. 4)
/// and the noncirculatory deficiencies and loads (LB89 Eqs. 8-12, with rate differences so that
/// dt may vary) with the exponentials `e` of the step, idt = 1/dt (1/s), cu = c/U (s) and the
/// K factors ka, kq, kqm, kam. Reads the previous alpha, alpha34, q and rates from `s` and
/// leaves them there.
inline Rates advance_indicial(std::span<double> s, const Indicial& k, double ka, double kq, double kqm, double kam,
                              const IndicialExp& e, double alpha, double a34, double q, double idt, double cu) {
  const double da34 = a34 - s[kAlpha34];
  const double e1 = e.e1, e2 = e.e2, e5 = e.e5;
  s[kX1] = s[kX1] * e1 * e1 + k.A1 * da34 * e1;
  s[kX2] = s[kX2] * e2 * e2 + k.A2 * da34 * e2;
  s[kZq] = s[kZq] * e5 * e5 + (q - s[kQ]) * e5;

  const double dadt = (alpha - s[kAlpha]) * idt;
  const double dqdt = (q - s[kQ]) * idt;
  const double ea = e.ea, eq = e.eq, em = e.em, e3 = e.e3, e4 = e.e4;
  s[kDa] = s[kDa] * ea * ea + (dadt - s[kDadt]) * ea;
  s[kDq] = s[kDq] * eq * eq + (dqdt - s[kDqdt]) * eq;
  s[kDqm] = s[kDqm] * em * em + (dqdt - s[kDqdt]) * em;
  s[kDm3] = s[kDm3] * e3 * e3 + (dadt - s[kDadt]) * e3;
  s[kDm4] = s[kDm4] * e4 * e4 + (dadt - s[kDadt]) * e4;
  // (4 K_a T_I / M)(..) with T_I / M = c / U.
  s[kCnI] = 4.0 * ka * cu * (dadt - s[kDa]) + kq * cu * (dqdt - s[kDq]);
  s[kCmI] = -kam * cu * (kA3 * kB3 * (dadt - s[kDm3]) + kA4 * kB4 * (dadt - s[kDm4])) -
            (7.0 / 12.0) * kqm * cu * (dqdt - s[kDqm]);
  return {dadt, dqdt};
}

/// A memo, kept in the section's state after the model's own slots, of the step quantities
/// that depend only on the Mach number, c/U and dt -- the semichords of the step, 1/dt, the K
/// factors and the nine lag exponentials of fixed time constants -- plus the last argument and
/// value of the two exponentials whose time constants switch (T_f, T_v). A step whose
/// (M, c/U, dt) equal the memo's key bit for bit reuses the values, which are then the very
/// numbers the step would compute: the results do not change, only the work (a rotor in
/// hover, a section at constant speed). Any other key recomputes them. The key starts as NaN
/// (equal to nothing), so a settled state always recomputes.
namespace cache {
enum Slot : std::size_t {
  kMach,    ///< key: Mach number, [-]
  kCu,      ///< key: c/U, s
  kDt,      ///< key: dt, s
  kDs,      ///< 2 dt / (c/U), semichords
  kIdt,     ///< 1/dt, 1/s
  kKa, kKq, kKqm, kKam,  ///< K factors (KFactors), [-]
  kE1, kE2, kE5, kEa, kEq, kEm, kE3, kE4,  ///< IndicialExp, [-]
  kEp,      ///< pressure lag exp(-hds / T_p), [-]
  kEx,      ///< the model's extra fixed lag (sgc: the incidence lag exp(-hds / T_alpha)), [-]
  kFArg,    ///< last argument of the boundary-layer lag exponential, [-] (NaN: none)
  kEf,      ///< exp(kFArg), [-]
  kVArg,    ///< last argument of the vortex-lift decay exponential, [-] (NaN: none)
  kEv,      ///< exp(kVArg), [-]
  kSize
};
/// Marks a memo at `c` (kSize doubles) empty.
inline void clear(double* c) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  c[kMach] = c[kCu] = c[kDt] = nan;
  c[kFArg] = c[kVArg] = nan;
}
/// exp(arg) through the memo pair (arg at c[slot_arg], value at c[slot_arg + 1]).
inline double exp_memo(double* c, std::size_t slot_arg, double arg) {
  if (!(arg == c[slot_arg])) {
    c[slot_arg] = arg;
    c[slot_arg + 1] = std::exp(arg);
  }
  return c[slot_arg + 1];
}
/// Recomputes the memo at `c` for the key (M, cu, dt) -- cu = c/U in s, dt > 0 in s -- with
/// the model's indicial constants `k`, pressure-lag rate itp = 1/T_p and extra lag rate itx
/// (sgc's 1/T_alpha; 0 without one), in the operations and order of the step itself: T_I =
/// c/a = cu M with a floor that keeps exp(-dt/T_I) defined at M = 0 (the loads there are the
/// quasi-steady limits, independent of T_I).
inline void fill(double* c, const Indicial& k, double M, double cu, double dt, double itp, double itx) {
  const double beta2 = 1.0 - M * M;
  const double ds = 2.0 * dt / cu;  // semichords travelled
  const double TI = cu * (M < 1e-4 ? 1e-4 : M);
  const KFactors kf = k_factors(M, std::sqrt(beta2), k);
  const IndicialExp e = indicial_exponentials(k, kf, beta2, ds, dt, TI);
  const double hds = 0.5 * ds;
  c[kMach] = M; c[kCu] = cu; c[kDt] = dt;
  c[kDs] = ds;
  c[kIdt] = 1.0 / dt;
  c[kKa] = kf.ka; c[kKq] = kf.kq; c[kKqm] = kf.kqm; c[kKam] = kf.kam;
  c[kE1] = e.e1; c[kE2] = e.e2; c[kE5] = e.e5;
  c[kEa] = e.ea; c[kEq] = e.eq; c[kEm] = e.em; c[kE3] = e.e3; c[kE4] = e.e4;
  c[kEp] = std::exp(-hds * itp);
  c[kEx] = itx != 0.0 ? std::exp(-hds * itx) : 0.0;
  c[kFArg] = c[kVArg] = std::numeric_limits<double>::quiet_NaN();
}
/// The memo at `c` for (M, cu, dt): reused when the key matches bit for bit, else refilled.
inline void update(double* c, const Indicial& k, double M, double cu, double dt, double itp, double itx) {
  if (!(c[kMach] == M && c[kCu] == cu && c[kDt] == dt)) fill(c, k, M, cu, dt, itp, itx);
}
/// The memo's exponentials as IndicialExp.
inline IndicialExp exponentials(const double* c) {
  return {c[kE1], c[kE2], c[kE5], c[kEa], c[kEq], c[kEm], c[kE3], c[kE4]};
}
}  // namespace cache

/// The potential normal force after advance_indicial and its lagged value.
struct Potential {
  double ae;       ///< alpha_E - alpha0, rad
  double cnc;      ///< circulatory C_nC = C_na (alpha_E - alpha0) (LB89 Eq. 5), [-]
  double cnprime;  ///< lagged potential C_n' = C_nP - Dp (LB89 Eq. 16), [-]
};
/// C_nP = C_nC + C_nI and its pressure lag (LB89 Eqs. 14-16) with ep = exp(-hds / T_p) over
/// the half step hds (semichords); updates s[kDp] and s[kCnP].
inline Potential potential_cn(std::span<double> s, double a34, double cn_alpha, double alpha0, double ep) {
  const double ae = a34 - s[kX1] - s[kX2] - alpha0;
  const double cnc = cn_alpha * ae;
  const double cnp = cnc + s[kCnI];
  s[kDp] = s[kDp] * ep * ep + (cnp - s[kCnP]) * ep;
  s[kCnP] = cnp;
  return {ae, cnc, cnp - s[kDp]};
}

/// The lagged separation point after lag_separation_point.
struct Lagged {
  double fpp;  ///< f'' = f' - Df clamped to [0, 1], [-]
  double sf;   ///< sqrt f'', [-]
};
/// Boundary-layer lag on the separation point (LB89 Eq. 18) with ef = exp(-hds / T_f), T_f as
/// the model modifies it; stores f' = fp and updates s[kDf].
inline Lagged lag_separation_point(std::span<double> s, double fp, double ef) {
  s[kDf] = s[kDf] * ef * ef + (fp - s[kFp]) * ef;
  s[kFp] = fp;
  const double fpp = clamp01(fp - s[kDf]);
  return {fpp, std::sqrt(fpp)};
}

/// The vortex time tau_v (semichords) after one step of ds (LB89 section 4): it runs from the
/// onset (`separated`); a vortex already shed keeps convecting after the onset condition ends
/// until it has passed the trailing edge (tau_v = T_vl); while the condition holds a new vortex
/// cycle begins at tau_v = tau_v_reset T_vl.
inline double advance_vortex_time(double tau, bool separated, double ds, double Tvl, double tau_v_reset) {
  if (separated) {
    tau += ds;
    if (tau > tau_v_reset * Tvl) tau = 0.0;
  } else if (tau > 0.0 && tau < Tvl) {
    tau += ds;
  } else {
    tau = 0.0;
  }
  return tau;
}

/// The centre of pressure cp(f) between two Mach rows' tables a and b (weight t of b), each
/// linear in f (lbstatic::cp_lookup), chord fraction aft of c/4 per unit C_n.
inline double cp_between(const lbstatic::CpTable& a, const lbstatic::CpTable& b, double t, double f) {
  const double va = lbstatic::cp_lookup(a, f);
  const double vb = lbstatic::cp_lookup(b, f);
  return va + t * (vb - va);
}

/// The attached-flow and Kirchhoff terms of the output loads, from the state.
struct AttachedLoads {
  double ae;   ///< alpha_E - alpha0, rad
  double fpp;  ///< f'' clamped to [0, 1], [-]
  double sf;   ///< sqrt f'', [-]
  double cnf;  ///< Kirchhoff normal force K_N C_nC (LB89 Eqs. 5, 17), [-]
  double cmq;  ///< circulatory pitch-rate moment -C_na/16 (q - Zq) (PHA), [-]
};
inline AttachedLoads attached_loads(std::span<const double> s, double cn_alpha, double alpha0) {
  const double ae = s[kAlpha34] - s[kX1] - s[kX2] - alpha0;
  const double cnc = cn_alpha * ae;
  const double fpp = clamp01(s[kFp] - s[kDf]);
  const double sf = std::sqrt(fpp);
  const double cnf = kirchhoff_kn(sf) * cnc;
  const double cmq = -cn_alpha / 16.0 * (s[kQ] - s[kZq]);
  return {ae, fpp, sf, cnf, cmq};
}

/// Linear blend of the loads o towards the static table's st with weight w in [0, 1] (the
/// hand-over between handover_start and handover_end).
inline void blend_to_static(SectionCoeffs& o, const SectionCoeffs& st, double w) {
  o.cn += w * (st.cn - o.cn);
  o.cm += w * (st.cm - o.cm);
  o.cl += w * (st.cl - o.cl);
  o.cd += w * (st.cd - o.cd);
}

/// The step's cheap input checks; validate_input builds the error message when one fails.
inline void check_step_input(const SectionInput& in) {
  if (!(std::isfinite(in.alpha) && std::isfinite(in.alpha_dot) && std::isfinite(in.alpha_ddot) &&
        std::isfinite(in.dt) && in.U > 0.0 && in.U < 1e300 && in.chord > 0.0 && in.chord < 1e300 &&
        in.mach >= 0.0 && in.mach < 1.0 && in.dt >= 0.0))
    validate_input(in);
}

/// SectionModel::step_batch_perturbed_b for the L-B models. Where step() runs the L-B
/// formulation without the static table (|alpha| <= handover_start, and with dt = 0 a state not
/// handed over) the coefficients ignore alpha_ddot but for B, so `minus` is `plus` with its own
/// B and costs no step. `step(input, state)` is the model's own (non-virtual) step; `ss` its
/// state size. The results are those of the base-class loop (test LbFastPath).
template <class Step>
void perturbed_b_batch(const SectionBatch& in, std::span<const double> state, const double* d_alpha_ddot,
                       const CoeffBatch& plus, const CoeffBatch& minus, std::span<double> scratch,
                       std::size_t ss, double handover_start, Step&& step) {
  if (scratch.size() < ss) throw std::logic_error("step_batch_perturbed_b: scratch smaller than the state");
  const std::span<double> t = scratch.first(ss);
  for (std::size_t i = 0; i < in.n; ++i) {
    SectionInput ip = in.input(i);
    const double add = ip.alpha_ddot;
    const auto s0 = state.subspan(i * ss, ss);
    const double a = wrap_angle_fast(ip.alpha);  // the wrapped angle as step() takes it
    ip.alpha_ddot = add + d_alpha_ddot[i];
    std::copy(s0.begin(), s0.end(), t.begin());
    const SectionCoeffs cp = step(ip, t);
    plus.set(i, cp);
    ip.alpha_ddot = add - d_alpha_ddot[i];
    const bool b_free =
        std::abs(a) <= handover_start && (ip.dt != 0.0 || s0[kMode] == 0.0) && std::isfinite(ip.alpha_ddot);
    if (b_free) {
      SectionCoeffs cm = cp;
      cm.B = ip.B();
      minus.set(i, cm);
    } else {
      std::copy(s0.begin(), s0.end(), t.begin());
      minus.set(i, step(ip, t));
    }
  }
}

/// Throws InputError("state", ...) when the caller's state has fewer than `need` doubles.
void check_state_size(std::size_t size, std::size_t need);

}  // namespace stallflutter::airfoil::lbattached
