#pragma once
// The state, inputs and outputs of one Blade Response run (the "data" half; see
// rotor_model.hpp). As MuJoCo keeps `ctrl` in mjData, the controls and the flight condition a
// run is solved at live here, not in the model: trim and manoeuvres change them between or
// during runs, and the per-azimuth matrices derived from them are rebuilt from the model's
// control-free parts whenever they change (nothing cached can go stale).
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Dense>

#include "airfoil/section_model.hpp"
#include "blade/workspace.hpp"
#include "inflow/inflow_map.hpp"
#include "rotor/rotor_model.hpp"

namespace stallflutter::rotor {

/// What a run is solved at: the pilot's controls and the flight condition (the atmosphere,
/// rho and a, is part of the case and stays in the model's config).
struct RotorInputs {
  Controls controls;         ///< theta75, A1s, B1s, rad
  double mu = 0.0;           ///< advance ratio V cos(alpha_s) / (Omega R), -
  double shaft_angle = 0.0;  ///< alpha_s, rad, positive tilted downstream (aft)

  bool operator==(const RotorInputs&) const = default;
};

/// The inputs a deck gives (its controls and flight section).
RotorInputs inputs_from_config(const RotorConfig& config);

/// Section quantities at one aerodynamic station and step.
struct StationState {
  double alpha = 0;     ///< quarter-chord angle of attack, rad
  double alpha34 = 0;   ///< three-quarter-chord angle of attack (geometric c/4 in reversed flow), rad
  double A = 0, B = 0;  ///< unsteady parameters c alpha_dot/2U, (c/2U)^2 alpha_ddot, -
  double mach = 0;      ///< section Mach number, -
  double U = 0;         ///< resultant velocity, m/s
  double phi = 0;       ///< inflow angle atan2(u_P, u_T), rad
  double theta = 0;     ///< total pitch incl. twist, -K_pbeta beta and elastic twist, rad
  double theta_e = 0;   ///< elastic twist, rad
  double lag_slope = 0; ///< local lag angle v' (lead positive), rad: the free stream is resolved at psi + v'
  double cn = 0, cm = 0, cl = 0, cd = 0;  ///< section coefficients, -
  airfoil::Region region_cn = airfoil::Region::Steady;  ///< data region of C_n
  airfoil::Region region_cm = airfoil::Region::Steady;  ///< data region of C_m
  double fz = 0;        ///< out-of-plane aerodynamic force per length (up), N/m
  double fx = 0;        ///< in-plane aerodynamic force per length opposing rotation, N/m
  double m_ea = 0;      ///< aerodynamic moment per length about the elastic axis, nose up, N m/m
  double lambda = 0;    ///< inflow ratio used at the station (positive down), -
  double phidot = 0;    ///< d(phi)/dt at the committed step, rad/s
  double phiddot = 0;   ///< d2(phi)/dt2 from the last two committed steps, rad/s^2
  double phidot_next = 0;  ///< d(phi)/dt at the step being computed, rad/s
  double alpha_dot = 0;    ///< d(alpha)/dt at the committed step, rad/s (B filter input)
  double b_filter = 0;     ///< B filter state: alpha_dot low-passed with tau_B, rad/s (b_parameter: filtered)
  double b_filter_next = 0;  ///< its value at the step being computed, rad/s
  double phi_filter = 0;     ///< phi_dot low-passed with tau_B, rad/s (consistent B: phi_ddot = (phi_dot - it)/tau_B)
  double phi_filter_next = 0;  ///< its value at the step being computed, rad/s
};

/// Blade root loads by force summation (aerodynamic, inertial and centrifugal) at the hinge,
/// the loads the blade exerts on the hub, in the hub-rotating frame of the blade: r radially
/// out, t in the direction of rotation (lead), z up the shaft.
struct RootLoads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< (F_r, F_t, F_z) shear at the hinge, N
  /// Moment about the hinge point in the hub-rotating axes (r, t, z), N m.
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  /// The same moment about the blade's hinge axes (feathering about the lagged blade axis, flap
  /// about the lagged flap-hinge axis, lag about z), N m: for an articulated blade the flap
  /// part is ~0 and the lag part the damper moment; the feathering part is the pitch-link
  /// moment by force summation.
  Eigen::Vector3d hinge_moment = Eigen::Vector3d::Zero();
};

