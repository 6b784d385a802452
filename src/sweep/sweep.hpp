#pragma once
// Parameter sweeps: a base deck plus either a Cartesian product of override values (`grid`) or
// a list of override sets (`cases`), each case a `--set`-style override of the base deck
// (docs/trim_and_sweeps.md, docs/reliability.md). Cases run on a pool of threads; each writes
// its own folder atomically (a temporary DIR/.<id>.tmp-<pid>-<n> renamed to DIR/<id>), so an
// interrupted sweep can be resumed and a reader never sees half a case. One sweep at a time
// writes a folder (OutputLock); --resume reruns a case whose recorded specification differs. The aggregate DIR/sweep.csv is rebuilt from the case
// folders, in the sweep's case order, so that it does not depend on how cases were scheduled
// (threads or MPI ranks). A case with a `trim` section in its deck is trimmed first.
//
//   base: ../tr70-2/reference_run.yaml      # relative to the sweep file
//   set: [solution.dpsi_deg=3]              # optional: overrides applied to every case
//   grid: {controls.theta75_deg: [12.2, 14.2], flight.mu: [0.3, 0.4]}
//   # or
//   cases: [{controls.theta75_deg: 12.2, aero.model: uac}, {id: my-case, ...}]
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

namespace stallflutter::sweep {

/// One case: its id (folder name) and its overrides (key path, value as YAML text).
struct SweepCase {
  std::string id;
  std::vector<std::pair<std::string, std::string>> overrides;
  std::string base_deck;  ///< this case's base deck when it differs from the sweep's (studies); empty: the sweep's
};

/// Most cases one sweep or study may have (a grid's product is checked before it is expanded).
inline constexpr std::size_t kMaxSweepCases = 100000;

struct SweepSpec {
  std::string base_deck;             ///< path of the base deck
  std::vector<std::string> common;   ///< "key=value" applied to every case before its own overrides
  std::vector<std::string> keys;     ///< override keys, in column order
  std::vector<SweepCase> cases;      ///< in sweep order
};

/// The program version recorded in every case.json ("stallflutter 0.1.0").
std::string program_version();

/// Deterministic, filesystem-safe id from the override values: "theta75_deg=12.2__mu=0.4"
/// (last key component unless two keys share it, then the full path with '-' for '.'),
/// characters outside [A-Za-z0-9._+=-] replaced by '_' and, when anything was replaced or
/// the id exceeds 120 characters, an 8-digit hash of the exact text appended ("~1a2b3c4d").
/// `short_keys` lists the key of each override as it appears in the id. "base" when empty.
std::string case_id(const std::vector<std::pair<std::string, std::string>>& overrides,
                    const std::vector<std::string>& short_keys);

/// The filesystem-safe form of any name, as case_id makes it (unsafe characters replaced and
/// the exact text's hash appended; never "", ".", ".." or a name starting with '.' or '-').
std::string safe_folder_name(const std::string& raw);

/// Cartesian product, first axis slowest (as nested loops in the order given).
std::vector<std::vector<std::pair<std::string, std::string>>> expand_grid(
    const std::vector<std::pair<std::string, std::vector<std::string>>>& axes);

/// Parses a sweep file node; `dir` resolves the base deck path. Throws InputError (key path,
/// value, expected) for a malformed file or duplicate case ids.
SweepSpec sweep_from_yaml(const YAML::Node& node, const std::string& dir);
/// read_yaml_file + sweep_from_yaml.
SweepSpec load_sweep(const std::string& path);

struct CaseOutcome {
  std::string id;
  std::string status;   ///< "ok", "trim_not_converged", "error", "skipped" (resume)
  std::string message;  ///< error message or trim message
  double seconds = 0;
  std::vector<std::string> warnings;  ///< plausibility warnings of the case's deck (io/plausibility.hpp)
  bool write_error = false;           ///< the case folder could not be written
};

/// Runs one case into DIR/<id> (atomically). Never throws for the case's own failures (bad
/// input, non-physical state, trim failure): those are recorded in DIR/<id>/case.json.
CaseOutcome run_case(const SweepSpec& spec, const SweepCase& c, const std::string& dir);

/// The specification of a case as recorded in its case.json: program version, base deck path,
/// common and own overrides, and a fingerprint (64-bit FNV-1a, hex) of the resolved deck (base
/// deck with every override applied, as YAML) and of the C81 table it names, so that an edit of
/// the base deck or of a table also counts as a change. Throws what loading the deck throws.
nlohmann::json case_spec(const SweepSpec& spec, const SweepCase& c);

/// A case is finished when DIR/<id>/summary.json exists (written only by a successful case) and
/// the specification recorded in DIR/<id>/case.json equals `current` (case_spec).
bool case_finished(const std::string& dir, const SweepCase& c, const nlohmann::json& current);
/// As above with the case's current specification computed (false when it cannot be).
bool case_finished(const SweepSpec& spec, const std::string& dir, const SweepCase& c);

/// An exclusive lock on an output folder (DIR/.stallflutter.lock, flock), held for the lifetime
/// of the object and released by the system when the process ends (also on SIGKILL). Taking it
/// removes the temporaries an interrupted run left in DIR. Throws FileError naming DIR and the
/// process holding it when another sweep or study writes there.
class OutputLock {
 public:
  explicit OutputLock(const std::string& dir);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

