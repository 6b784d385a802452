#pragma once
// The UAC unsteady NACA 0012 data of TR 70-2 at M = 0: Table I (normal force C_n) and
// Table II (quarter-chord pitching moment C_m), functions of the instantaneous angle of
// attack alpha, the angular-velocity parameter A = c alpha_dot / 2U (Eq. 12) and the
// angular-acceleration parameter B = (c/2U)^2 alpha_ddot (Eq. 13); and Table IV, the
// scaling parameters for Mach number (Eqs. 17-20).
//
// Lookup is multilinear in (alpha, A, B); outside the tabulated range the corner (clamped)
// values are used, as the report's program did (text under Figure 13); negative alpha by
// the odd symmetry of the symmetric airfoil, C(-alpha, -A, -B) = -C(alpha, A, B).
// The data files (data/tr70-2/*.csv) are produced from the report text by
// tools/parse_tr70_tables.py with the corrections of docs/tables_transcription.md.
#include <algorithm>
#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace stallflutter::airfoil {

/// O(1) bracketing on a small non-uniform grid: a bucket index no coarser than the smallest
/// interval gives the interval directly (one comparison to step into the next).
class GridBracket {
 public:
  GridBracket() = default;
  explicit GridBracket(const std::vector<double>& nodes);
  struct At {
    int i;     ///< interval index: nodes[i] <= v <= nodes[i+1]
    double t;  ///< fraction in [0, 1] (values outside the grid are clamped: corner values)
  };
  At operator()(double v) const {
    if (v <= x0_) return {0, 0.0};
    if (v >= xn_) return {n_ - 2, 1.0};
    int i = bucket_[static_cast<std::size_t>((v - x0_) * inv_h_)];
    if (i < n_ - 2 && x_[i + 1] <= v) ++i;
    return {i, (v - x_[i]) * inv_dx_[i]};
  }

 private:
  std::vector<double> x_;
  double x0_ = 0.0, xn_ = 0.0;  // x_.front(), x_.back()
  std::vector<double> inv_dx_;  // 1 / (x[i+1] - x[i])
  std::vector<int> bucket_;
  double inv_h_ = 1.0;
  int n_ = 0;
};

/// One coefficient tabulated over (alpha, B, A) at M = 0, resampled to a uniform 1-degree
/// alpha grid 0..alpha_max (exact: the report's alpha nodes are a subset of the integers,
/// so linear interpolation on the resampled grid reproduces the original piecewise-linear
/// function).
class UacTable {
 public:
  /// Parses CSV text with header "alpha_deg,B,A,<name>" (complete grid required).
  /// `source` names the data in errors; `line_offset` is added to the line numbers reported
  /// (the CSV is a section of a larger file).
  static UacTable parse(std::string_view csv, const std::string& source, int line_offset = 0);

  /// Trilinear value at alpha (deg, >= 0 expected; clamped to [0, alpha_max]), A and B
  /// (clamped to their table ranges). No symmetry applied here.
  double lookup_positive(double alpha_deg, double A, double B) const;
  /// The same with the A and B brackets already found (they depend only on the grids).
  double lookup_positive(double alpha_deg, GridBracket::At a_at, GridBracket::At b_at) const;
  GridBracket::At bracket_A(double A) const { return bracket_a_(A); }
  GridBracket::At bracket_B(double B) const { return bracket_b_(B); }
  /// Value with the odd symmetry C(-alpha, -A, -B) = -C(alpha, A, B) for alpha < 0.
  double lookup(double alpha_deg, double A, double B) const;

  /// The value stored at the report's grid node (alpha_deg must be a tabulated alpha).
  double node(double alpha_deg, double B, double A) const;

  const std::vector<double>& alpha_nodes_deg() const { return alpha_nodes_; }  ///< report's alpha nodes
  const std::vector<double>& a_values() const { return a_; }   ///< A grid, ascending
  const std::vector<double>& b_values() const { return b_; }   ///< B grid, ascending
  double alpha_max_deg() const { return alpha_max_; }
  const std::string& source() const { return source_; }
  const std::string& coefficient() const { return coefficient_; }  ///< the header's coefficient name (cn, cm)

