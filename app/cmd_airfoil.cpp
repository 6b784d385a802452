// `stallflutter airfoil ...`: section aerodynamics on their own -- coefficients at a condition,
// sinusoidal loops with their damping, damping maps and the McAlister validation.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string_view>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "airfoil/factory.hpp"
#include "airfoil/loops.hpp"
#include "airfoil/model_options.hpp"
#include "airfoil/uac_tables.hpp"
#include "airfoil/validation.hpp"
#include "io/yaml_section.hpp"
#include "command_registry.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "io/atomic_file.hpp"

namespace {

using namespace stallflutter;
using namespace stallflutter::airfoil;
using units::deg;

// Options shared by the airfoil sub-commands.
struct AeroArgs {
  std::string model = "uac";
  std::string c81;
  std::string alpha_sm = "original";
  double m1 = 0.5, m2 = 0.85;
  bool drop_pg = false;
  std::vector<std::string> settings;

  static std::string model_list() {
    std::string list;
    for (const auto& n : section_model_names()) list += (list.empty() ? "" : " | ") + n;
    return list;
  }
  void add(CLI::App* c, bool with_theory) {
    // Model names in any case (UAC, Leishman_Beddoes), as in a deck's aero.model.
    c->add_option("--model", model, model_list() + (with_theory ? " | theory" : "") + " (any case)")
        ->capture_default_str()
        ->transform(CLI::Validator(
            [](std::string& v) {
              std::vector<std::string> names = section_model_names();
              names.push_back("theory");
              v = stallflutter::io::match_word(v, names).value_or(v);
              return std::string();
            },
            ""));
    c->add_option("--set", settings,
                  "a model constant, MODEL.KEY=VALUE (e.g. lb89.Tf=2.5; the keys of the deck section aero.MODEL); "
                  "repeatable");
    c->add_option("--c81", c81, "steady table (C81 format) instead of the built-in NACA 0012");
    c->add_option("--alpha-sm", alpha_sm, "Table IV moment stall-angle column: original | revised")->capture_default_str();
    c->add_option("--m1", m1, "M1: scaled unsteady data above steady stall up to this Mach")->capture_default_str();
    c->add_option("--m2", m2, "M2: scaled unsteady data below steady stall up to this Mach")->capture_default_str();
    c->add_flag("--drop-pg-negative-A", drop_pg, "no Prandtl-Glauert factor where A < 0 (Figure 32)");
  }
  AirfoilConfig config(std::shared_ptr<const C81Table> steady = nullptr) const {
    AirfoilConfig cfg;
    cfg.model = model;
    if (steady) cfg.steady = std::move(steady);
    else if (!c81.empty()) cfg.steady = std::make_shared<C81Table>(read_c81(c81));
    cfg.uac.mach_limit_above_stall = m1;
    cfg.uac.mach_limit_below_stall = m2;
    cfg.uac.alpha_sm = parse_alpha_sm(alpha_sm, "--alpha-sm");
    cfg.uac.drop_prandtl_glauert_negative_A = drop_pg;
    for (const auto& a : settings) apply_model_setting(cfg, a, "--set");
    validate_airfoil_config(cfg, "");
    return cfg;
  }
  // UAC beyond its Mach scaling's last row (Table IV, 0.85) holds that row: said on stderr, as
  // a deck's plausibility warnings say it for a rotor.
  void warn_mach(double mach) const {
    const auto& rows = uac_data().scaling.mach;
    if (model == "uac" && !rows.empty() && mach > rows.back())
      std::cerr << fmt::format("stallflutter: warning: --mach {:g}: beyond the UAC tables' Mach scaling (last row M "
                               "= {:.2f}), which is held there\n",
                               mach, rows.back());
  }
};

nlohmann::json coeffs_json(const SectionCoeffs& c) {
  return {{"cn", c.cn}, {"cm", c.cm}, {"cl", c.cl}, {"cd", c.cd}, {"A", c.A}, {"B", c.B},
          {"region", std::string(c.region())}, {"region_cn", std::string(region_name(c.region_cn))},
          {"region_cm", std::string(region_name(c.region_cm))}};
}

// A whole argument field as a number ("0.1x", "1.2.3", "0x1" are not).
bool whole_number(std::string_view t, double& v) {
  while (!t.empty() && t.front() == ' ') t.remove_prefix(1);
  while (!t.empty() && t.back() == ' ') t.remove_suffix(1);
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::general);
  return r.ec == std::errc() && r.ptr == t.data() + t.size() && std::isfinite(v);
}

