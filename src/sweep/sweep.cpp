#include "sweep/sweep.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/input_file.hpp"
#include "io/atomic_file.hpp"
#include "io/blade_deck.hpp"
#include "io/rotor_deck.hpp"
#include "io/run_output.hpp"
#include "io/plausibility.hpp"
#include "io/trim_deck.hpp"
#include "io/deck_schema.hpp"
#include "io/yaml_section.hpp"
#include "rotor/metrics.hpp"
#include "rotor/solve.hpp"
#include "trim/trim.hpp"

namespace stallflutter::sweep {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::uint32_t fnv1a(const std::string& s) {
  std::uint32_t h = 2166136261u;
  for (unsigned char c : s) {
    h ^= c;
    h *= 16777619u;
  }
  return h;
}

std::uint64_t fnv1a64(const std::string& s, std::uint64_t h = 14695981039346656037ull) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// A YAML value as override text: scalars as written, lists and maps in flow style.
std::string yaml_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// Short id key of each override key: the last path component unless it is shared.
std::vector<std::string> short_keys(const std::vector<std::string>& keys) {
  std::map<std::string, int> count;
  auto last = [](const std::string& k) { return k.substr(k.rfind('.') + 1); };
  for (const auto& k : keys) ++count[last(k)];
  std::vector<std::string> out;
  for (const auto& k : keys) {
    if (count[last(k)] == 1) {
      out.push_back(last(k));
    } else {
      std::string f = k;
      std::replace(f.begin(), f.end(), '.', '-');
      out.push_back(f);
    }
  }
  return out;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// JSON scalar as CSV text: numbers as nlohmann writes them (round-trip), strings unquoted.
std::string json_text(const json& v) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "";
  return v.dump();
}

json read_json(const fs::path& p) {
  std::ifstream in(p);
  if (!in) return json();
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return json();
  }
}

}  // namespace

// Filesystem-safe form of a case name (see case_id).
std::string safe_folder_name(const std::string& raw) {
  std::string id;
  bool replaced = false;
  for (char c : raw) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '+' || c == '=' || c == '-';
    id += ok ? c : '_';
    replaced |= !ok;
  }
  if (id.empty() || id.front() == '.' || id.front() == '-') {  // no hidden folders, no option-like names
    id.insert(id.begin(), '_');
    replaced = true;
  }
  if (replaced || id.size() > 120) id = id.substr(0, 100) + fmt::format("~{:08x}", fnv1a(raw));
  return id;
}

std::string case_id(const std::vector<std::pair<std::string, std::string>>& overrides,
                    const std::vector<std::string>& keys) {
  if (overrides.empty()) return "base";
  std::string raw;
  for (std::size_t i = 0; i < overrides.size(); ++i)
    raw += (i ? "__" : "") + (i < keys.size() ? keys[i] : overrides[i].first) + "=" + overrides[i].second;
  return safe_folder_name(raw);
}

std::vector<std::vector<std::pair<std::string, std::string>>> expand_grid(
    const std::vector<std::pair<std::string, std::vector<std::string>>>& axes) {
  std::vector<std::vector<std::pair<std::string, std::string>>> out{{}};
  for (const auto& [key, values] : axes) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& partial : out)
      for (const auto& v : values) {
        auto c = partial;
        c.emplace_back(key, v);
        next.push_back(std::move(c));
      }
    out = std::move(next);
  }
  return out;
}

