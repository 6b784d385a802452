// Speed of the airfoil layer: one UAC evaluation (lookup + Mach scaling + region + steady drag),
// one steady (quasi-steady) evaluation and a 360-point loop. Report figures as ratios against
// the steady evaluation measured in the same run.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <memory>
#include <random>
#include <vector>

#include "airfoil/c81.hpp"
#include "airfoil/loops.hpp"
#include "airfoil/quasi_steady.hpp"
#include "airfoil/uac_model.hpp"
#include "core/units.hpp"

using namespace stallflutter;
using namespace stallflutter::airfoil;

namespace {
std::shared_ptr<const C81Table> builtin() {
  return std::shared_ptr<const C81Table>(&builtin_naca0012(), [](const C81Table*) {});
}
// Rotor-like section conditions: alpha -10..30 deg, M 0.1..0.8, |A| < 0.05, |B| < 0.012.
std::vector<SectionInput> inputs(std::size_t n, double amin = -10, double amax = 30, double mmin = 0.1,
                                 double mmax = 0.8) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ua(amin, amax), um(mmin, mmax), uA(-0.05, 0.05), uB(-0.012, 0.012);
  std::vector<SectionInput> v(n);
  for (auto& in : v) {
    in.mach = um(rng);
    in.U = in.mach * units::a_sea_level;
    in.chord = 0.46;
    in.alpha = ua(rng) * units::deg;
    in.alpha_dot = uA(rng) * 2 * in.U / in.chord;
    in.alpha_ddot = uB(rng) * std::pow(2 * in.U / in.chord, 2);
  }
  return v;
}
}  // namespace

static void BM_UacEvaluate(benchmark::State& st) {
  const UacModel m(builtin());
  const auto in = inputs(4096);
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(m.step(in[i++ & 4095], {}));
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_UacEvaluate);

// Only the scaled-unsteady path (alpha 0..25 deg, M 0.1..0.5: every input in the unsteady region).
static void BM_UacEvaluateUnsteadyRegion(benchmark::State& st) {
  const UacModel m(builtin());
  const auto in = inputs(4096, 0, 25, 0.1, 0.5);
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(m.step(in[i++ & 4095], {}));
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_UacEvaluateUnsteadyRegion);

// The sequence a rotor section sees: r/R = 0.75, mu = 0.4, one revolution in 1-degree steps,
// alpha = 8 deg + 6 deg sin(psi + 200 deg) + a 8P flutter ripple (smooth: branches predictable).
static void BM_UacEvaluateRotorSequence(benchmark::State& st) {
  const UacModel m(builtin());
  std::vector<SectionInput> in(360);
  for (int k = 0; k < 360; ++k) {
    const double psi = k * units::deg;
    auto& s = in[k];
    s.mach = 662 * 0.3048 / units::a_sea_level * (0.75 + 0.4 * std::sin(psi));
    s.U = s.mach * units::a_sea_level;
    s.chord = 0.46;
    s.alpha = (8 + 6 * std::sin(psi + 200 * units::deg) + 1.5 * std::sin(8 * psi)) * units::deg;
    s.alpha_dot = 0.02 * 2 * s.U / s.chord * std::cos(8 * psi);
    s.alpha_ddot = -0.004 * std::pow(2 * s.U / s.chord, 2) * std::sin(8 * psi);
  }
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(m.step(in[i], {}));
    if (++i == 360) i = 0;
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_UacEvaluateRotorSequence);

static void BM_SteadyEvaluate(benchmark::State& st) {
  const QuasiSteadyModel m(builtin());
  const auto in = inputs(4096);
  std::size_t i = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(m.step(in[i++ & 4095], {}));
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_SteadyEvaluate);

static void BM_UacLoop360(benchmark::State& st) {
  const UacModel m(builtin());
  LoopSpec s;
  s.mach = 0.3;
  s.alpha_mean = 15 * units::deg;
  s.alpha_amp = 8 * units::deg;
  s.k = 0.2;
  s.points = 360;
  for (auto _ : st) benchmark::DoNotOptimize(run_loop(m, s).damping);
}
BENCHMARK(BM_UacLoop360)->Unit(benchmark::kMicrosecond);