constexpr std::size_t kMaxListValues = 100000;

// "a:b:step" or "a,b,c" -> values; the count is checked before any value is made.
std::vector<double> parse_list(const std::string& s, const std::string& key) {
  const std::string expected = "a list 'a,b,c' or a range 'start:stop:step' (step > 0) of finite numbers";
  std::vector<double> v;
  if (s.find(':') != std::string::npos) {
    const auto c1 = s.find(':'), c2 = s.find(':', c1 + 1);
    double a, b, st;
    if (c2 == std::string::npos || s.find(':', c2 + 1) != std::string::npos ||
        !whole_number(std::string_view(s).substr(0, c1), a) ||
        !whole_number(std::string_view(s).substr(c1 + 1, c2 - c1 - 1), b) ||
        !whole_number(std::string_view(s).substr(c2 + 1), st) || !(st > 0) || b < a)
      throw InputError(key, s, expected);
    const double n = std::floor((b - a) / st + 1e-9) + 1;
    if (!(n <= static_cast<double>(kMaxListValues)))
      throw InputError(key, s, fmt::format("at most {} values, got {:g}", kMaxListValues, n));
    for (int i = 0; i < static_cast<int>(n); ++i) v.push_back(a + i * st);
  } else {
    if (static_cast<std::size_t>(std::count(s.begin(), s.end(), ',')) >= kMaxListValues)
      throw InputError(key, s.substr(0, 40) + "...", fmt::format("at most {} values", kMaxListValues));
    std::size_t start = 0;
    while (true) {
      const auto c = s.find(',', start);
      double x;
      if (!whole_number(std::string_view(s).substr(start, c == std::string::npos ? std::string::npos : c - start), x))
        throw InputError(key, s, expected);
      v.push_back(x);
      if (c == std::string::npos) break;
      start = c + 1;
    }
  }
  return v;
}

void add_coeffs(CLI::App* airfoil) {
  auto* c = airfoil->add_subcommand("coeffs", "coefficients at one condition (JSON on standard output)");
  static AeroArgs aero;
  static double mach = 0.3, alpha = 0, A = 0, B = 0, chord = 0.61;
  aero.add(c, false);
  c->add_option("--mach", mach, "Mach number")->required();
  c->add_option("--alpha", alpha, "angle of attack at the quarter chord, deg")->required();
  c->add_option("--A", A, "angular-velocity parameter c alpha_dot / 2U")->capture_default_str();
  c->add_option("--B", B, "angular-acceleration parameter (c/2U)^2 alpha_ddot")->capture_default_str();
  c->add_option("--chord", chord, "chord, m (time scale of stateful models)")->capture_default_str();
  c->callback([] {
    require_finite(mach, "--mach");
    require_finite(alpha, "--alpha");
    require_finite(A, "--A");
    require_finite(B, "--B");
    require_finite(chord, "--chord");
    if (!(mach >= 0 && mach < 1)) throw InputError("--mach", fmt::format("{}", mach), "a Mach number in [0, 1)");
    if (!(std::abs(alpha) <= 180)) throw InputError("--alpha", fmt::format("{}", alpha), "an angle of attack in [-180, 180] deg");
    if (!(chord > 0 && chord <= 100)) throw InputError("--chord", fmt::format("{}", chord), "a chord in (0, 100] m");
    if (!(std::abs(A) <= 1))
      throw InputError("--A", fmt::format("{}", A), "|A| <= 1 (c alpha_dot / 2U; rotor sections stay below 0.1)");
    if (!(std::abs(B) <= 1))
      throw InputError("--B", fmt::format("{}", B), "|B| <= 1 ((c / 2U)^2 alpha_ddot; rotor sections stay below 0.01)");
    auto model = make_section_model(aero.config(), "--model");
    aero.warn_mach(mach);
    const SectionInput in = input_from_parameters(mach, alpha * deg, A, B, chord);
    const SectionCoeffs co = settled_coefficients(*model, in);
    nlohmann::json j = coeffs_json(co);
    j["model"] = std::string(model->name());
    j["mach"] = mach;
    j["alpha_deg"] = alpha;
    std::cout << j.dump(2) << "\n";
  });
}

