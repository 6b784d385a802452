#pragma once
// Deep-stall Leishman–Beddoes model (`lb89`) behind the SectionModel interface.
//
// Leishman, J.G. & Beddoes, T.S., "A Semi-Empirical Model for Dynamic Stall", JAHS 34(3), 1989
// ("LB89"), with the Mach-dependent constants of its Table 1 for the NACA 0012, in the
// discrete-time form of the paper: attached flow by compressible indicial functions,
// trailing-edge separation by a Kirchhoff flow with a lagged separation point, and the
// leading-edge (dynamic-stall) vortex with its convection over the chord, secondary vortex
// shedding, reattachment and the chord-force loss in stall. docs/leishman_beddoes.md and
// docs/dynamic_stall.md list every equation with its source.
//
// Differences from the project's first L–B model (`lb`, kept unchanged): constants and time
// constants depend on the Mach number (LB89 Table 1); the separation point and the centre of
// pressure come by default from LB89's exponential fits (Eqs. 14-15, 19) instead of the
// inversion of the static table; the vortex centre of pressure is LB89 Eq. 23; the chord
// force drops in stall (LB89 Eq. 20 with D_f); the pitch rate is taken from the 3/4-chord
// angle (q = 2 (alpha_34 - alpha)), so plunge (alpha_34 = alpha) carries no pitch-rate terms.
//
// Immutable after construction; all memory of the flow is in the caller's state span.
#include <array>
#include <cstddef>
#include <functional>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "airfoil/c81.hpp"
#include "airfoil/lb_attached.hpp"
#include "airfoil/section_model.hpp"

namespace stallflutter::airfoil {

/// Which constants describe the separated flow.
enum class LB89Constants : int {
  Published = 0,    ///< LB89 Table 1 (NACA 0012) throughout: f(alpha) exponential fit, K0..K2, C_N1
  StaticTable = 1,  ///< f(alpha), C_n1 and the centre of pressure from the airfoil's static table by
                    ///< LB89's procedure (Kirchhoff inversion, C_N1 at the static stall, cp(f));
                    ///< time constants and D_f from LB89 Table 1 -- the default
};

/// One column of LB89 Table 1 (NACA 0012): the published constants at one Mach number.
struct LB89TableRow {
  double mach;   ///< Mach number
  double alpha1; ///< angle where f = 0.7, deg
  double S1;     ///< f(alpha) shape below alpha1, deg
  double S2;     ///< f(alpha) shape above alpha1, deg
  double K0;     ///< aerodynamic-centre offset ahead of c/4, chord fraction
  double K1;     ///< centre-of-pressure shift with separation, chord fraction
  double K2;     ///< moment-break shape, chord fraction
  double cn1;    ///< critical C_n' for leading-edge separation, [-]
  double Tp;     ///< pressure lag, semichords
  double Tf;     ///< boundary-layer (separation-point) lag, semichords
  double Tv;     ///< vortex-lift decay, semichords
  double Tvl;    ///< vortex transit over the chord, semichords
  double Df;     ///< chord-force loss exponent in stall, [-]
};

/// LB89 Table 1 for the NACA 0012, M = 0.3 ... 0.8 (held constant outside that range).
const std::array<LB89TableRow, 7>& lb89_table1();

/// Options of the lb89 model. Every scalar set to NaN takes the LB89 Table 1 value at the
/// section Mach number; a finite value overrides it at every Mach number.
struct LB89Options {
  LB89Constants constants = LB89Constants::StaticTable;  ///< separated-flow description
  // Indicial circulatory response (Beddoes' two-pole fit, LB89 Eq. 2) and the pitch-rate
  // moment lag (PHA, A5 = 1); non-dimensional times in semichords s = 2Ut/c.
  double A1 = 0.3, b1 = 0.14;   ///< first pole: amplitude [-], rate [1/semichord]
  double A2 = 0.7, b2 = 0.53;   ///< second pole: amplitude [-], rate [1/semichord]
  double b5 = 5.0;              ///< pitch-rate circulatory moment lag rate [1/semichord]
  static constexpr double kTable = std::numeric_limits<double>::quiet_NaN();
  double Tp = kTable;           ///< pressure lag, semichords
  double Tf = kTable;           ///< separation-point lag, semichords
  double Tv = kTable;           ///< vortex-lift decay, semichords
  double Tvl = kTable;          ///< vortex transit time, semichords
  double Df = kTable;           ///< chord-force loss exponent in stall, [-]
  double cn1 = kTable;          ///< critical C_n' (positive stall; negative side -cn1), [-]
  double alpha1 = kTable;       ///< f = 0.7 angle, deg (Published constants only)
  double S1 = kTable, S2 = kTable;  ///< f(alpha) shape, deg (Published constants only)
  double K0 = kTable, K1 = kTable, K2 = kTable;  ///< centre-of-pressure fit (Published only)
  double m = 2.0;               ///< exponent of the moment-break term sin(pi f^m) (LB89 Eq. 19)
  double eta = 0.95;            ///< chord-force recovery factor (LB89 Eq. 20)
  double xv_max = 0.2;          ///< vortex centre-of-pressure travel factor: x_v = xv_max (1 - cos(pi tau/T_vl)) (LB89 Eq. 23)
  // Modified time constants (LB89 "dynamic stall" section).
  double tf_shedding = 0.5;     ///< T_f factor while the vortex sheds, T_vl < tau_v <= 2 T_vl
  double tv_shedding = 0.5;     ///< T_v factor once the vortex has passed the trailing edge
  double tf_reattach = 1.5;     ///< T_f factor during reattachment (C_n' < C_n1, f' > f'')
  double tau_v_reset = 2.0;     ///< secondary vortex: a new cycle begins at tau_v = tau_v_reset * T_vl
                                ///< while C_n' > C_n1
  // Static-data processing (as `lb`).
  double fit_alpha_max = 6.0;   ///< |alpha| range of the C_nalpha, alpha0 fit, deg
  double cm_break = 0.02;       ///< moment departure marking static stall (StaticTable C_n1), [-]
  double handover_start = 30.0; ///< |alpha| (deg) where blending to the static table begins
  double handover_end = 40.0;   ///< |alpha| (deg) beyond which the static table alone is used
  double mach_step = 0.025;     ///< Mach grid of the precomputed tables
  double mach_max = 0.95;       ///< last Mach number of the grid (inputs above are clamped)
  double alpha_step = 0.25;     ///< alpha grid of the f and chord-force tables, deg
  double alpha_table = 60.0;    ///< tables span |alpha| <= alpha_table, deg

