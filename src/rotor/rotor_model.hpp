#pragma once
// The immutable rotor model of the Blade Response Program (report, "Blade Response Program";
// docs/blade_response.md): the blade, its uncoupled modes, the aerodynamic span stations with
// every mode shape sampled there, the structural quadrature points for the coupling integrals,
// the section aerodynamic model, the flight condition, controls and solution options. Built once
// from a deck; any number of runs (RotorData) share it, as MuJoCo's mjModel / mjData.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "airfoil/factory.hpp"
#include "airfoil/section_model.hpp"
#include "rotor/control_convention.hpp"
#include "structure/blade_properties.hpp"
#include "structure/modes.hpp"

namespace stallflutter::rotor {

/// Blade pitch inputs (report's convention): theta = theta75 + theta1 (r/R - 0.75)
/// - A1s cos(psi) - B1s sin(psi) - K_pbeta beta + theta_e.
struct Controls {
  double theta75 = 0.0;  ///< collective pitch at 0.75R, rad
  double A1s = 0.0;      ///< lateral cyclic, coefficient of -cos(psi), rad
  double B1s = 0.0;      ///< longitudinal cyclic, coefficient of -sin(psi), rad

  bool operator==(const Controls&) const = default;
};

struct FlightCondition {
  double mu = 0.0;              ///< advance ratio V cos(alpha_s) / (Omega R)
  double shaft_angle = 0.0;     ///< alpha_s, rad, positive tilted downstream (aft)
  double density = 1.225;       ///< air density rho, kg/m^3
  double speed_of_sound = 340.294;  ///< a, m/s
};

enum class InflowModel { Momentum, Prescribed };

/// Variable inflow over the disc (docs/inflow.md): None (uniform), the Circulation Program's
/// prescribed wake (report), or, beyond the report, Drees' linear inflow, Pitt-Peters and
/// Peters-He dynamic inflow (steady states driven by the rotor's thrust and hub moments) and a
/// free-vortex wake. The prescribed wake and Drees keep the momentum inflow
/// (InflowModel::Momentum) for the mean: it convects the wake / scales the Drees distribution.
enum class VariableInflow { None, PrescribedWake, Drees, PittPeters, PetersHe, FreeWake };

struct InflowOptions {
  InflowModel model = InflowModel::Momentum;  ///< momentum (Glauert) iterated with thrust, or prescribed
  double lambda_prescribed = 0.0;   ///< total inflow ratio lambda (positive down) for Prescribed
  double relaxation = 0.5;          ///< under-relaxation of the momentum inflow update per revolution
  std::array<double, 3> harmonic_cos{0.0, 0.0, 0.0};  ///< added lambda: h0 + h1 cos(psi) + h2 cos(2 psi)
  VariableInflow variable = VariableInflow::None;  ///< deck inflow.model prescribed_wake | drees
  int iterations = 1;               ///< blade response <-> circulation passes (report: 1, Figure 1)
  int wake_turns = 4;               ///< prescribed-wake length, revolutions
  double wake_dpsi = 15.0 * 3.14159265358979323846 / 180.0;  ///< wake / disc-mesh azimuth step, rad
  double core_radius_R = 0.02;      ///< vortex cut-off distance, fraction of R (report: 0.02R)
  int harmonics = 4;                ///< Peters-He: highest azimuthal harmonic of the inflow
  int radial_shapes = 4;            ///< Peters-He: radial shape functions per harmonic
  int max_passes = 20;              ///< Pitt-Peters / Peters-He / free wake: inflow <-> blade-response passes at most
  double pass_tolerance = 1e-4;     ///< those passes stop when the inflow map changes by less (inflow ratio)
  // Free-vortex wake (inflow/free_wake.hpp, docs/inflow.md).
  double free_wake_dpsi = 0.0;      ///< wake azimuth step, rad (0: the largest divisor of 360/b deg not above 10 deg)
  int free_wake_turns = 4;          ///< far-wake length, revolutions
  int free_turns = 2;               ///< of which free (the rest continues straight at the velocity of the free end)
  int free_wake_passes = 4;         ///< blade-response <-> free-wake passes at most
  double free_wake_pass_tolerance = 2e-3;  ///< ... fewer once the map changes by less (RMS inflow ratio)
  double near_wake_deg = 30.0;      ///< age of the full trailed sheet before roll-up, deg (rounded to wake steps, >= 1)
  int inboard_trailers = 3;         ///< far-wake trailers inboard of the circulation peak (1: a root vortex; deck default 1 below mu 0.1)
  double initial_core_c = 0.5;      ///< core radius of the rolled-up vortices at release, fraction of chord
  double near_core_c = 0.05;        ///< core radius of the trailed sheet and bound vortex, fraction of chord
  double core_a1 = 6.5e-5;          ///< Squire / Bhagwat-Leishman coefficient: delta = 1 + a1 Gamma_v / nu
  double wake_relaxation = 0.5;     ///< geometry under-relaxation per iteration
  double wake_tolerance = 1e-5;     ///< free-wake convergence: RMS change of the blade's induced inflow per iteration
  int wake_iterations = 30;         ///< geometry iterations per pass at most
};

/// How the acceleration parameter B = (c/2U)^2 alpha_ddot reaches the section model
/// (docs/blade_response.md, "The B parameter"):
/// - Filtered (default): alpha_ddot = (alpha_dot - z)/tau_B with tau_B dz/dt = alpha_dot - z,
///   a first-order "dirty derivative" with tau_B = b_filter_time x c/(2U) (one semichord
///   convective time by default): a time-continuous model, so results converge as dpsi -> 0;
///   the tables' B-dependence then acts as an aerodynamic inertia lagged by tau_B;
/// - Consistent: alpha_ddot of the accelerations being solved for (theta_ddot by Newton within
///   the step, phi_ddot filtered with tau_B): the tables' B-dependence as an instantaneous
///   aerodynamic inertia; where its slope would leave the pitch inertia below
///   `b_inertia_margin` of the structural one, that step falls back to the previous step's B
///   (counted). In deep stall this limit is dynamically unstable (docs);
/// - Report: the report's form, the elastic-torsion acceleration of the previous step (its
///   effect scales with the step: results drift as dpsi -> 0).
enum class BParameter { Report, Consistent, Filtered };

/// The first iterate of a step (solution.predictor). Acceleration: the accelerations
/// extrapolated linearly from the last two steps. Force: the generalized force extrapolated
/// linearly from the last two steps, and the accelerations that the step's linear (Newmark)
/// equations give for it: the structural response, stiff in the high modes, is then solved
/// for, and only the slower aerodynamic load is extrapolated.
enum class StepPredictor { Acceleration, Force };
/// The acceptance test of a step's iterate (solution.iteration_test). Global: max_i |delta q_i|
/// below iteration_tolerance x max_i |q_i| (the largest coordinate, in practice the flap).
/// PerMode: every |delta q_i| below iteration_tolerance x that coordinate's own amplitude (its
/// largest |q_i| over the current and previous revolution), so that a small torsion mode is
/// held to its own size rather than the flap's.
enum class IterationTest { Global, PerMode };

/// One airfoil of the span (deck aero.airfoils): a span range with its own section data. The
/// stations between two ranges blend the two airfoils' coefficients linearly over
/// AeroOptions::airfoil_transition_R centred on the boundary.
struct SpanAirfoil {
  std::string name;                 ///< deck name, reported per station
  double r_begin_R = 0.0;           ///< inboard end of the range, fraction of R
  double r_end_R = 1.0;             ///< outboard end, fraction of R
  airfoil::AirfoilConfig airfoil;   ///< section model, steady table (null: built-in NACA 0012), unsteady tables
  std::string steady_source;        ///< the steady table: a C81 file path or "builtin naca0012"
  std::string unsteady_source;      ///< uac: the unsteady tables' file, or "TR 70-2 Tables I, II, IV"
};

struct AeroOptions {
  airfoil::AirfoilConfig airfoil;   ///< section model and its options (aero.model: uac | steady | lb)
  /// Airfoils along the span (aero.airfoils); empty: `airfoil` everywhere.
  std::vector<SpanAirfoil> airfoils;
  double airfoil_transition_R = 0.0;  ///< width of the linear blend at each airfoil boundary, fraction of R
  int stations = 20;                ///< aerodynamic span stations (strip midpoints)
  double root_cutout_R = 0.2;       ///< inboard end of the lifting blade, fraction of R
  BParameter b_parameter = BParameter::Filtered;  ///< how B = (c/2U)^2 alpha_ddot is formed
  double b_filter_time = 1.0;       ///< Filtered (and phi_ddot of Consistent): tau_B in semichord times c/(2U), -
  double b_inertia_margin = 0.1;    ///< Consistent: smallest pitch inertia left by the B slope, fraction of structural, -
  bool enabled = true;              ///< false: in-vacuo (verification)
};

struct SolutionOptions {
  double dpsi = 1.0 * 3.14159265358979323846 / 180.0;  ///< azimuth step, rad
  int max_revolutions = 24;         ///< revolution limit
  int min_revolutions = 4;          ///< revolutions before convergence is accepted
  double tolerance = 2e-3;          ///< rev-to-rev change of C_BPM (relative to its PTP) and of C_T
  /// A self-excited response is stationary, not periodic: it is accepted ("stationary") when the
  /// metrics of the last `stationary_revolutions` revolutions (C_T, 1/2 PTP C_BPM and its
  /// self-excited part) lie within +-stationary_band of their mean (the self-excited part
  /// relative to the total 1/2 PTP) and show no trend beyond half the band.
  int stationary_revolutions = 8;   ///< window of revolutions the stationary test looks at, -
  double stationary_band = 0.10;    ///< half-width of the band, fraction of the window mean, -
  /// Fraction of steps that may end at the iteration limit before the run is "not converged".
  double max_iteration_limit_fraction = 0.01;  ///< fraction of steps, -
  int max_iterations = 12;          ///< iterations on the accelerations per step (a cap: most steps take 2-3)
  double iteration_tolerance = 1e-7;  ///< on |delta qdd| dt^2/4, relative to the largest |q| (Global) or each mode's amplitude (PerMode)
  StepPredictor predictor = StepPredictor::Acceleration;  ///< first iterate of a step
  IterationTest iteration_test = IterationTest::Global;   ///< acceptance test of an iterate
  double structural_damping = 0.0;  ///< viscous damping of the elastic modes, fraction of critical
  int flatwise_modes = 3, edgewise_modes = 2, torsion_modes = 2;  ///< elastic modes kept
  bool rigid_flap = true, rigid_lag = true;  ///< keep the rigid modes (articulated blade)
};

struct OutputOptions {
  std::vector<double> bending_stations_R{0.46, 0.65};  ///< where flatwise/edgewise/torsion moments are written
  std::vector<double> airload_stations_R{0.75};        ///< where section airloads (M^2 c_n, ...) are written
  bool disc_maps = true;            ///< write r x psi maps of alpha, C_n, C_m and data region (and the work maps)
  /// Channels written (io/channels.hpp): names or glob patterns; empty: every channel.
  std::vector<std::string> channels;
  std::vector<int> blades;          ///< blades written (0-based); empty: all
  int revolutions = 1;              ///< revolutions kept in the outputs (the last N)
  int harmonics = 10;               ///< highest harmonic in harmonics.csv
  bool imperial = false;            ///< CSV channels in ft, lbf, slug (names with those units)
};

/// Everything a run needs, in SI.
struct RotorConfig {
  std::string name;
  structure::BladeProperties blade;
  Controls controls;                  ///< the blade's controls (report's form, blade axes)
  ControlConvention control_convention;  ///< how the deck stated them (outputs and trim write them back so)
  FlightCondition flight;
  InflowOptions inflow;
  AeroOptions aero;
  SolutionOptions solution;
  OutputOptions outputs;
};

/// Which motion a modal coordinate describes.
enum class DofKind { Flap, Lag, Torsion };

/// One aerodynamic span station (strip midpoint) with the mode shapes sampled there.
struct AeroStation {
  double r;          ///< radius from the shaft, m
  double dr;         ///< strip width, m
  double chord;      ///< m
  double twist;      ///< built-in twist theta_1 (r/R - 0.75) or the deck's, rad
  double x_ea;       ///< elastic axis aft of the leading edge, fraction of chord
  int airfoil = 0;        ///< index into RotorModel::section_models (weight 1 - blend)
  int airfoil_b = -1;     ///< the second model of a blend (-1: none)
  double blend = 0.0;     ///< weight of airfoil_b in the coefficients, [0, 1)
  Eigen::VectorXd phi;    ///< value of every mode at r (flap/lag: m per unit q; torsion: rad per unit q)
  Eigen::VectorXd dphi;   ///< slope of every mode at r (1/m)
};

/// One structural quadrature point (Gauss points of the FE elements and concentrated masses).
struct StructPoint {
  double r;          ///< radius, m
  double w;          ///< weight: dr for distributed points (m), 1 for a concentrated mass
  double m;          ///< mass per length (kg/m) or mass (kg)
  double I_theta;    ///< pitch inertia per length about the elastic axis (kg m) or inertia (kg m^2)
  double m_ycg;      ///< mass times cg offset ahead of the elastic axis (kg or kg m)
  double dEI;        ///< EI_edge - EI_flap, N m^2 (0 for concentrated masses)
  double twist;      ///< built-in twist, rad
  Eigen::VectorXd phi, dphi, ddphi;  ///< value, slope and curvature of every mode
};

/// Stations that share one section model, contiguous in the stations' order: the batched
/// station loop makes one section-model call per group (blade/ and response.cpp).
struct AirfoilGroup {
  int first = 0;                 ///< first station of the group
  int count = 0;                 ///< stations in the group
  const airfoil::SectionModel* model = nullptr;  ///< their section model (owned by RotorModel)
  std::size_t state_offset = 0;  ///< their state in RotorData::airfoil_state, doubles
  std::size_t state_size = 0;    ///< doubles of state per station
};

/// The immutable model.
struct RotorModel {
  RotorConfig config;                 ///< the inputs, SI
  structure::BladeModes modes;        ///< uncoupled modes at the operating speed
  std::vector<const structure::Mode*> dof_modes;  ///< the modes kept, one per coordinate
  std::vector<DofKind> dof_kind;      ///< kind of each coordinate
  std::vector<int> flap, lag, torsion;  ///< coordinate indices of each family
  int rigid_flap = -1;                ///< coordinate of the rigid flap mode (-1: none)
  int rigid_lag = -1;                 ///< coordinate of the rigid lag mode (-1: none)
  Eigen::VectorXd modal_mass;         ///< generalized mass of each coordinate
  Eigen::VectorXd modal_stiffness;    ///< M_i omega_i^2 (rotating, from the FE)
  Eigen::VectorXd modal_damping;      ///< viscous damping (structural + lag damper)
  Eigen::VectorXd torsion_root;       ///< gamma_k(e) of each coordinate (0 for bending), rad per unit q
  Eigen::VectorXd I_theta_gamma;      ///< int I_theta gamma_k dr (torsion coordinates), kg m^2 per unit q
  Eigen::VectorXd m_ycg_phi;          ///< int m y_cg phi_i dr (flap coordinates), kg m per unit q
  /// Coriolis tensor: lag force j = sum_{i,k} C[j](i,k) q_i qdot_k over flap coordinates i, k.
  std::vector<Eigen::MatrixXd> coriolis;
  std::vector<AeroStation> stations;  ///< aerodynamic stations, root to tip
  std::vector<StructPoint> points;    ///< structural quadrature points
  std::shared_ptr<const airfoil::SectionModel> airfoil;  ///< section model of the first airfoil (the only one without aero.airfoils)
  /// The section model of every airfoil along the span (one per AeroOptions::airfoils entry, or
  /// just `airfoil`); stations index them (rotor/station_aero.hpp evaluates a station).
  std::vector<std::shared_ptr<const airfoil::SectionModel>> section_models;
  std::vector<std::string> airfoil_names;  ///< name of each section model's airfoil
  std::size_t model_state_slot = 0;   ///< doubles of section state per model slot (largest state_size)
  std::size_t station_state = 0;      ///< doubles of section state per station (one slot, two with blends)
  /// The section model of every station without a blend, and the stations grouped by it
  /// (group_stations_by_airfoil): the batched station loop and the state layout read these.
  /// With a blend anywhere (blended_stations) the stations are evaluated one by one through
  /// station_coefficients, each with station_state doubles of state.
  std::vector<const airfoil::SectionModel*> station_airfoil;
  std::vector<AirfoilGroup> airfoil_groups;  ///< contiguous runs of stations with one model
  bool blended_stations = false;             ///< some station blends two airfoils
  std::size_t airfoil_state_size = 0;        ///< doubles of section state of all stations
  std::size_t airfoil_state_max = 0;         ///< the largest state of one station, doubles
  /// Virtual pitch rotation of the rigid flap coordinate: theta holds -K_pbeta beta, so a unit
  /// rigid-flap q rotates every section by -K_pbeta/(R - e) rad (0 without rigid flap). Every
  /// distributed pitching moment does work through it: the delta-3 reaction in the flap equation.
  double gamma_flap = 0.0;
  double omega = 0.0;                 ///< rotor speed, rad/s
  double radius = 0.0;                ///< R, m
  double hinge = 0.0;                 ///< e, m
  double k_control = 0.0;             ///< control-system stiffness k_c, N m/rad
  double norm_force = 0.0;            ///< rho pi R^2 (Omega R)^2 (rho of the deck's atmosphere), N
  double norm_moment = 0.0;           ///< rho pi R^3 (Omega R)^2, N m
  double solidity = 0.0;              ///< b c / (pi R)
  int n_dof = 0;                      ///< number of modal coordinates