void add_loop(CLI::App* airfoil) {
  auto* c = airfoil->add_subcommand("loop",
      "sinusoidal loop alpha = alpha_M + alpha_bar cos(wt) (Eq. 8): CSV of the last cycle on standard output");
  static AeroArgs aero;
  static LoopSpec spec;
  static double am = 15, aa = 8;
  static std::string out_json;
  aero.add(c, true);
  c->add_option("--mach", spec.mach, "Mach number")->required();
  c->add_option("--alpha-mean", am, "alpha_M, deg")->required();
  c->add_option("--alpha-amp", aa, "alpha_bar, deg")->required();
  c->add_option("--k", spec.k, "reduced frequency c omega / 2U (Eq. 14)")->required();
  c->add_option("--cycles", spec.cycles, "cycles (stateful models; the last is written)")->capture_default_str();
  c->add_option("--points", spec.points, "points per cycle")->capture_default_str();
  c->add_option("--chord", spec.chord, "chord, m (time scale of stateful models)")->capture_default_str();
  c->add_option("-o,--output", out_json, "write the damping and loop summary to this JSON file");
  c->callback([] {
    require_finite(spec.chord, "--chord");
    if (!(spec.chord > 0 && spec.chord <= 100))
      throw InputError("--chord", fmt::format("{}", spec.chord), "a chord in (0, 100] m");
    spec.alpha_mean = am * deg;
    spec.alpha_amp = aa * deg;
    spec.validate();
    aero.warn_mach(spec.mach);
    Loop loop;
    std::string name = aero.model;
    if (aero.model == "theory") {
      loop = theory_loop(spec);
    } else {
      auto model = make_section_model(aero.config(), "--model");
      loop = run_loop(*model, spec);
    }
    std::cout << "phase_deg,alpha_deg,A,B,cn,cm,cl,cd,region\n";
    double cn_max = -1e9, cm_min = 1e9;
    for (const auto& p : loop.points) {
      std::cout << fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{}\n", p.phase_deg,
                               p.alpha / deg, p.c.A, p.c.B, p.c.cn, p.c.cm, p.c.cl, p.c.cd, p.c.region());
      cn_max = std::max(cn_max, p.c.cn);
      cm_min = std::min(cm_min, p.c.cm);
    }
    nlohmann::json j{{"model", name}, {"mach", spec.mach}, {"alpha_mean_deg", am}, {"alpha_amp_deg", aa},
                     {"k", spec.k}, {"damping", loop.damping}, {"cn_max", cn_max}, {"cm_min", cm_min}};
    if (!out_json.empty()) io::write_file_atomic(out_json, j.dump(2) + "\n");
    else std::cerr << fmt::format("damping Xi = {:.6g} ({})\n", loop.damping, loop.damping >= 0 ? "stable" : "unstable");
  });
}

