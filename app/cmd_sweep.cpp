// `stallflutter sweep SWEEP.yaml [-o DIR] [--resume] [-j N]`: parameter sweeps over a base deck
// (src/sweep/sweep.hpp, docs/trim_and_sweeps.md). Under `mpirun -np N` (OpenMPI, when built
// with it) the ranks draw the cases from one work queue (a counter in rank 0's memory, advanced
// by MPI one-sided atomic fetch-and-add, so no rank is a dedicated master), each rank on -j
// threads; a rank that finds the queue empty waits for the others without spinning, and rank 0
// writes the aggregate after every rank has finished. Without mpirun, threads only. Rank 0 holds
// the output folder's lock for the whole run.
#include <chrono>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <thread>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli_util.hpp"
#include "command_registry.hpp"
#include "core/error.hpp"
#include "sweep/sweep.hpp"

#ifdef STALLFLUTTER_HAVE_MPI
#include <mpi.h>
#endif

namespace {

using namespace stallflutter;

// Started by mpirun/mpiexec (OpenMPI's or a PMIx launcher)? A plain run never initialises MPI,
// so the command also works where no MPI runtime is configured.
bool launched_by_mpi() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_SIZE");
}

void add_sweep(CLI::App& app) {
  auto* c = app.add_subcommand("sweep", "parameter sweep over a base deck (case folders + sweep.csv), threads or MPI");
  static std::string file, out = "sweep_out";
  static bool resume = false, quiet = false;
  static int threads = 0;
  c->add_option("sweep", file, "sweep file (YAML: base, grid or cases, set)")->required();
  c->add_option("-o,--output", out, "output folder")->capture_default_str();
  c->add_flag("--resume", resume, "skip cases finished with the same specification (others are rerun)");
  c->add_option("-j,--threads", threads, "threads per process, 0 to 1024 (default 0: all cores; 1 per rank under mpirun)")
      ->check(CLI::Range(0, 1024));
  c->add_flag("-q,--quiet", quiet, "no progress bar or report");
  c->callback([] {
    const sweep::SweepSpec spec = sweep::load_sweep(file);  // bad input fails on every rank alike
    sweep::SweepOptions o;
    o.output_dir = out;
    o.resume = resume;
    o.threads = threads;
    bool mpi = false;
#ifdef STALLFLUTTER_HAVE_MPI
    if (launched_by_mpi()) {
      // The queue is drawn by one thread at a time (run_sweep holds its lock), so SERIALIZED.
      int provided = 0;
      MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
      MPI_Comm_rank(MPI_COMM_WORLD, &o.rank);
      MPI_Comm_size(MPI_COMM_WORLD, &o.size);
      mpi = true;
      if (threads <= 0) o.threads = 1;  // ranks already fill the cores
    }
#else
    if (launched_by_mpi() && !quiet)
      std::cerr << "stallflutter: built without MPI; every rank would run every case, running threads only\n";
#endif
    o.progress = !quiet && o.rank == 0 && isatty(STDERR_FILENO);
    // One process (rank 0) takes the folder's lock for all ranks, before any rank starts. Errors
    // are kept (not thrown) until every rank has reached the same point, then rethrown as they
    // are, so that their exit code (bad output folder: 2) is kept.
    std::optional<sweep::OutputLock> lock;
    std::exception_ptr error;
    if (o.rank == 0) {
      try {
        lock.emplace(out);
      } catch (...) {
        error = std::current_exception();
      }
    }
    o.lock = false;
#ifdef STALLFLUTTER_HAVE_MPI
    if (mpi) {
      int locked = error ? 0 : 1;
      MPI_Bcast(&locked, 1, MPI_INT, 0, MPI_COMM_WORLD);
      if (!locked && !error)
        error = std::make_exception_ptr(FileError(out, 0, "an output folder rank 0 could lock (see rank 0's error)"));
    }
#endif
#ifdef STALLFLUTTER_HAVE_MPI
    // The work queue: the next undrawn case index, one long in rank 0's window.
    MPI_Win queue_win = MPI_WIN_NULL;
    long* queue_counter = nullptr;
    if (mpi) {
      MPI_Win_allocate(o.rank == 0 ? static_cast<MPI_Aint>(sizeof(long)) : 0, sizeof(long), MPI_INFO_NULL,
                       MPI_COMM_WORLD, &queue_counter, &queue_win);
      if (o.rank == 0) *queue_counter = 0;
      MPI_Barrier(MPI_COMM_WORLD);  // the counter is zero before any rank draws
      MPI_Win_lock_all(0, queue_win);
      o.next_case = [queue_win] {
        const long one = 1;
        long got = 0;
        MPI_Fetch_and_op(&one, &got, MPI_LONG, 0, 0, MPI_SUM, queue_win);
        MPI_Win_flush(0, queue_win);
        return static_cast<std::size_t>(got);
      };
    }
#endif
    sweep::SweepReport rep;
    if (!error) {
      try {
        rep = sweep::run_sweep(spec, o);
      } catch (...) {
        error = std::current_exception();
      }
    }
    int failures = 0;
    std::vector<std::pair<std::string, std::string>> failed;
    std::vector<std::vector<std::string>> case_warnings;  // rank 0: each case's, from its case.json
#ifdef STALLFLUTTER_HAVE_MPI
    if (mpi) {
      // Also the barrier. Non-blocking and polled with sleeps: a blocking collective would spin
      // a core at 100 % in a rank that finished early (OpenMPI busy-waits).
      int local = error ? 1 : 0, any = 0;
      MPI_Request req;
      MPI_Iallreduce(&local, &any, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD, &req);
      for (int flag = 0; MPI_Test(&req, &flag, MPI_STATUS_IGNORE), !flag;)
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (any && !error) error = std::make_exception_ptr(std::runtime_error("another rank failed"));
      MPI_Win_unlock_all(queue_win);
      MPI_Win_free(&queue_win);
    }
#endif
    if (!error && o.rank == 0) {
      try {
        failures = sweep::write_aggregate(spec, out, &failed, &case_warnings);
      } catch (...) {
        error = std::current_exception();
      }
    }
#ifdef STALLFLUTTER_HAVE_MPI
    if (mpi) MPI_Finalize();
#endif
    if (error) std::rethrow_exception(error);
    // Rank 0 reports every case's warnings from the case folders (under MPI the other ranks'
    // cases too, so that each kind is printed once with its full count); the other ranks none.
    app::print_case_warnings(case_warnings);
    if (!quiet) {
      if (rep.rerun > 0)
        std::cerr << fmt::format("sweep: {} finished case(s) rerun: their specification (deck, set, overrides or "
                                 "program version) changed since they were run\n",
                                 rep.rerun);
      std::cerr << fmt::format("sweep{}: rank {} ran {} cases ({} skipped, {} ok, {} failed) in {:.2f} s{}\n",
                               mpi ? fmt::format(" ({} ranks)", o.size) : std::string(), o.rank,
                               rep.total - rep.skipped, rep.skipped, rep.ok, rep.failed, rep.seconds,
                               o.rank == 0 ? "; aggregate " + out + "/sweep.csv" : "");
    }
    if (o.rank == 0 && failures > 0)
      throw std::runtime_error(fmt::format("{} of {} cases did not finish (status column of {}/sweep.csv){}", failures,
                                           spec.cases.size(), out, app::failure_list(failed)));
  });
}

const bool registered = stallflutter::app::register_command(320, add_sweep);

}  // namespace
