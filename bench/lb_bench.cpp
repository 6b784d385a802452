// Steps per second of the Leishman–Beddoes models (`lb`, `lb89`, `sgc`) on a deep-stall loop
// (M = 0.3, alpha = 10 + 10 sin(wt) deg, k = 0.1, 720 steps per cycle), one core:
//   *StallLoop       one section through SectionModel::step (the figure of the targets table);
//   *Batch           40 stations through one step_batch call per step, each station at its own
//                    constant Mach number and speed (hover-like: the lag exponentials' inputs
//                    repeat from step to step);
//   *BatchVarying    the same with every station's speed and Mach number changing every step
//                    (forward flight, U = Omega r + V sin psi: no input repeats);
//   *PerturbedB      the rotor's finite-difference pair step_batch_perturbed_b on the batch.
// items_per_second = section steps per second. Run: ./build/bench/bench_lb --benchmark_min_time=0.5
// The static table is the built-in NACA 0012 deck when it is available, else a small
// in-memory NACA 0012-like table (the step cost does not depend on the table: the models
// interpolate their own precomputed grids).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "airfoil/c81.hpp"
#include "airfoil/leishman_beddoes.hpp"
#include "airfoil/leishman_beddoes89.hpp"
#include "airfoil/sgc.hpp"

namespace sa = stallflutter::airfoil;