void add_damping_map(CLI::App* airfoil) {
  auto* c = airfoil->add_subcommand("damping-map",
      "aerodynamic damping Xi over alpha_M x k (x M), as the report's Figures 14 and 25 (CSV)");
  static AeroArgs aero;
  static std::string means = "0:27:3", ks = "0.025:0.5:0.025", machs = "0.3", out;
  static double aa = 8;
  static int points = 360, cycles = 3;
  aero.add(c, true);
  c->add_option("--alpha-means", means, "alpha_M values, deg: 'a,b,c' or 'start:stop:step'")->capture_default_str();
  c->add_option("--k", ks, "reduced frequencies: list or range")->capture_default_str();
  c->add_option("--mach", machs, "Mach numbers: list or range")->capture_default_str();
  c->add_option("--alpha-amp", aa, "alpha_bar, deg")->capture_default_str();
  c->add_option("--points", points, "points per cycle")->capture_default_str();
  c->add_option("--cycles", cycles, "cycles (stateful models)")->capture_default_str();
  c->add_option("-o,--output", out, "CSV file (default: standard output)");
  c->callback([] {
    const auto vm = parse_list(means, "--alpha-means"), vk = parse_list(ks, "--k"), vM = parse_list(machs, "--mach");
    // Bounded work: at most 100000 loops and 1e9 section evaluations (about a minute) in all.
    const double loops = static_cast<double>(vm.size()) * static_cast<double>(vk.size()) * static_cast<double>(vM.size());
    if (loops > static_cast<double>(kMaxListValues))
      throw InputError("--alpha-means x --k x --mach", fmt::format("{:g} loops", loops),
                       fmt::format("at most {} loops in one map", kMaxListValues));
    if (loops * cycles * points > 1e9)
      throw InputError("--points x --cycles", fmt::format("{} x {} for {:g} loops", points, cycles, loops),
                       "at most 1e9 section evaluations in one map");
    {  // every loop's own limits, checked once before the map runs
      LoopSpec s;
      s.mach = vM.front();
      s.alpha_mean = vm.front() * deg;
      s.alpha_amp = aa * deg;
      s.k = vk.front();
      s.points = points;
      s.cycles = cycles;
      for (double M : vM) s.mach = M, s.validate();
      s.mach = vM.front();
      for (double am : vm) s.alpha_mean = am * deg, s.validate();
      s.alpha_mean = vm.front() * deg;
      for (double k : vk) s.k = k, s.validate();
    }
    std::shared_ptr<const SectionModel> model;
    if (aero.model != "theory") model = make_section_model(aero.config(), "--model");
    aero.warn_mach(*std::max_element(vM.begin(), vM.end()));
    std::string csv = "mach,alpha_mean_deg,k,alpha_amp_deg,damping\n";
    for (double M : vM)
      for (double am : vm)
        for (double k : vk) {
          LoopSpec s;
          s.mach = M;
          s.alpha_mean = am * deg;
          s.alpha_amp = aa * deg;
          s.k = k;
          s.points = points;
          s.cycles = cycles;
          const Loop l = model ? run_loop(*model, s) : theory_loop(s);
          csv += fmt::format("{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", M, am, k, aa, l.damping);
        }
    if (out.empty()) std::cout << csv;
    else io::write_file_atomic(out, csv);
  });
}

// Mach bands of the validation tables.
struct Band {
  const char* name;
  double lo, hi;
};
constexpr Band kBands[] = {{"M < 0.15", 0.0, 0.15}, {"0.15 <= M < 0.25", 0.15, 0.25}, {"M >= 0.25", 0.25, 1.0}};

std::string fmt_or_dash(double v, const char* f) {
  return std::isfinite(v) ? fmt::format(fmt::runtime(f), v) : std::string("-");
}

