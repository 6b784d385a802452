// The UAC model's evaluation (inline lookups, Table IV column chosen once, shared work in the
// B-perturbed pair) against a plain reference implementation of the same procedure kept here:
// linear-search brackets, the resampled 1-degree Tables I and II rebuilt from the report's
// nodes, the steady table read from the C81 grids directly. Both do the same floating-point
// operations in the same order, so the results must be equal bit for bit (no tolerance) on a
// dense grid of (alpha, A, B, M) that covers every region: scaled unsteady, steady with
// quasi-steady theory, reversed flow, |alpha| above the unsteady limit, both mixed regions,
// both alpha_sm columns and the Prandtl-Glauert drop option.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <memory>
#include <vector>

#include <fmt/format.h>

#include "airfoil/c81.hpp"
#include "airfoil/uac_model.hpp"
#include "airfoil/uac_tables.hpp"
#include "core/fast_math.hpp"
#include "core/units.hpp"

using namespace stallflutter;
using namespace stallflutter::airfoil;

namespace {

// Interval i with x[i] <= v <= x[i+1] by linear search (v == x[i+1] goes to the next interval),
// t = (v - x[i]) / (x[i+1] - x[i]) formed as a product with the reciprocal; clamped outside.
void ref_bracket(const std::vector<double>& x, double v, int& i, double& t) {
  const int n = static_cast<int>(x.size());
  if (v <= x.front()) { i = 0; t = 0.0; return; }
  if (v >= x.back()) { i = n - 2; t = 1.0; return; }
  i = 0;
  while (i < n - 2 && x[i + 1] <= v) ++i;
  t = (v - x[i]) * (1.0 / (x[i + 1] - x[i]));
}

// Bilinear C81 value [alpha][mach] with clamped brackets.
double ref_c81(const C81Grid& g, double a_deg, double mach) {
  int ia, im;
  double ta, tm;
  ref_bracket(g.alpha_deg, a_deg, ia, ta);
  ref_bracket(g.mach, mach, im, tm);
  const std::size_t nm = g.mach.size();
  const double* r0 = &g.values[ia * nm];
  const double* r1 = &g.values[(ia + 1) * nm];
  return (1.0 - ta) * ((1.0 - tm) * r0[im] + tm * r0[im + 1]) + ta * ((1.0 - tm) * r1[im] + tm * r1[im + 1]);
}

// A UAC table resampled to 1-degree alpha steps from the report's nodes, trilinear lookup.
struct RefTable {
  std::vector<double> a, b;  // A and B grids
  int n_alpha = 0;
  double alpha_max = 0;
  std::vector<double> v;  // [alpha][b][a]
  explicit RefTable(const UacTable& t) : a(t.a_values()), b(t.b_values()) {
    const auto& nodes = t.alpha_nodes_deg();
    alpha_max = nodes.back();
    n_alpha = static_cast<int>(alpha_max) + 1;
    std::size_t lo = 0;
    for (int ia = 0; ia < n_alpha; ++ia) {
      const double x = ia;
      while (lo + 1 < nodes.size() - 1 && nodes[lo + 1] <= x) ++lo;
      const double a0 = nodes[lo], a1 = nodes[lo + 1];
      const double w = std::clamp((x - a0) / (a1 - a0), 0.0, 1.0);
      for (double bb : b)
        for (double aa : a) v.push_back((1 - w) * t.node(a0, bb, aa) + w * t.node(a1, bb, aa));
    }
  }
  double at(int ia, int ib, int iA) const { return v[(static_cast<std::size_t>(ia) * b.size() + ib) * a.size() + iA]; }
  double lookup_positive(double alpha_deg, double A, double B) const {
    const double x = std::clamp(alpha_deg, 0.0, alpha_max);
    int ia = static_cast<int>(x);
    if (ia >= n_alpha - 1) ia = n_alpha - 2;
    const double ta = x - ia;
    int ib, iA;
    double tb, tA;
    ref_bracket(b, B, ib, tb);
    ref_bracket(a, A, iA, tA);
    auto bilin = [&](int i) {
      const double v00 = at(i, ib, iA), v01 = at(i, ib, iA + 1);
      const double v10 = at(i, ib + 1, iA), v11 = at(i, ib + 1, iA + 1);
      return (1 - tb) * ((1 - tA) * v00 + tA * v01) + tb * ((1 - tA) * v10 + tA * v11);
    };
    return (1 - ta) * bilin(ia) + ta * bilin(ia + 1);
  }
};

// The model's sin and cos: Taylor series for |a| <= 0.8 rad, else the library.
void ref_sin_cos(double a, double& s, double& c) {
  if (std::abs(a) > 0.8) {
    s = std::sin(a);
    c = std::cos(a);
    return;
  }
  const double x2 = a * a;
  s = a * (1 - x2 / 6 * (1 - x2 / 20 * (1 - x2 / 42 * (1 - x2 / 72 * (1 - x2 / 110 * (1 - x2 / 156))))));
  c = 1 - x2 / 2 * (1 - x2 / 12 * (1 - x2 / 30 * (1 - x2 / 56 * (1 - x2 / 90 * (1 - x2 / 132)))));
}

// The UAC procedure of TR 70-2 as the model applies it (regions of Figure 31; Eqs. 17-20).
struct RefUac {
  const C81Table& st;
  const UacData& d;
  UacOptions opt;
  RefTable cn, cm;
  RefUac(const C81Table& steady, const UacData& data, UacOptions o) : st(steady), d(data), opt(o), cn(d.cn), cm(d.cm) {}