namespace {
std::shared_ptr<const sa::C81Table> bench_table() {
  try {
    return std::make_shared<const sa::C81Table>(sa::builtin_naca0012());
  } catch (const std::exception&) {
    // Linear-to-stall lift, a drop after 14 deg; enough to exercise every branch.
    auto t = std::make_shared<sa::C81Table>();
    std::vector<double> alphas;
    for (double a = -180; a <= 180.001; a += 1.0) alphas.push_back(a);
    const std::vector<double> machs = {0.0, 0.3, 0.6, 0.9};
    for (sa::C81Grid* g : {&t->cl, &t->cd, &t->cm}) {
      g->mach = machs;
      g->alpha_deg = alphas;
      g->values.assign(alphas.size() * machs.size(), 0.0);
    }
    for (std::size_t i = 0; i < alphas.size(); ++i)
      for (std::size_t j = 0; j < machs.size(); ++j) {
        const double a = alphas[i] * std::numbers::pi / 180, aa = std::abs(alphas[i]);
        const double cla = 2 * std::numbers::pi / std::sqrt(1 - machs[j] * machs[j]);
        const double k = i * machs.size() + j;
        t->cl.values[k] = aa < 14 ? cla * a : std::copysign(1.0, a) * std::max(0.8, 1.5 - 0.05 * (aa - 14)) * std::cos(a);
        t->cd.values[k] = aa < 14 ? 0.01 : 0.02 + 1.8 * std::sin(a) * std::sin(a);
        t->cm.values[k] = aa < 14 ? 0.0 : -0.1 * std::sin(a);
      }
    return t;
  }
}

const std::shared_ptr<const sa::C81Table>& table() {
  static const std::shared_ptr<const sa::C81Table> t = bench_table();
  return t;
}

enum class Kind { Lb, Lb89, Sgc };
std::unique_ptr<const sa::SectionModel> make(Kind k) {
  switch (k) {
    case Kind::Lb: return std::make_unique<const sa::LeishmanBeddoes>(table());
    case Kind::Lb89: return std::make_unique<const sa::LeishmanBeddoes89>(table());
    case Kind::Sgc: return std::make_unique<const sa::SgcModel>(table());
  }
  return nullptr;
}

constexpr double kM = 0.3, kA = 340.0, kChord = 0.61, kK = 0.1;
constexpr int kSteps = 720;  // per cycle

void stall_loop(benchmark::State& st, Kind kind) {
  const auto model = make(kind);
  const double U = kM * kA, c = kChord;
  const double w = 2 * kK * U / c, a0 = 10 * std::numbers::pi / 180, a1 = a0;
  const double dt = 2 * std::numbers::pi / w / kSteps;
  // Precomputed inputs: the benchmark times the model, not sin/cos of the motion.
  std::vector<sa::SectionInput> ins(kSteps);
  for (int i = 0; i < kSteps; ++i) {
    const double ph = w * (i + 1) * dt;
    auto& in = ins[i];
    in.alpha = a0 + a1 * std::sin(ph);
    in.alpha_dot = a1 * w * std::cos(ph);
    in.alpha_ddot = -a1 * w * w * std::sin(ph);
    in.U = U; in.mach = kM; in.chord = c; in.dt = dt;
  }
  std::vector<double> s(model->state_size());
  sa::SectionInput in0 = ins.back();
  in0.dt = 0;
  model->init(in0, s);
  std::size_t i = 0;
  double sink = 0;
  for (auto _ : st) {
    const auto co = model->step(ins[i], s);
    sink += co.cn;
    if (++i == ins.size()) i = 0;
  }
  benchmark::DoNotOptimize(sink);
  st.SetItemsProcessed(st.iterations());
  st.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
}

// A blade of kN stations over one cycle of kSteps steps, structure of arrays per step.
constexpr std::size_t kN = 40;
struct BladeInputs {
  std::vector<double> alpha, a34, adot, addot, U, mach, chord, prate, paccel;  // [step * kN + i]
  double dt = 0;
  sa::SectionBatch at(int step) const {
    const std::size_t o = static_cast<std::size_t>(step) * kN;
    sa::SectionBatch b;
    b.n = kN;
    b.alpha = alpha.data() + o; b.alpha_34 = a34.data() + o; b.alpha_dot = adot.data() + o;
    b.alpha_ddot = addot.data() + o; b.U = U.data() + o; b.mach = mach.data() + o;
    b.chord = chord.data() + o; b.pitch_rate = prate.data() + o; b.pitch_accel = paccel.data() + o;
    b.dt = dt;
    return b;
  }
};
// Station i at radius fraction r = 0.3 + 0.7 i/(kN-1), tip Mach 0.6; `varying`: the speed and
// Mach number carry a 1/rev advance-ratio term mu = 0.2 (forward flight), else constant.
BladeInputs blade_inputs(bool varying) {
  BladeInputs b;
  const std::size_t n = kN * kSteps;
  for (auto* v : {&b.alpha, &b.a34, &b.adot, &b.addot, &b.U, &b.mach, &b.chord, &b.prate, &b.paccel}) v->resize(n);
  const double omega_r_tip = 0.6 * kA, Omega = omega_r_tip / 8.0;  // 8 m radius
  b.dt = 2 * std::numbers::pi / Omega / kSteps;
  for (int k = 0; k < kSteps; ++k) {
    const double psi = Omega * (k + 1) * b.dt;
    for (std::size_t i = 0; i < kN; ++i) {
      const std::size_t j = static_cast<std::size_t>(k) * kN + i;
      const double r = 0.3 + 0.7 * static_cast<double>(i) / (kN - 1);
      const double U = omega_r_tip * (r + (varying ? 0.2 * std::sin(psi) : 0.0));
      // Deep stall on the retreating side: alpha = 8 + 9 cos psi deg plus a 3/rev torsion.
      const double d = std::numbers::pi / 180;
      const double a = (8 + 9 * std::cos(psi) + 2 * std::sin(3 * psi + r)) * d;
      const double adot = (-9 * std::sin(psi) + 6 * std::cos(3 * psi + r)) * d * Omega;
      const double addot = (-9 * std::cos(psi) - 18 * std::sin(3 * psi + r)) * d * Omega * Omega;
      b.alpha[j] = a; b.adot[j] = adot; b.addot[j] = addot;
      b.a34[j] = a + kChord * adot / (2 * U);
      b.U[j] = U; b.mach[j] = U / kA; b.chord[j] = kChord;
      b.prate[j] = adot; b.paccel[j] = addot;
    }
  }
  return b;
}

struct CoeffStore {
  std::vector<double> cn, cm, cl, cd, A, B;
  std::vector<sa::Region> rn, rm;
  CoeffStore() : cn(kN), cm(kN), cl(kN), cd(kN), A(kN), B(kN), rn(kN), rm(kN) {}
  sa::CoeffBatch batch() { return {cn.data(), cm.data(), cl.data(), cd.data(), A.data(), B.data(), rn.data(), rm.data()}; }
};

void batch(benchmark::State& st, Kind kind, bool varying) {
  const auto model = make(kind);
  const BladeInputs b = blade_inputs(varying);
  std::vector<double> s(model->state_size() * kN);
  {
    sa::SectionBatch b0 = b.at(kSteps - 1);
    b0.dt = 0;
    model->init_batch(b0, s);
  }
  CoeffStore co;
  const sa::CoeffBatch out = co.batch();
  int k = 0;
  double sink = 0;
  for (auto _ : st) {
    model->step_batch(b.at(k), s, out);
    sink += co.cn[kN / 2];
    if (++k == kSteps) k = 0;
  }
  benchmark::DoNotOptimize(sink);
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(kN));
}