SweepSpec sweep_from_yaml(const YAML::Node& node, const std::string& dir) {
  const io::Section root(node, "", io::schema_keys("sweep"));
  SweepSpec s;
  if (!root.has("base") || !root.get("base").IsScalar())
    throw InputError("base", io::describe(root.get("base")), "the path of the base deck (relative to the sweep file)");
  fs::path base(root.get("base").Scalar());
  if (base.is_relative()) base = fs::path(dir) / base;
  s.base_deck = base.lexically_normal().string();
  std::error_code ec;  // the non-throwing form: a path too long or unreadable is also "no deck there"
  if (!fs::is_regular_file(s.base_deck, ec)) throw InputError("base", root.get("base").Scalar(), "an existing deck file");
  if (root.has("set")) {
    const YAML::Node st = root.get("set");
    if (st.IsSequence()) {
      for (std::size_t i = 0; i < st.size(); ++i) {
        if (!st[i].IsScalar() || st[i].Scalar().find('=') == std::string::npos)
          throw InputError(fmt::format("set[{}]", i), io::describe(st[i]), "key.path=value");
        s.common.push_back(st[i].Scalar());
      }
    } else if (st.IsMap()) {
      for (const auto& kv : st) s.common.push_back(kv.first.Scalar() + "=" + yaml_text(kv.second));
    } else {
      throw InputError("set", io::describe(st), "a list of key.path=value or a map of key.path: value");
    }
  }
  const bool has_grid = root.has("grid"), has_cases = root.has("cases");
  if (has_grid == has_cases) throw InputError("grid", has_grid ? "(both grid and cases)" : "(missing)", "either grid or cases");
  std::vector<std::vector<std::pair<std::string, std::string>>> sets;
  std::vector<std::string> explicit_ids;
  if (has_grid) {
    const YAML::Node g = root.get("grid");
    if (!g.IsMap() || g.size() == 0) throw InputError("grid", io::describe(g), "a map of key.path: [values]");
    std::vector<std::pair<std::string, std::vector<std::string>>> axes;
    for (const auto& kv : g) {
      const std::string k = kv.first.Scalar();
      std::vector<std::string> vals;
      if (kv.second.IsSequence()) {
        if (kv.second.size() == 0) throw InputError("grid." + k, "(empty list)", "a list of values");
        for (const auto& v : kv.second) vals.push_back(yaml_text(v));
      } else if (kv.second.IsScalar()) {
        vals.push_back(kv.second.Scalar());
      } else {
        throw InputError("grid." + k, io::describe(kv.second), "a list of values");
      }
      s.keys.push_back(k);
      axes.emplace_back(k, std::move(vals));
    }
    double product = 1;
    for (const auto& [k, v] : axes) product *= static_cast<double>(v.size());
    if (product > static_cast<double>(kMaxSweepCases))
      throw InputError("grid", fmt::format("{:g} cases", product), fmt::format("at most {} cases", kMaxSweepCases));
    sets = expand_grid(axes);
    explicit_ids.assign(sets.size(), "");
  } else {
    const YAML::Node cs = root.get("cases");
    if (!cs.IsSequence() || cs.size() == 0) throw InputError("cases", io::describe(cs), "a list of maps key.path: value");
    if (cs.size() > kMaxSweepCases)
      throw InputError("cases", fmt::format("{} cases", cs.size()), fmt::format("at most {} cases", kMaxSweepCases));
    std::set<std::string> seen;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      if (!cs[i].IsMap()) throw InputError(fmt::format("cases[{}]", i), io::describe(cs[i]), "a map key.path: value");
      std::vector<std::pair<std::string, std::string>> ov;
      std::string id;
      for (const auto& kv : cs[i]) {
        const std::string k = kv.first.Scalar();
        if (k == "id") {
          id = kv.second.IsScalar() ? kv.second.Scalar() : "";
          if (id.empty()) throw InputError(fmt::format("cases[{}].id", i), io::describe(kv.second), "a case name");
          continue;
        }
        ov.emplace_back(k, yaml_text(kv.second));
        if (seen.insert(k).second) s.keys.push_back(k);
      }
      sets.push_back(std::move(ov));
      explicit_ids.push_back(id);
    }
  }
  const auto sk = short_keys(s.keys);
  std::map<std::string, std::string> key_to_short;
  for (std::size_t i = 0; i < s.keys.size(); ++i) key_to_short[s.keys[i]] = sk[i];
  std::map<std::string, std::size_t> ids;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    SweepCase c;
    c.overrides = sets[i];
    std::vector<std::string> shorts;
    for (const auto& [k, v] : c.overrides) shorts.push_back(key_to_short[k]);
    c.id = explicit_ids[i].empty() ? case_id(c.overrides, shorts) : safe_folder_name(explicit_ids[i]);
    if (auto [it, fresh] = ids.emplace(c.id, i); !fresh)
      throw InputError(fmt::format("cases[{}]", i), c.id, fmt::format("a case different from case {} (same id)", it->second));
    s.cases.push_back(std::move(c));
  }
  return s;
}

