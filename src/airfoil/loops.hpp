#pragma once
// Sinusoidal-pitch loop reconstruction (report Figures 9-16) and the aerodynamic damping
// parameter of a loop, Xi = -(closed integral of C_m d alpha) / (pi alpha_bar^2) (Carta's
// definition as the report's Figure 14 uses it; positive = stable).
//
// The motion is the report's Eq. (8), alpha = alpha_M + alpha_bar cos(omega t), so that
// A = -k alpha_bar sin(omega t) and B = -k^2 alpha_bar cos(omega t) (Eqs. 12-13, 46-47), with
// k = c omega / 2U (Eq. 14). Stateful models (L-B) are run for several cycles from a settled
// start and the last cycle is returned.
#include <string>
#include <vector>

#include "airfoil/section_model.hpp"

namespace stallflutter::airfoil {

struct LoopSpec {
  double mach = 0.3;             ///< free-stream Mach number
  double alpha_mean = 0.0;       ///< alpha_M, rad
  double alpha_amp = 0.0;        ///< alpha_bar, rad (> 0)
  double k = 0.1;                ///< reduced frequency c omega / 2U (> 0)
  int cycles = 3;                ///< cycles run (stateful models); the last one is returned
  int points = 360;              ///< points per cycle (phases 0, 360/points, ... deg)
  double chord = 0.61;           ///< chord, m (sets the time scale for stateful models)
  double speed_of_sound = 340.294;  ///< m/s; U = M a (M = 0 uses U = 0.01 a in the time scale)

  /// Throws InputError naming the field (as the CLI option) when a value is unusable.
  void validate() const;
  double velocity() const;       ///< U, m/s
  double omega() const;          ///< omega = 2 U k / c, rad/s
};

struct LoopPoint {
  double phase_deg;   ///< omega t, deg
  double alpha;       ///< rad
  SectionCoeffs c;    ///< coefficients (c.A, c.B are the motion's A and B)
};

struct Loop {
  std::vector<LoopPoint> points;  ///< the last cycle, `points` evenly spaced phases from 0
  double damping = 0.0;           ///< Xi of that cycle
};

/// Runs the loop with a section model (stateless or stateful).
Loop run_loop(const SectionModel& model, const LoopSpec& spec);

/// Theodorsen's loop (Eqs. 44-45); region is Unsteady (theory has none).
Loop theory_loop(const LoopSpec& spec);

/// Xi = -(closed loop integral of cm d alpha) / (pi alpha_bar^2) for a closed sampled cycle
/// (trapezoidal rule, the last point joined to the first). alpha, alpha_bar in rad.
double damping_parameter(const std::vector<double>& alpha, const std::vector<double>& cm, double alpha_bar);

}  // namespace stallflutter::airfoil
