// Table-driven robustness suite: representative bad inputs across decks, --set, C81 tables,
// motion CSVs, sweep and study files, airfoil arguments and output paths. Each runs the real
// command line in a folder of its own and must
//   - exit with the documented code (2 bad input, 3 non-physical; never an abort or 1),
//   - name the culprit (every listed text appears in the message: key, file, value),
//   - use none of the library's raw wording (yaml-cpp, std::filesystem, iostreams),
//   - write no result file (the folder is unchanged, inputs aside),
//   - and finish quickly (bounded work: no input may make it run for minutes).
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "../support/cli_runner.hpp"

namespace {

using namespace sf_test;

const std::string kSrc = STALLFLUTTER_SOURCE_DIR;
const std::string kCli = SF_CLI_PATH;

struct File {
  std::string name;
  std::string text;
  std::size_t sparse_size = 0;  ///< > 0: a sparse file of this size instead of `text`
  bool folder = false;          ///< a folder instead of a file
};

struct BadInput {
  std::string name;
  std::vector<File> files;
  std::vector<std::string> args;  ///< "{d}" is the case folder, "{src}" the source tree
  int code = 2;
  std::vector<std::string> culprit;
};

// ---------------------------------------------------------------------------------------------
// Inputs built from the shipped examples by small edits.

const std::string& ref_deck() {
  static const std::string s = slurp(kSrc + "/examples/sweeps/reference_run.yaml");
  return s;
}

// The reference deck with the first occurrence of each `from` replaced by `to`.
std::string ref(const std::vector<std::pair<std::string, std::string>>& edits) {
  std::string s = ref_deck();
  for (const auto& [from, to] : edits) {
    const auto p = s.find(from);
    if (p == std::string::npos) throw std::logic_error("robustness table: '" + from + "' not in reference_run.yaml");
    s.replace(p, from.size(), to);
  }
  return s;
}
std::string ref_plus(const std::string& extra) { return ref_deck() + "\n" + extra; }

File deck(const std::string& text) { return {"deck.yaml", text}; }

// Runs of the deck: fast settings so that the few inputs that do compute stay short.
std::vector<std::string> run_args(std::vector<std::string> extra = {}) {
  std::vector<std::string> a{"run", "deck.yaml", "-q", "-o", "out"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// A small C81 table in strict fixed format (2 Mach numbers x 3 angles per coefficient).
std::string c81(const std::string& counts = " 2 3 2 3 2 3", const std::string& row2 = "   0.00  0.000  0.000",
                bool truncate = false) {
  std::string title = "SMALL TEST DECK";
  title.resize(30, ' ');
  std::string s = title + counts + "\n";
  for (int c = 0; c < 3; ++c) {
    s += "         0.000  0.500\n";
    s += " -10.00 -1.000 -1.100\n";
    s += row2 + "\n";
    if (!(truncate && c == 2)) s += "  10.00  1.000  1.100\n";
  }
  return s;
}
std::vector<std::string> coeffs_c81(const std::string& path) {
  return {"airfoil", "coeffs", "--model", "steady", "--c81", path, "--mach", "0.3", "--alpha", "5"};
}

// A motion CSV and the manoeuvre command on the reference deck.
const std::string kMotionHead = "time_s,airspeed_kt,theta75_deg\n";
std::string motion(const std::string& rows, const std::string& head = kMotionHead) { return head + rows; }
std::vector<std::string> manoeuvre_args(const std::string& csv = "m.csv") {
  return {"manoeuvre", "deck.yaml", "--motion", csv, "-o", "out", "--start-revolutions", "2"};
}

std::string sweep_file(const std::string& body) { return "base: " + kSrc + "/examples/sweeps/reference_run.yaml\n" + body; }
std::vector<std::string> sweep_args(std::vector<std::string> extra = {}) {
  std::vector<std::string> a{"sweep", "s.yaml", "-o", "out", "-q"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}
std::string study_file(const std::string& body) {
  return "blades:\n  ref: " + kSrc + "/examples/sweeps/reference_run.yaml\n" + body;
}
std::vector<std::string> study_args(std::vector<std::string> extra = {}) {
  std::vector<std::string> a{"study", "st.yaml", "-o", "out", "-q"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// An alias bomb: 9 levels of 10 references, 10^9 nodes when walked naively.
std::string alias_bomb() {
  std::string s = "units: SI\na0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i < 9; ++i) {
    s += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int k = 0; k < 10; ++k) s += (k ? ", *a" : "*a") + std::to_string(i - 1);
    s += "]\n";
  }
  return s;
}

std::vector<BadInput> table() {
  std::vector<BadInput> t;
  auto add = [&](BadInput b) { t.push_back(std::move(b)); };
  const std::string R = "deck.yaml";

  // ---- Decks: the file itself -------------------------------------------------------------
  add({"deck_missing", {}, {"run", "nope.yaml", "-q"}, 2, {"nope.yaml", "No such file"}});
  add({"deck_is_a_directory", {{"d", "", 0, true}}, {"run", "d", "-q"}, 2, {"d:", "directory"}});
  add({"deck_is_dev_zero", {}, {"run", "/dev/zero", "-q"}, 2, {"/dev/zero", "regular"}});
  add({"deck_empty", {deck("")}, run_args(), 2, {R, "deck"}});
  add({"deck_not_yaml", {deck("units: SI\nrotor: [1, 2\n")}, run_args(), 2, {R, "valid YAML"}});
  add({"deck_top_level_list", {deck("- 1\n- 2\n")}, run_args(), 2, {R, "map"}});
  add({"deck_too_large", {{"deck.yaml", "", 5u << 20}}, run_args(), 2, {R, "at most 4 MiB"}});
  add({"deck_alias_bomb", {deck(alias_bomb())}, run_args(), 2, {R, "1000000 YAML nodes"}});
  add({"deck_nested_too_deep", {deck("units: SI\nx: " + std::string(100, '[') + std::string(100, ']') + "\n")},
       run_args(), 2, {R, "64 levels"}});
  add({"deck_non_scalar_key", {deck("? [a, b]\n: 1\nunits: SI\n")}, run_args(), 2, {R, "plain keys"}});
  // Duplicate keys (first value used to win silently).
  add({"deck_duplicate_units", {deck("units: SI\n" + ref_deck())}, run_args(), 2, {R, "'units'", "line 1"}});
  add({"deck_duplicate_flight_section", {deck(ref_plus("flight:\n  mu: 0.2\n"))}, run_args(), 2, {R, "'flight'"}});
  add({"deck_duplicate_theta75", {deck(ref({{"  theta75_deg: 14.2", "  theta75_deg: 12.2\n  theta75_deg: 14.2"}}))},
       run_args(), 2, {R, "controls.theta75_deg"}});
  add({"deck_duplicate_station_key", {deck(ref({{"{r_R: 0.30,", "{r_R: 0.30, GJ: 1,"}}))}, run_args(), 2,
       {R, "blade.stations[2].GJ"}});
  // ---- Decks: keys and values ---------------------------------------------------------------
  add({"deck_unknown_top_key", {deck(ref_plus("flihgt: {mu: 0.3}\n"))}, run_args(), 2, {R, "flihgt", "unknown key"}});
  add({"deck_unknown_controls_key", {deck(ref({{"A1s_deg:", "theta_75: 3\n  A1s_deg:"}}))}, run_args(), 2,
       {R, "controls.theta_75", "unknown key", "did you mean 'theta75_deg'"}});
  add({"deck_check_unknown_key", {deck(ref({{"A1s_deg:", "theta_75: 3\n  A1s_deg:"}}))}, {"deck", "check", "deck.yaml"}, 2,
       {R, "controls.theta_75", "did you mean 'theta75_deg'"}});
  add({"deck_check_missing_file", {}, {"deck", "check", "nope.yaml"}, 2, {"nope.yaml"}});
  add({"deck_check_bad_value", {deck(ref({{"GJ: 362500, cg", "GJ: -1, cg"}}))}, {"deck", "check", "deck.yaml"}, 2,
       {R + ":", "blade.stations[2].GJ", "'-1'"}});
  add({"deck_check_trim_typo", {deck(ref_plus("trim:\n  targets: {CT_over_sigma: 0.08}\n  unknown: [theta75]\n"))},
       {"deck", "check", "deck.yaml"}, 2, {R, "trim.unknown", "did you mean 'unknowns'"}});
  add({"deck_without_subcommand", {}, {"deck"}, 2, {"deck", "sub-command"}});
  add({"deck_unknown_subcommand", {}, {"deck", "chek", "deck.yaml"}, 2, {"chek", "check DECK"}});
  add({"deck_unknown_station_key_suggests", {deck(ref({{"{r_R: 0.30,", "{r_R: 0.30, gj: 1,"}}))}, run_args(), 2,
       {R, "blade.stations[2].gj", "did you mean 'GJ'"}});
  add({"deck_units_missing", {deck(ref({{"units: imperial", "# no units"}}))}, run_args(), 2, {R, "units", "SI or imperial"}});
  add({"deck_units_metric", {deck(ref({{"units: imperial", "units: metric"}}))}, run_args(), 2, {R, "units", "metric"}});
  add({"deck_name_is_a_map", {deck(ref({{"name: Reference", "name: {a: 1}\nx_name: Reference"}}))}, run_args(), 2,
       {R, "name"}});
  add({"deck_description_is_a_list", {deck(ref_plus("description: [a, b]\n"))}, run_args(), 2, {R, "description"}});
  add({"rotor_blades_zero", {deck(ref({{"blades: 5", "blades: 0"}}))}, run_args(), 2, {R, "rotor.blades", "'0'"}});
  add({"rotor_blades_fraction", {deck(ref({{"blades: 5", "blades: 2.5"}}))}, run_args(), 2, {R, "rotor.blades", "2.5"}});
  add({"rotor_radius_negative", {deck(ref({{"radius: 31.0", "radius: -31.0"}}))}, run_args(), 2, {R, "rotor.radius", "-31"}});
  add({"rotor_radius_text", {deck(ref({{"radius: 31.0", "radius: thirty"}}))}, run_args(), 2, {R, "rotor.radius", "thirty"}});
  add({"rotor_radius_list", {deck(ref({{"radius: 31.0", "radius: [31]"}}))}, run_args(), 2, {R, "rotor.radius", "(a list)"}});
  add({"rotor_tip_speed_and_rpm", {deck(ref({{"tip_speed: 662.0", "tip_speed: 662.0\n  rotor_speed_rpm: 204"}}))},
       run_args(), 2, {R, "rotor.rotor_speed_rpm", "not both"}});
  add({"rotor_no_speed", {deck(ref({{"tip_speed: 662.0", "# none"}}))}, run_args(), 2, {R, "rotor.rotor_speed_rpm"}});
  add({"rotor_chord_zero", {deck(ref({{"chord: 1.52", "chord: 0"}}))}, run_args(), 2, {R, "rotor.chord"}});
  add({"rotor_twist_90", {deck(ref({{"twist_deg: -4.0", "twist_deg: -90"}}))}, run_args(), 2, {R, "rotor.twist_deg", "-90"}});
  add({"rotor_hinge_offset_large", {deck(ref({{"hinge_offset_R: 0.034", "hinge_offset_R: 0.6"}}))}, run_args(), 2,
       {R, "rotor.hinge_offset_R", "0.6"}});
  add({"rotor_control_stiffness_negative", {deck(ref({{"control_stiffness: 1.0e5", "control_stiffness: -1"}}))}, run_args(),
       2, {R, "rotor.control_stiffness"}});
  add({"rotor_pitch_flap_10", {deck(ref({{"pitch_flap_coupling: 0.17", "pitch_flap_coupling: 10"}}))}, run_args(), 2,
       {R, "rotor.pitch_flap_coupling"}});
  add({"rotor_lag_damper_negative", {deck(ref({{"lag_damper: 5000", "lag_damper: -5"}}))}, run_args(), 2,
       {R, "rotor.lag_damper", "-5"}});
  add({"rotor_missing", {deck("units: SI\nblade: {stations: []}\n")}, run_args(), 2, {R, "rotor", "missing"}});
  add({"blade_stations_scalar", {deck(ref({{"blade:\n  stations:", "blade:\n  stations: 4\n  old_stations:"}}))}, run_args(),
       2, {R}});
  add({"blade_station_decreasing", {deck(ref({{"{r_R: 0.30,", "{r_R: 0.20,"}}))}, run_args(), 2,
       {R, "blade.stations[2].r_R", "strictly increasing"}});
  add({"blade_station_missing_GJ", {deck(ref({{"GJ: 362500, cg", "cg"}}))}, run_args(), 2, {R, "blade.stations[2].GJ", "missing"}});
  add({"blade_station_negative_GJ", {deck(ref({{"GJ: 362500, cg", "GJ: -362500, cg"}}))}, run_args(), 2,
       {R, "blade.stations[2].GJ", "-362500"}});
  add({"blade_station_elastic_axis_1p5", {deck(ref({{"elastic_axis: 0.25}", "elastic_axis: 1.5}"}}))}, run_args(), 2,
       {R, "blade.stations[0].elastic_axis", "1.5"}});
  add({"blade_station_cg_two_chords", {deck(ref({{"cg_offset_c: 0.0", "cg_offset_c: 2.0"}}))}, run_args(), 2,
       {R, "blade.stations[0].cg_offset_c"}});
  add({"blade_station_r_and_r_R", {deck(ref({{"{r_R: 0.30,", "{r_R: 0.30, r: 9.3,"}}))}, run_args(), 2,
       {R, "blade.stations[2].r", "not both"}});
  add({"blade_station_not_a_map", {deck(ref({{"    - {r_R: 0.30,", "    - 0.30\n    - {r_R: 0.31,"}}))}, run_args(), 2,
       {R, "blade.stations[2]", "a map"}});
  add({"blade_mass_negative", {deck(ref({{"mass: 0.15", "mass: -0.15"}}))}, run_args(), 2,
       {R, "blade.concentrated_masses[0].mass"}});
  add({"controls_theta75_missing", {deck(ref({{"theta75_deg: 14.2", "theta_75_deg_removed: 1"}}))}, run_args(), 2,
       {R, "controls"}});
  add({"controls_theta75_84", {deck(ref({{"theta75_deg: 14.2", "theta75_deg: 84.2"}}))}, run_args(), 2,
       {R + ":", "controls.theta75_deg", "84.2", "40 deg"}});
  add({"controls_theta75_text", {deck(ref({{"theta75_deg: 14.2", "theta75_deg: high"}}))}, run_args(), 2,
       {R, "controls.theta75_deg", "high"}});
  add({"controls_theta75_inf", {deck(ref({{"theta75_deg: 14.2", "theta75_deg: .inf"}}))}, run_args(), 2,
       {R, "controls.theta75_deg", "finite"}});
  add({"controls_theta75_nan", {deck(ref({{"theta75_deg: 14.2", "theta75_deg: .nan"}}))}, run_args(), 2,
       {R, "controls.theta75_deg", "finite"}});
  add({"controls_not_a_map", {deck(ref({{"controls:\n", "controls: 14.2\nold_controls:\n"}}))}, run_args(), 2, {R}});
  add({"flight_mu_negative", {deck(ref({{"mu: 0.4", "mu: -0.1"}}))}, run_args(), 2, {R, "flight.mu", "-0.1"}});
  add({"flight_mu_2", {deck(ref({{"mu: 0.4", "mu: 2"}}))}, run_args(), 2, {R, "flight.mu", "1.5"}});
  add({"flight_shaft_angle_70", {deck(ref({{"shaft_angle_deg: -8.0", "shaft_angle_deg: 70"}}))}, run_args(), 2,
       {R, "flight.shaft_angle_deg", "70"}});
  add({"flight_density_zero", {deck(ref({{"density: 0.0023769", "density: 0"}}))}, run_args(), 2, {R, "flight.density"}});
  add({"flight_speed_of_sound_negative", {deck(ref({{"speed_of_sound: 1116.45", "speed_of_sound: -1"}}))}, run_args(), 2,
       {R, "flight.speed_of_sound"}});
  add({"aero_model_unknown", {deck(ref({{"model: uac", "model: ucas"}}))}, run_args(), 2, {R, "aero.model", "ucas"}});
  add({"aero_stations_5", {deck(ref({{"stations: 20", "stations: 5"}}))}, run_args(), 2, {R, "aero.stations", "'5'"}});
  add({"aero_stations_fraction", {deck(ref({{"stations: 20", "stations: 20.5"}}))}, run_args(), 2, {R, "aero.stations", "20.5"}});
  add({"aero_alpha_sm_unknown", {deck(ref({{"alpha_sm: original", "alpha_sm: newest"}}))}, run_args(), 2,
       {R, "aero.alpha_sm", "newest"}});
  add({"aero_drop_pg_maybe", {deck(ref({{"  alpha_sm: original", "  alpha_sm: original\n  drop_pg_negative_A: maybe"}}))},
       run_args(), 2, {R, "aero.drop_pg_negative_A", "maybe"}});
  add({"aero_c81_missing", {deck(ref({{"stations: 20", "stations: 20\n  c81: missing.c81"}}))}, run_args(), 2,
       {"missing.c81", "No such file"}});
  add({"aero_c81_directory", {{"tab", "", 0, true}, deck(ref({{"stations: 20", "stations: 20\n  c81: tab"}}))}, run_args(),
       2, {"tab", "directory"}});
  add({"aero_c81_dev_zero", {deck(ref({{"stations: 20", "stations: 20\n  c81: /dev/zero"}}))}, run_args(), 2,
       {"/dev/zero", "regular"}});
  add({"aero_c81_a_map", {deck(ref({{"stations: 20", "stations: 20\n  c81: {file: x}"}}))}, run_args(), 2, {R, "aero.c81"}});
  add({"aero_c81_malformed", {{"t.c81", c81(" 2 3 2 3 2 3", "   0.00  0.000  abcde")},
                              deck(ref({{"stations: 20", "stations: 20\n  c81: t.c81"}}))},
       run_args(), 2, {"t.c81:"}});
  add({"inflow_model_unknown", {deck(ref({{"model: uniform", "model: vortex"}}))}, run_args(), 2, {R, "inflow.model", "vortex"}});
  add({"inflow_prescribed_without_lambda", {deck(ref({{"model: uniform", "model: prescribed"}}))}, run_args(), 2,
       {R, "inflow.lambda", "missing"}});
  add({"inflow_iterations_zero", {deck(ref({{"model: uniform", "model: uniform\n  iterations: 0"}}))}, run_args(), 2,
       {R, "inflow.iterations"}});
  add({"inflow_wake_dpsi_7", {deck(ref({{"model: uniform", "model: prescribed_wake\n  wake_dpsi_deg: 7"}}))}, run_args(), 2,
       {R, "inflow.wake_dpsi_deg", "'7'"}});
  add({"inflow_core_radius_large", {deck(ref({{"model: uniform", "model: uniform\n  core_radius_R: 0.7"}}))}, run_args(), 2,
       {R, "inflow.core_radius_R"}});
  add({"inflow_harmonics_two", {deck(ref({{"model: uniform", "model: uniform\n  harmonic_cos: [1, 2]"}}))}, run_args(), 2,
       {R, "inflow.harmonic_cos"}});
  add({"solution_dpsi_7", {deck(ref({{"dpsi_deg: 3.0", "dpsi_deg: 7"}}))}, run_args(), 2,
       {R + ":", "solution.dpsi_deg", "'7'", "divides 360"}});
  add({"solution_dpsi_1e-4", {deck(ref({{"dpsi_deg: 3.0", "dpsi_deg: 1e-4"}}))}, run_args(), 2, {R, "solution.dpsi_deg"}});
  add({"solution_dpsi_zero", {deck(ref({{"dpsi_deg: 3.0", "dpsi_deg: 0"}}))}, run_args(), 2, {R, "solution.dpsi_deg"}});
  add({"solution_dpsi_20", {deck(ref({{"dpsi_deg: 3.0", "dpsi_deg: 20"}}))}, run_args(), 2, {R, "solution.dpsi_deg", "'20'"}});
  add({"solution_max_revolutions_zero", {deck(ref({{"max_revolutions: 30", "max_revolutions: 0"}}))}, run_args(), 2,
       {R, "solution.max_revolutions"}});
  add({"solution_max_revolutions_1e6", {deck(ref({{"max_revolutions: 30", "max_revolutions: 1000000"}}))}, run_args(), 2,
       {R, "solution.max_revolutions"}});
  add({"solution_steps_over_bound", {deck(ref({{"dpsi_deg: 3.0", "dpsi_deg: 0.1"}, {"max_revolutions: 30", "max_revolutions: 10000"}}))},
       run_args(), 2, {R, "solution.max_revolutions", "azimuth steps"}});
  add({"solution_iteration_tolerance_2", {deck(ref({{"tolerance: 0.002", "tolerance: 0.002\n  iteration_tolerance: 2"}}))},
       run_args(), 2, {R, "solution.iteration_tolerance"}});
  add({"solution_modes_torsion_11", {deck(ref({{"tolerance: 0.002", "tolerance: 0.002\n  modes: {torsion: 11}"}}))},
       run_args(), 2, {R, "solution.modes.torsion"}});
  add({"solution_modes_unknown", {deck(ref({{"tolerance: 0.002", "tolerance: 0.002\n  modes: {twist: 1}"}}))}, run_args(), 2,
       {R, "solution.modes.twist"}});
  add({"outputs_bending_station_1p5", {deck(ref({{"[0.46, 0.65]", "[0.46, 1.5]"}}))}, run_args(), 2,
       {R, "outputs.bending_stations_R[1]"}});
  add({"outputs_bending_scalar", {deck(ref({{"[0.46, 0.65]", "0.46"}}))}, run_args(), 2, {R, "outputs.bending_stations_R"}});
  add({"outputs_disc_maps_perhaps", {deck(ref_plus("outputs2: 1\n"))}, run_args(), 2, {R, "outputs2"}});
  // A trim section is checked by `run` too (it used to be ignored without a word).
  add({"run_invalid_trim_target", {deck(ref_plus("trim:\n  targets: {CT_over_sigmaa: 0.08}\n  unknowns: [theta75]\n"))},
       run_args(), 2, {R, "trim.targets.CT_over_sigmaa"}});
  add({"run_trim_unknowns_mismatch", {deck(ref_plus("trim:\n  targets: {CT_over_sigma: 0.08}\n  unknowns: [theta75, A1s]\n"))},
       run_args(), 2, {R, "trim.unknowns"}});
  add({"run_trim_not_a_map", {deck(ref_plus("trim: yes\n"))}, run_args(), 2, {R, "trim"}});
  // Non-physical states: exit 3 naming the quantity.
  add({"nonphysical_supersonic_tip", {deck(ref({{"tip_speed: 662.0", "tip_speed: 1200.0"}}))}, run_args(), 3, {"Mach"}});

  // ---- --set ----------------------------------------------------------------------------------
  const File D = deck(ref_deck());
  add({"set_without_equals", {D}, run_args({"--set", "controls.theta75_deg"}), 2, {"--set", "key.path=value"}});
  add({"set_empty_key", {D}, run_args({"--set", "=5"}), 2, {"--set", "=5"}});
  add({"set_empty_component", {D}, run_args({"--set", "controls..theta75_deg=1"}), 2, {"--set", "empty parts"}});
  add({"set_bad_yaml", {D}, run_args({"--set", "controls.theta75_deg=[1"}), 2, {"--set controls.theta75_deg", "[1"}});
  add({"set_through_a_scalar", {D}, run_args({"--set", "controls.theta75_deg.x=1"}), 2, {"controls.theta75_deg", "not a map"}});
  add({"set_unknown_section", {D}, run_args({"--set", "contrls.theta75_deg=1"}), 2, {"contrls", "unknown key"}});
  add({"set_unknown_key", {D}, run_args({"--set", "controls.bogus=1"}), 2, {"controls.bogus"}});
  add({"set_index_out_of_range", {D}, run_args({"--set", "blade.stations[9].GJ=1"}), 2,
       {"--set blade.stations[9].GJ", "[0, 3]", "4 entries"}});
  add({"set_index_not_a_list", {D}, run_args({"--set", "controls[0]=1"}), 2, {"--set controls[0]", "controls to be a list"}});
  add({"set_index_malformed", {D}, run_args({"--set", "blade.stations[two].GJ=1"}), 2, {"--set", "blade.stations[two].GJ"}});
  add({"set_index_bad_value", {D}, run_args({"--set", "blade.stations[2].GJ=-5"}), 2, {"blade.stations[2].GJ", "'-5'"}});
  add({"set_text_for_number", {D}, run_args({"--set", "flight.mu=fast"}), 2, {"flight.mu", "fast", "override"}});
  add({"set_dpsi_7", {D}, run_args({"--set", "solution.dpsi_deg=7"}), 2, {"solution.dpsi_deg", "'7'"}});
  add({"set_dpsi_1e-4", {D}, run_args({"--set", "solution.dpsi_deg=1e-4"}), 2, {"solution.dpsi_deg", "1e-4"}});
  add({"set_dpsi_1e-7", {D}, run_args({"--set", "solution.dpsi_deg=1e-7"}), 2, {"solution.dpsi_deg", "1e-7"}});
  add({"set_duplicate_key_in_value", {D}, run_args({"--set", "controls={theta75_deg: 12, theta75_deg: 14}"}), 2,
       {"--set controls", "'theta75_deg'"}});
  add({"set_theta75_80", {D}, run_args({"--set", "controls.theta75_deg=80"}), 2, {"controls.theta75_deg", "'80'", "override"}});
  add({"set_wake_turns_1000", {D}, run_args({"--set", "inflow.model=prescribed_wake", "--set", "inflow.wake_turns=1000"}), 2,
       {"inflow.wake_turns", "1000"}});
  add({"set_on_a_scalar_deck", {deck("just some text\n")}, run_args({"--set", "controls.theta75_deg=12"}), 2,
       {"--set controls.theta75_deg", "a YAML map"}});  // found by fuzz_deck: a raw yaml-cpp exception, exit 1
  add({"deck_scalar", {deck("just some text\n")}, run_args(), 2, {R, "(deck)", "a YAML map"}});
  add({"set_wake_mesh_too_large", {D},
       run_args({"--set", "inflow.model=prescribed_wake", "--set", "aero.stations=400", "--set", "inflow.wake_dpsi_deg=0.5"}),
       2, {"inflow.wake_dpsi_deg", "5000 points"}});
  add({"set_too_many_bending_stations", {D}, run_args({"--set", "outputs.bending_stations_R=[" + [] {
         std::string l;
         for (int i = 0; i < 51; ++i) l += (i ? "," : "") + std::to_string(0.3 + 0.01 * i);
         return l;
       }() + "]"}),
       2, {"outputs.bending_stations_R", "at most 50"}});
  add({"blade_too_many_stations", {deck(ref({{"    - {r_R: 0.30,", [] {
         std::string l;
         for (int i = 0; i < 1000; ++i)
           l += "    - {r_R: " + std::to_string(0.26 + 0.00004 * i) + ", mass_per_length: 0.2, torsional_inertia_per_length: "
                "0.02, EI_flap: 1e5, EI_edge: 1e6, GJ: 3e5, cg_offset_c: 0.0, elastic_axis: 0.25}\n";
         return l + "    - {r_R: 0.30,";
       }()}}))},
       run_args(), 2, {R, "blade.stations", "2 to 1000"}});
  add({"set_aero_model_list", {D}, run_args({"--set", "aero.model=[uac, lb]"}), 2, {"aero.model", "(a list)"}});

  // ---- C81 tables ------------------------------------------------------------------------------
  add({"c81_missing", {}, coeffs_c81("nope.c81"), 2, {"nope.c81", "No such file"}});
  add({"c81_directory", {{"t.c81", "", 0, true}}, coeffs_c81("t.c81"), 2, {"t.c81", "directory"}});
  add({"c81_dev_zero", {}, coeffs_c81("/dev/zero"), 2, {"/dev/zero", "regular"}});
  add({"c81_too_large", {{"t.c81", "", 20u << 20}}, coeffs_c81("t.c81"), 2, {"t.c81", "at most 16 MiB"}});
  add({"c81_empty", {{"t.c81", ""}}, coeffs_c81("t.c81"), 2, {"t.c81"}});
  add({"c81_header_only", {{"t.c81", c81().substr(0, 43)}}, coeffs_c81("t.c81"), 2, {"t.c81"}});
  add({"c81_zero_counts", {{"t.c81", c81(" 0 0 0 0 0 0")}}, coeffs_c81("t.c81"), 2, {"t.c81:1"}});
  add({"c81_negative_count", {{"t.c81", c81("-1 3 2 3 2 3")}}, coeffs_c81("t.c81"), 2, {"t.c81:1"}});
  add({"c81_huge_counts", {{"t.c81", c81("99999999999")}}, coeffs_c81("t.c81"), 2, {"t.c81"}});
  add({"c81_count_text", {{"t.c81", c81(" x 3 2 3 2 3")}}, coeffs_c81("t.c81"), 2, {"t.c81:1"}});
  add({"c81_value_text", {{"t.c81", c81(" 2 3 2 3 2 3", "   0.00  0.000  abcde")}}, coeffs_c81("t.c81"), 2, {"t.c81:4"}});
  add({"c81_alpha_not_increasing", {{"t.c81", c81(" 2 3 2 3 2 3", " -20.00  0.000  0.000")}}, coeffs_c81("t.c81"), 2,
       {"t.c81:4"}});
  add({"c81_truncated", {{"t.c81", c81(" 2 3 2 3 2 3", "   0.00  0.000  0.000", true)}}, coeffs_c81("t.c81"), 2, {"t.c81"}});
  add({"c81_binary", {{"t.c81", std::string("\x01\x02\xff\xfe\x00\x13garbage\n\x7f", 16)}}, coeffs_c81("t.c81"), 2, {"t.c81"}});
  add({"c81_mach_decreasing", {{"t.c81", [] {
         std::string s = c81();
         s.replace(s.find("0.000  0.500"), 12, "0.500  0.000");
         return s;
       }()}}, coeffs_c81("t.c81"), 2, {"t.c81:2"}});

  // ---- Motion CSVs -----------------------------------------------------------------------------
  const std::string good_rows = "0,120,14.2\n0.5,121,14.2\n";
  add({"motion_missing", {D}, manoeuvre_args("nope.csv"), 2, {"nope.csv", "No such file"}});
  add({"motion_directory", {D, {"m.csv", "", 0, true}}, manoeuvre_args(), 2, {"m.csv", "directory"}});
  add({"motion_dev_zero", {D}, manoeuvre_args("/dev/zero"), 2, {"/dev/zero", "regular"}});
  add({"motion_too_large", {D, {"m.csv", "", 65u << 20}}, manoeuvre_args(), 2, {"m.csv", "at most 64 MiB"}});
  add({"motion_empty", {D, {"m.csv", ""}}, manoeuvre_args(), 2, {"m.csv", "time_s"}});
  add({"motion_no_time_column", {D, {"m.csv", motion(good_rows, "t,airspeed_kt,theta75_deg\n")}}, manoeuvre_args(), 2,
       {"m.csv:1", "column 1", "time_s"}});
  add({"motion_unknown_column", {D, {"m.csv", motion(good_rows, "time_s,airspeed_kts,theta75_deg\n")}}, manoeuvre_args(), 2,
       {"m.csv:1", "column 2", "airspeed_kts"}});
  add({"motion_duplicate_quantity", {D, {"m.csv", motion("0,120,60\n1,120,60\n", "time_s,airspeed_kt,airspeed_mps\n")}},
       manoeuvre_args(), 2, {"m.csv:1", "column 3", "airspeed"}});
  add({"motion_no_airspeed", {D, {"m.csv", motion("0,14\n1,14\n", "time_s,theta75_deg\n")}}, manoeuvre_args(), 2,
       {"m.csv:1", "airspeed"}});
  add({"motion_header_trailing_comma", {D, {"m.csv", motion(good_rows, "time_s,airspeed_kt,theta75_deg,\n")}},
       manoeuvre_args(), 2, {"m.csv:1", "column 4", "trailing comma"}});
  add({"motion_unit_suffix", {D, {"m.csv", motion("0,120kt,14.2\n1,120,14.2\n")}}, manoeuvre_args(), 2,
       {"m.csv:2", "column 2", "airspeed_kt", "120kt"}});
  add({"motion_two_points", {D, {"m.csv", motion("0,1.2.3,14.2\n1,120,14.2\n")}}, manoeuvre_args(), 2,
       {"m.csv:2", "column 2", "1.2.3"}});
  add({"motion_hex", {D, {"m.csv", motion("0,0x78,14.2\n1,120,14.2\n")}}, manoeuvre_args(), 2, {"m.csv:2", "column 2", "0x78"}});
  add({"motion_trailing_comma", {D, {"m.csv", motion("0,120,14.2,\n1,120,14.2\n")}}, manoeuvre_args(), 2,
       {"m.csv:2", "trailing comma"}});
  add({"motion_empty_field", {D, {"m.csv", motion("0,,14.2\n1,120,14.2\n")}}, manoeuvre_args(), 2, {"m.csv:2", "column 2"}});
  add({"motion_nan", {D, {"m.csv", motion("0,nan,14.2\n1,120,14.2\n")}}, manoeuvre_args(), 2, {"m.csv:2", "column 2", "nan"}});
  add({"motion_inf_time", {D, {"m.csv", motion("0,120,14.2\ninf,120,14.2\n")}}, manoeuvre_args(), 2, {"m.csv:3", "column 1"}});
  add({"motion_time_not_increasing", {D, {"m.csv", motion("0,120,14.2\n0,120,14.2\n")}}, manoeuvre_args(), 2,
       {"m.csv:3", "time strictly increasing"}});
  add({"motion_one_row", {D, {"m.csv", motion("0,120,14.2\n")}}, manoeuvre_args(), 2, {"m.csv", "two time points"}});
  add({"motion_span_1e300", {D, {"m.csv", motion("0,120,14.2\n1e300,120,14.2\n")}}, manoeuvre_args(), 2,
       {"m.csv:3", "column 1"}});
  add({"motion_span_1e7", {D, {"m.csv", motion("0,120,14.2\n1e7,120,14.2\n")}}, manoeuvre_args(), 2, {"m.csv:3", "column 1"}});
  add({"motion_span_over_600s", {D, {"m.csv", motion("0,120,14.2\n601,120,14.2\n")}}, manoeuvre_args(), 2,
       {"m.csv:3", "at most 600 s"}});
  add({"motion_theta75_80", {D, {"m.csv", motion("0,120,80\n1,120,14.2\n")}}, manoeuvre_args(), 2,
       {"m.csv:2", "column 3", "theta75_deg", "40 deg"}});
  add({"motion_negative_airspeed", {D, {"m.csv", motion("0,120,14.2\n1,-10,14.2\n")}}, manoeuvre_args(), 2,
       {"m.csv:3", "column 2", "airspeed_kt", "-10"}});
  add({"motion_airspeed_mu_over_1p5", {D, {"m.csv", motion("0,120,14.2\n1,650,14.2\n")}}, manoeuvre_args(), 2,
       {"m.csv:3", "advance ratio"}});
  add({"motion_too_many_fields", {D, {"m.csv", motion("0,120,14.2,3\n1,120,14.2\n")}}, manoeuvre_args(), 2,
       {"m.csv:2", "3 fields"}});
  add({"motion_too_few_fields", {D, {"m.csv", motion("0,120\n1,120,14.2\n")}}, manoeuvre_args(), 2, {"m.csv:2", "3 fields"}});
  add({"motion_load_factor_50", {D, {"m.csv", motion("0,120,1\n1,120,50\n", "time_s,airspeed_kt,load_factor\n")}},
       manoeuvre_args(), 2, {"m.csv:3", "load_factor"}});
  add({"motion_rate_1000", {D, {"m.csv", motion("0,120,1000\n1,120,0\n", "time_s,airspeed_kt,p_dps\n")}}, manoeuvre_args(),
       2, {"m.csv:2", "p_dps"}});
  add({"motion_inflow_unknown", {D, {"m.csv", motion(good_rows)}},
       {"manoeuvre", "deck.yaml", "--motion", "m.csv", "-o", "out", "--inflow", "vortex"}, 2, {"--inflow", "vortex"}});
  add({"motion_start_revolutions_zero", {D, {"m.csv", motion(good_rows)}},
       {"manoeuvre", "deck.yaml", "--motion", "m.csv", "-o", "out", "--start-revolutions", "0"}, 2, {"--start-revolutions"}});

  // ---- Sweep files -----------------------------------------------------------------------------
  add({"sweep_missing", {}, {"sweep", "nope.yaml", "-o", "out"}, 2, {"nope.yaml"}});
  add({"sweep_empty", {{"s.yaml", ""}}, sweep_args(), 2, {"s.yaml", "empty"}});
  add({"sweep_no_base", {{"s.yaml", "grid: {flight.mu: [0.3]}\n"}}, sweep_args(), 2, {"s.yaml", "base"}});
  add({"sweep_base_missing", {{"s.yaml", "base: nope.yaml\ngrid: {flight.mu: [0.3]}\n"}}, sweep_args(), 2,
       {"s.yaml:1", "base", "nope.yaml"}});
  add({"sweep_base_list", {{"s.yaml", "base: [a]\ngrid: {flight.mu: [0.3]}\n"}}, sweep_args(), 2, {"s.yaml", "base"}});
  add({"sweep_neither", {{"s.yaml", sweep_file("")}}, sweep_args(), 2, {"s.yaml", "grid", "either grid or cases"}});
  add({"sweep_both", {{"s.yaml", sweep_file("grid: {flight.mu: [0.3]}\ncases: [{flight.mu: 0.3}]\n")}}, sweep_args(), 2,
       {"s.yaml", "both grid and cases"}});
  add({"sweep_grid_empty", {{"s.yaml", sweep_file("grid: {}\n")}}, sweep_args(), 2, {"s.yaml", "grid"}});
  add({"sweep_grid_axis_empty", {{"s.yaml", sweep_file("grid: {flight.mu: []}\n")}}, sweep_args(), 2,
       {"s.yaml:2", "grid.flight.mu", "empty"}});
  add({"sweep_grid_axis_map", {{"s.yaml", sweep_file("grid: {flight.mu: {a: 1}}\n")}}, sweep_args(), 2, {"s.yaml", "grid.flight.mu"}});
  add({"sweep_cases_scalar", {{"s.yaml", sweep_file("cases: 3\n")}}, sweep_args(), 2, {"s.yaml", "cases"}});
  add({"sweep_case_not_map", {{"s.yaml", sweep_file("cases: [3]\n")}}, sweep_args(), 2, {"s.yaml", "cases[0]"}});
  add({"sweep_duplicate_cases", {{"s.yaml", sweep_file("cases: [{flight.mu: 0.3}, {flight.mu: 0.3}]\n")}}, sweep_args(), 2,
       {"s.yaml", "cases[1]", "same id"}});
  add({"sweep_duplicate_grid_key", {{"s.yaml", sweep_file("grid:\n  flight.mu: [0.3]\n  flight.mu: [0.4]\n")}}, sweep_args(),
       2, {"s.yaml:4", "'grid.flight.mu'"}});
  add({"sweep_case_empty_id", {{"s.yaml", sweep_file("cases: [{id: '', flight.mu: 0.3}]\n")}}, sweep_args(), 2,
       {"s.yaml", "cases[0].id"}});
  add({"sweep_set_scalar", {{"s.yaml", sweep_file("set: 3\ngrid: {flight.mu: [0.3]}\n")}}, sweep_args(), 2, {"s.yaml", "set"}});
  add({"sweep_set_without_equals", {{"s.yaml", sweep_file("set: [solution.dpsi_deg]\ngrid: {flight.mu: [0.3]}\n")}},
       sweep_args(), 2, {"s.yaml", "set[0]"}});
  add({"sweep_grid_too_many_cases",
       {{"s.yaml", sweep_file("grid:\n  a.b: [1,2,3,4,5,6,7,8,9,10]\n  a.c: [1,2,3,4,5,6,7,8,9,10]\n  a.d: "
                              "[1,2,3,4,5,6,7,8,9,10]\n  a.e: [1,2,3,4,5,6,7,8,9,10]\n  a.f: [1,2,3,4,5,6,7,8,9,10]\n"
                              "  a.g: [1,2,3,4,5,6,7,8,9,10]\n")}},
       sweep_args(), 2, {"s.yaml", "grid", "at most 100000 cases"}});
  add({"sweep_unknown_key", {{"s.yaml", sweep_file("grid: {flight.mu: [0.3]}\ngirds: 1\n")}}, sweep_args(), 2,
       {"s.yaml", "girds"}});
  add({"sweep_threads_negative", {{"s.yaml", sweep_file("grid: {flight.mu: [0.3]}\n")}}, sweep_args({"-j", "-5"}), 2,
       {"--threads", "-5"}});
  add({"sweep_threads_text", {{"s.yaml", sweep_file("grid: {flight.mu: [0.3]}\n")}}, sweep_args({"-j", "many"}), 2, {"many"}});
  add({"sweep_output_is_a_file", {{"s.yaml", sweep_file("grid: {flight.mu: [0.3]}\n")}, {"f", "x"}},
       {"sweep", "s.yaml", "-o", "f", "-q"}, 2, {"f:", "got a file"}});
  add({"sweep_output_under_a_file", {{"s.yaml", sweep_file("grid: {flight.mu: [0.3]}\n")}, {"f", "x"}},
       {"sweep", "s.yaml", "-o", "f/sub", "-q"}, 2, {"f/sub"}});
  add({"sweep_output_read_only_fs", {{"s.yaml", sweep_file("grid: {flight.mu: [0.3]}\n")}},
       {"sweep", "s.yaml", "-o", "/proc/sf_robustness_out", "-j", "2", "-q"}, 2, {"/proc/sf_robustness_out"}});

  // ---- Study files -----------------------------------------------------------------------------
  const std::string th = "theta75_deg: [12.2]\naero: [uac]\n";
  add({"study_missing", {}, {"study", "nope.yaml", "-o", "out"}, 2, {"nope.yaml"}});
  add({"study_empty", {{"st.yaml", ""}}, study_args(), 2, {"st.yaml", "empty"}});
  add({"study_no_blades", {{"st.yaml", th}}, study_args(), 2, {"st.yaml", "blades"}});
  add({"study_blades_empty", {{"st.yaml", "blades: {}\n" + th}}, study_args(), 2, {"st.yaml", "blades"}});
  add({"study_label_dotdot", {{"st.yaml", "blades:\n  ../../x: " + kSrc + "/examples/sweeps/reference_run.yaml\n" + th}},
       study_args(), 2, {"st.yaml:2", "blades.../../x", "label"}});
  add({"study_label_slash", {{"st.yaml", "blades:\n  a/b: " + kSrc + "/examples/sweeps/reference_run.yaml\n" + th}},
       study_args(), 2, {"st.yaml", "a/b"}});
  add({"study_label_hidden", {{"st.yaml", "blades:\n  .x: " + kSrc + "/examples/sweeps/reference_run.yaml\n" + th}},
       study_args(), 2, {"st.yaml", ".x"}});
  add({"study_blade_deck_list", {{"st.yaml", "blades:\n  a: [x]\n" + th}}, study_args(), 2, {"st.yaml", "blades.a"}});
  add({"study_duplicate_label", {{"st.yaml", "blades:\n  a: x.yaml\n  a: y.yaml\n" + th}}, study_args(), 2,
       {"st.yaml:3", "'blades.a'"}});
  add({"study_theta_scalar", {{"st.yaml", study_file("theta75_deg: 12.2\naero: [uac]\n")}}, study_args(), 2,
       {"st.yaml", "theta75_deg"}});
  add({"study_theta_duplicate", {{"st.yaml", study_file("theta75_deg: [12.2, 12.2]\naero: [uac]\n")}}, study_args(), 2,
       {"st.yaml", "theta75_deg[1]", "12.2"}});
  add({"study_theta_text", {{"st.yaml", study_file("theta75_deg: [high]\naero: [uac]\n")}}, study_args(), 2,
       {"st.yaml", "theta75_deg[0]", "high"}});
  add({"study_aero_scalar", {{"st.yaml", study_file("theta75_deg: [12.2]\naero: uac\n")}}, study_args(), 2, {"st.yaml", "aero"}});
  add({"study_aero_duplicate", {{"st.yaml", study_file("theta75_deg: [12.2]\naero: [uac, uac]\n")}}, study_args(), 2,
       {"st.yaml", "aero[1]"}});
  add({"study_aero_path", {{"st.yaml", study_file("theta75_deg: [12.2]\naero: [../x]\n")}}, study_args(), 2,
       {"st.yaml", "aero[0]"}});
  add({"study_overrides_scalar", {{"st.yaml", study_file(th + "overrides: flight.mu=1.49\n")}}, study_args(), 2,
       {"st.yaml", "overrides"}});
  add({"study_override_without_equals", {{"st.yaml", study_file(th + "overrides: [flight.mu]\n")}}, study_args(), 2,
       {"st.yaml", "overrides[0]"}});
  add({"study_name_map", {{"st.yaml", study_file(th + "name: {a: 1}\n")}}, study_args(), 2, {"st.yaml", "name"}});
  add({"study_unknown_key", {{"st.yaml", study_file(th + "blade: x\n")}}, study_args(), 2, {"st.yaml", "blade"}});
  add({"study_set_without_equals", {{"st.yaml", study_file(th)}}, study_args({"--set", "flight.mu"}), 2, {"--set", "flight.mu"}});
  add({"study_threads_negative", {{"st.yaml", study_file(th)}}, study_args({"-j", "-5"}), 2, {"--threads", "-5"}});
  add({"study_output_is_a_file", {{"st.yaml", study_file(th)}, {"f", "x"}}, {"study", "st.yaml", "-o", "f", "-q"}, 2,
       {"f:", "got a file"}});

  // ---- Airfoil arguments -----------------------------------------------------------------------
  auto coeffs = [](std::vector<std::string> extra) {
    std::vector<std::string> a{"airfoil", "coeffs"};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  add({"coeffs_chord_zero", {}, coeffs({"--mach", "0.3", "--alpha", "5", "--chord", "0"}), 2, {"--chord", "'0'"}});
  add({"coeffs_chord_negative", {}, coeffs({"--mach", "0.3", "--alpha", "5", "--chord", "-1"}), 2, {"--chord", "'-1'"}});
  add({"coeffs_alpha_1e308", {}, coeffs({"--mach", "0.3", "--alpha", "1e308"}), 2, {"--alpha", "1e+308"}});
  add({"coeffs_mach_1p2", {}, coeffs({"--mach", "1.2", "--alpha", "5"}), 2, {"--mach", "1.2"}});
  add({"coeffs_mach_nan", {}, coeffs({"--mach", "nan", "--alpha", "5"}), 2, {"--mach"}});
  add({"coeffs_A_5", {}, coeffs({"--mach", "0.3", "--alpha", "5", "--A", "5"}), 2, {"--A", "'5'"}});
  add({"coeffs_model_unknown", {}, coeffs({"--mach", "0.3", "--alpha", "5", "--model", "vortex"}), 2, {"--model", "vortex"}});
  add({"coeffs_mach_missing", {}, coeffs({"--alpha", "5"}), 2, {"--mach"}});
  add({"coeffs_mach_text", {}, coeffs({"--mach", "fast", "--alpha", "5"}), 2, {"--mach", "fast"}});
  // Arguments from defaults, each option given once ({option, value} pairs replace a default).
  auto with = [](std::vector<std::string> a, const std::vector<std::string>& extra) {
    for (std::size_t i = 0; i + 1 < extra.size(); i += 2) {
      const auto it = std::find(a.begin(), a.end(), extra[i]);
      if (it != a.end()) *(it + 1) = extra[i + 1];
      else a.insert(a.end(), {extra[i], extra[i + 1]});
    }
    return a;
  };
  auto loop = [&](std::vector<std::string> extra) {
    return with({"airfoil", "loop", "--mach", "0.3", "--alpha-mean", "15", "--alpha-amp", "8", "--k", "0.1"}, extra);
  };
  add({"loop_k_zero", {}, loop({"--k", "0"}), 2, {"--k", "'0'"}});
  add({"loop_points_two", {}, loop({"--points", "2"}), 2, {"--points", "'2'"}});
  add({"loop_cycles_zero", {}, loop({"--cycles", "0"}), 2, {"--cycles", "'0'"}});
  add({"loop_chord_negative", {}, loop({"--chord", "-1"}), 2, {"--chord", "'-1'"}});
  add({"loop_amp_100", {}, loop({"--alpha-amp", "100"}), 2, {"--alpha-amp"}});
  // Zero amplitude: the damping parameter (work over pi alpha_bar^2) is undefined, not 0.
  add({"loop_amp_zero", {}, loop({"--alpha-amp", "0"}), 2, {"--alpha-amp", "(0, 90) deg"}});
  add({"loop_output_is_a_folder", {{"o", "", 0, true}}, loop({"-o", "o"}), 2, {"o"}});
  auto dmap = [&](std::vector<std::string> extra) {
    return with({"airfoil", "damping-map", "--model", "steady", "--points", "36"}, extra);
  };
  add({"dmap_k_range_1e12", {}, dmap({"--k", "0:1e12:1"}), 2, {"--k", "0:1e12:1", "at most 100000"}});
  add({"dmap_k_suffix", {}, dmap({"--k", "0.1x"}), 2, {"--k", "0.1x"}});
  add({"dmap_k_empty_item", {}, dmap({"--k", "0.1,,0.2"}), 2, {"--k", "0.1,,0.2"}});
  add({"dmap_alpha_range_backwards", {}, dmap({"--alpha-means", "5:1:1"}), 2, {"--alpha-means", "5:1:1"}});
  add({"dmap_alpha_range_zero_step", {}, dmap({"--alpha-means", "0:5:0"}), 2, {"--alpha-means", "0:5:0"}});
  add({"dmap_too_many_loops", {}, dmap({"--k", "0.001:1:0.001", "--alpha-means", "0:100:0.5"}), 2,
       {"--alpha-means x --k x --mach", "at most 100000 loops"}});
  add({"dmap_too_much_work", {}, dmap({"--k", "0.1:1:0.1", "--points", "100000", "--cycles", "1000"}), 2,
       {"--points x --cycles", "1e9"}});
  add({"dmap_k_out_of_range", {}, dmap({"--k", "0.1,9"}), 2, {"--k", "'9'"}});
  add({"dmap_mach_range", {}, dmap({"--mach", "0.3,1.5"}), 2, {"--mach", "1.5"}});
  add({"dmap_amp_zero", {}, dmap({"--alpha-amp", "0"}), 2, {"--alpha-amp", "(0, 90) deg"}});
  add({"airfoil_c81_directory", {{"t", "", 0, true}}, coeffs({"--mach", "0.3", "--alpha", "5", "--c81", "t"}), 2,
       {"t", "directory"}});

  // ---- Output paths and the argument parser ---------------------------------------------------------
  add({"run_output_under_a_file", {D, {"f", "x"}}, {"run", "deck.yaml", "-q", "-o", "f/sub"}, 2, {"f/sub", "'f' is a file"}});
  add({"run_output_is_a_file", {D, {"f", "x"}}, {"run", "deck.yaml", "-q", "-o", "f"}, 2, {"f:", "got a file"}});
  add({"run_output_foreign_files", {D, {"o/notes.txt", "mine"}}, {"run", "deck.yaml", "-q", "-o", "o"}, 2,
       {"o:", "notes.txt"}});
  add({"run_output_dot", {D}, {"run", "deck.yaml", "-q", "-o", "."}, 2, {".", "not . or .."}});
  add({"run_output_read_only", {D}, {"run", "deck.yaml", "-q", "-o", "/proc/sf_robustness_run"}, 2, {"/proc/sf_robustness_run"}});
  add({"trim_output_under_a_file", {deck(ref_plus("trim:\n  targets: {CT_over_sigma: 0.08}\n  unknowns: [theta75]\n")), {"f", "x"}},
       {"trim", "deck.yaml", "-q", "-o", "f/sub"}, 2, {"f/sub"}});
  add({"trim_without_section", {D}, {"trim", "deck.yaml", "-q", "-o", "out"}, 2, {"trim", "missing"}});
  add({"manoeuvre_output_under_a_file", {D, {"m.csv", motion(good_rows)}, {"f", "x"}},
       {"manoeuvre", "deck.yaml", "--motion", "m.csv", "-o", "f/sub"}, 2, {"f/sub"}});
  add({"modes_output_under_a_file", {D, {"f", "x"}}, {"modes", "deck.yaml", "-o", "f/sub"}, 2, {"f/sub"}});
  add({"modes_extra_argument", {D}, {"modes", "deck.yaml", "extra"}, 2, {"extra"}});
  add({"modes_unknown_option", {D}, {"modes", "deck.yaml", "--bogus"}, 2, {"--bogus"}});
  add({"modes_elements_too_few", {D}, {"modes", "deck.yaml", "--elements", "1"}, 2, {"--elements"}});
  add({"modes_set_bad_value", {D}, {"modes", "deck.yaml", "--set", "blade.stations[2].GJ=-1"}, 2, {"blade.stations[2].GJ"}});
  add({"modes_set_out_of_range", {D}, {"modes", "deck.yaml", "--set", "blade.stations[7].GJ=1"}, 2,
       {"--set blade.stations[7].GJ", "4 entries"}});
  add({"modes_set_malformed", {D}, {"modes", "deck.yaml", "--set", "rotor.radius"}, 2, {"--set", "key.path=value"}});
  add({"modes_elements_too_many", {D}, {"modes", "deck.yaml", "--elements", "100000"}, 2, {"--elements"}});
  add({"modes_deck_error_names_file", {deck(ref({{"GJ: 362500, cg", "GJ: -1, cg"}}))}, {"modes", "deck.yaml"}, 2,
       {R + ":", "blade.stations[2].GJ"}});
  add({"unknown_command", {}, {"rnu", "deck.yaml"}, 2, {"rnu"}});
  add({"no_command", {}, {}, 2, {"subcommand"}});
  return t;
}

// gtest prints a parameter in test listings (and ctest keeps it in the name): the case name.
void PrintTo(const BadInput& b, std::ostream* os) { *os << b.name; }

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, ExitsWithItsCodeNamesTheCulpritWritesNothing) {
  const BadInput& b = GetParam();
  const fs::path dir = fs::path(::testing::TempDir()) / "sf_robustness" / b.name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const auto& f : b.files) {
    const fs::path p = dir / f.name;
    fs::create_directories(p.parent_path());
    if (f.folder) {
      fs::create_directories(p);
    } else if (f.sparse_size > 0) {
      std::ofstream(p).close();
      fs::resize_file(p, f.sparse_size);
    } else {
      std::ofstream(p, std::ios::binary) << f.text;
    }
  }
  const auto before = snapshot(dir);
  const CliResult r = run_cli(kCli, b.args, dir, {60, -1});
  const std::string msg = r.err + r.out;
  EXPECT_EQ(r.code, b.code) << msg;
  for (const auto& c : b.culprit) EXPECT_NE(msg.find(c), std::string::npos) << "'" << c << "' not named in: " << msg;
  // The library's own wording never reaches the user.
  for (const char* raw : {"terminate called", "bad conversion", "invalid node", "basic_filebuf", "filesystem error",
                          "vector::", "std::", "got '(nothing)'", ": got"}) {
    if (std::string(raw) == ": got" && msg.find("error: : got") == std::string::npos) continue;  // only an empty key
    EXPECT_EQ(msg.find(raw), std::string::npos) << "raw message '" << raw << "' in: " << msg;
  }
  EXPECT_EQ(snapshot(dir), before) << "files written or changed by a failing command: " << msg;
  EXPECT_LT(r.seconds, 30.0) << "bounded work: a bad input must fail fast";
}

INSTANTIATE_TEST_SUITE_P(Robustness, BadInputTest, ::testing::ValuesIn(table()),
                         [](const ::testing::TestParamInfo<BadInput>& i) {
                           std::string n = i.param.name;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(Robustness, TableSize) {
  // The suite's size is part of what it promises (about 150 representative bad inputs).
  EXPECT_GE(table().size(), 150u);
}

}  // namespace