SweepSpec load_sweep(const std::string& path) {
  const YAML::Node node = io::read_yaml_file(path);
  if (node.IsNull()) throw FileError(path, 0, "a sweep file: a YAML map with base and grid or cases (the file is empty)");
  return io::in_file(path, node, [&] { return sweep_from_yaml(node, fs::path(path).parent_path().string()); });
}

std::string program_version() {
#ifdef STALLFLUTTER_VERSION
  return std::string("stallflutter ") + STALLFLUTTER_VERSION;
#else
  return "stallflutter (unknown version)";
#endif
}

namespace {

const std::string& base_of(const SweepSpec& spec, const SweepCase& c) {
  return c.base_deck.empty() ? spec.base_deck : c.base_deck;
}

// The case's deck: the base deck with the sweep's and the case's overrides applied.
YAML::Node case_deck(const SweepSpec& spec, const SweepCase& c) {
  YAML::Node deck = io::read_yaml_file(base_of(spec, c));
  for (const auto& s : spec.common) io::apply_override(deck, s);
  for (const auto& [k, v] : c.overrides) io::apply_override(deck, k + "=" + v);
  return deck;
}

std::string emit(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return e.c_str();
}

// Names a case folder may hold: the run or trim outputs and case.json.
bool case_output_name(const std::string& n) { return n == "case.json" || io::run_output_name(n); }

}  // namespace

nlohmann::json case_spec(const SweepSpec& spec, const SweepCase& c) {
  const YAML::Node deck = case_deck(spec, c);
  std::uint64_t h = fnv1a64(emit(deck));
  if (deck.IsMap() && deck["aero"] && deck["aero"].IsMap() && deck["aero"]["c81"] && deck["aero"]["c81"].IsScalar()) {
    fs::path p(deck["aero"]["c81"].Scalar());
    if (p.is_relative()) p = fs::path(base_of(spec, c)).parent_path() / p;
    h = fnv1a64(core::read_input_file(p.string(), core::kMaxC81Bytes, "C81 airfoil table"), h);
  }
  json j;
  j["program"] = program_version();
  j["base"] = base_of(spec, c);
  j["set"] = spec.common;
  json ov = json::object();
  for (const auto& [k, v] : c.overrides) ov[k] = v;
  j["overrides"] = ov;
  j["fingerprint"] = fmt::format("{:016x}", h);
  return j;
}

bool case_finished(const std::string& dir, const SweepCase& c, const json& current) {
  const fs::path d = fs::path(dir) / c.id;
  if (!fs::exists(d / "summary.json")) return false;
  const json cj = read_json(d / "case.json");
  return cj.is_object() && cj.value("status", "") == "ok" && cj.contains("spec") && cj["spec"] == current;
}

bool case_finished(const SweepSpec& spec, const std::string& dir, const SweepCase& c) {
  try {
    return case_finished(dir, c, case_spec(spec, c));
  } catch (const std::exception&) {
    return false;  // a case whose deck no longer loads is not finished: running it reports why
  }
}

