// `stallflutter manoeuvre DECK --motion FILE.csv [-o DIR] [--set ...]`: prescribed fuselage motion.
// DIR is written whole, as by `run`.
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "cli_util.hpp"
#include "command_registry.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/plausibility.hpp"
#include "io/rotor_deck.hpp"
#include "manoeuvre/manoeuvre.hpp"

namespace {

using namespace stallflutter;

void add_manoeuvre(CLI::App& app) {
  auto* c = app.add_subcommand("manoeuvre", "prescribed-fuselage-motion manoeuvre: every blade integrated in time");
  static std::string deck, motion, out;
  static std::vector<std::string> sets;
  static int start_revs = 12;
  static std::string inflow_model = "momentum";
  c->add_option("deck", deck, "analysis deck (YAML)")->required();
  c->add_option("--motion", motion, "motion history CSV (docs/manoeuvres.md)")->required();
  c->add_option("-o,--output", out,
                "output folder (default out/<deck name>[__<overrides>]__<motion name>); an earlier run's folder is "
                "replaced, a folder holding other files refused");
  c->add_option("--set", sets, "override a deck key: key.path=value (repeatable)");
  c->add_option("--start-revolutions", start_revs, "revolutions of the periodic start, 1 to 1000")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  c->add_option("--inflow", inflow_model, "momentum (required-thrust history, the report's way) | pitt-peters")
      ->capture_default_str();
  c->callback([] {
    if (inflow_model != "momentum" && inflow_model != "pitt-peters")
      throw InputError("--inflow", inflow_model, "momentum | pitt-peters");
    const auto cfg = io::load_rotor_deck(deck, sets);
    const auto mh = manoeuvre::MotionHistory::read_csv(motion);
    const std::string dir =
        out.empty() ? app::default_output(deck, sets, std::filesystem::path(motion).stem().string()) : out;
    io::check_output_folder(dir, io::run_output_name);
    app::print_warnings(io::plausibility_warnings(cfg));
    const auto model = rotor::build_rotor_model(cfg);
    manoeuvre::check_motion(mh, *model);
    manoeuvre::ManoeuvreOptions o;
    o.revolutions_to_periodic = start_revs;
    if (inflow_model == "pitt-peters") o.inflow = manoeuvre::ManoeuvreInflow::PittPeters;
    const auto r = manoeuvre::run_manoeuvre(*model, mh, o);
    if (!r.start.converged)  // the manoeuvre then begins from a state still settling
      app::print_warnings({fmt::format("the periodic start at the motion's first state did not converge in {} "
                                       "revolutions ({}): the manoeuvre begins from its last revolution (raise "
                                       "--start-revolutions; manoeuvre_summary.json has start_converged = false)",
                                       r.start.revolutions, r.start.stop_reason)});
    io::write_folder_atomic(dir, io::run_output_name,
                            [&](const std::string& tmp) { manoeuvre::write_manoeuvre_outputs(tmp, *model, r); });
    double peak = 0;
    for (const auto& rv : r.revolutions) peak = std::max(peak, rv.cbpm_half_ptp_max);
    std::cout << fmt::format("{} revolutions, peak 1/2 PTP C_BPM {:.3e}; files in {}\n", r.revolutions.size(), peak, dir);
  });
}

const bool registered = stallflutter::app::register_command(320, add_manoeuvre);

}  // namespace