// The rotor's station pass: 20 sections of the rotor sequence per call, through the batched
// call (one virtual call per batch) and, as this run's baseline, one virtual step() per section
// as the pre-batch station loop made them. items/s = section evaluations per second.
namespace {
struct StationBatch {
  std::vector<double> alpha, alpha34, alpha_dot, alpha_ddot, U, mach, chord, pr, pa;
  std::vector<double> cn, cm, cl, cd, A, B;
  std::vector<Region> rn, rm;
  std::vector<SectionInput> ins;
  explicit StationBatch(std::size_t n, int k0) {
    for (auto* v : {&alpha, &alpha34, &alpha_dot, &alpha_ddot, &U, &mach, &chord, &pr, &pa, &cn, &cm, &cl, &cd, &A, &B})
      v->assign(n, 0.0);
    rn.assign(n, Region::Steady);
    rm.assign(n, Region::Steady);
    const double psi = k0 * units::deg;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = 0.2 + 0.8 * (i + 0.5) / n;  // r/R
      SectionInput s;
      s.mach = 662 * 0.3048 / units::a_sea_level * (x + 0.4 * std::sin(psi));
      s.U = s.mach * units::a_sea_level;
      s.chord = 0.46;
      s.alpha = (8 + 6 * std::sin(psi + 200 * units::deg) * x + 1.5 * std::sin(8 * psi)) * units::deg;
      s.alpha_dot = 0.02 * 2 * s.U / s.chord * std::cos(8 * psi);
      s.alpha_ddot = -0.004 * std::pow(2 * s.U / s.chord, 2) * std::sin(8 * psi);
      ins.push_back(s);
      alpha[i] = s.alpha;
      alpha34[i] = s.alpha_34;
      alpha_dot[i] = s.alpha_dot;
      alpha_ddot[i] = s.alpha_ddot;
      U[i] = s.U;
      mach[i] = s.mach;
      chord[i] = s.chord;
      pr[i] = s.pitch_rate;
      pa[i] = s.pitch_accel;
    }
  }
  SectionBatch in() const {
    return {ins.size(), alpha.data(), alpha34.data(), alpha_dot.data(), alpha_ddot.data(), U.data(),
            mach.data(), chord.data(), pr.data(), pa.data(), 0.0};
  }
  CoeffBatch out() { return {cn.data(), cm.data(), cl.data(), cd.data(), A.data(), B.data(), rn.data(), rm.data()}; }
};
}  // namespace

namespace {
// The rotor's stations at the 24 azimuths of a revolution (15 deg apart, 20 stations each),
// cycled through by the timed loop: `call(sm, x, minus)` is one timed call on azimuth x
// (`minus`: a second output batch of the same azimuth). items/s = section evaluations per second.
template <class Call>
void station_ring(benchmark::State& st, std::int64_t evaluations_per_call, Call call) {
  const auto m = std::make_unique<UacModel>(builtin());
  const SectionModel& sm = *m;
  std::vector<StationBatch> b, minus;
  for (int k = 0; k < 360; k += 15) {
    b.emplace_back(20, k);
    minus.emplace_back(20, k);
  }
  std::size_t i = 0;
  for (auto _ : st) {
    call(sm, b[i], minus[i]);
    benchmark::DoNotOptimize(b[i].cn.data());
    benchmark::DoNotOptimize(minus[i].cn.data());
    if (++i == b.size()) i = 0;
  }
  st.SetItemsProcessed(st.iterations() * evaluations_per_call);
}
}  // namespace

static void BM_UacStationsBatched(benchmark::State& st) {
  station_ring(st, 20, [](const SectionModel& sm, StationBatch& x, StationBatch&) {
    sm.step_batch(x.in(), {}, x.out());
  });
}
BENCHMARK(BM_UacStationsBatched);

static void BM_UacStationsVirtualLoop(benchmark::State& st) {
  station_ring(st, 20, [](const SectionModel& sm, StationBatch& x, StationBatch&) {
    const CoeffBatch o = x.out();
    for (std::size_t s = 0; s < x.ins.size(); ++s) o.set(s, sm.step(x.ins[s], {}));
  });
}
BENCHMARK(BM_UacStationsVirtualLoop);

// The B-perturbed pair the rotor asks for at the first evaluation of a step (the B-slopes):
// one step_batch_perturbed_b call, against two step_batch calls (plus and minus) in the same run.
// 40 evaluations per call.
static void BM_UacStationsPerturbedPair(benchmark::State& st) {
  const std::vector<double> d(20, 1000.0);  // rad/s^2: a B step of about 1e-3
  station_ring(st, 40, [&d](const SectionModel& sm, StationBatch& x, StationBatch& minus) {
    sm.step_batch_perturbed_b(x.in(), {}, d.data(), x.out(), minus.out(), {});
  });
}
BENCHMARK(BM_UacStationsPerturbedPair);

static void BM_UacStationsTwoBatches(benchmark::State& st) {
  station_ring(st, 40, [](const SectionModel& sm, StationBatch& x, StationBatch& minus) {
    sm.step_batch(x.in(), {}, x.out());
    sm.step_batch(x.in(), {}, minus.out());
  });
}
BENCHMARK(BM_UacStationsTwoBatches);