OutputLock::OutputLock(const std::string& dir) {
  io::ensure_writable_folder(dir, "an output folder");
  const std::string path = (fs::path(dir) / ".stallflutter.lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw FileError(dir, 0, fmt::format("an output folder where a lock file can be made ({})", std::strerror(errno)));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    char buf[32] = {};
    const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
    ::close(fd_);
    fd_ = -1;
    const std::string pid = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string("?");
    throw FileError(dir, 0,
                    fmt::format("an output folder no other sweep or study is writing (process {} holds {}; wait for "
                                "it to end, or choose another folder)",
                                pid.substr(0, pid.find_first_of("\n")), path));
  }
  // Our pid, for the message a refused second sweep gives; the lock holds without it, so a
  // failure to write it is not an error.
  const std::string me = fmt::format("{}\n", static_cast<long>(::getpid()));
  if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, me.data(), me.size(), 0);
  // Temporaries of an interrupted run (case folders and files being written): nobody else
  // can be writing them while we hold the lock.
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() > 1 && name[0] == '.' && (name.find(".tmp-") != std::string::npos || name.find(".old-") != std::string::npos)) {
      std::error_code rc;
      fs::remove_all(it->path(), rc);
    }
  }
}

OutputLock::~OutputLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

CaseOutcome run_case(const SweepSpec& spec, const SweepCase& c, const std::string& dir) {
  const auto t0 = std::chrono::steady_clock::now();
  CaseOutcome o;
  o.id = c.id;
  json cj;
  cj["id"] = c.id;
  cj["base"] = base_of(spec, c);
  cj["set"] = spec.common;
  json ov = json::object();
  for (const auto& [k, v] : c.overrides) ov[k] = v;
  cj["overrides"] = ov;
  std::string tmp_used;  // the temporary folder, named in errors as the case folder it becomes
  const std::string final_dir = (fs::path(dir) / c.id).string();
  try {
    // The case folder is written whole into a temporary and then moved into place, so that a
    // killed sweep leaves either the finished case or nothing (io/atomic_file.hpp).
    io::write_folder_atomic(final_dir, case_output_name, [&](const std::string& tmp) {
      tmp_used = tmp;
      try {
        cj["spec"] = case_spec(spec, c);
        YAML::Node deck = case_deck(spec, c);
        const std::string base = base_of(spec, c);
        const auto topt = io::in_file(base, deck, [&] { return io::trim_options_from_yaml(deck); });
        const auto cfg = io::in_file(base, deck, [&] {
          return io::rotor_config_from_yaml(deck, fs::path(base).parent_path().string());
        });
        o.warnings = io::plausibility_warnings(cfg);
        const auto model = rotor::build_rotor_model(cfg);
        if (topt) {
          const trim::TrimResult res = trim::trim_rotor(model, *topt);
          io::write_trim_outputs(tmp, res, &deck, fs::path(base).parent_path().string());
          o.status = res.summary.converged ? "ok" : "trim_not_converged";
          o.message = res.summary.message;
        } else {
          rotor::RotorData data;
          const rotor::RunSummary run = rotor::solve_rotor(*model, data);
          const rotor::RunMetrics met = rotor::compute_metrics(*model, run);
          io::write_run_outputs(tmp, *model, run, met);
          o.status = "ok";
          o.warnings.insert(o.warnings.end(), run.warnings.begin(), run.warnings.end());  // e.g. not converged
        }
      } catch (const FileError& e) {
        // A file of the case's own input (deck, table) is a case failure; a file of its
        // output (the temporary folder) is a write error of the sweep.
        if (e.path().rfind(tmp, 0) == 0) throw;
        o.status = "error";
        o.message = e.what();
      } catch (const std::exception& e) {
        // Bad input or a non-physical state in this case: recorded, the sweep goes on.
        o.status = "error";
        o.message = e.what();
      }
      if (o.status == "error") {
        // A failed case never looks finished: only case.json stays.
        std::error_code ec;
        for (fs::directory_iterator it(tmp, ec), end; !ec && it != end; it.increment(ec)) fs::remove_all(it->path(), ec);
      }
      o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      cj["status"] = o.status;
      cj["message"] = o.message;
      cj["warnings"] = o.warnings;
      cj["seconds"] = o.seconds;
      io::write_file_atomic((fs::path(tmp) / "case.json").string(), cj.dump(2) + "\n");
    });
  } catch (const std::exception& e) {
    std::string m = e.what();
    if (!tmp_used.empty())
      for (std::size_t p; (p = m.find(tmp_used)) != std::string::npos;) m.replace(p, tmp_used.size(), final_dir);
    o.status = "error";
    o.message = "could not write the case folder: " + m;
    o.write_error = true;
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return o;
}

SweepReport run_sweep(const SweepSpec& spec, const SweepOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  // Writable before any case runs: a read-only or full folder is one clear error, not a
  // failure per case (and never an exception through the worker threads).
  io::ensure_writable_folder(opt.output_dir, "a sweep output folder");
  std::optional<OutputLock> lock;
  if (opt.lock) lock.emplace(opt.output_dir);
  SweepReport rep;
  const std::size_t ncases = spec.cases.size();
  const bool queue = static_cast<bool>(opt.next_case);
  // This process's cases: its round-robin share, or whatever it draws from the shared queue.
  std::vector<std::size_t> mine;
  if (!queue)
    for (std::size_t i = 0; i < ncases; ++i)
      if (static_cast<int>(i % static_cast<std::size_t>(std::max(opt.size, 1))) == opt.rank) mine.push_back(i);
  std::atomic<std::size_t> next{0};
  std::mutex mu;  // guards the results, the counters, the progress bar and the queue
  auto draw_case = [&]() -> std::size_t {  // caller holds mu
    if (queue) return opt.next_case();
    const std::size_t j = next.fetch_add(1);
    return j < mine.size() ? mine[j] : ncases;
  };
  int threads = opt.threads > 0 ? opt.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::max(1, queue ? threads : std::min<int>(threads, static_cast<int>(mine.size())));
  std::atomic<bool> stop{false};  // a case could not write its folder: start no more
  std::map<std::size_t, CaseOutcome> results;  // by sweep index
  int done = 0, failed = 0;
  auto draw = [&] {  // caller holds mu
    if (!opt.progress) return;
    const int n = static_cast<int>(queue ? ncases : mine.size()), w = 30;
    const int fill = n ? std::min(w, done * w / n) : w;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double eta = done ? el * std::max(0, n - done) / done : 0.0;
    std::cerr << fmt::format("\r[{}{}] {}/{} cases{}  {} failed  {:.1f} s  eta {:.1f} s ", std::string(fill, '#'),
                             std::string(w - fill, '.'), done, n, queue ? " (this rank)" : "", failed, el, eta)
              << std::flush;
  };
  {
    std::lock_guard lk(mu);
    draw();
  }
  auto worker = [&] {
    while (!stop) {
      std::size_t i;
      {
        std::lock_guard lk(mu);
        i = draw_case();
      }
      if (i >= ncases) break;
      const auto& c = spec.cases[i];
      CaseOutcome o;
      const bool there = opt.resume && fs::exists(fs::path(opt.output_dir) / c.id / "summary.json");
      const bool skip = there && case_finished(spec, opt.output_dir, c);
      if (skip) {
        o = {c.id, "skipped", "finished in an earlier run", 0.0, {}, false};
      } else {
        try {
          o = run_case(spec, c, opt.output_dir);
        } catch (const std::exception& e) {  // run_case records its failures; this is belt and braces
          o = {c.id, "error", e.what(), 0.0, {}, false};
        } catch (...) {
          o = {c.id, "error", "unknown error", 0.0, {}, false};
        }
      }
      if (o.write_error) stop = true;
      std::lock_guard lk(mu);
      if (skip) ++rep.skipped;
      else if (there) ++rep.rerun;  // finished, but with another specification (or program version)
      ++done;
      if (o.status != "ok" && o.status != "skipped") ++failed;
      results[i] = std::move(o);
      draw();
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (opt.progress) std::cerr << "\n";
  for (std::size_t i : mine)
    if (!results.count(i)) results[i] = {spec.cases[i].id, "not_run", "not started: an earlier case could not write its folder", 0.0, {}, false};
  for (auto& [i, o] : results) rep.outcomes.push_back(std::move(o));
  rep.total = static_cast<int>(rep.outcomes.size());
  std::string first_write_error;
  for (const auto& o : rep.outcomes) {
    if (o.status == "ok") ++rep.ok;
    else if (o.status != "skipped") ++rep.failed;
    if (o.write_error) {
      ++rep.write_errors;
      if (first_write_error.empty()) first_write_error = o.message;
    }
  }
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (rep.write_errors > 0)
    throw FileError(opt.output_dir, 0,
                    fmt::format("room to write the sweep: {} case folder(s) could not be written, {} case(s) not "
                                "started; first: {}",
                                rep.write_errors,
                                std::count_if(rep.outcomes.begin(), rep.outcomes.end(),
                                              [](const CaseOutcome& o) { return o.status == "not_run"; }),
                                first_write_error));
  return rep;
}

int write_aggregate(const SweepSpec& spec, const std::string& dir,
                    std::vector<std::pair<std::string, std::string>>* not_ok_list,
                    std::vector<std::vector<std::string>>* warnings) {
  struct Row {
    std::string status, message;
    json summary, trim;
  };
  std::vector<Row> rows;
  std::set<std::string> metric_cols, trim_cols;
  int not_ok = 0;
  for (const auto& c : spec.cases) {
    Row r;
    const fs::path d = fs::path(dir) / c.id;
    const json cj = read_json(d / "case.json");
    if (cj.is_object()) {
      r.status = cj.value("status", "error");
      r.message = cj.value("message", "");
      if (warnings) {
        std::vector<std::string> w;
        if (cj.contains("warnings") && cj["warnings"].is_array())
          for (const auto& x : cj["warnings"])
            if (x.is_string()) w.push_back(x.get<std::string>());
        warnings->push_back(std::move(w));
      }
    } else {
      r.status = "missing";
      r.message = "no case folder";
    }
    r.summary = read_json(d / "summary.json");
    r.trim = read_json(d / "trim.json");
    if (r.status == "ok" && !r.summary.is_object()) {
      r.status = "error";
      r.message = "summary.json missing or unreadable";
    }
    if (r.summary.is_object())
      for (const auto& [k, v] : r.summary.items())
        if (v.is_primitive()) metric_cols.insert(k);
    if (r.trim.is_object())
      for (const auto& [k, v] : r.trim.items())
        if (v.is_primitive()) trim_cols.insert(k);
    if (r.status != "ok") {
      ++not_ok;
      if (not_ok_list) not_ok_list->emplace_back(c.id, r.status + ": " + r.message);
    }
    rows.push_back(std::move(r));
  }
  std::string csv = "case_id,status,message";
  for (const auto& k : spec.keys) csv += "," + csv_field(k);
  for (const auto& k : metric_cols) csv += "," + csv_field(k);
  for (const auto& k : trim_cols) csv += "," + csv_field("trim_" + k);
  csv += "\n";
  for (std::size_t i = 0; i < spec.cases.size(); ++i) {
    const auto& c = spec.cases[i];
    const Row& r = rows[i];
    csv += csv_field(c.id) + "," + r.status + "," + csv_field(r.message);
    for (const auto& k : spec.keys) {
      std::string v;
      for (const auto& [ok, ov] : c.overrides)
        if (ok == k) v = ov;
      csv += "," + csv_field(v);
    }
    for (const auto& k : metric_cols)
      csv += "," + csv_field(r.summary.is_object() && r.summary.contains(k) ? json_text(r.summary[k]) : "");
    for (const auto& k : trim_cols)
      csv += "," + csv_field(r.trim.is_object() && r.trim.contains(k) ? json_text(r.trim[k]) : "");
    csv += "\n";
  }
  io::write_file_atomic((fs::path(dir) / "sweep.csv").string(), csv);
  return not_ok;
}

}  // namespace stallflutter::sweep