void add_validate(CLI::App* airfoil) {
  auto* c = airfoil->add_subcommand("validate",
      "run every model on every dynamic frame of the refdata loops (McAlister 1982, Glasgow, other NACA 0012 sets): "
      "CSV per frame, tables per model and Mach band, loops for plots");
  static std::string refdata = "../shared/refdata", models = "uac,lb,lb89,oye,gormont,onera,sgc,steady", out_dir,
                     statics = "deck", sources = "mcalister1982,glasgow,misc";
  static std::vector<std::string> settings;
  static int points = 720;
  c->add_option("--refdata", refdata, "the shared/refdata folder")->capture_default_str();
  c->add_option("--models", models, "comma-separated models (" + AeroArgs::model_list() + ") or 'all'")
      ->capture_default_str();
  c->add_option("--sources", sources, "comma-separated sources: mcalister1982, glasgow, misc (absent ones are skipped)")
      ->capture_default_str();
  c->add_option("--set", settings, "a model constant MODEL.KEY=VALUE (repeatable), as in aero.MODEL of a deck");
  c->add_option("--static", statics,
                "static data for every model but uac: deck (REFDATA/c81_naca0012/NACA0012.C81) | builtin | frames "
                "(the McAlister quasi-static frames) | a C81 path")
      ->capture_default_str();
  c->add_option("--points", points, "loop points per cycle")->capture_default_str();
  c->add_option("-o,--output", out_dir,
                "folder for frames.csv, loops.csv, tables.md, summary.json (McAlister) and bands.json (default: standard output)");
  c->callback([] {
    std::vector<std::string> src;
    {
      std::stringstream ss(sources);
      std::string m;
      while (std::getline(ss, m, ',')) src.push_back(m == "mcalister" ? "mcalister1982" : m);
    }
    std::vector<std::string> notes;
    const auto frames = read_dynamic_frames(refdata, src, &notes);
    if (frames.empty()) throw InputError("--refdata", refdata, "a folder with at least one of the loop sources");
    std::shared_ptr<const C81Table> stat;
    if (statics == "deck")
      stat = std::make_shared<C81Table>(read_c81(refdata + "/c81_naca0012/NACA0012.C81"));
    else if (statics == "frames")
      stat = static_table_from_frames(read_mcalister(refdata), builtin_naca0012());
    else if (statics == "builtin") stat = std::shared_ptr<const C81Table>(&builtin_naca0012(), [](auto*) {});
    else stat = std::make_shared<C81Table>(read_c81(statics));
    std::vector<std::string> names;
    if (models == "all") names = section_model_names();
    else {
      std::stringstream ss(models);
      std::string m;
      while (std::getline(ss, m, ',')) names.push_back(m);
    }
    std::vector<FrameResult> results;
    for (const auto& name : names) {
      AeroArgs a;
      a.model = name;
      a.settings = settings;
      // UAC uses its own unsteady tables with the built-in steady table, as the report did;
      // the other models take the chosen static data.
      auto model = make_section_model(a.config(name == "uac" ? nullptr : stat), "--models");
      for (const auto& f : frames) results.push_back(validate_frame(*model, name, f, points));
    }
    std::string csv =
        "frame,model,mach,k,alpha0_deg,alpha1_deg,quasi_static,rms_cn,rms_cm,rms_cn_up,rms_cn_down,rms_cm_up,"
        "rms_cm_down,xi_exp,xi_model,source\n";
    auto num = [](double v) { return std::isfinite(v) ? fmt::format("{:.5f}", v) : std::string("nan"); };
    for (const auto& r : results)
      csv += fmt::format("{},{},{:.4g},{:.4g},{:.4g},{:.4g},{},{},{},{},{},{},{},{},{},{}\n", r.frame, r.model, r.mach,
                         r.k, r.alpha0_deg, r.alpha1_deg, r.quasi_static ? 1 : 0, num(r.rms_cn), num(r.rms_cm),
                         num(r.rms_cn_up), num(r.rms_cn_down), num(r.rms_cm_up), num(r.rms_cm_down), num(r.xi_exp),
                         num(r.xi_model), r.source);
    // Loops on the frames' grids: the experiment ("exp") and each model, per branch.
    std::string loops = "source,frame,model,branch,alpha_deg,cn,cm\n";
    for (const auto& f : frames) {
      auto rows = [&](const std::string& label, const std::vector<double>& cu, const std::vector<double>& cd,
                      const std::vector<double>& mu, const std::vector<double>& md) {
        for (int j = 0; j < f.n_alpha; ++j) {
          const double a = (f.alpha0 + f.alpha1 * branch_x(j, f.n_alpha)) / units::deg;
          auto at = [j](const std::vector<double>& v) {
            return v.empty() ? std::numeric_limits<double>::quiet_NaN() : v[static_cast<std::size_t>(j)];
          };
          loops += fmt::format("{},{},{},up,{:.4f},{},{}\n", f.source, f.id, label, a, num(at(cu)), num(at(mu)));
          loops += fmt::format("{},{},{},down,{:.4f},{},{}\n", f.source, f.id, label, a, num(at(cd)), num(at(md)));
        }
      };
      rows("exp", f.cn_up, f.cn_down, f.cm_up, f.cm_down);
      for (const auto& r : results)
        if (r.frame == f.id && r.source == f.source)
          rows(r.model, r.model_cn_up, r.model_cn_down, r.model_cm_up, r.model_cm_down);
    }
    // Tables per model and Mach band: all sources together, then per source.
    std::string md = fmt::format(
        "Dynamic frames (k >= 0.005) of {}; static data of all models but uac: {}. RMS over the {}-point branch grid "
        "(ends excluded); Xi = -(loop integral of C_m d alpha)/(pi alpha1^2).\n\n",
        fmt::join(src, ", "), statics, frames.empty() ? 24 : frames.front().n_alpha);
    nlohmann::json bands = nlohmann::json::array();
    std::vector<std::string> present;
    for (const auto& s : src)
      for (const auto& f : frames)
        if (f.source == s) {
          present.push_back(s);
          break;
        }
    std::vector<std::string> scopes{""};
    scopes.insert(scopes.end(), present.begin(), present.end());
    for (const auto& scope : scopes) {
      md += fmt::format("### {}\n\n", scope.empty() ? "All sources" : scope);
      md += "| model | Mach band | frames | C_n RMS | up | down | C_m RMS (frames) | up | down | Xi sign right | "
            "Xi sign right, abs(Xi_exp) > 0.1 |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
      for (const auto& name : names)
        for (const auto& bd : kBands) {
          const BandSummary b = summarize_band(results, name, scope, bd.lo, bd.hi);
          if (b.frames == 0) continue;
          md += fmt::format("| {} | {} | {} | {:.3f} | {:.3f} | {:.3f} | {} ({}) | {} | {} | {}/{} | {}/{} |\n", name,
                            bd.name, b.frames, b.cn, b.cn_up, b.cn_down,
                            b.frames_cm ? fmt::format("{:.4f}", b.cm) : "-", b.frames_cm,
                            b.frames_cm ? fmt::format("{:.4f}", b.cm_up) : "-",
                            b.frames_cm ? fmt::format("{:.4f}", b.cm_down) : "-", b.xi_agree, b.xi_frames,
                            b.xi_strong_agree, b.xi_strong);
          bands.push_back({{"model", name}, {"source", scope.empty() ? "all" : scope}, {"band", bd.name},
                           {"frames", b.frames}, {"cn", b.cn}, {"cn_up", b.cn_up}, {"cn_down", b.cn_down},
                           {"frames_cm", b.frames_cm}, {"cm", b.cm}, {"cm_up", b.cm_up}, {"cm_down", b.cm_down},
                           {"xi_frames", b.xi_frames}, {"xi_agree", b.xi_agree}, {"xi_strong", b.xi_strong},
                           {"xi_strong_agree", b.xi_strong_agree}});
        }
      md += "\n";
    }
    nlohmann::json summary = nlohmann::json::array();
    std::string lines;
    for (const auto& n : notes) lines += "note: " + n + "\n";
    const bool have_mcalister = std::find(present.begin(), present.end(), "mcalister1982") != present.end();
    for (const auto& name : names) {
      if (have_mcalister) {
        const ValidationSummary s = summarize(results, name);
        summary.push_back({{"model", name}, {"dynamic_frames", s.frames}, {"mean_rms_cn", s.mean_rms_cn},
                           {"mean_rms_cm", s.mean_rms_cm}, {"frames_M0.3", s.frames_m03},
                           {"mean_rms_cn_M0.3", s.mean_rms_cn_m03}, {"mean_rms_cm_M0.3", s.mean_rms_cm_m03},
                           {"xi_sign_agreement", s.xi_sign_agreement},
                           {"static_data", name == "uac" ? "builtin" : statics}});
        lines += fmt::format(
            "summary {:7s} dynamic frames {:3d}: mean RMS C_n {:.4f}, C_m {:.4f}; at M~0.3 ({} frames): C_n {:.4f}, "
            "C_m {:.4f}; damping sign agrees in {:.0f}%\n",
            name, s.frames, s.mean_rms_cn, s.mean_rms_cm, s.frames_m03, s.mean_rms_cn_m03, s.mean_rms_cm_m03,
            100 * s.xi_sign_agreement);
      }
      const BandSummary all = summarize_band(results, name, "", 0.0, 1.0);
      const BandSummary hi = summarize_band(results, name, "", 0.25, 1.0);
      lines += fmt::format(
          "all     {:7s} dynamic frames {:3d}: mean RMS C_n {:.4f}, C_m {:.4f}; at M >= 0.25 ({} frames): C_n {}, "
          "C_m {}; damping sign {}/{} ({}/{} where |Xi_exp| > 0.1)\n",
          name, all.frames, all.cn, all.cm, hi.frames, fmt_or_dash(hi.frames ? hi.cn : NAN, "{:.4f}"),
          fmt_or_dash(hi.frames_cm ? hi.cm : NAN, "{:.4f}"), all.xi_agree, all.xi_frames, all.xi_strong_agree,
          all.xi_strong);
    }
    if (out_dir.empty()) {
      std::cout << csv << "\n" << md << lines;
    } else {
      std::filesystem::create_directories(out_dir);
      io::write_file_atomic(out_dir + "/frames.csv", csv);
      io::write_file_atomic(out_dir + "/loops.csv", loops);
      io::write_file_atomic(out_dir + "/tables.md", md);
      io::write_file_atomic(out_dir + "/summary.json", summary.dump(2) + "\n");
      io::write_file_atomic(out_dir + "/bands.json", bands.dump(2) + "\n");
      std::cout << lines;
    }
  });
}

