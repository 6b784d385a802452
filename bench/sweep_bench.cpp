// Sweep throughput on 1 and 2 threads: 16 cases of the coarse Reference Blade deck
// (examples/sweeps/reference_run.yaml, 4 revolutions each, collective x advance ratio), run
// into a temporary folder. BM_SweepSpeedup runs both thread counts alternately in the same
// process and reports cases/s on each and their ratio (the target: >= 1.8 on 2 free
// cores), and the process CPU time per case on each (equal when the threads do not slow each
// other, whatever the load of the machine); BM_Sweep/threads reports each alone.
// BM_Study runs the report's 24-case parametric study (examples/tr70-2/study.yaml: 4 blades x
// 3 collectives x UAC/steady, constant inflow) on 2 threads, as `stallflutter study` does, and
// reports its wall time and the process CPU time per run.
// BM_StudyAlternate runs `stallflutter study` of two executables alternately (SF_BASELINE_BIN,
// e.g. a build of the previous commit, and SF_CURRENT_BIN, default build/stallflutter) and
// reports the median wall and child CPU time of each and their ratios.
//   ./build/bench/bench_sweep --benchmark_min_time=1
//   ./build/bench/bench_sweep --benchmark_filter=Study --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include <spawn.h>
#include <sys/resource.h>
#include <fcntl.h>
#include <sys/wait.h>

#include <yaml-cpp/yaml.h>

#include "sweep/study.hpp"
#include "sweep/sweep.hpp"

namespace {

using namespace stallflutter;
namespace fs = std::filesystem;

sweep::SweepSpec bench_spec() {
  const std::string base = std::string(STALLFLUTTER_SOURCE_DIR) + "/examples/sweeps/reference_run.yaml";
  return sweep::sweep_from_yaml(
      YAML::Load("base: " + base +
                 "\nset: [solution.max_revolutions=4, solution.min_revolutions=4]\n"
                 "grid: {controls.theta75_deg: [11.2, 12.2, 13.2, 14.2], flight.mu: [0.3, 0.35, 0.4, 0.45]}\n"),
      "/");
}

double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double run_once(const sweep::SweepSpec& spec, int threads, double* cpu = nullptr) {
  const double c0 = process_cpu_s();
  const fs::path dir = fs::temp_directory_path() / ("sf_sweep_bench_" + std::to_string(threads));
  fs::remove_all(dir);
  sweep::SweepOptions o;
  o.output_dir = dir.string();
  o.threads = threads;
  const auto t0 = std::chrono::steady_clock::now();
  const auto rep = sweep::run_sweep(spec, o);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (rep.ok != static_cast<int>(spec.cases.size())) throw std::runtime_error("a bench case failed");
  if (cpu) *cpu += process_cpu_s() - c0;
  return s;
}

void BM_Sweep(benchmark::State& st) {
  const auto spec = bench_spec();
  const int threads = static_cast<int>(st.range(0));
  for (auto _ : st) run_once(spec, threads);
  st.counters["cases_per_s"] =
      benchmark::Counter(static_cast<double>(spec.cases.size()) * st.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Sweep)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SweepSpeedup(benchmark::State& st) {
  const auto spec = bench_spec();
  double t1 = 0, t2 = 0, c1 = 0, c2 = 0;
  for (auto _ : st) {
    t1 += run_once(spec, 1, &c1);
    t2 += run_once(spec, 2, &c2);
  }
  const double n = static_cast<double>(spec.cases.size()) * st.iterations();
  st.counters["cases_per_s_1thread"] = n / t1;
  st.counters["cases_per_s_2threads"] = n / t2;
  st.counters["speedup_2_over_1"] = t1 / t2;
  // CPU seconds of the whole process per case: equal on 1 and 2 threads when the threads do
  // not serialise or slow each other (the wall-clock ratio then depends only on free cores).
  st.counters["cpu_ms_per_case_1thread"] = 1e3 * c1 / n;
  st.counters["cpu_ms_per_case_2threads"] = 1e3 * c2 / n;
}
BENCHMARK(BM_SweepSpeedup)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// The 24-case study on `threads` threads into a fresh temporary folder.
void BM_Study(benchmark::State& st) {
  const auto spec = sweep::load_study(std::string(STALLFLUTTER_SOURCE_DIR) + "/examples/tr70-2/study.yaml");
  const int threads = static_cast<int>(st.range(0));
  const fs::path dir = fs::temp_directory_path() / ("sf_study_bench_" + std::to_string(threads));
  double cpu = 0;
  for (auto _ : st) {
    st.PauseTiming();
    fs::remove_all(dir);
    st.ResumeTiming();
    const double c0 = process_cpu_s();
    const auto res = sweep::run_study(spec, dir.string(), threads, true);
    cpu += process_cpu_s() - c0;
    for (const auto& r : res)
      if (!r.ok) throw std::runtime_error("a study case failed: " + r.id);
  }
  // CPU seconds of the whole process (all threads) per study.
  st.counters["process_cpu_s"] = cpu / static_cast<double>(st.iterations());
}
BENCHMARK(BM_Study)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace

namespace {

extern "C" char** environ;

// Runs `bin study examples/tr70-2/study.yaml -o DIR -q -j2` into a fresh folder; returns its
// wall time and adds the child's CPU time (user + system, all threads) to *cpu.
double run_study_cli(const std::string& bin, const fs::path& dir, double* cpu) {
  fs::remove_all(dir);
  const std::string study = std::string(STALLFLUTTER_SOURCE_DIR) + "/examples/tr70-2/study.yaml";
  std::vector<std::string> args{bin, "study", study, "-o", dir.string(), "-q", "-j", "2"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, "/dev/null", O_WRONLY, 0);
  const auto t0 = std::chrono::steady_clock::now();
  pid_t pid = 0;
  if (posix_spawn(&pid, bin.c_str(), &fa, nullptr, argv.data(), environ) != 0) throw std::runtime_error("cannot run " + bin);
  posix_spawn_file_actions_destroy(&fa);
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error(bin + " study failed");
  *cpu += static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
          1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  return s;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

void BM_StudyAlternate(benchmark::State& st) {
  const char* base = std::getenv("SF_BASELINE_BIN");
  const char* cur = std::getenv("SF_CURRENT_BIN");
  const std::string current = cur ? cur : std::string(STALLFLUTTER_SOURCE_DIR) + "/build/stallflutter";
  if (!base || !fs::exists(base) || !fs::exists(current)) {
    st.SkipWithError("set SF_BASELINE_BIN (and SF_CURRENT_BIN unless build/stallflutter) to stallflutter executables");
    return;
  }
  const fs::path dir = fs::temp_directory_path() / "sf_study_bench_cli";
  std::vector<double> wb, wn, cb, cn;
  for (auto _ : st) {
    double c = 0;
    wb.push_back(run_study_cli(base, dir, &c));
    cb.push_back(c);
    c = 0;
    wn.push_back(run_study_cli(current, dir, &c));
    cn.push_back(c);
  }
  st.counters["baseline_wall_s"] = median(wb);
  st.counters["current_wall_s"] = median(wn);
  st.counters["baseline_cpu_s"] = median(cb);
  st.counters["current_cpu_s"] = median(cn);
  st.counters["wall_ratio"] = median(wb) / median(wn);
  st.counters["cpu_ratio"] = median(cb) / median(cn);
}
BENCHMARK(BM_StudyAlternate)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(7);

}  // namespace