/// Rotor-level quantities of one step (this blade).
struct StepOutput {
  double psi = 0;            ///< azimuth of blade 0, rad (0 = downstream)
  double time = 0;           ///< s since the start
  double root_moment = 0;    ///< blade root pitching moment (deflection method k_c theta_e(e)), nose up, N m
  double root_moment_fs = 0; ///< the same by force summation over the span, N m
  double thrust = 0;         ///< aerodynamic force along the shaft, N
  double h_force = 0;        ///< aerodynamic in-plane force, +downstream (x), N
  double y_force = 0;        ///< aerodynamic in-plane force, +advancing side (y), N
  double torque = 0;         ///< aerodynamic torque about the shaft (drag direction), N m
  double flap = 0;           ///< rigid flap angle beta, rad
  double flap_accel = 0;     ///< beta double-dot, rad/s^2
  double lag = 0;            ///< rigid lag angle zeta (lead positive), rad
  RootLoads root;            ///< root shears and moments by force summation (rotating frame)
  /// This blade's loads on the hub in shaft axes (x downstream, y advancing side, z up the shaft),
  /// about the hub centre; the feathering moment goes to the pitch link, not the hub.
  Eigen::Vector3d hub_force = Eigen::Vector3d::Zero();   ///< N
  Eigen::Vector3d hub_moment = Eigen::Vector3d::Zero();  ///< N m
};

/// Prescribed fuselage (hub) motion at the current time, for manoeuvres (report Appendix I).
/// Hub axes: x downstream (psi = 0), y toward the advancing side (psi = 90 deg), z up the shaft.
struct HubState {
  double theta75 = 0, A1s = 0, B1s = 0;            ///< controls, rad
  double theta75_d = 0, A1s_d = 0, B1s_d = 0;      ///< their rates, rad/s
  double theta75_dd = 0, A1s_dd = 0, B1s_dd = 0;   ///< their accelerations, rad/s^2
  Eigen::Vector3d air_velocity = Eigen::Vector3d::Zero();  ///< air velocity relative to the hub, hub axes, m/s
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();  ///< hub acceleration minus gravity, change since the start, m/s^2
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();      ///< fuselage angular velocity, hub axes, rad/s
  Eigen::Vector3d omega_dot = Eigen::Vector3d::Zero();  ///< its derivative, rad/s^2
};

/// Per-azimuth matrices of steady flight at the run's controls, built by prepare_inputs from the
/// model's control-free parts (rotor_model.hpp) and rebuilt whenever the controls differ from
/// the ones they were built at.
struct StepMatrices {
  Controls built_for;                         ///< the controls these were built at
  bool valid = false;                         ///< false: rebuild before use
  std::vector<Eigen::MatrixXd> M, K;          ///< mass and stiffness at psi_k = k dpsi
  std::vector<Eigen::PartialPivLU<Eigen::MatrixXd>> lu;  ///< M + h/2 C + h^2/4 K factorised
};

/// Counters of the step solution, for the summary.
struct StepDiagnostics {
  int iterations_last = 0;        ///< fixed-point / Newton iterations of the last step
  long steps = 0;                 ///< steps counted since the last reset
  long max_iterations_hit = 0;    ///< steps that ended at the iteration limit
  long iterations_total = 0;      ///< iterations summed over the counted steps
  long b_lagged_steps = 0;        ///< steps where the B inertia rule fell back to the lagged B
  long jacobian_evaluations = 0;  ///< B-Jacobians formed (consistent B)
  long force_evaluations = 0;     ///< generalized-force evaluations (forces()) in the counted steps
};

