#include "rotor/solve.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <limits>
#include <string>

#include <fmt/format.h>

#include "inflow/anderson.hpp"
#include "inflow/pitt_peters.hpp"
#include "core/error.hpp"
#include "rotor/variable_inflow.hpp"

namespace stallflutter::rotor {

namespace {
void append(RunSummary& total, RunSummary&& part) {
  const int offset = total.revolutions;
  for (auto rm : part.history) {
    rm.revolution += offset;
    total.history.push_back(rm);
  }
  total.revolutions += part.revolutions;
  total.inputs = part.inputs;
  total.termination = part.termination;
  total.converged = part.converged;
  total.stop_reason = part.stop_reason;
  total.steps += part.steps;
  total.steps_at_iteration_limit += part.steps_at_iteration_limit;
  total.b_lagged_steps += part.b_lagged_steps;
  total.stationary_window = part.stationary_window;
  for (auto& w : part.warnings) total.warnings.push_back(std::move(w));
  total.last_rev = std::move(part.last_rev);
  total.previous_revs = std::move(part.previous_revs);  // the last pass's kept revolutions
}
/// A dynamic-inflow model used for its steady states: loading from a revolution of blade
/// records, steady states for a loading, and the induced inflow of a state.
struct SteadyInflow {
  std::string name;
  int n_loading = 0, n_states = 0;
  std::function<Eigen::VectorXd(const std::vector<StepRecord>&)> loading;
  std::function<Eigen::VectorXd(const Eigen::VectorXd& loading, const Eigen::VectorXd& guess)> steady;
  std::function<double(const Eigen::VectorXd& states, double r_R, double psi)> lambda;
};

/// Azimuths of the dynamic-inflow maps: 3 deg, so that bilinear interpolation keeps a 4/rev
/// harmonic to 0.3 %.
constexpr int kMapAzimuths = 120;

/// Blade response <-> steady dynamic inflow. The first pass runs with uniform momentum inflow
/// (or starts from the map a previous solve of this model left in `data`); every later pass
/// runs the blade response to periodic with the map of the current states, takes the loading
/// of its last revolution and the steady states for it, until the inflow map changes by less
/// than inflow.pass_tolerance from one pass to the next.
RunSummary solve_steady_inflow(const RotorModel& model, RotorData& data, const SteadyInflow& sm,
                               const std::function<void(const RevolutionMetrics&)>& progress) {
  const auto& inf = model.config.inflow;
  RunSummary total;
  Eigen::VectorXd loading, states;
  double CT_ref = 0;
  const auto src = data.inflow_map ? data.inflow_map->source : nullptr;
  if (src && src->model == sm.name && src->loading.size() == sm.n_loading && src->states.size() == sm.n_states) {
    loading = src->loading;
    states = src->states;
    CT_ref = src->CT;
  } else {
    data.inflow_map.reset();
    append(total, run_to_periodic(model, data, progress));
    loading = sm.loading(total.last_rev);
    CT_ref = rotor_loading(model, total.last_rev).CT;
    states = sm.steady(loading, {});
  }
  auto map_of = [&](const Eigen::VectorXd& st) {
    return induced_inflow_map(model, data.in, kMapAzimuths, [&](double rb, double psi) { return sm.lambda(st, rb, psi); });
  };
  auto publish = [&] {
    inflow::InflowMap map = map_of(states);
    auto source = std::make_shared<inflow::InflowMapSource>();
    source->model = sm.name;
    source->loading = loading;
    source->states = states;
    source->CT = CT_ref;
    map.source = std::move(source);
    data.inflow_map = std::make_shared<const inflow::InflowMap>(std::move(map));
  };
  // Each pass evaluates g(states) = steady(loading(blade response with the map of states));
  // the passes are a fixed-point iteration on the states, Anderson-accelerated.
  inflow::AndersonMixer mixer(4, inf.relaxation);
  bool settled = false;
  for (int pass = 1; pass <= inf.max_passes; ++pass) {
    publish();
    RunSummary part = run_to_periodic(model, data, progress);
    loading = sm.loading(part.last_rev);
    CT_ref = rotor_loading(model, part.last_rev).CT;
    const Eigen::VectorXd target = sm.steady(loading, states);
    const double change = (map_of(target).lambda - map_of(states).lambda).cwiseAbs().maxCoeff();
    append(total, std::move(part));
    if (!std::isfinite(change)) throw NonPhysicalError("dynamic inflow states (NaN)", sm.name, change);
    if (change < inf.pass_tolerance) {
      states = target;
      settled = true;
      break;
    }
    states = mixer.next(states, target);
  }
  publish();
  if (!settled) {
    total.converged = false;
    total.stop_reason = "inflow pass limit";
  }
  return total;
}

/// Blade response <-> free-vortex wake, as the Circulation Program iteration (report Figure 1)
/// but repeated until the map changes by less than inflow.free_wake_pass_tolerance (RMS) or
/// inflow.free_wake_passes are done: response to periodic
/// (uniform momentum inflow, or the map a previous solve of this model left in `data`), then the
/// free wake relaxed together with the circulation on its last revolution, then the response
/// with the new map, and so on. The wake geometry carries over from pass to pass.
RunSummary solve_free_wake(const RotorModel& model, RotorData& data,
                           const std::function<void(const RevolutionMetrics&)>& progress) {
  const auto& inf = model.config.inflow;
  RunSummary total;
  std::shared_ptr<inflow::FreeWake> wake;
  const auto src = data.inflow_map ? data.inflow_map->source : nullptr;
  if (src && src->model == "free_wake" && src->free_wake) {
    wake = std::make_shared<inflow::FreeWake>(*src->free_wake);
  } else {
    data.inflow_map.reset();
  }
  append(total, run_to_periodic(model, data, progress));
  if (!wake) wake = make_free_wake(model, data.in, data.lambda_total);
  bool settled = false;
  for (int pass = 1; pass <= inf.free_wake_passes; ++pass) {
    FreeWakeResult r = free_wake_program(model, data.in, total.last_rev, *wake);
    // RMS over the map: a tip vortex passing a control point within a core radius moves single
    // map points by far more than the disc's inflow changes (blade-vortex interaction).
    const double change = data.inflow_map ? std::sqrt((r.map.lambda - data.inflow_map->lambda).squaredNorm() /
                                                      static_cast<double>(r.map.lambda.size()))
                                          : std::numeric_limits<double>::infinity();
    // Between passes the map is under-relaxed (inflow.relaxation): blade response and wake
    // answer each other with opposite signs (more inflow, less lift, weaker wake), which
    // otherwise leaves the passes oscillating.
    if (data.inflow_map && data.inflow_map->lambda.rows() == r.map.lambda.rows() &&
        data.inflow_map->lambda.cols() == r.map.lambda.cols())
      r.map.lambda = data.inflow_map->lambda + inf.relaxation * (r.map.lambda - data.inflow_map->lambda);
    auto source = std::make_shared<inflow::InflowMapSource>();
    source->model = "free_wake";
    source->CT = rotor_loading(model, total.last_rev).CT;
    source->free_wake = std::make_shared<const inflow::FreeWake>(*wake);
    r.map.source = std::move(source);
    data.inflow_map = std::make_shared<const inflow::InflowMap>(std::move(r.map));
    if (change < inf.free_wake_pass_tolerance) {
      settled = true;
      break;
    }
    append(total, run_to_periodic(model, data, progress));
  }
  if (!settled) {
    total.converged = false;
    total.stop_reason = "inflow pass limit";
  }
  return total;
}

SteadyInflow pitt_peters_model(const RotorModel& model, const RotorInputs& in) {
  const double mu = in.mu, lc = -mu * std::tan(in.shaft_angle);
  SteadyInflow s;
  s.name = "pitt_peters";
  s.n_loading = s.n_states = 3;
  s.loading = [&model](const std::vector<StepRecord>& rec) {
    const RotorLoading L = rotor_loading(model, rec);
    return Eigen::VectorXd(Eigen::Vector3d(L.CT, L.CR, L.CP));
  };
  s.steady = [mu, lc](const Eigen::VectorXd& C, const Eigen::VectorXd& guess) {
    inflow::PittPeters pp(mu, lc);
    if (guess.size() == 3) pp.set_state(guess);
    return Eigen::VectorXd(pp.steady(Eigen::Vector3d(C[0], C[1], C[2])));
  };
  s.lambda = [](const Eigen::VectorXd& l, double rb, double psi) {
    return l[0] + rb * (l[1] * std::sin(psi) + l[2] * std::cos(psi));
  };
  return s;
}

SteadyInflow peters_he_model(const RotorModel& model, const RotorInputs& in, std::shared_ptr<const inflow::PetersHe> ph) {
  const double mu = in.mu, lc = -mu * std::tan(in.shaft_angle);
  SteadyInflow s;
  s.name = "peters_he";
  s.n_loading = s.n_states = ph->size();
  s.loading = [&model, ph](const std::vector<StepRecord>& rec) { return peters_he_loading(model, *ph, rec); };
  s.steady = [mu, lc, ph](const Eigen::VectorXd& tau, const Eigen::VectorXd& guess) { return ph->steady(tau, mu, lc, guess); };
  s.lambda = [ph](const Eigen::VectorXd& a, double rb, double psi) { return ph->lambda(a, rb, psi); };
  return s;
}
}  // namespace

namespace {
RunSummary solve_passes(const RotorModel& model, RotorData& data,
                        const std::function<void(const RevolutionMetrics&)>& progress, const RunLimits* limits) {
  const auto& inf = model.config.inflow;
  switch (inf.variable) {
    case VariableInflow::None:
      return run_to_periodic(model, data, progress, limits);
    case VariableInflow::Drees: {
      // Drees map from the momentum lambda_i, refreshed after every revolution (the response
      // updates lambda_i after the callback, so the map lags it by one revolution; both are
      // converged together by the periodicity test).
      data.inflow_map = std::make_shared<const inflow::InflowMap>(drees_inflow_map(model, data.in, data.lambda_i));
      return run_to_periodic(
          model, data,
          [&](const RevolutionMetrics& rm) {
            if (progress) progress(rm);
            data.inflow_map = std::make_shared<const inflow::InflowMap>(drees_inflow_map(model, data.in, data.lambda_i));
          },
          limits);
    }
    case VariableInflow::PrescribedWake: {
      // Report Figure 1: blade response with uniform momentum inflow, then `iterations` times
      // circulation program -> blade response with the new lambda(r, psi) (report: 1 iteration,
      // "two passes through the Blade Response Program and one pass through the Circulation
      // Program"). The wake is convected at the current momentum inflow (lambda_total).
      RunSummary total;
      append(total, run_to_periodic(model, data, progress, limits));
      for (int it = 0; it < inf.iterations; ++it) {
        const CirculationResult c = circulation_program(model, data.in, total.last_rev, data.lambda_total);
        data.inflow_map = std::make_shared<const inflow::InflowMap>(c.map);
        append(total, run_to_periodic(model, data, progress, limits));
      }
      return total;
    }
    case VariableInflow::PittPeters:
      return solve_steady_inflow(model, data, pitt_peters_model(model, data.in), progress);
    case VariableInflow::PetersHe:
      return solve_steady_inflow(
          model, data, peters_he_model(model, data.in, std::make_shared<const inflow::PetersHe>(inf.harmonics, inf.radial_shapes)),
          progress);
    case VariableInflow::FreeWake:
      return solve_free_wake(model, data, progress);
  }
  return run_to_periodic(model, data, progress, limits);
}

/// The deck key that lets a run stopped for `stop_reason` go further.
std::string limit_key(const RotorModel& model, const std::string& stop_reason) {
  const auto& c = model.config;
  if (stop_reason == "revolution limit") return fmt::format("solution.max_revolutions ({})", c.solution.max_revolutions);
  if (stop_reason == "inflow pass limit")
    return c.inflow.variable == VariableInflow::FreeWake ? fmt::format("inflow.free_wake_passes ({})", c.inflow.free_wake_passes)
                                                         : fmt::format("inflow.max_passes ({})", c.inflow.max_passes);
  return "solution.max_iterations (or a smaller solution.dpsi_deg)";  // the step iteration
}
}  // namespace

RunSummary solve_rotor(const RotorModel& model, RotorData& data,
                       const std::function<void(const RevolutionMetrics&)>& progress, const RunLimits* limits) {
  if (data.q.size() != model.n_dof) initialize(model, data);
  RunSummary run = solve_passes(model, data, progress, limits);
  // The step counts over every pass of the solve (a variable-inflow solve runs several), once.
  if (run.steps_at_iteration_limit > 0)
    run.warnings.push_back(fmt::format("{} of {} steps ({:.2f} %) ended at the iteration limit ({} iterations)",
                                       run.steps_at_iteration_limit, run.steps,
                                       100.0 * run.steps_at_iteration_limit / std::max(run.steps, 1L),
                                       model.config.solution.max_iterations));
  if (run.b_lagged_steps > 0)
    run.warnings.push_back(fmt::format("{} of {} steps used the previous step's B (the tables' B-slope would leave no "
                                       "pitch inertia)",
                                       run.b_lagged_steps, run.steps));
  // A run on the deck's own limits that stops unconverged says so where the user looks (stderr,
  // summary.json "warnings"), not only in its termination field. Callers that set their own
  // limits (trim's evaluations) judge convergence themselves.
  if (!run.converged && !limits)
    run.warnings.push_back(fmt::format("not converged ({}): the outputs are the last revolution's, marked termination "
                                       "= not_converged; raise {}",
                                       run.stop_reason, limit_key(model, run.stop_reason)));
  return run;
}

}  // namespace stallflutter::rotor
