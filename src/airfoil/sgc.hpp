#pragma once
// Sheng–Galbraith–Coton low-Mach dynamic-stall model (`sgc`) behind the SectionModel interface.
//
// Sheng, W., Galbraith, R.A.McD. & Coton, F.N., "A new stall-onset criterion for low speed
// dynamic-stall", J. Solar Energy Eng. 128:461 (2006) ("SGC06"), and "A modified dynamic stall
// model for low Mach numbers", J. Solar Energy Eng. 130:031013 (2008) ("SGC08"): the
// Leishman–Beddoes model with its C_n1 onset criterion (a compressible-flow construction)
// replaced by a criterion in a lagged incidence alpha' and a reduced pitch rate r, and the
// trailing-edge separation point taken at alpha'. Everything else -- the indicial attached
// flow, the static-table separation point and centre of pressure, the vortex lift and its
// convection, the modified time constants and the chord force -- is lb89's (composition: the
// model is a LeishmanBeddoes89 run with an IncidenceOnsetLaw). docs/dynamic_stall.md, "sgc",
// lists the equations and which details come from where.
//
// Immutable after construction; all memory of the flow is in the caller's state span.
#include <array>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "airfoil/c81.hpp"
#include "airfoil/leishman_beddoes89.hpp"
#include "airfoil/section_model.hpp"

namespace stallflutter::airfoil {

/// One Mach column of the published NACA 0012 onset constants of dos Santos & Marques (2021),
/// J. Fluids Struct. 106:103375, fitted by them to the Glasgow data (the SGC06 criterion).
struct SgcTableRow {
  double mach;       ///< Mach number
  double alpha_ds0;  ///< critical angle at r >= r0, deg
  double alpha_ss;   ///< static-stall angle, deg
  double r0;         ///< reduced pitch rate where alpha_cr reaches alpha_ds0, [-]
  double Talpha;     ///< incidence-lag time constant, semichords
};

/// dos Santos & Marques (2021) NACA 0012, M = 0.035 ... 0.3 (held constant outside that range).
const std::array<SgcTableRow, 7>& sgc_dsm2021_table();
/// That table interpolated linearly in M, held at the end columns.
SgcTableRow sgc_dsm2021_at(double mach);

/// Options of the sgc model. NaN in alpha_ds0, r0, Talpha = the dos Santos & Marques (2021)
/// value at the section Mach number; a finite value replaces it at every Mach number.
struct SgcOptions {
  static constexpr double kTable = std::numeric_limits<double>::quiet_NaN();
  /// Where alpha_ss comes from.
  enum class AlphaSs : int {
    StaticTable = 0,  ///< the static table's stall angle at the Mach number (moment break; default)
    Published = 1,    ///< the dos Santos & Marques (2021) column
    Value = 2,        ///< alpha_ss_deg at every Mach number
  };
  double alpha_ds0 = kTable;  ///< critical angle at r >= r0, deg
  double r0 = kTable;         ///< reduced pitch rate c alpha_dot/(2U) where alpha_cr reaches alpha_ds0, [-]
  double Talpha = kTable;     ///< time constant of the incidence lag alpha' = alpha - D_alpha, semichords
  AlphaSs alpha_ss = AlphaSs::StaticTable;  ///< source of the static-stall angle
  double alpha_ss_deg = 0;    ///< static-stall angle when alpha_ss == Value, deg
  /// The lb89 machinery (indicial constants, T_p, T_f, T_v, T_vl, D_f, modified time constants,
  /// static-data processing, hand-over); always with the static-table separated flow.
  LB89Options lb;

  /// Throws InputError naming `prefix`.key (e.g. "aero.sgc.r0"), the value and the range.
  void validate(const std::string& prefix = "sgc") const;
};

/// Sheng–Galbraith–Coton low-Mach model, name() == "sgc". State: lb89's 24 doubles, the
/// incidence deficiency D_alpha (slot LeishmanBeddoes89::kDAlpha, rad), then lb89's memo of the
/// step quantities (lbattached::cache).
class SgcModel final : public SectionModel {
 public:
  explicit SgcModel(std::shared_ptr<const C81Table> static_data, SgcOptions options = {});

  std::string_view name() const override { return "sgc"; }
  std::size_t state_size() const override { return core_->state_size(); }
  void init(const SectionInput& in, std::span<double> state) const override { core_->init(in, state); }
  SectionCoeffs step(const SectionInput& in, std::span<double> state) const override { return core_->step(in, state); }
  void step_batch(const SectionBatch& in, std::span<double> state, const CoeffBatch& out) const override {
    core_->step_batch(in, state, out);
  }
  void step_batch_perturbed_b(const SectionBatch& in, std::span<const double> state, const double* d_alpha_ddot,
                              const CoeffBatch& plus, const CoeffBatch& minus,
                              std::span<double> scratch) const override {
    core_->step_batch_perturbed_b(in, state, d_alpha_ddot, plus, minus, scratch);
  }

  const SgcOptions& options() const { return opt_; }
  /// Constants in effect at one Mach number (the onset fields are filled).
  LB89MachConstants constants_at(double mach) const { return core_->constants_at(mach); }
  /// The static separation point f(alpha) in effect at (alpha, M).
  double f_static(double alpha, double mach) const { return core_->f_static(alpha, mach); }
  /// The lagged incidence alpha' of a state, rad.
  static double alpha_lagged(std::span<const double> s) {
    return s[LeishmanBeddoes89::kAlpha] - s[LeishmanBeddoes89::kDAlpha];
  }
  /// The vortex time tau_v of a state (> 0 from the stall onset), semichords.
  static double tau_v(std::span<const double> s) { return s[LeishmanBeddoes89::kTauV]; }

 private:
  SgcOptions opt_;
  std::unique_ptr<const LeishmanBeddoes89> core_;
};

}  // namespace stallflutter::airfoil