  MachScaling scaling(double M) const {
    const auto& t = d.scaling;
    const auto& sm = opt.alpha_sm == AlphaSmColumn::Original ? t.alpha_sm_orig_deg : t.alpha_sm_rev_deg;
    int i;
    double w;
    ref_bracket(t.mach, M, i, w);
    auto lerp = [&](const std::vector<double>& y) { return (1 - w) * y[i] + w * y[i + 1]; };
    return {lerp(t.alpha_sn_deg), lerp(t.cn_stall), lerp(sm)};
  }
  SectionCoeffs quasi_steady(const SectionInput& in, Region r) const {
    SectionCoeffs c;
    c.A = in.A();
    c.B = in.B();
    const double a = wrap_angle(in.alpha);
    const double a34 = units::to_deg(wrap_angle(in.alpha_three_quarter()));
    c.cl = ref_c81(st.cl, a34, in.mach);
    c.cd = ref_c81(st.cd, a34, in.mach);
    double sa, ca;  // the quasi-steady coefficients' sin and cos (series below 0.5 rad)
    fastmath::sin_cos_small(a, sa, ca);
    c.cn = c.cl * ca + c.cd * sa;
    const double hc = in.chord / (2.0 * in.U);
    const double Ap = std::isnan(in.pitch_rate) ? c.A : hc * in.pitch_rate;
    const double Bp = std::isnan(in.pitch_accel) ? c.B : hc * hc * in.pitch_accel;
    c.cm = ref_c81(st.cm, a34, in.mach) - 0.5 * units::pi * (Ap + 0.375 * Bp);
    c.region_cn = c.region_cm = r;
    return c;
  }
  SectionCoeffs step(const SectionInput& in) const {
    const double a = wrap_angle(in.alpha);
    const double a_deg = units::to_deg(a);
    const double aa_deg = std::abs(a_deg);
    if (aa_deg > 90.0) return quasi_steady(in, Region::Reversed);
    const double M = in.mach;
    const MachScaling ms = scaling(M);
    auto unsteady_here = [&](double stall_deg) {
      if (aa_deg > opt.alpha_max_unsteady_deg) return false;
      return aa_deg < stall_deg ? M <= opt.mach_limit_below_stall : M <= opt.mach_limit_above_stall;
    };
    const bool un_n = unsteady_here(ms.alpha_sn_deg), un_m = unsteady_here(ms.alpha_sm_deg);
    if (!un_n && !un_m) return quasi_steady(in, Region::Steady);
    SectionCoeffs c;
    if (!un_n || !un_m) c = quasi_steady(in, Region::Steady);
    const double hc = in.chord / (2.0 * in.U);
    c.A = hc * in.alpha_dot;
    c.B = hc * hc * in.alpha_ddot;
    const MachScaling m0 = scaling(0.0);
    const double s = a_deg < 0.0 ? -1.0 : 1.0;
    const double aa = s * a_deg, As = s * c.A, Bs = s * c.B;
    const double pg = (opt.drop_prandtl_glauert_negative_A && As < 0.0) ? 1.0 : 1.0 / std::sqrt(1.0 - M * M);
    if (un_n) {
      const double a0n = aa / ms.alpha_sn_deg * m0.alpha_sn_deg;
      c.cn = s * (cn.lookup_positive(a0n, As, Bs) * pg * (ms.cn_stall / m0.cn_stall));
      c.cd = ref_c81(st.cd, a_deg, M);
      double sa, ca;
      ref_sin_cos(a, sa, ca);
      c.cl = (c.cn - c.cd * sa) / ca;
      c.region_cn = Region::Unsteady;
    }
    if (un_m) {
      const double a0m = aa / ms.alpha_sm_deg * m0.alpha_sm_deg;
      c.cm = s * (cm.lookup_positive(a0m, As, Bs) * pg);
      c.region_cm = Region::Unsteady;
    }
    return c;
  }
};

bool same_bits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }
bool same(const SectionCoeffs& x, const SectionCoeffs& y) {
  return same_bits(x.cn, y.cn) && same_bits(x.cm, y.cm) && same_bits(x.cl, y.cl) && same_bits(x.cd, y.cd) &&
         same_bits(x.A, y.A) && same_bits(x.B, y.B) && x.region_cn == y.region_cn && x.region_cm == y.region_cm;
}
std::string show(const SectionCoeffs& c) {
  return fmt::format("cn {:.17g} cm {:.17g} cl {:.17g} cd {:.17g} A {:.17g} B {:.17g} regions {}/{}", c.cn, c.cm,
                     c.cl, c.cd, c.A, c.B, static_cast<int>(c.region_cn), static_cast<int>(c.region_cm));
}