 private:
  std::string source_;
  std::string coefficient_;
  std::vector<double> alpha_nodes_;  // the report's alpha nodes, deg
  std::vector<double> a_, b_;
  GridBracket bracket_a_, bracket_b_;
  double alpha_max_ = 0.0;
  int n_alpha_ = 0;                  // resampled 1-degree nodes 0..alpha_max
  std::vector<double> v_;            // [alpha][b][a], resampled
  std::size_t n_a_ = 0;              // a_.size(): stride of B in v_
  std::size_t n_ba_ = 0;             // b_.size() * a_.size(): stride of alpha in v_
  friend class UacCellTable;
  double at(int ia, int ib, int iaa) const { return v_[(static_cast<std::size_t>(ia) * b_.size() + ib) * a_.size() + iaa]; }
};

inline double UacTable::lookup_positive(double alpha_deg, GridBracket::At a_at, GridBracket::At b_at) const {
  const double a = std::clamp(alpha_deg, 0.0, alpha_max_);
  int ia = static_cast<int>(a);
  if (ia >= n_alpha_ - 1) ia = n_alpha_ - 2;
  const double ta = a - ia;
  const double tb = b_at.t, tA = a_at.t;
  // The 8 corners from one base pointer and the precomputed strides.
  const double* p = v_.data() + (static_cast<std::size_t>(ia) * n_ba_ + static_cast<std::size_t>(b_at.i) * n_a_ +
                                 static_cast<std::size_t>(a_at.i));
  const std::size_t sb = n_a_;
  auto bilin = [&](const double* q) {
    return (1 - tb) * ((1 - tA) * q[0] + tA * q[1]) + tb * ((1 - tA) * q[sb] + tA * q[sb + 1]);
  };
  return (1 - ta) * bilin(p) + ta * bilin(p + n_ba_);
}

/// A UacTable with the 8 corners of every (alpha, B, A) cell of the resampled grid stored
/// together (64 bytes, one cache line), so that a trilinear lookup is one contiguous read
/// instead of four pairs strided over the table. Built once from the table (the models do it
/// at construction); the same operations in the same order as UacTable::lookup_positive, so
/// the same values bit for bit. Cell layout, for the corner (alpha i + da, B j + db, A k + dA):
/// index 4 dA + 2 da + db, i.e. the four A-low corners, then the four A-high ones.
class UacCellTable {
 public:
  UacCellTable() = default;
  explicit UacCellTable(const UacTable& t);
  struct alignas(64) Cell {
    double v[8];  ///< corner values (layout above), coefficient units
  };
  /// UacTable::lookup_positive(alpha_deg, a_at, b_at) from the packed cells.
  double lookup_positive(double alpha_deg, GridBracket::At a_at, GridBracket::At b_at) const {
    return interpolate(cell(alpha_deg, a_at.i, b_at.i), frac(alpha_deg), a_at.t, b_at.t);
  }
  /// The cell holding alpha (deg, clamped to the table) and the A and B intervals.
  const Cell& cell(double alpha_deg, int iA, int iB) const {
    return cells_[(static_cast<std::size_t>(alpha_index(alpha_deg)) * n_b_ + static_cast<std::size_t>(iB)) * n_a_ +
                  static_cast<std::size_t>(iA)];
  }
  /// Fraction in the alpha interval of `cell` (the same clamping as UacTable).
  double frac(double alpha_deg) const {
    const double a = std::clamp(alpha_deg, 0.0, alpha_max_);
    return a - alpha_index(alpha_deg);
  }
  /// The trilinear value in a cell, as UacTable::lookup_positive forms it: A first, then B,
  /// then alpha. The corners are taken two at a time in the lanes of a vector register (the
  /// layout puts each lane pair next to each other); every lane does the scalar expression's
  /// products and sums, so the value is the same bit for bit.
  static double interpolate(const Cell& c, double ta, double tA, double tb) {
    typedef double v2 __attribute__((vector_size(16)));
    const double* q = c.v;
    v2 lo0, lo1, hi0, hi1;  // A-low and A-high corners: {(da 0, db 0), (0, 1)} and {(1, 0), (1, 1)}
    __builtin_memcpy(&lo0, q, sizeof lo0);
    __builtin_memcpy(&lo1, q + 2, sizeof lo1);
    __builtin_memcpy(&hi0, q + 4, sizeof hi0);
    __builtin_memcpy(&hi1, q + 6, sizeof hi1);
    const v2 wA0 = {1 - tA, 1 - tA}, wA1 = {tA, tA};
    const v2 r0 = wA0 * lo0 + wA1 * hi0;  // along A at alpha 0: {B 0, B 1}
    const v2 r1 = wA0 * lo1 + wA1 * hi1;  // along A at alpha 1
    const v2 b0 = {r0[0], r1[0]}, b1 = {r0[1], r1[1]};
    const v2 wb0 = {1 - tb, 1 - tb}, wb1 = {tb, tb};
    const v2 bl = wb0 * b0 + wb1 * b1;    // along B: {alpha 0, alpha 1}
    return (1 - ta) * bl[0] + ta * bl[1];
  }
  GridBracket::At bracket_A(double A) const { return bracket_a_(A); }
  GridBracket::At bracket_B(double B) const { return bracket_b_(B); }

