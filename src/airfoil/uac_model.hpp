#pragma once
// The UAC unsteady airfoil model of TR 70-2: Tables I and II looked up with (alpha, A, B),
// scaled to the section Mach number with Table IV (normal force: steps 1-7 and Eqs. 17-18;
// moment: steps 1-6 and Eq. 20), used where the report used them (Figure 31): below the
// steady stall angle up to M2, above it up to M1, with the stall angles alpha_sn(M) for C_n and
// alpha_sm(M) for C_m. Elsewhere, and always in reversed flow, steady tables with quasi-steady
// theory. Where the unsteady data are used, alpha is the quarter-chord angle and no
// quasi-steady damping moment is added (Appendix I); C_d is the steady table's at alpha and
// C_l = (C_n - C_d sin alpha) / cos alpha ("trigonometrically converted").
#include <memory>
#include <string>
#include <vector>

#include "airfoil/c81.hpp"
#include "airfoil/polar_lookup.hpp"
#include "airfoil/section_model.hpp"
#include "airfoil/uac_tables.hpp"

namespace stallflutter::airfoil {

struct UacOptions {
  double mach_limit_above_stall = 0.5;   ///< M1: scaled unsteady data above steady stall up to this M
  double mach_limit_below_stall = 0.85;  ///< M2: scaled unsteady data below steady stall up to this M
  AlphaSmColumn alpha_sm = AlphaSmColumn::Original;  ///< Table IV moment-stall column (report studies: original)
  bool drop_prandtl_glauert_negative_A = false;  ///< Figure 32 option: no 1/sqrt(1-M^2) where A < 0
  /// Beyond the tables' 27 deg the report used the corner values; above this angle (deg) the
  /// steady tables take over so that C_l = (C_n - C_d sin a)/cos a stays well conditioned.
  double alpha_max_unsteady_deg = 40.0;

  /// True when the options are usable; otherwise `why` says which field and why.
  bool IsValid(std::string* why = nullptr) const;
};

/// Scaled unsteady values of Tables I and II at (alpha, A, B, M) without any region logic
/// (the raw report procedure). alpha in rad (any sign: odd symmetry).
struct UacScaled {
  double cn;  ///< (C_n)_{sigma_n, M}, Eq. (18)
  double cm;  ///< (C_m,c/4)_{sigma_m, M}, Eq. (20)
};
UacScaled uac_scaled(const UacData& data, double alpha_rad, double A, double B, double mach,
                     AlphaSmColumn col, bool drop_pg_negative_A = false);

class UacModel final : public SectionModel {
 public:
  /// `steady`: the steady table used outside the unsteady regions (and for C_d everywhere);
  /// `unsteady`: the airfoil's unsteady tables in the report's form (read_unsteady_table), or
  /// null for the report's NACA 0012 Tables I, II and IV.
  explicit UacModel(std::shared_ptr<const C81Table> steady, UacOptions options = {},
                    std::shared_ptr<const UacData> unsteady = nullptr);
  std::string_view name() const override { return "uac"; }
  SectionCoeffs step(const SectionInput& in, std::span<double> state) const override;
  /// Stateless: the batch is step() per section with no virtual call between them (results
  /// identical to the per-section loop); the B-perturbed pair needs no state copies.
  void step_batch(const SectionBatch& in, std::span<double> state, const CoeffBatch& out) const override;
  void step_batch_perturbed_b(const SectionBatch& in, std::span<const double> state, const double* d_alpha_ddot,
                              const CoeffBatch& plus, const CoeffBatch& minus, std::span<double> scratch) const override;

  const UacOptions& options() const { return opt_; }
  const C81Table& steady_table() const { return *steady_; }
  const UacData& unsteady_tables() const { return *data_; }

 private:
  std::shared_ptr<const C81Table> steady_;
  PolarLookup lookup_;      // fast exact lookup in *steady_
  std::shared_ptr<const UacData> own_;  // a user's tables (null: the report's)
  const UacData* data_;
  UacOptions opt_;
  MachScaling scaling_m0_;  // Table IV at M = 0 for the selected alpha_sm column
  GridBracket mach_bracket_;       // Table IV Mach grid (a copy of data_->scaling.mach_bracket)
  std::vector<MachScaling> iv_;    // Table IV rows with the selected alpha_sm column
  UacCellTable cn_cells_, cm_cells_;  // Tables I and II with each cell's 8 corners together
  bool lanes_ = false;             // batches go through evaluate_lanes4 (the CPU has AVX2)

  MachScaling scaling_at(double mach) const;
  /// The evaluation of n <= 2 inputs that differ only in alpha_ddot (in.alpha_ddot replaced by
  /// alpha_ddot[k]): what depends on alpha, A and M alone is done once.
  void evaluate_n(const SectionInput& in, const double* alpha_ddot, int n, SectionCoeffs* out) const;
  /// Sections i0 .. i0+3 of a batch, four at a time in the lanes of vector registers, for the
  /// ones in the scaled-unsteady region of both C_n and C_m (the rotor's usual case); nb = 1 or 2
  /// sets of alpha_ddot (add[k][l], lane l) written to out[k]. The other lanes are evaluated by
  /// evaluate_n. The same operations in the same order as evaluate_n in every lane. Used by the
  /// batch calls where it pays (lanes_); they are the scalar loop otherwise.
  void evaluate_lanes4(const SectionBatch& in, std::size_t i0, const double (*add)[4], int nb,
                       const CoeffBatch* out) const;
};

}  // namespace stallflutter::airfoil
