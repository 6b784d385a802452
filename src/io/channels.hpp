#pragma once
// The output-channel registry (docs/outputs.md): every time-history channel of a run is defined
// here once, with its name, unit, description and how it is computed from the recorded state.
// The CSV writer (blade_history.csv, hub_loads.csv, harmonics.csv), the Python bindings' history,
// the manoeuvre outputs and the plots read it. The deck selects channels (outputs.channels:
// names or glob patterns; all by default) and blades (outputs.blades; all by default).
//
// Naming: <quantity>[_<station>R]_<unit suffix>; blade k > 0 appends _b<k> (blade 0, the
// reference blade, has none). With outputs.units: imperial the unit suffixes and values are
// those of ft, lbf (Nm -> ftlbf, N -> lbf, m -> ft).
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "rotor/metrics.hpp"
#include "rotor/section_loads.hpp"

namespace stallflutter::io {

/// What a channel measures, for its unit, name suffix and imperial conversion.
enum class Quantity { None, Angle, Time, Length, Force, Moment, MomentSquared, AngularAcceleration };

struct ChannelInfo {
  std::string name;         ///< column name in the output units, blade suffix included
  std::string si_name;      ///< the SI name without the blade suffix (what the docs list)
  std::string unit;         ///< unit text in the output units ("N m", "deg", "-")
  std::string description;  ///< what it is, in words
  Quantity quantity = Quantity::None;
  int blade = -1;           ///< blade (0-based); -1: not a blade's channel
  std::vector<std::string> files;  ///< the CSV files holding it (blade_history, hub_loads)
  bool periodic = true;     ///< harmonics.csv analyses it (not time, azimuth or data regions)
  double scale = 1.0;       ///< output value = SI value x scale
  int digits = 7;           ///< significant digits in the CSV files
  int decimals = -1;        ///< fixed decimals in the CSV files instead (>= 0), e.g. the Mach number
};

/// Values the blades share through a kept record: each bending station's four moments (Mtor,
/// Mflat_fs, Medge_fs, Mtor_fs), computed for the first blade that reaches the record (every
/// blade passes through the same kept records, and the moments are a function of the record's
/// state alone).
struct RecordMemo {
  struct Entry {
    bool done = false;          ///< v holds the record's moments
    std::array<double, 4> v{};  ///< N m
  };
  std::vector<std::vector<Entry>> bend;  ///< [bending station][record]
};

/// All blades at one output step.
struct OutputSample {
  double psi = 0;    ///< blade 0's azimuth, rad
  double time = 0;   ///< s
  std::vector<rotor::BladeState> blades;           ///< every blade's state
  std::vector<const rotor::StepOutput*> outputs;   ///< every blade's step output
  /// Each blade's record among the kept records of a run (run_channel_table), so that work done
  /// for one record is shared by the blades that pass through it; empty (or -1): no sharing.
  std::vector<int> record;
  /// Where that shared work is kept: owned by whoever evaluates one table of samples (one per
  /// table, so that record indices never mix runs); null: no sharing.
  RecordMemo* memo = nullptr;
};

class ChannelRegistry {
 public:
  /// The channels of the model's outputs, selected by its outputs section. Throws InputError
  /// naming outputs.channels[i] for a name or pattern that matches no channel. Without
  /// outputs.channels in the deck, `default_selection` (names or patterns; a pattern that matches
  /// nothing is no error) selects, and an empty one selects every channel.
  explicit ChannelRegistry(const rotor::RotorModel& model, const std::vector<std::string>& default_selection = {});
  ~ChannelRegistry();
  ChannelRegistry(ChannelRegistry&&) noexcept;
  /// The selected channels, in column order.
  const std::vector<ChannelInfo>& channels() const { return selected_; }
  /// Every channel the model offers (before selection).
  const std::vector<ChannelInfo>& available() const { return all_; }
  /// The selected channels' values at one sample (output units), in channels() order.
  void evaluate(const OutputSample& sample, std::vector<double>& row) const;

 private:
  struct Group;
  const rotor::RotorModel* m_;
  std::vector<std::unique_ptr<Group>> groups_;
  std::vector<ChannelInfo> all_, selected_;
  std::vector<std::pair<int, int>> pick_;  // (group, index in the group's values) per selected channel
};

/// Values of the selected channels over a run's kept revolutions (oldest first).
struct ChannelTable {
  std::vector<ChannelInfo> info;              ///< the channels
  std::vector<std::vector<double>> columns;   ///< one per channel, one value per step
  std::vector<double> psi;                    ///< blade 0's azimuth of each step, rad (unwrapped)
  int index(const std::string& name) const;   ///< column of a channel, -1 if absent
};

/// The records a run's outputs keep: the previous revolutions (outputs.revolutions - 1) and the
/// last one, in time order.
std::vector<const rotor::StepRecord*> kept_records(const rotor::RunSummary& run);

/// The channel table of a steady-flight run: blade k at step i is blade 0's record shifted by
/// k/b of a revolution (nearest record), wrapped within the kept revolutions.
ChannelTable run_channel_table(const rotor::RotorModel& model, const rotor::RunSummary& run);

/// CSV text of the channels of one file ("blade_history" or "hub_loads"), with a first line
/// "# units: ..." giving each column's unit.
std::string channel_csv(const ChannelTable& table, const std::string& file);
/// harmonics.csv: channel, harmonic, amplitude, phase_deg, unit for every periodic channel,
/// harmonics 0..nmax of the kept revolutions (x = A_0 + sum A_n cos(n psi - phi_n), psi blade 0's azimuth).
std::string harmonics_csv(const ChannelTable& table, int nmax);
/// channels.csv: name, unit, file, blade, description of every selected channel.
std::string channel_list_csv(const std::vector<ChannelInfo>& channels);

}  // namespace stallflutter::io