  // Dense forms of the tables above for the inner loop (rows: points or stations, columns:
  // coordinates; the families are contiguous column blocks, see flap_begin()).
  Eigen::MatrixXd pt_phi, pt_dphi;    ///< mode values and slopes at the structural points
  Eigen::ArrayXd pt_w, pt_r, pt_I, pt_mycg, pt_twist;  ///< weight, radius, I_theta, m y_cg, twist per point
  Eigen::ArrayXd pt_sin_tw, pt_cos_tw;  ///< sin and cos of the built-in twist per point
  Eigen::ArrayXd pt_mass;            ///< mass per length (or mass) per point
  Eigen::MatrixXd pt_ddphi;           ///< mode curvatures at the structural points, 1/m^2 per unit q
  Eigen::ArrayXd pt_dEI;              ///< EI_edge - EI_flap per point, N m^2
  /// Radial foreshortening integrals at the points, G_ik(r) = int_e^r phi_i' phi_k', for the
  /// radial kinematics of force summation: one column per pair i <= k (G is symmetric), the
  /// flap pairs (0,0), (0,1), ..., (1,1), ... over the flap coordinates, then the lag pairs.
  Eigen::MatrixXd pt_G;
  Eigen::MatrixXd st_phi, st_dphi;    ///< mode values and slopes at the aerodynamic stations
  // Station tables of the batched loop (one entry per station).
  Eigen::ArrayXd st_r, st_dr, st_chord, st_twist, st_x_ea;  ///< radius m, strip width m, chord m, twist rad, EA/chord
  Eigen::ArrayXd st_x4, st_x34;       ///< quarter- and three-quarter-chord points aft of the EA, m
  // Per-point constants of the structural terms, in the units of their loads (points).
  Eigen::ArrayXd pt_kI;               ///< Omega^2 w I_theta, N m per rad (per point)
  Eigen::ArrayXd pt_kmy;              ///< Omega^2 w m y_cg, N
  Eigen::ArrayXd pt_krmy;             ///< Omega^2 w r m y_cg, N m
  Eigen::ArrayXd pt_kEI;              ///< w (EI_edge - EI_flap), N m^3
  Eigen::ArrayXd pt_wI;               ///< w I_theta, kg m^2
  Eigen::ArrayXd pt_ycg;              ///< cg offset ahead of the EA, m (force summation)
  Eigen::ArrayXd pt_mw;               ///< w m, kg
  Eigen::ArrayXd pt_Icg_w;            ///< w (I_theta - m y_cg^2), kg m^2 (pitch inertia about the cg)
  /// Modal integrals of the loads that are known functions of psi and theta_c (the structural
  /// quadrature only re-projects them): int m y_cg cos(twist) phi_a, int m y_cg sin(twist) phi_a,
  /// int m phi_a, int m r phi_a over every coordinate (kg m, kg m, kg, kg m per unit q) and
  /// int I_theta (kg m^2).
  Eigen::VectorXd mi_mycg_cos, mi_mycg_sin, mi_mass, mi_mass_r;
  double int_I = 0.0;
  /// Pitch-dependent matrices as exact trigonometric functions of the control pitch theta_c
  /// (docs/blade_response.md, section 3): M(theta_c) = M0 + cos(theta_c) Mc + sin(theta_c) Ms,
  /// K(theta_c) = K0 + cos(2 theta_c) Kc + sin(2 theta_c) Ks; control-free, so never stale.
  Eigen::MatrixXd M0, Mc, Ms, K0, Kc, Ks;
  int steps_per_rev = 0;              ///< 2 pi / dpsi (rounded)
  double dt = 0.0;                    ///< time step, s

