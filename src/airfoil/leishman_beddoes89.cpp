// Deep-stall Leishman–Beddoes model (lb89); equations in docs/leishman_beddoes.md.
// "LB89" = Leishman & Beddoes, JAHS 34(3) 1989; "PHA" = Leishman, Principles of Helicopter
// Aerodynamics, 2nd ed.; "L88" = Leishman, J. Aircraft 25(10) 1988.
#include "airfoil/leishman_beddoes89.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "airfoil/lb_attached.hpp"
#include "airfoil/lb_static.hpp"
#include "airfoil/static_polar.hpp"
#include "core/cpu.hpp"
#include "core/error.hpp"
#include "core/fast_math.hpp"
#include "core/units.hpp"

namespace stallflutter::airfoil {

namespace {
constexpr double kPi = units::pi;
using namespace lbattached;  // the shared attached-flow pieces (lb_attached.hpp)

// The indicial constants of the options.
inline Indicial indicial(const LB89Options& o) { return {o.A1, o.b1, o.A2, o.b2, o.b5}; }

bool is_table(double v) { return std::isnan(v); }
}  // namespace

const std::array<LB89TableRow, 7>& lb89_table1() {
  // LB89 Table 1, NACA 0012: M, alpha1 (deg), S1, S2 (deg), K0, K1, K2, C_N1, T_p, T_f, T_v,
  // T_vl (semichords), D_f.
  static const std::array<LB89TableRow, 7> t{{
      {0.30, 15.25, 3.00, 2.30, 0.0025, -0.135, 0.04, 1.45, 1.7, 3.0, 6.0, 7.0, 8.00},
      {0.40, 12.50, 3.25, 1.60, 0.0060, -0.135, 0.05, 1.20, 1.8, 2.5, 6.0, 9.0, 7.75},
      {0.50, 10.50, 3.50, 1.20, 0.0200, -0.125, 0.04, 1.05, 2.0, 2.2, 6.0, 9.0, 6.20},
      {0.60, 8.50, 4.00, 0.70, 0.0380, -0.120, 0.04, 0.92, 2.5, 2.0, 6.0, 9.0, 6.00},
      {0.70, 5.60, 4.50, 0.50, 0.0300, -0.090, 0.15, 0.68, 3.0, 2.0, 6.0, 9.0, 5.90},
      {0.75, 3.50, 3.50, 0.80, 0.0010, -0.130, -0.02, 0.50, 3.3, 2.0, 6.0, 9.0, 5.50},
      {0.80, 0.70, 0.70, 0.18, -0.0100, 0.020, -0.01, 0.18, 4.3, 2.0, 4.0, 9.0, 4.00},
  }};
  return t;
}

namespace {
// LB89 Table 1 interpolated linearly in M, held at the end columns.
LB89TableRow table1_at(double M) {
  const auto& t = lb89_table1();
  if (M <= t.front().mach) return t.front();
  if (M >= t.back().mach) return t.back();
  std::size_t j = 0;
  while (t[j + 1].mach < M) ++j;
  const LB89TableRow& a = t[j];
  const LB89TableRow& b = t[j + 1];
  const double w = (M - a.mach) / (b.mach - a.mach);
  auto mix = [w](double x, double y) { return x + w * (y - x); };
  return {M, mix(a.alpha1, b.alpha1), mix(a.S1, b.S1), mix(a.S2, b.S2), mix(a.K0, b.K0), mix(a.K1, b.K1),
          mix(a.K2, b.K2), mix(a.cn1, b.cn1), mix(a.Tp, b.Tp), mix(a.Tf, b.Tf), mix(a.Tv, b.Tv), mix(a.Tvl, b.Tvl),
          mix(a.Df, b.Df)};
}
}  // namespace

void LB89Options::validate(const std::string& prefix) const {
  auto key = [&](const char* k) { return prefix + "." + k; };
  auto positive = [&](double v, const char* k) {
    if (!(v > 0.0) || !std::isfinite(v)) throw InputError(key(k), fmt::format("{}", v), "a finite number > 0");
  };
  auto positive_or_table = [&](double v, const char* k) {
    if (!is_table(v) && !(v > 0.0 && std::isfinite(v)))
      throw InputError(key(k), fmt::format("{}", v), "a finite number > 0 (or absent: LB89 Table 1 by Mach)");
  };
  auto finite_or_table = [&](double v, const char* k) {
    if (!is_table(v) && !std::isfinite(v))
      throw InputError(key(k), fmt::format("{}", v), "a finite number (or absent: LB89 Table 1 by Mach)");
  };
  positive(b1, "b1"); positive(b2, "b2"); positive(b5, "b5");
  if (!(A1 >= 0 && A2 >= 0 && A1 + A2 <= 1.0 + 1e-12))
    throw InputError(key("A1"), fmt::format("{} (A2 = {})", A1, A2), "A1, A2 >= 0 with A1 + A2 <= 1");
  positive_or_table(Tp, "Tp"); positive_or_table(Tf, "Tf"); positive_or_table(Tv, "Tv");
  positive_or_table(Tvl, "Tvl"); positive_or_table(cn1, "cn1"); positive_or_table(S1, "S1");
  positive_or_table(S2, "S2"); positive_or_table(alpha1, "alpha1");
  if (!is_table(Df) && !(Df >= 0.0 && std::isfinite(Df)))
    throw InputError(key("Df"), fmt::format("{}", Df), "a finite number >= 0 (or absent: LB89 Table 1 by Mach)");
  finite_or_table(K0, "K0"); finite_or_table(K1, "K1"); finite_or_table(K2, "K2");
  positive(m, "m");
  if (!(eta >= 0.0 && eta <= 1.0)) throw InputError(key("eta"), fmt::format("{}", eta), "a factor in [0, 1]");
  if (!(xv_max >= 0.0 && xv_max <= 0.75))
    throw InputError(key("xv_max"), fmt::format("{}", xv_max), "a chord fraction in [0, 0.75]");
  positive(tf_shedding, "tf_shedding"); positive(tv_shedding, "tv_shedding");
  positive(tf_reattach, "tf_reattach");
  if (!(tau_v_reset > 1.0 && std::isfinite(tau_v_reset)))
    throw InputError(key("tau_v_reset"), fmt::format("{}", tau_v_reset), "a factor > 1 (of T_vl)");
  positive(fit_alpha_max, "fit_alpha_max"); positive(cm_break, "cm_break");
  positive(mach_step, "mach_step"); positive(alpha_step, "alpha_step");
  if (!(mach_max > 0.0 && mach_max < 1.0))
    throw InputError(key("mach_max"), fmt::format("{}", mach_max), "a Mach number in (0, 1)");
  if (!(handover_start > fit_alpha_max && handover_end > handover_start && handover_end < 90.0 &&
        alpha_table >= handover_end + 10.0 && alpha_table <= 90.0))
    throw InputError(key("handover_start"), fmt::format("{}/{}/{}", handover_start, handover_end, alpha_table),
                     "fit_alpha_max < handover_start < handover_end < 90 deg and "
                     "handover_end + 10 <= alpha_table <= 90 deg (handover_start/handover_end/alpha_table)");
}

// The constants at one Mach number: the MachScalars interpolated between the rows r0 and r1
// with weight t of r1 (the stall angles ass_* zero without an onset law), and the rows for
// the tables.
struct LeishmanBeddoes89::Interp : MachScalars {
  const Row* r0;
  const Row* r1;
  double t;
};

LeishmanBeddoes89::LeishmanBeddoes89(std::shared_ptr<const C81Table> static_data, LB89Options options,
                                     IncidenceOnsetLaw onset)
    : table_(std::move(static_data)), opt_(options), onset_(std::move(onset)), incidence_(static_cast<bool>(onset_)) {
  if (!table_) throw InputError("static_data", "null", "a C81 table");
  opt_.validate("lb89");
  const auto& o = opt_;
  if_shed_ = 1.0 / o.tf_shedding;
  iv_shed_ = 1.0 / o.tv_shedding;
  if_reattach_ = 1.0 / o.tf_reattach;
  avx2_ = cpu::has_avx2();
  ho0_ = units::to_rad(o.handover_start);
  ho1_ = units::to_rad(o.handover_end);
  const long half = std::lround(o.alpha_table / o.alpha_step);
  n_alpha_ = 2 * static_cast<std::size_t>(half) + 1;
  inv_alpha_step_ = 1.0 / units::to_rad(o.alpha_step);
  alpha_lo_ = -static_cast<double>(half) * units::to_rad(o.alpha_step);
  const auto n_mach = static_cast<std::size_t>(std::lround(o.mach_max / o.mach_step)) + 1;
  inv_mach_step_ = 1.0 / o.mach_step;
  rows_.resize(n_mach);
  for (std::size_t j = 0; j < n_mach; ++j) build_row(rows_[j], std::min(o.mach_max, static_cast<double>(j) * o.mach_step));
  if (incidence_) {
    const auto n_on = static_cast<std::size_t>(std::lround(o.mach_max / kOnsetMachStep)) + 1;
    onset_nodes_.resize(n_on);
    for (std::size_t j = 0; j < n_on; ++j) {
      const IncidenceOnset on = onset_(std::min(o.mach_max, static_cast<double>(j) * kOnsetMachStep));
      onset_nodes_[j] = {on.alpha_ds0, 1.0 / on.r0, 1.0 / on.Talpha, on.alpha_ss};
    }
  }
}

void LeishmanBeddoes89::build_row(Row& row, double M) const {
  const C81Table& tab = *table_;
  const lbstatic::AlphaGrid grid{n_alpha_, 1.0 / inv_alpha_step_};
  const lbstatic::AttachedLine line = lbstatic::fit_attached_line(tab, M, opt_.fit_alpha_max);
  row.cn_alpha = line.cn_alpha;
  row.alpha0 = line.alpha0;
  row.cm0 = line.cm0;
  row.cd0 = tab.cd_at(line.alpha0, M);
  const LB89TableRow t1 = table1_at(M);
  auto pick = [](double opt, double tab1) { return is_table(opt) ? tab1 : opt; };
  const double Tp = pick(opt_.Tp, t1.Tp), Tf = pick(opt_.Tf, t1.Tf), Tv = pick(opt_.Tv, t1.Tv);
  row.Tvl = pick(opt_.Tvl, t1.Tvl);
  row.itp = 1.0 / Tp;
  row.itf = 1.0 / Tf;
  row.itv = 1.0 / Tv;
  row.ivl = 1.0 / row.Tvl;
  row.Df = pick(opt_.Df, t1.Df);
  row.f.assign(n_alpha_, 1.0);
  row.cc_d.assign(n_alpha_, 0.0);
  if (opt_.constants == LB89Constants::Published) {
    // LB89 Eqs. 14-15 (the exponential fit of the static separation point), symmetric about alpha0:
    //   f = 1 - 0.3 exp((|a| - alpha1)/S1), |a| <= alpha1;  f = 0.04 + 0.66 exp((alpha1 - |a|)/S2) above.
    const double a1 = units::to_rad(pick(opt_.alpha1, t1.alpha1));
    const double S1 = units::to_rad(pick(opt_.S1, t1.S1)), S2 = units::to_rad(pick(opt_.S2, t1.S2));
    for (std::size_t i = 0; i < n_alpha_; ++i) {
      const double aa = std::abs(grid.at(i) - line.alpha0);
      row.f[i] = aa <= a1 ? 1.0 - 0.3 * std::exp((aa - a1) / S1) : 0.04 + 0.66 * std::exp((a1 - aa) / S2);
    }
    row.cn1_pos = pick(opt_.cn1, t1.cn1);
    row.cn1_neg = -row.cn1_pos;
    // LB89 Eq. 19: centre of pressure K0 + K1 (1 - f) + K2 sin(pi f^m), both sides.
    const double K0 = pick(opt_.K0, t1.K0), K1 = pick(opt_.K1, t1.K1), K2 = pick(opt_.K2, t1.K2);
    for (int k = 0; k <= kCpLevels; ++k) {
      const double f = static_cast<double>(k) / kCpLevels;
      row.cp_pos[k] = row.cp_neg[k] = K0 + K1 * (1.0 - f) + K2 * std::sin(kPi * std::pow(f, opt_.m));
    }
  } else {
    // The static table's own separation point, stall and centre of pressure (as `lb`).
    const lbstatic::StaticColumns st = lbstatic::static_columns(tab, M, grid);
    row.f = lbstatic::kirchhoff_f(st.cn, grid, line);
    for (std::size_t i = 0; i < n_alpha_; ++i) {
      const double ae = grid.at(i) - line.alpha0;
      row.cc_d[i] = st.cc[i] - opt_.eta * line.cn_alpha * ae * ae * std::sqrt(row.f[i]);
    }
    const std::size_t ip = lbstatic::static_stall_index(st, grid, line, +1, opt_.cm_break);
    const std::size_t in = lbstatic::static_stall_index(st, grid, line, -1, opt_.cm_break);
    row.cn1_pos = is_table(opt_.cn1) ? st.cn[ip] : opt_.cn1;
    row.cn1_neg = is_table(opt_.cn1) ? st.cn[in] : -opt_.cn1;
    row.cp_pos = lbstatic::cp_table(st, row.f, grid, line, +1);
    row.cp_neg = lbstatic::cp_table(st, row.f, grid, line, -1);
    row.cd0 = 0.0;  // the table's drag is in cc_d
  }
  if (incidence_) {
    // The static table's stall angle at this Mach number for the incidence onset law (the
    // moment break or the C_n maximum, as C_n1 above), used where the law gives no alpha_ss.
    const lbstatic::StaticColumns st = lbstatic::static_columns(tab, M, grid);
    row.ass_pos = grid.at(lbstatic::static_stall_index(st, grid, line, +1, opt_.cm_break));
    row.ass_neg = grid.at(lbstatic::static_stall_index(st, grid, line, -1, opt_.cm_break));
  }
}

// The incidence onset constants at `mach` (linear between the fine Mach nodes); negative stall
// is the mirror about alpha0.
LeishmanBeddoes89::OnsetAt LeishmanBeddoes89::onset_at(const Interp& m, double mach) const {
  const double u = std::clamp(mach, 0.0, opt_.mach_max) * (1.0 / kOnsetMachStep);
  auto j = static_cast<std::size_t>(u);
  if (j + 1 >= onset_nodes_.size()) j = onset_nodes_.size() - 2;
  const double t = std::clamp(u - static_cast<double>(j), 0.0, 1.0);
  const OnsetNode& a = onset_nodes_[j];
  const OnsetNode& b = onset_nodes_[j + 1];
  auto mix = [t](double x, double y) { return x + t * (y - x); };
  const double ads = mix(a.ads, b.ads);
  OnsetAt o{m.ass_pos, m.ass_neg, ads, 2.0 * m.alpha0 - ads, mix(a.ir0, b.ir0), mix(a.ita, b.ita)};
  if (!std::isnan(a.ass)) {
    const double ass = mix(a.ass, b.ass);
    o.ass_pos = ass;
    o.ass_neg = 2.0 * m.alpha0 - ass;
  }
  return o;
}

inline void LeishmanBeddoes89::at_mach(double M, Interp& m) const {
  const double u = std::clamp(M, 0.0, opt_.mach_max) * inv_mach_step_;
  auto j = static_cast<std::size_t>(u);
  if (j + 1 >= rows_.size()) j = rows_.size() - 2;
  const double t = std::clamp(u - static_cast<double>(j), 0.0, 1.0);
  const Row& a = rows_[j];
  const Row& b = rows_[j + 1];
  m.r0 = &a;
  m.r1 = &b;
  m.t = t;
  // Every scalar x + t (y - x), two per SSE2 vector (each lane the scalar operations).
  typedef double v2d __attribute__((vector_size(16)));
  constexpr std::size_t kPairs = sizeof(MachScalars) / sizeof(v2d);
  static_assert(sizeof(MachScalars) == kPairs * sizeof(v2d));
  const auto* x = reinterpret_cast<const char*>(static_cast<const MachScalars*>(&a));
  const auto* y = reinterpret_cast<const char*>(static_cast<const MachScalars*>(&b));
  auto* z = reinterpret_cast<char*>(static_cast<MachScalars*>(&m));
  for (std::size_t p = 0; p < kPairs; ++p) {
    v2d xv, yv;
    __builtin_memcpy(&xv, x + p * sizeof(v2d), sizeof(v2d));
    __builtin_memcpy(&yv, y + p * sizeof(v2d), sizeof(v2d));
    const v2d zv = xv + t * (yv - xv);
    __builtin_memcpy(z + p * sizeof(v2d), &zv, sizeof(v2d));
  }
}

inline LeishmanBeddoes89::Interp LeishmanBeddoes89::at_mach(double M) const {
  Interp m;
  at_mach(M, m);
  return m;
}

double LeishmanBeddoes89::table1(const std::vector<double> Row::*arr, const Interp& m, double alpha) const {
  return grid_lookup(arr, *m.r0, *m.r1, m.t, alpha, alpha_lo_, inv_alpha_step_, n_alpha_);
}

// (Inlined into the output: the call was a fifth of the output's time in forward flight.)
[[gnu::always_inline]] inline double LeishmanBeddoes89::cp_of_f(const Interp& m, double f, bool positive) const {
  return cp_between(positive ? m.r0->cp_pos : m.r0->cp_neg, positive ? m.r1->cp_pos : m.r1->cp_neg, m.t, f);
}

LB89MachConstants LeishmanBeddoes89::constants_at(double mach) const {
  const Interp m = at_mach(mach);
  LB89MachConstants c;
  c.mach = mach;
  c.cn_alpha = m.cn_alpha; c.alpha0 = m.alpha0; c.cm0 = m.cm0; c.cd0 = m.cd0;
  c.cn1_pos = m.cn1_pos; c.cn1_neg = m.cn1_neg;
  c.Tp = 1.0 / m.itp; c.Tf = 1.0 / m.itf; c.Tv = 1.0 / m.itv; c.Tvl = m.Tvl; c.Df = m.Df;
  if (incidence_) {
    const OnsetAt on = onset_at(m, mach);
    c.alpha_ss_pos = on.ass_pos; c.alpha_ss_neg = on.ass_neg;
    c.alpha_ds0_pos = on.ads_pos; c.alpha_ds0_neg = on.ads_neg;
    c.r0 = 1.0 / on.ir0; c.Talpha = 1.0 / on.ita;
  }
  return c;
}

double LeishmanBeddoes89::f_static(double alpha, double mach) const { return table1(&Row::f, at_mach(mach), alpha); }

SectionCoeffs LeishmanBeddoes89::static_coeffs(const SectionInput& in, Region region) const {
  return static_table_coeffs(*table_, in, region);
}

// A flow settled at `in` with the angle replaced by `alpha`: deficiencies zero, impulsive
// loads at their constant-rate values, f' = f(alpha_f), no vortex.
void LeishmanBeddoes89::settle(const SectionInput& in, double alpha, std::span<double> s) const {
  std::fill(s.begin(), s.end(), 0.0);
  const Interp m = at_mach(in.mach);
  const double M = std::clamp(in.mach, 0.0, 0.999);
  const KFactors kf = k_factors(M, std::sqrt(1.0 - M * M), indicial(opt_));
  const double cu = in.chord / in.U;
  const double a34 = alpha + (in.alpha_three_quarter() - in.alpha);
  const double q = 2.0 * (a34 - alpha);  // c theta_dot / U from the 3/4-chord angle
  const bool plunge = !std::isnan(in.alpha_34) && in.alpha_34 == in.alpha;  // no rotation: no pitch acceleration
  const double dqdt = plunge ? 0.0 : cu * in.alpha_ddot;
  const double cnc = settle_attached(s, alpha, a34, q, in.alpha_dot, dqdt, cu, kf, m.cn_alpha, m.alpha0);
  // f' = f(alpha_f) (LB89); with the incidence law f' = f(alpha'), alpha' = alpha (D_alpha = 0).
  s[kFp] = table1(&Row::f, m, incidence_ ? alpha : s[kCnP] / m.cn_alpha + m.alpha0);
  s[kCv] = vortex_feed(cnc, std::sqrt(s[kFp]));
  cache::clear(s.data() + memo_offset());
}

void LeishmanBeddoes89::init(const SectionInput& in, std::span<double> state) const {
  validate_input(in);
  check_state_size(state.size(), state_size());
  const double a = wrap_angle(in.alpha);
  SectionInput w = in;
  w.alpha = a;
  if (!std::isnan(in.alpha_34)) w.alpha_34 = a + (in.alpha_34 - in.alpha);
  if (std::abs(a) > ho1_) {
    settle(w, std::clamp(a, -ho1_, ho1_), state);
    state[kMode] = 1.0;
  } else {
    settle(w, a, state);
  }
}

SectionCoeffs LeishmanBeddoes89::output(const SectionInput& in, std::span<const double> s, const Interp& m,
                                        const AttachedLoads* given) const {
  const double alpha = in.alpha;
  const double aa = std::abs(alpha);
  if (s[kMode] != 0.0 || aa > ho1_) return static_coeffs(in, aa > 0.5 * kPi ? Region::Reversed : Region::Steady);
  const AttachedLoads a = given ? *given : attached_loads(s, m.cn_alpha, m.alpha0);  // LB89 Eqs. 5, 17
  const double ae = a.ae, fpp = a.fpp, sf = a.sf, cnf = a.cnf;
  const double cnv = s[kCnv];
  SectionCoeffs o;
  o.cn = cnf + s[kCnI] + cnv;                                   // LB89 Eq. 24
  o.cm = m.cm0 + cp_of_f(m, fpp, ae >= 0.0) * cnf + a.cmq + s[kCmI] - s[kXv] * cnv;  // LB89 Eqs. 19, 23, 25
  // Chord force, LB89 Eq. 20, reduced after leading-edge separation by f''^(D_f (|C_n'| - C_n1))
  // (LB89 "chord force in stall"); the exponent is capped at 1 (then C_c ~ f''^1.5). At the cap
  // the factor is f'' itself, which pow(f'', 1) returns exactly (its result is exact when
  // representable), so the library call is made below the cap only.
  const double cnp = s[kCnP] - s[kDp];
  const double excess = cnp >= 0.0 ? cnp - m.cn1_pos : m.cn1_neg - cnp;
  const double e = m.Df * excess;
  const double phi = excess > 0.0 && fpp > 0.0 ? (e >= 1.0 ? fpp : std::pow(fpp, e)) : 1.0;
  // (table1, written out so that the step inlines the lookup)
  const double cc = grid_lookup(&Row::cc_d, *m.r0, *m.r1, m.t, alpha, alpha_lo_, inv_alpha_step_, n_alpha_) +
                    opt_.eta * m.cn_alpha * ae * ae * sf * phi;
  double sa, ca;
  fastmath::sin_cos_small(alpha, sa, ca);  // the series below 0.5 rad (core/fast_math.hpp)
  o.cl = o.cn * ca + cc * sa;
  o.cd = o.cn * sa - cc * ca + m.cd0;
  o.region_cn = o.region_cm = Region::Unsteady;
  o.A = in.A();
  o.B = in.B();
  if (aa > ho0_) {  // linear blend to the static table over [handover_start, handover_end]
    const double w = (aa - ho0_) / (ho1_ - ho0_);
    blend_to_static(o, static_coeffs(in, Region::Steady), w);
  }
  return o;
}

inline lbattached::cache::LagRates LeishmanBeddoes89::lag_rates(const Interp& m, const OnsetAt& on) const {
  return {m.itp, incidence_ ? on.ita : 0.0, {m.itf, m.itf * if_shed_, m.itf * if_reattach_}, {m.itv, m.itv * iv_shed_}};
}

SectionCoeffs LeishmanBeddoes89::step(const SectionInput& in, std::span<double> s) const {
  check_step_input(in);
  check_state_size(s.size(), state_size());
  return step_at(in, s, at_mach(in.mach), nullptr);
}

SectionCoeffs LeishmanBeddoes89::step_at(const SectionInput& in, std::span<double> s, const Interp& m,
                                         const OnsetAt* on_given) const {
  SectionInput w = in;
  const double alpha = (in.alpha >= -kPi && in.alpha < kPi) ? in.alpha : wrap_angle(in.alpha);
  if (alpha != in.alpha && !std::isnan(in.alpha_34)) w.alpha_34 = alpha + (in.alpha_34 - in.alpha);
  w.alpha = alpha;
  if (in.dt == 0.0) return output(w, s, m);
  if (std::abs(alpha) > ho1_) {  // static table; keep the state settled at the hand-over angle
    settle(w, std::clamp(alpha, -ho1_, ho1_), s);
    s[kMode] = 1.0;
    return output(w, s, m);
  }
  const LB89Options& k = opt_;
  const double M = in.mach;
  const double cu = in.chord / in.U;
  // The onset law's constants at M (sgc only).
  OnsetAt own{};
  if (!on_given && incidence_) own = onset_at(m, M);
  const OnsetAt& on = on_given ? *on_given : own;
  // The quantities of (M, c/U, dt): the semichords ds, 1/dt, the K factors and the fixed-time-
  // constant lag exponentials (T_p(M), sgc's T_alpha(M)), reused from the memo when this
  // section's last step had the same.
  double* c = s.data() + memo_offset();
  if (!cache::holds(c, M, cu, in.dt)) cache::fill(c, indicial(k), M, cu, in.dt, lag_rates(m, on), avx2_);
  const double ds = c[cache::kDs];  // semichords travelled
  const double a34 = w.alpha_three_quarter();
  const double q = 2.0 * (a34 - alpha);  // c theta_dot / U (zero in plunge)

  // Circulatory and noncirculatory indicial loads (LB89 Eqs. 4, 8-12).
  const Rates rates = advance_indicial(s, indicial(k), c[cache::kKa], c[cache::kKq], c[cache::kKqm], c[cache::kKam],
                                       cache::exponentials(c), alpha, a34, q, c[cache::kIdt], cu);

  // Potential C_n and its pressure lag (LB89 Eqs. 14-16), T_p(M).
  const double hds = 0.5 * ds;
  const Potential p = potential_cn(s, a34, m.cn_alpha, m.alpha0, c[cache::kEp]);
  const double cnc = p.cnc, cnprime = p.cnprime;
  double fp;
  bool separated;
  if (!incidence_) {
    const double alpha_f = cnprime / m.cn_alpha + m.alpha0;
    fp = grid_lookup(&Row::f, *m.r0, *m.r1, m.t, alpha_f, alpha_lo_, inv_alpha_step_, n_alpha_);  // f' = f(alpha_f)
    // Leading-edge separation: C_n' > C_n1(M) (LB89 section 4).
    separated = cnprime >= 0.0 ? cnprime > m.cn1_pos : cnprime < m.cn1_neg;
  } else {
    // Sheng, Galbraith & Coton (2006): the lagged incidence alpha' = alpha - D_alpha, D_alpha a
    // first-order deficiency with T_alpha (same mid-point recursion as LB89 Eq. 4); the
    // separation point f' = f(alpha') (SGC 2008); onset when alpha' passes
    // alpha_cr = alpha_ss + (alpha_ds0 - alpha_ss) r/r0 (r < r0), alpha_ds0 (r >= r0), with r the
    // reduced pitch rate c alpha_dot/(2U) towards stall (a falling angle: the static alpha_ss).
    const double ea = c[cache::kEx];  // exp(-hds / T_alpha)
    s[kDAlpha] = s[kDAlpha] * ea * ea + (alpha - s[kAlpha]) * ea;
    const double ap = alpha - s[kDAlpha];
    fp = grid_lookup(&Row::f, *m.r0, *m.r1, m.t, ap, alpha_lo_, inv_alpha_step_, n_alpha_);
    const bool pos = ap >= m.alpha0;
    const double r = (pos ? 0.5 : -0.5) * cu * in.alpha_dot;
    const double w = std::clamp(r * on.ir0, 0.0, 1.0);
    separated = pos ? ap > on.ass_pos + w * (on.ads_pos - on.ass_pos) : ap < on.ass_neg + w * (on.ads_neg - on.ass_neg);
  }

  // The vortex time tau_v (LB89 section 4; secondary shedding at tau_v_reset T_vl).
  const double tau = advance_vortex_time(s[kTauV], separated, ds, m.Tvl, k.tau_v_reset);
  s[kTauV] = tau;

  // Modified time constants (LB89): faster separation and vortex decay once the vortex has
  // passed the trailing edge; slower reattachment below C_n1 while f' > f''.
  // (lag_rates: 1/T_f, 1/T_v and their modified values by cache::Lag.)
  int lf = cache::kGiven, lv = cache::kGiven;
  double itf = m.itf, itv = m.itv;
  if (tau > m.Tvl) {
    lf = lv = cache::kShed;
    itf = m.itf * if_shed_;
    itv = m.itv * iv_shed_;
  } else if (!separated && fp > s[kFp] - s[kDf]) {
    lf = cache::kReattach;
    itf = m.itf * if_reattach_;
  }

  // Boundary-layer lag on f (LB89 Eq. 18).
  const double ef = cache::lag_exp(c, cache::kFArg, cache::kFSel, hds, itf, lf);
  const Lagged lagged = lag_separation_point(s, fp, ef);
  const double cv = vortex_feed(cnc, lagged.sf);  // LB89 Eq. 21

  // Vortex lift (LB89 Eq. 22): the increments of C_v accumulate, with decay T_v, whenever no
  // vortex is past the trailing edge (tau_v <= T_vl) -- growing while separation spreads,
  // falling (a deficit) while the flow reattaches -- and only decay once it has passed.
  const double ev = cache::lag_exp(c, cache::kVArg, cache::kVSel, hds, itv, lv);
  const double dcv = cv - s[kCv];
  s[kCnv] = tau <= m.Tvl ? s[kCnv] * ev * ev + dcv * ev : s[kCnv] * ev * ev;
  s[kCv] = cv;
  // Vortex centre of pressure aft of c/4 (LB89 Eq. 23) at the present tau_v, held at its
  // trailing-edge value 2 xv_max beyond T_vl.
  // (No vortex, tau_v = 0: the series' value is +0, taken without its long chain.)
  s[kXv] = tau >= m.Tvl ? 2.0 * k.xv_max : (tau == 0.0 ? 0.0 : xv_quarter_wave(2.0 * k.xv_max, tau * m.ivl));

  s[kAlpha] = alpha;
  s[kAlpha34] = a34;
  s[kQ] = q;
  s[kDadt] = rates.dadt;
  s[kDqdt] = rates.dqdt;
  s[kMode] = 0.0;
  // attached_loads of the new state, from the step's own values (the same operations).
  const AttachedLoads a = attached_loads(p.ae, lagged, cnc, m.cn_alpha, q - s[kZq]);
  return output(w, s, m, &a);
}

void LeishmanBeddoes89::constants_at(const SectionBatch& in, std::size_t i0, std::size_t nl, Interp* m,
                                     OnsetAt* on) const {
  for (std::size_t l = 0; l < nl; ++l) {
    const double M = in.mach[i0 + l];
    if (M >= 0.0 && M < 1.0) {
      at_mach(M, m[l]);
      if (incidence_) on[l] = onset_at(m[l], M);
    }
  }
}

SectionCoeffs LeishmanBeddoes89::step_with(const SectionInput& in, std::span<double> s, const Interp& m,
                                           const OnsetAt& on) const {
  return step_input_ok(in) ? step_at(in, s, m, incidence_ ? &on : nullptr) : LeishmanBeddoes89::step(in, s);
}

void LeishmanBeddoes89::step_batch(const SectionBatch& in, std::span<double> state, const CoeffBatch& out) const {
  const std::size_t ss = state_size(), mo = memo_offset();
  const Indicial k = indicial(opt_);
  Interp m[4];
  OnsetAt on[4];
  for (std::size_t i0 = 0; i0 < in.n; i0 += 4) {
    // The Mach-interpolated constants and the memos of (M, c/U, dt) four stations at a time,
    // then the steps (which find them).
    const std::size_t nl = std::min<std::size_t>(4, in.n - i0);
    double* memo[4] = {};
    for (std::size_t l = 0; l < nl; ++l) memo[l] = state.data() + (i0 + l) * ss + mo;
    constants_at(in, i0, nl, m, on);
    prefill_memos(in, i0, nl, memo, memo, ho1_, k, avx2_, [&](std::size_t l) { return lag_rates(m[l], on[l]); });
    for (std::size_t l = 0; l < nl; ++l) {
      const std::size_t i = i0 + l;
      out.set(i, step_with(in.input(i), state.subspan(i * ss, ss), m[l], on[l]));
    }
  }
}

void LeishmanBeddoes89::step_batch_perturbed_b(const SectionBatch& in, std::span<const double> state,
                                                   const double* d_alpha_ddot, const CoeffBatch& plus,
                                                   const CoeffBatch& minus, std::span<double> scratch) const {
  const Indicial k = indicial(opt_);
  Interp m[4];
  OnsetAt on[4];
  const auto prefill = [&](std::size_t i0, std::size_t nl, const double* const memo[4], double* const dst[4]) {
    constants_at(in, i0, nl, m, on);
    return prefill_memos(in, i0, nl, memo, dst, ho1_, k, avx2_, [&](std::size_t l) { return lag_rates(m[l], on[l]); });
  };
  const auto own_step = [&](std::size_t l, const SectionInput& ip, std::span<double> t) {
    return step_with(ip, t, m[l], on[l]);
  };
  lbattached::perturbed_b_batch(in, state, d_alpha_ddot, plus, minus, scratch, state_size(), memo_offset(), ho0_,
                                prefill, own_step);
}

}  // namespace stallflutter::airfoil