void add_options(CLI::App* airfoil) {
  auto* c = airfoil->add_subcommand("options",
      "the constants of each section model: deck keys aero.MODEL.KEY, --set MODEL.KEY=VALUE");
  static std::string model;
  c->add_option("model", model, "one model (default: all; any case)")->transform(CLI::Validator(
      [](std::string& v) {
        v = stallflutter::io::match_word(v, section_model_names()).value_or(v);
        return std::string();
      },
      ""));
  c->callback([] {
    std::vector<std::string> names = model.empty() ? section_model_names() : std::vector<std::string>{model};
    for (const auto& n : names) {
      const auto& keys = model_option_keys(n);
      std::cout << n << (keys.empty() ? ": no constants of its own" : ":") << "\n";
      if (n == "uac") std::cout << "  (the UAC options are aero.M1, aero.M2, aero.alpha_sm, ... in a deck)\n";
      if (n == "lb89") {
        std::string sets;
        for (const auto& s : lb89_constant_sets()) sets += (sets.empty() ? "" : ", ") + s;
        std::cout << "  constant sets: " << sets << "\n";
      }
      for (const auto& k : keys) std::cout << fmt::format("  {:16s} {}\n", k.key, k.meaning);
    }
  });
}

void add_airfoil(CLI::App& app) {
  auto* a = app.add_subcommand("airfoil", "section aerodynamics: coefficients, loops, damping, validation");
  a->require_subcommand(1);
  add_coeffs(a);
  add_loop(a);
  add_damping_map(a);
  add_validate(a);
  add_options(a);
}

const bool registered = stallflutter::app::register_command(100, add_airfoil);

}  // namespace