// The dense grid: alpha (deg) on every integer and between them out to +-100 deg plus wrapped
// and reversed angles; A and B on and between the table nodes and beyond them; M on and
// between the Table IV rows, at the limits M1 = 0.5 and M2 = 0.85 and above them.
std::vector<double> alphas_deg() {
  std::vector<double> v;
  for (int k = -100; k <= 100; ++k) {
    v.push_back(k);
    v.push_back(k + 0.37);
  }
  for (double x : {-179.5, -135.0, 135.0, 179.9, 190.0, 270.0, -200.0, 400.0, 40.0 + 1e-9, -27.0, 13.5, -6.5})
    v.push_back(x);
  return v;
}
const std::vector<double> kA = {-0.07, -0.04, -0.03, -0.01, -0.002, 0.0, 0.004, 0.01, 0.025, 0.033, 0.04, 0.06};
const std::vector<double> kB = {-0.02, -0.01, -0.0055, -0.004, -0.001, 0.0, 0.0007, 0.001, 0.005, 0.007, 0.01, 0.015};
const std::vector<double> kM = {0.0, 0.1, 0.2, 0.25, 0.3, 0.4, 0.45, 0.5, 0.5000001, 0.6, 0.73, 0.8, 0.85, 0.86, 0.95};

std::shared_ptr<const C81Table> builtin() {
  return std::shared_ptr<const C81Table>(&builtin_naca0012(), [](const C81Table*) {});
}

SectionInput make_input(double a_deg, double A, double B, double M, int variant) {
  SectionInput in;
  in.mach = M;
  in.U = std::max(M, 0.05) * units::a_sea_level;
  in.chord = 0.46;
  const double hc = in.chord / (2 * in.U);
  in.alpha = a_deg * units::deg;
  in.alpha_dot = A / hc;
  in.alpha_ddot = B / (hc * hc);
  if (variant == 1) {  // plunge and pitch given apart (the rotor's inputs)
    in.alpha_34 = in.alpha + 0.3 * A;
    in.pitch_rate = 0.7 * in.alpha_dot;
    in.pitch_accel = 1.3 * in.alpha_ddot;
  }
  return in;
}

}  // namespace