/// Preallocated working memory of step() and initialize() (sized once for the model by
/// prepare_workspace in response.cpp): a step allocates nothing. Scratch between steps.
struct StepWorkspace {
  int n_dof = -1;                      ///< the model size it was sized for (-1: not yet)
  blade::StationArrays st;             ///< per-station quantities of the iterate
  blade::PointArrays pt;               ///< per-point quantities of the iterate
  std::vector<double> state;           ///< section-model states advanced by the iterate
  std::vector<double> scratch;         ///< one station's state (default B-perturbed evaluation)
  Eigen::VectorXd qp, qdp, rhs_lin;    ///< Newmark predictors and the linear right-hand side
  Eigen::VectorXd qdd, q1, qd1, F, rhs, next;  ///< the iterate and its generalized forces
  Eigen::VectorXd F0;                  ///< generalized forces known from psi and theta_c alone
  Eigen::VectorXd Cw, Sw;              ///< int m y_cg cos(theta_0) phi, int m y_cg sin(theta_0) phi at psi, kg m
  Eigen::MatrixXd J, A, M_live, K_live;  ///< B-Jacobian, Newton matrix, manoeuvre matrices
  Eigen::VectorXd tol_q;               ///< per-mode test: the bound on each |delta q_i| of this step, m or rad
  Eigen::VectorXd Jq;                  ///< J qdd (B-Jacobian times the accelerations)
  Eigen::MatrixXd Jmax, Mp;            ///< inertia rule: the larger-slope Jacobian and the pitch block
  std::vector<double> bj_g, bj_kfa;    ///< B-Jacobian: pitch shapes (stations x pitch coordinates) and k times the load shapes (stations x n_dof) of the stations with B-slopes
  std::vector<double> fore_ku, fore_kud, fore_kudd;  ///< force summation: the factors of each pair of model.pt_G for u, u_dot, u_ddot, m^2 (per m of G) and rates
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_newton, lu_live;
  Eigen::LLT<Eigen::MatrixXd> llt;     ///< inertia rule's test
  // The azimuth of the step being solved and what depends on it alone.
  double psi = 0;                      ///< this blade's azimuth, rad
  bool quasi_static_start = false;     ///< initialize()'s mean-load passes are running (error locations say so)
  double sin_psi = 0, cos_psi = 1;     ///< sin and cos of psi (the stations' angle addition), -
  double th_c = 0, th_c_d = 0, th_c_dd = 0;  ///< control pitch and its rates, rad, rad/s, rad/s^2
  double hub_pitch_rate = 0;           ///< manoeuvres: Omega (p_y cos psi - p_x sin psi), rad/s^2
  double fs0 = 0;                      ///< force-summation root moment known from psi alone, N m
  // Scalars of the last evaluation.
  double fs_moment = 0;                ///< force-summation root moment of the structural terms, N m
};

struct RotorData {
  RotorInputs in;                 ///< controls and flight condition of this run
  long step = 0;                  ///< steps taken
  double psi = 0;                 ///< current azimuth of blade 0, rad (unwrapped)
  double psi_offset = 0;          ///< this blade's azimuth ahead of blade 0, 2 pi k / b (manoeuvres)
  std::optional<HubState> hub;    ///< prescribed fuselage motion and controls (manoeuvres); none in steady flight
  Eigen::VectorXd q, qd, qdd;     ///< modal coordinates (m or rad per the unit-tip shapes), rates, accelerations
  Eigen::VectorXd qdd_prev;       ///< accelerations of the previous step (predictor)
  Eigen::VectorXd F_prev, F_prev2;  ///< generalized forces of the last evaluation of the previous two steps (force predictor), N or N m
  int F_history = 0;              ///< how many of F_prev, F_prev2 hold a step's forces (0-2)
  /// Largest |q_i| over the revolution in progress and over the previous one (per-mode test),
  /// m or rad.
  Eigen::VectorXd q_peak, q_peak_prev;
  std::vector<double> airfoil_state;  ///< per-station section-model state (n_stations x state_size)
  std::vector<StationState> stations; ///< section quantities at the current step
  StepOutput out;                 ///< rotor quantities at the current step
  double lambda_i = 0;            ///< momentum induced-inflow ratio (positive down), -
  double lambda_total = 0;        ///< mean inflow ratio lambda_i - mu tan(alpha_s) (or prescribed), -
  double lambda_1s = 0, lambda_1c = 0;  ///< first-harmonic inflow: lambda += r/R (l1s sin psi + l1c cos psi) (dynamic inflow), -
  /// Variable inflow lambda(r/R, psi) from the Circulation Program (or another inflow model);
  /// when set it replaces the uniform lambda_total (the harmonic increment is still added).
  std::shared_ptr<const inflow::InflowMap> inflow_map;
  StepMatrices matrices;          ///< steady-flight per-azimuth matrices at in.controls
  StepDiagnostics diag;           ///< step-solution counters
  StepWorkspace ws;               ///< preallocated working memory (scratch)
};

}  // namespace stallflutter::rotor