  /// Throws InputError naming `prefix`.key (e.g. "aero.lb89.Tf"), the value and the range.
  void validate(const std::string& prefix = "lb89") const;
};

/// An alternative stall-onset law in lagged incidence, given per Mach number: the
/// Sheng-Galbraith-Coton criterion that the `sgc` model (sgc.hpp) runs on lb89's machinery.
/// With it, the state has one more slot (the incidence deficiency D_alpha), the separation
/// point is f' = f(alpha') and leading-edge separation starts when alpha' passes alpha_cr(r)
/// (sgc.hpp gives the equations and their sources). Absent in lb89 itself.
struct IncidenceOnset {
  double alpha_ds0 = 0;  ///< critical angle at reduced pitch rates r >= r0, rad (positive stall; mirrored about alpha0)
  double r0 = 0;         ///< reduced pitch rate c alpha_dot/(2U) above which alpha_cr = alpha_ds0, [-]
  double Talpha = 0;     ///< time constant of the incidence lag, semichords
  double alpha_ss = std::numeric_limits<double>::quiet_NaN();  ///< static-stall angle, rad; NaN: from the static table (moment break)
};
using IncidenceOnsetLaw = std::function<IncidenceOnset(double mach)>;

/// Constants in effect at one Mach number (tests, docs).
struct LB89MachConstants {
  double mach = 0;
  double cn_alpha = 0, alpha0 = 0, cm0 = 0, cd0 = 0;  ///< 1/rad, rad, -, -
  double cn1_pos = 0, cn1_neg = 0;                    ///< critical C_n', positive / negative stall
  double Tp = 0, Tf = 0, Tv = 0, Tvl = 0, Df = 0;     ///< semichords; D_f [-]
  // Incidence onset law only (zero in lb89):
  double alpha_ss_pos = 0, alpha_ss_neg = 0;          ///< static-stall angles, positive / negative side, rad
  double alpha_ds0_pos = 0, alpha_ds0_neg = 0;        ///< critical angles at r >= r0, rad
  double r0 = 0, Talpha = 0;                          ///< [-]; semichords
};

/// Deep-stall Leishman–Beddoes model, name() == "lb89".
class LeishmanBeddoes89 final : public SectionModel {
 public:
  /// State layout (doubles): see docs/leishman_beddoes.md, "lb89 state".
  using Slot = lbattached::Slot;  // the state layout shared with lb (lb_attached.hpp)
  using enum lbattached::Slot;

  /// Slot of the incidence deficiency D_alpha (rad) when an IncidenceOnsetLaw is given.
  static constexpr std::size_t kDAlpha = kStateSize;

  explicit LeishmanBeddoes89(std::shared_ptr<const C81Table> static_data, LB89Options options = {},
                             IncidenceOnsetLaw onset = {});

  std::string_view name() const override { return "lb89"; }
  /// The model's slots, then the memo of the step quantities of (M, c/U, dt)
  /// (lbattached::cache, lb_attached.hpp), which changes the work of a step, never its results.
  std::size_t state_size() const override { return memo_offset() + lbattached::cache::kSize; }
  void init(const SectionInput& in, std::span<double> state) const override;
  SectionCoeffs step(const SectionInput& in, std::span<double> state) const override;
  /// One call for the batch: step() per section without a virtual call each.
  void step_batch(const SectionBatch& in, std::span<double> state, const CoeffBatch& out) const override;
  /// As the default, but where the coefficients cannot depend on alpha_ddot (below
  /// handover_start: alpha_ddot enters only the static table's quasi-steady terms and B), the
  /// `minus` step is the `plus` one with its own B.
  void step_batch_perturbed_b(const SectionBatch& in, std::span<const double> state, const double* d_alpha_ddot,
                              const CoeffBatch& plus, const CoeffBatch& minus,
                              std::span<double> scratch) const override;