TEST(UacFastPath, EqualsTheReferenceBitForBitInEveryRegion) {
  const auto steady = builtin();
  const auto as = alphas_deg();
  // Both alpha_sm columns, with and without the Prandtl-Glauert drop; and M1 > M2 (a user's
  // choice), the only way to reach C_n unsteady with C_m steady (alpha_sm >= alpha_sn in Table IV).
  std::vector<UacOptions> configs;
  for (AlphaSmColumn col : {AlphaSmColumn::Original, AlphaSmColumn::Revised})
    for (bool drop : {false, true}) {
      UacOptions o;
      o.alpha_sm = col;
      o.drop_prandtl_glauert_negative_A = drop;
      configs.push_back(o);
    }
  UacOptions swapped;
  swapped.mach_limit_above_stall = 0.85;
  swapped.mach_limit_below_stall = 0.5;
  configs.push_back(swapped);
  std::map<std::pair<Region, Region>, long> regions;
  {
    for (const UacOptions& o : configs) {
      const UacModel m(steady, o);
      const RefUac ref(*steady, uac_data(), o);
      long n = 0, bad = 0;
      for (double M : kM)
        for (double a : as)
          for (double A : kA)
            for (double B : kB)
              for (int variant : {0, 1}) {
                if (variant == 1 && (B != 0.001 && B != -0.02)) continue;  // a subset is enough for the plunge inputs
                const SectionInput in = make_input(a, A, B, M, variant);
                const SectionCoeffs got = m.step(in, {});
                const SectionCoeffs want = ref.step(in);
                ++n;
                ++regions[{want.region_cn, want.region_cm}];
                if (!same(got, want) && bad++ < 5)
                  ADD_FAILURE() << fmt::format("alpha {} deg, A {}, B {}, M {}, variant {}:\n  got  {}\n  want {}", a, A,
                                               B, M, variant, show(got), show(want));
              }
      EXPECT_EQ(bad, 0) << "of " << n << " evaluations";
    }
  }
  // Every region was exercised: scaled unsteady, steady + quasi-steady, reversed flow, and
  // both mixed regions (C_n unsteady with C_m steady, and the converse).
  EXPECT_GT((regions[{Region::Unsteady, Region::Unsteady}]), 1000);
  EXPECT_GT((regions[{Region::Steady, Region::Steady}]), 1000);
  EXPECT_GT((regions[{Region::Reversed, Region::Reversed}]), 100);
  EXPECT_GT((regions[{Region::Steady, Region::Unsteady}]), 100);
  EXPECT_GT((regions[{Region::Unsteady, Region::Steady}]), 10);
}