  int n_stations() const { return static_cast<int>(stations.size()); }
  /// First coordinate of each family (the families are contiguous: flap, lag, torsion).
  int flap_begin() const { return flap.empty() ? 0 : flap.front(); }
  int lag_begin() const { return lag.empty() ? 0 : lag.front(); }
  int torsion_begin() const { return torsion.empty() ? 0 : torsion.front(); }
};

/// Control pitch theta_c(psi) = theta75 - A1s cos(psi) - B1s sin(psi), rad.
double control_pitch_at(const Controls& c, double psi);

/// Mass and stiffness matrices at the control pitch theta_c: modal masses and rotating
/// stiffnesses of the FE modes plus the couplings through the pitch angle (cg-offset inertia,
/// pitch-rotated bending stiffness) and the pitch-flap constraint (docs/blade_response.md,
/// section 3), from the model's trigonometric decomposition.
void mass_stiffness_at_pitch(const RotorModel& m, double theta_c, Eigen::MatrixXd& M, Eigen::MatrixXd& K);

/// Groups the stations by m.station_airfoil into m.airfoil_groups (contiguous runs of one model)
/// and lays out their section states (airfoil_state_size, each group's offset).
void group_stations_by_airfoil(RotorModel& m);

/// Builds the model (modal analysis, station tables, quadrature). Throws InputError for
/// inconsistent options (naming the deck key).
std::shared_ptr<const RotorModel> build_rotor_model(const RotorConfig& config);

/// Foreshortening integrals G_ab(r) = int_e^r phi_a' phi_b' over the coordinates `family` (the
/// flap or the lag coordinates of the model) at each of `radii`, m: the trapezoid rule on a
/// uniform grid of 600 intervals from the hinge to the tip, interpolated linearly in r. The radial
/// shortening of a point at r is u = -1/2 sum_ab G_ab(r) q_a q_b (docs/blade_response.md). Needs
/// only the model's modes, dof_modes, hinge and radius (build_rotor_model calls it for pt_G and
/// the Coriolis tensor; force summation at other radii, rotor/section_loads.hpp).
std::vector<Eigen::MatrixXd> foreshortening_integrals(const RotorModel& m, const std::vector<int>& family,
                                                      const std::vector<double>& radii);

/// The integrals of foreshortening_integrals at each point as a table for the modal sums: one row
/// per point, one column per pair (a, b), a <= b (G is symmetric), the flap pairs (0,0), (0,1),
/// ..., (1,1), ... then the lag pairs (the order of blade::foreshortening_factors). `flap` and
/// `lag` hold one matrix per point (0 x 0 for a family without coordinates).
Eigen::MatrixXd foreshortening_pair_columns(const std::vector<Eigen::MatrixXd>& flap,
                                            const std::vector<Eigen::MatrixXd>& lag);

}  // namespace stallflutter::rotor