  const LB89Options& options() const { return opt_; }
  LB89MachConstants constants_at(double mach) const;
  /// The static separation point f(alpha) in effect at (alpha, M).
  double f_static(double alpha, double mach) const;
  static double cn_prime(std::span<const double> s) { return s[kCnP] - s[kDp]; }
  static double f_lagged(std::span<const double> s) { return s[kFp] - s[kDf]; }

 private:
  /// First slot of the memo: after kStateSize and, with an onset law, kDAlpha.
  std::size_t memo_offset() const { return incidence_ ? kStateSize + 1 : kStateSize; }
  static constexpr int kCpLevels = 40;
  // The scalars of a Mach row that at_mach interpolates, contiguous (an even number of
  // doubles), so that the interpolation runs two at a time.
  struct MachScalars {
    double cn_alpha = 0, alpha0 = 0, cm0 = 0, cd0 = 0, cn1_pos = 0, cn1_neg = 0;  // 1/rad, rad, -, -, -, -
    double itp = 0, itf = 0, itv = 0, ivl = 0, Df = 0, Tvl = 0;  // inverses of the time constants; D_f; T_vl
    double ass_pos = 0, ass_neg = 0;  // static-table stall angles for the incidence onset law, rad
  };
  struct Row : MachScalars {
    std::vector<double> f;                     // static separation point on the alpha grid
    std::vector<double> cc_d;                  // static-table chord-force correction (StaticTable)
    lbstatic::CpTable cp_pos{}, cp_neg{};  // centre of pressure vs f = 0, 0.025, ..., 1
  };
  // The incidence onset law's constants at M = j * kOnsetMachStep (fine enough that the columns
  // of a published table at 0.001 spacing are nodes): alpha_ds0 (rad), 1/r0, 1/T_alpha, alpha_ss
  // (rad; NaN: the static table's, Row::ass_*).
  static constexpr double kOnsetMachStep = 0.001;
  struct OnsetNode { double ads, ir0, ita, ass; };
  struct OnsetAt { double ass_pos, ass_neg, ads_pos, ads_neg, ir0, ita; };
  struct Interp;
  OnsetAt onset_at(const Interp& m, double mach) const;
  void build_row(Row& row, double mach) const;
  Interp at_mach(double mach) const;
  void at_mach(double mach, Interp& m) const;  // at_mach(mach) into m
  double table1(const std::vector<double> Row::*arr, const Interp& m, double alpha) const;
  double cp_of_f(const Interp& m, double f, bool positive) const;
  void settle(const SectionInput& in, double alpha, std::span<double> s) const;
  // The loads of state s; `given`: attached_loads(s, ...) as the step computed them.
  SectionCoeffs output(const SectionInput& in, std::span<const double> s, const Interp& m,
                       const lbattached::AttachedLoads* given = nullptr) const;
  // step() after its input checks, with the Mach-interpolated constants m = at_mach(in.mach) and,
  // with the incidence law, *on = onset_at(m, in.mach) (null: computed here).
  SectionCoeffs step_at(const SectionInput& in, std::span<double> s, const Interp& m, const OnsetAt* on) const;
  // at_mach (m[l]) and, with the incidence law, onset_at (on[l]) for the stations i0 + l,
  // l < nl, of a batch that are in at_mach's domain 0 <= M < 1 (prefill_memos asks for no other).
  void constants_at(const SectionBatch& in, std::size_t i0, std::size_t nl, Interp* m, OnsetAt* on) const;
  // step() of a batch station with its constants_at: step_at after the input checks pass.
  SectionCoeffs step_with(const SectionInput& in, std::span<double> s, const Interp& m, const OnsetAt& on) const;
  // The memo's lag rates at m (and on, with the incidence law).
  lbattached::cache::LagRates lag_rates(const Interp& m, const OnsetAt& on) const;
  SectionCoeffs static_coeffs(const SectionInput& in, Region region) const;

  std::shared_ptr<const C81Table> table_;
  LB89Options opt_;
  IncidenceOnsetLaw onset_;  // empty in lb89
  bool incidence_ = false;   // onset_ given: the SGC onset and separation point
  std::vector<OnsetNode> onset_nodes_;
  std::vector<Row> rows_;
  double inv_mach_step_ = 0, inv_alpha_step_ = 0, alpha_lo_ = 0;
  std::size_t n_alpha_ = 0;
  double ho0_ = 0, ho1_ = 0;
  double if_shed_ = 1, iv_shed_ = 1, if_reattach_ = 1;  // 1/tf_shedding, 1/tv_shedding, 1/tf_reattach
  bool avx2_ = false;  // the CPU runs the AVX2 build of the four-lane memo fill
};

}  // namespace stallflutter::airfoil