 private:
  int alpha_index(double alpha_deg) const {
    const double a = std::clamp(alpha_deg, 0.0, alpha_max_);
    int ia = static_cast<int>(a);
    if (ia >= n_alpha_ - 1) ia = n_alpha_ - 2;
    return ia;
  }
  std::vector<Cell> cells_;      // [alpha interval][B interval][A interval]
  GridBracket bracket_a_, bracket_b_;
  double alpha_max_ = 0.0;       // deg
  int n_alpha_ = 0;              // resampled 1-degree nodes (cells: n_alpha_ - 1 intervals)
  std::size_t n_b_ = 0, n_a_ = 0;  // B and A intervals
};

/// Table IV: steady-state stall parameters vs Mach number used by the scaling.
struct MachScalingTable {
  std::vector<double> mach;              ///< Mach numbers, ascending
  std::vector<double> alpha_sn_deg;      ///< normal-force stall angle alpha_sn, deg
  std::vector<double> cn_stall;          ///< steady normal force at stall (C_n,STALL,SS)
  std::vector<double> alpha_sm_orig_deg; ///< original pitching-moment stall angle alpha_sm, deg
  std::vector<double> alpha_sm_rev_deg;  ///< revised alpha_sm, deg (Sikorsky correlation runs)
  GridBracket mach_bracket;              ///< O(1) interval search on `mach`

  /// Header "mach,alpha_sn_deg,cn_stall_ss,alpha_sm_original_deg,alpha_sm_revised_deg", or
  /// "mach,alpha_sn_deg,cn_stall_ss,alpha_sm_deg" (one moment-stall column, used for both).
  static MachScalingTable parse(std::string_view csv, const std::string& source, int line_offset = 0);
};

/// Which Table IV alpha_sm column the moment scaling uses.
enum class AlphaSmColumn { Original, Revised };

/// Table IV interpolated linearly in M (held constant beyond its last row, 0.85).
struct MachScaling {
  double alpha_sn_deg;  ///< alpha_sn(M), deg
  double cn_stall;      ///< C_n,STALL,SS(M)
  double alpha_sm_deg;  ///< alpha_sm(M), deg, of the selected column
};
MachScaling interpolate(const MachScalingTable& t, double mach, AlphaSmColumn col);

/// The three UAC tables of the report, parsed once from the embedded data files; or a user's
/// airfoil in the same form (read_unsteady_table).
struct UacData {
  UacTable cn;                 ///< Table I (normal force at M = 0)
  UacTable cm;                 ///< Table II (quarter-chord moment at M = 0)
  MachScalingTable scaling;    ///< Table IV (Mach scaling parameters)
  std::string name;            ///< airfoil name ("NACA 0012 (TR 70-2 Tables I, II, IV)" for the built-in data)
};
/// The embedded report data (thread-safe, parsed on first use).
const UacData& uac_data();

/// Unsteady airfoil tables in the report's form, one text file (docs/unsteady_tables.md):
/// '#' comment lines, and the sections "[airfoil]" (a line "name: ..."), "[scaling]" (Table IV
/// columns), "[cn]" (alpha_deg,B,A,cn) and "[cm]" (alpha_deg,B,A,cm), each a CSV with its header
/// line. The two coefficient tables must share their A values. Throws FileError naming the file
/// and line.
UacData parse_unsteady_table(std::string_view text, const std::string& source);
/// read + parse_unsteady_table; FileError when the file cannot be read.
UacData read_unsteady_table(const std::string& path);
/// The file text of `data` (the report's nodes, shortest round-trip decimals): parse_unsteady_table
/// of it gives the same tables.
std::string format_unsteady_table(const UacData& data, const std::string& header_comment = "");

}  // namespace stallflutter::airfoil