// step_batch and step_batch_perturbed_b take the sections four at a time through vector lanes
// (lanes in other regions by the scalar path, the remainder of the batch too): every lane equal
// to the reference, with and without the Prandtl-Glauert drop (a per-lane select) and with the
// revised alpha_sm column.
TEST(UacFastPath, BatchedCallsEqualTheReferenceBitForBit) {
  for (int config = 0; config < 3; ++config) {
  UacOptions opt;
  opt.drop_prandtl_glauert_negative_A = config == 1;
  if (config == 2) opt.alpha_sm = AlphaSmColumn::Revised;
  const auto steady = builtin();
  const UacModel m(steady, opt);
  const RefUac ref(*steady, uac_data(), opt);
  const auto as = alphas_deg();
  const std::size_t n = as.size();
  std::vector<double> al(n), a34(n), ad(n), add(n), U(n), M(n), c(n), pr(n), pa(n), dadd(n);
  std::vector<double> o[3][6];
  std::vector<Region> rn[3], rm[3];
  for (auto& oo : o)
    for (auto& v : oo) v.assign(n, 0.0);
  for (int k = 0; k < 3; ++k) {
    rn[k].assign(n, Region::Steady);
    rm[k].assign(n, Region::Steady);
  }
  std::vector<SectionInput> ins(n);
  for (std::size_t i = 0; i < n; ++i) {
    const SectionInput in = make_input(as[i], kA[i % kA.size()], kB[(i / 3) % kB.size()], kM[i % kM.size()],
                                       static_cast<int>(i % 2));
    ins[i] = in;
    al[i] = in.alpha;
    a34[i] = in.alpha_34;
    ad[i] = in.alpha_dot;
    add[i] = in.alpha_ddot;
    U[i] = in.U;
    M[i] = in.mach;
    c[i] = in.chord;
    pr[i] = in.pitch_rate;
    pa[i] = in.pitch_accel;
    dadd[i] = 0.002 / std::pow(in.chord / (2 * in.U), 2);  // a B step of 0.002
  }
  const SectionBatch b{n, al.data(), a34.data(), ad.data(), add.data(), U.data(), M.data(), c.data(),
                       pr.data(), pa.data(), 0.0};
  auto out = [&](int k) {
    return CoeffBatch{o[k][0].data(), o[k][1].data(), o[k][2].data(), o[k][3].data(),
                      o[k][4].data(), o[k][5].data(), rn[k].data(), rm[k].data()};
  };
  const SectionModel& sm = m;
  sm.step_batch(b, {}, out(0));
  sm.step_batch_perturbed_b(b, {}, dadd.data(), out(1), out(2), {});
  long bad = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      SectionInput in = ins[i];
      if (k == 1) in.alpha_ddot = ins[i].alpha_ddot + dadd[i];
      if (k == 2) in.alpha_ddot = ins[i].alpha_ddot - dadd[i];
      const SectionCoeffs want = ref.step(in);
      const SectionCoeffs got{o[k][0][i], o[k][1][i], o[k][2][i], o[k][3][i], rn[k][i], rm[k][i], o[k][4][i], o[k][5][i]};
      if (!same(got, want) && bad++ < 5)
        ADD_FAILURE() << fmt::format("config {}, section {} (alpha {} deg), call {}:\n  got  {}\n  want {}", config, i,
                                     as[i], k, show(got), show(want));
    }
  EXPECT_EQ(bad, 0) << "config " << config;
  }
}

// The packed cells (the 8 corners of a Table I/II cell together) against the table's own
// trilinear lookup: the same operations on the same values, so equal bit for bit, on and
// between the nodes and beyond every edge (clamped corner values).
TEST(UacFastPath, PackedCellsEqualTheTableLookupBitForBit) {
  long n = 0, bad = 0;
  for (const UacTable* t : {&uac_data().cn, &uac_data().cm}) {
    const UacCellTable cells(*t);
    std::vector<double> as;
    for (int k = -2; k <= 2 * static_cast<int>(t->alpha_max_deg()) + 4; ++k) as.push_back(0.5 * k + 0.013 * (k % 3));
    as.push_back(t->alpha_max_deg());
    std::vector<double> Av = {-0.05, 0.05}, Bv = {-0.03, 0.03};
    for (std::size_t i = 0; i < t->a_values().size(); ++i) {
      Av.push_back(t->a_values()[i]);
      if (i + 1 < t->a_values().size()) Av.push_back(0.3 * t->a_values()[i] + 0.7 * t->a_values()[i + 1]);
    }
    for (std::size_t i = 0; i < t->b_values().size(); ++i) {
      Bv.push_back(t->b_values()[i]);
      if (i + 1 < t->b_values().size()) Bv.push_back(0.6 * t->b_values()[i] + 0.4 * t->b_values()[i + 1]);
    }
    for (double a : as)
      for (double A : Av)
        for (double B : Bv) {
          const double want = t->lookup_positive(a, t->bracket_A(A), t->bracket_B(B));
          const double got = cells.lookup_positive(a, cells.bracket_A(A), cells.bracket_B(B));
          ++n;
          if (!same_bits(got, want) && bad++ < 5)
            ADD_FAILURE() << fmt::format("{}: alpha {}, A {}, B {}: got {:.17g}, want {:.17g}", t->coefficient(), a, A,
                                         B, got, want);
        }
  }
  EXPECT_EQ(bad, 0) << "of " << n << " lookups";
  EXPECT_GT(n, 5000);
}