 private:
  int fd_ = -1;
};

struct SweepOptions {
  std::string output_dir = "sweep_out";
  bool resume = false;     ///< skip finished cases
  int threads = 0;         ///< 0: std::thread::hardware_concurrency()
  int rank = 0, size = 1;  ///< this process's share: cases i with i % size == rank (MPI ranks)
  bool progress = false;   ///< progress bar on stderr (give true only when stderr is a terminal)
  bool lock = true;        ///< take the OutputLock (false: the caller holds it, as MPI rank 0 or a study)
  /// A work queue shared by the processes of one sweep (under MPI a counter in rank 0's memory,
  /// app/cmd_sweep.cpp): each call returns the next case index that no process has drawn yet
  /// (the number of cases or more: none left); called by one thread at a time. When set, this
  /// process runs the cases it draws instead of its round-robin share (rank, size), so that one
  /// slow case (a wake case, a trim) does not leave the other processes idle.
  std::function<std::size_t()> next_case;
};

struct SweepReport {
  int total = 0;     ///< cases of this rank (its share, or those it drew from the work queue)
  int skipped = 0, ok = 0, failed = 0;
  int rerun = 0;     ///< with resume: finished cases run again because their specification changed
  int write_errors = 0;  ///< cases whose folder could not be written (disk full, ...); later cases not started
  double seconds = 0;
  std::vector<CaseOutcome> outcomes;  ///< this rank's cases, in sweep order
};

/// Runs this rank's cases on a pool of threads. Throws FileError when the output folder cannot
/// be created or written, or is locked by another sweep. A case that cannot write its folder
/// (disk full) stops the sweep from starting further cases; run_sweep then throws FileError
/// after the running cases have ended, so that such a sweep exits as bad output (code 2).
SweepReport run_sweep(const SweepSpec& spec, const SweepOptions& options);

/// Builds DIR/sweep.csv (atomically) from the case folders: one row per case in sweep order,
/// columns case_id, status, message, the override keys, every summary.json metric (union over
/// cases, sorted), and the scalar fields of trim.json prefixed "trim_". Numbers as written
/// in the JSON (round-trip exact). A case without a folder has status "missing".
/// Returns the number of rows whose status is not "ok"; `not_ok` (when given) receives their
/// ids and "status: message"; `warnings` (when given) the case.json warnings of each case that
/// has a case.json, in sweep order (every rank's cases: what rank 0 reports under MPI).
int write_aggregate(const SweepSpec& spec, const std::string& dir,
                    std::vector<std::pair<std::string, std::string>>* not_ok = nullptr,
                    std::vector<std::vector<std::string>>* warnings = nullptr);

}  // namespace stallflutter::sweep