void perturbed(benchmark::State& st, Kind kind) {
  const auto model = make(kind);
  const BladeInputs b = blade_inputs(true);
  const std::size_t ss = model->state_size();
  std::vector<double> s(ss * kN), scratch(ss);
  {
    sa::SectionBatch b0 = b.at(kSteps - 1);
    b0.dt = 0;
    model->init_batch(b0, s);
  }
  CoeffStore co, plus, minus;
  std::vector<double> dadd(kN, 1e-4 * 4 * (0.6 * kA) * (0.6 * kA) / (kChord * kChord));
  int k = 0;
  double sink = 0;
  for (auto _ : st) {
    const sa::SectionBatch in = b.at(k);
    model->step_batch_perturbed_b(in, s, dadd.data(), plus.batch(), minus.batch(), scratch);
    model->step_batch(in, s, co.batch());  // advance, so that the loop visits the whole cycle
    sink += plus.cn[kN / 2] - minus.cn[kN / 2];
    if (++k == kSteps) k = 0;
  }
  benchmark::DoNotOptimize(sink);
  st.SetItemsProcessed(st.iterations() * static_cast<std::int64_t>(kN));
}

void BM_LeishmanBeddoesStallLoop(benchmark::State& st) { stall_loop(st, Kind::Lb); }
void BM_Lb89StallLoop(benchmark::State& st) { stall_loop(st, Kind::Lb89); }
void BM_SgcStallLoop(benchmark::State& st) { stall_loop(st, Kind::Sgc); }
void BM_LbBatch(benchmark::State& st) { batch(st, Kind::Lb, false); }
void BM_Lb89Batch(benchmark::State& st) { batch(st, Kind::Lb89, false); }
void BM_SgcBatch(benchmark::State& st) { batch(st, Kind::Sgc, false); }
void BM_LbBatchVarying(benchmark::State& st) { batch(st, Kind::Lb, true); }
void BM_Lb89BatchVarying(benchmark::State& st) { batch(st, Kind::Lb89, true); }
void BM_SgcBatchVarying(benchmark::State& st) { batch(st, Kind::Sgc, true); }
void BM_LbPerturbedB(benchmark::State& st) { perturbed(st, Kind::Lb); }
void BM_Lb89PerturbedB(benchmark::State& st) { perturbed(st, Kind::Lb89); }
BENCHMARK(BM_LeishmanBeddoesStallLoop);
BENCHMARK(BM_Lb89StallLoop);
BENCHMARK(BM_SgcStallLoop);
BENCHMARK(BM_LbBatch);
BENCHMARK(BM_Lb89Batch);
BENCHMARK(BM_SgcBatch);
BENCHMARK(BM_LbBatchVarying);
BENCHMARK(BM_Lb89BatchVarying);
BENCHMARK(BM_SgcBatchVarying);
BENCHMARK(BM_LbPerturbedB);
BENCHMARK(BM_Lb89PerturbedB);
}  // namespace
