// The reproducers of the reliability review, one test each (numbered as the defects): what used
// to abort, mix cases or give a silently wrong result now gives the right result or a clear
// error. The plain bad inputs among them are also rows of bad_input_test.cpp; the sweep's
// kill/resume, lock and full-disk tests are in tests/sweep/integrity_test.cpp.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../support/cli_runner.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "io/plausibility.hpp"
#include "io/rotor_deck.hpp"
#include "manoeuvre/manoeuvre.hpp"
#include "sweep/sweep.hpp"

namespace {

using namespace sf_test;
using namespace stallflutter;

const std::string kSrc = STALLFLUTTER_SOURCE_DIR;
const std::string kCli = SF_CLI_PATH;
const std::string kRef = kSrc + "/examples/sweeps/reference_run.yaml";

fs::path fresh(const std::string& name) { return fresh_dir("sf_reproducers", name); }
void write(const fs::path& p, const std::string& text) { write_file(p, text); }

// Whether this process may mount a tmpfs in a private mount namespace (root in a container
// with CAP_SYS_ADMIN, as the project's CI); the tests that need one skip otherwise.
bool can_mount_tmpfs() {
  static const int ok = std::system("unshare -m sh -c 'mount -t tmpfs -o size=64k tmpfs /mnt' >/dev/null 2>&1") == 0;
  return ok;
}

// Small, fast cases: 2 revolutions at the report's 3 deg step.
const std::string kFast = "set: [solution.max_revolutions=2, solution.min_revolutions=2]\n";

// 1. A sweep whose output cannot be written exits 2 naming the folder, with any thread count:
//    no "terminate called" (exceptions through joinable threads).
TEST(Reproducer, D01_SweepIntoReadOnlyFolderExits2) {
  const fs::path d = fresh("d01");
  write(d / "s.yaml", "base: " + kRef + "\n" + kFast + "grid: {controls.theta75_deg: [12.2, 14.2]}\n");
  for (const char* j : {"1", "2", "8"}) {
    const auto r = run_cli(kCli, {"sweep", "s.yaml", "-o", "/proc/sf_ro/out", "-j", j, "-q"}, d);
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find("/proc/sf_ro/out"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("terminate"), std::string::npos) << r.err;
  }
  if (!can_mount_tmpfs()) GTEST_SKIP() << "cannot mount a tmpfs here: read-only mount variant not run";
  // The reproducer as reported: a read-only tmpfs, -j 2.
  const std::string cmd = "cd " + d.string() + " && unshare -m sh -c 'mkdir -p ro && mount -t tmpfs -o ro,size=64k tmpfs ro && " +
                          kCli + " sweep s.yaml -o ro/out -j 2 -q; echo rc=$?' > ro.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const std::string log = slurp(d / "ro.log");
  EXPECT_NE(log.find("rc=2"), std::string::npos) << log;
  EXPECT_NE(log.find("ro/out"), std::string::npos) << log;
  EXPECT_EQ(log.find("terminate"), std::string::npos) << log;
}

// 1 (study): the same for a study.
TEST(Reproducer, D01_StudyIntoUnwritableFolderExits2) {
  const fs::path d = fresh("d01s");
  write(d / "st.yaml", "blades: {ref: " + kRef + "}\ntheta75_deg: [12.2, 14.2]\naero: [steady]\n");
  write(d / "f", "a file in the way");
  const auto r = run_cli(kCli, {"study", "st.yaml", "-o", "f/out", "-j", "2", "-q"}, d);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("f/out"), std::string::npos) << r.err;
}

// 2. Study ids are exact: 12.2 and 12.25 are two cases with their own numbers, with -j 1 and 2.
TEST(Reproducer, D02_StudyIdsExactAndDistinct) {
  for (const char* j : {"1", "2"}) {
    const fs::path d = fresh(std::string("d02_j") + j);
    write(d / "st.yaml", "blades: {ref: " + kRef + "}\ntheta75_deg: [12.2, 12.25]\naero: [steady]\n"
                         "overrides: [solution.max_revolutions=2, solution.min_revolutions=2]\n");
    const auto r = run_cli(kCli, {"study", "st.yaml", "-o", "out", "-j", j, "-q"}, d);
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_TRUE(fs::exists(d / "out/ref_steady_th12.2/summary.json"));
    EXPECT_TRUE(fs::exists(d / "out/ref_steady_th12.25/summary.json"));
    std::ifstream csv(d / "out/study.csv");
    std::string header, a, b;
    std::getline(csv, header);
    std::getline(csv, a);
    std::getline(csv, b);
    EXPECT_EQ(a.substr(0, a.find(',')), "ref_steady_th12.2");
    EXPECT_EQ(b.substr(0, b.find(',')), "ref_steady_th12.25");
    // Each row carries its own case's numbers (the collective column and C_L/sigma differ).
    auto field = [](const std::string& row, int k) {
      std::size_t p = 0;
      for (int i = 0; i < k; ++i) p = row.find(',', p) + 1;
      return row.substr(p, row.find(',', p) - p);
    };
    EXPECT_EQ(field(a, 3), "12.2");
    EXPECT_EQ(field(b, 3), "12.25");
    EXPECT_NE(field(a, 5), field(b, 5)) << a << "\n" << b;
    const auto sa = nlohmann::json::parse(slurp(d / "out/ref_steady_th12.2/summary.json"));
    const auto sb = nlohmann::json::parse(slurp(d / "out/ref_steady_th12.25/summary.json"));
    EXPECT_DOUBLE_EQ(sa["theta75_deg"].get<double>(), 12.2);
    EXPECT_DOUBLE_EQ(sb["theta75_deg"].get<double>(), 12.25);
  }
}

// 2. Duplicate collectives and duplicate blade labels are refused up front.
TEST(Reproducer, D02_StudyDuplicatesRefused) {
  const fs::path d = fresh("d02dup");
  write(d / "a.yaml", "blades: {ref: " + kRef + "}\ntheta75_deg: [12.2, 12.20]\naero: [steady]\n");
  auto r = run_cli(kCli, {"study", "a.yaml", "-o", "out", "-q"}, d);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("theta75_deg[1]"), std::string::npos) << r.err;
  write(d / "b.yaml", "blades:\n  ref: " + kRef + "\n  ref: " + kRef + "\ntheta75_deg: [12.2]\naero: [steady]\n");
  r = run_cli(kCli, {"study", "b.yaml", "-o", "out", "-q"}, d);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("'blades.ref'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "out"));
}

// 3. A label "../../x" is refused; nothing outside -o is written or removed.
TEST(Reproducer, D03_StudyLabelCannotLeaveTheOutputFolder) {
  const fs::path d = fresh("d03");
  write(d / "a/x_steady_th12.2/keep.txt", "precious");
  write(d / "a/b/st.yaml", "blades: {'../../x': " + kRef + "}\ntheta75_deg: [12.2]\naero: [steady]\n");
  const auto r = run_cli(kCli, {"study", "st.yaml", "-o", "out", "-q"}, d / "a/b");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("../../x"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(d / "a/x_steady_th12.2/keep.txt"), "precious");
  EXPECT_FALSE(fs::exists(d / "a/b/out"));
}

// 4. --resume of a study with another --set reruns the cases (the old results are not reported).
TEST(Reproducer, D04_StudyResumeWithChangedSetReruns) {
  const fs::path d = fresh("d04");
  write(d / "st.yaml", "blades: {ref: " + kRef + "}\ntheta75_deg: [12.2]\naero: [steady]\n"
                       "overrides: [solution.max_revolutions=2, solution.min_revolutions=2]\n");
  ASSERT_EQ(run_cli(kCli, {"study", "st.yaml", "-o", "out", "-q"}, d).code, 0);
  auto s = nlohmann::json::parse(slurp(d / "out/ref_steady_th12.2/summary.json"));
  EXPECT_EQ(s["inflow_model"], "uniform");
  const auto r = run_cli(kCli, {"study", "st.yaml", "-o", "out", "-q", "--resume", "--set", "inflow.model=drees"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  s = nlohmann::json::parse(slurp(d / "out/ref_steady_th12.2/summary.json"));
  EXPECT_EQ(s["inflow_model"], "drees");
  const auto cj = nlohmann::json::parse(slurp(d / "out/ref_steady_th12.2/case.json"));
  EXPECT_NE(cj["spec"]["set"].dump().find("inflow.model=drees"), std::string::npos);
}

// 5. A second sweep into a folder another sweep holds is refused (see also integrity_test.cpp).
TEST(Reproducer, D05_LockedFolderRefused) {
  const fs::path d = fresh("d05");
  write(d / "s.yaml", "base: " + kRef + "\n" + kFast + "grid: {controls.theta75_deg: [12.2]}\n");
  const stallflutter::sweep::OutputLock held((d / "out").string());
  const auto r = run_cli(kCli, {"sweep", "s.yaml", "-o", "out", "-q"}, d);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("no other sweep or study"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(std::to_string(::getpid())), std::string::npos) << r.err;  // names the holder
  EXPECT_FALSE(fs::exists(d / "out/sweep.csv"));
}

// 7. Duplicate keys: the loader names the key and both lines.
TEST(Reproducer, D07_DuplicateKeysNamedWithLines) {
  const fs::path d = fresh("d07");
  write(d / "deck.yaml", slurp(kRef) + "\nflight:\n  mu: 0.2\n");
  try {
    io::load_rotor_deck((d / "deck.yaml").string());
    FAIL() << "accepted a second flight section";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("'flight' is already given on line"), std::string::npos) << e.what();
    EXPECT_GT(e.line(), 60);
  }
}

// 9. The motion CSV reader: whole fields, ranges, lines and columns; a byte-order mark is fine.
TEST(Reproducer, D09_MotionReaderStrictAndLocated) {
  using manoeuvre::MotionHistory;
  const std::string head = "time_s,airspeed_kt,theta75_deg\n";
  auto error_of = [&](const std::string& text) {
    try {
      MotionHistory::parse_csv(text, "m.csv");
    } catch (const FileError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(error_of(head + "0,120kt,14\n1,120,14\n"), "m.csv:2: column 2 (airspeed_kt): a number, got '120kt'");
  EXPECT_EQ(error_of(head + "0,1.2.3,14\n1,120,14\n"), "m.csv:2: column 2 (airspeed_kt): a number, got '1.2.3'");
  EXPECT_EQ(error_of(head + "0,0x78,14\n1,120,14\n"), "m.csv:2: column 2 (airspeed_kt): a number, got '0x78'");
  EXPECT_NE(error_of(head + "0,120,14,\n1,120,14\n").find("m.csv:2: 3 fields as in the header, got 4 (a trailing comma?)"),
            std::string::npos);
  EXPECT_NE(error_of(head + "0,120,14\n1e300,120,14\n").find("m.csv:3: column 1 (time_s)"), std::string::npos);
  EXPECT_NE(error_of(head + "0,120,80\n1,120,14\n").find("m.csv:2: column 3 (theta75_deg): |theta75| <= 40 deg"),
            std::string::npos);
  EXPECT_NE(error_of(head + "0,-5,14\n1,120,14\n").find("m.csv:2: column 2 (airspeed_kt)"), std::string::npos);
  // Accepted: a UTF-8 byte-order mark, CRLF line ends, blanks around fields, comments, '+'.
  const auto m = MotionHistory::parse_csv("\xEF\xBB\xBF# CH-53A\r\n" + std::string("time_s, airspeed_kt ,theta75_deg\r\n") +
                                              "0, 120 ,+14.2\r\n\r\n1.5,130,1.42e1\r\n",
                                          "m.csv");
  ASSERT_EQ(m.rows(), 2u);
  EXPECT_DOUBLE_EQ(m.t_end(), 1.5);
  EXPECT_DOUBLE_EQ(m.value("airspeed", 1), 130 * 1852.0 / 3600.0);
  EXPECT_EQ(m.line_of_row(1), 5);
}

// 9. The advance ratio of every row is checked against the rotor (it used to be reported as the
//    deck key flight.mu, or not at all after the first row).
TEST(Reproducer, D09_MotionAdvanceRatioNamesTheRow) {
  const auto model = rotor::build_rotor_model(io::load_rotor_deck(kRef));
  const auto m = manoeuvre::MotionHistory::parse_csv("time_s,airspeed_kt\n0,120\n1,650\n", "m.csv");
  try {
    manoeuvre::check_motion(m, *model);
    FAIL();
  } catch (const FileError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_NE(std::string(e.what()).find("advance ratio"), std::string::npos);
  }
}

// 10. Deck errors name the file and the line.
TEST(Reproducer, D10_DeckErrorsNameFileAndLine) {
  const fs::path d = fresh("d10");
  std::string deck = slurp(kRef);
  deck.replace(deck.find("mu: 0.4"), 7, "mu: 4.0");
  write(d / "deck.yaml", deck);
  const auto r = run_cli(kCli, {"run", "deck.yaml", "-q", "-o", "out"}, d);
  EXPECT_EQ(r.code, 2);
  int line = 0;
  {
    std::istringstream in(deck);
    std::string l;
    for (int n = 1; std::getline(in, l); ++n)
      if (l.find("mu: 4.0") != std::string::npos) line = n;
  }
  EXPECT_NE(r.err.find("deck.yaml:" + std::to_string(line) + ": flight.mu: got '4'"), std::string::npos) << r.err;
}

// 10. "N of M cases did not finish" gives the reasons.
TEST(Reproducer, D10_SweepFailuresListTheirReasons) {
  const fs::path d = fresh("d10s");
  write(d / "s.yaml", "base: " + kRef + "\n" + kFast + "cases: [{controls.theta75_deg: 12.2}, {controls.theta75_deg: 95}]\n");
  const auto r = run_cli(kCli, {"sweep", "s.yaml", "-o", "out", "-q"}, d);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("1 of 2 cases did not finish"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("theta75_deg=95: error:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("controls.theta75_deg: got '95'"), std::string::npos) << r.err;
}

// 11. Implausible settings are warned about on stderr and recorded in summary.json.
TEST(Reproducer, D11_PlausibilityWarningsPrintedAndRecorded) {
  const fs::path d = fresh("d11");
  write(d / "deck.yaml", slurp(kRef));
  const auto r = run_cli(kCli, {"run", "deck.yaml", "-q", "-o", "out", "--set", "rotor.lag_damper=0", "--set",
                                "solution.max_revolutions=2", "--set", "solution.min_revolutions=2"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("stallflutter: warning: rotor.lag_damper = 0"), std::string::npos) << r.err;
  const auto s = nlohmann::json::parse(slurp(d / "out/summary.json"));
  ASSERT_TRUE(s["warnings"].is_array());
  ASSERT_GE(s["warnings"].size(), 2u) << s["warnings"].dump();
  EXPECT_NE(s["warnings"][0].get<std::string>().find("lag_damper"), std::string::npos);
  // Two revolutions do not converge: the run's own warning follows the deck's, on stderr too.
  EXPECT_NE(s["warnings"].dump().find("not converged (revolution limit)"), std::string::npos) << s["warnings"].dump();
  EXPECT_NE(r.err.find("not converged (revolution limit)"), std::string::npos) << r.err;
  // Imperial magnitudes under units: SI.
  const auto cfg = io::load_rotor_deck(kRef, {"units=SI"});
  std::string all;
  for (const auto& w : io::plausibility_warnings(cfg)) all += w + "\n";
  EXPECT_NE(all.find("flight.density = 0.002377"), std::string::npos) << all;
  EXPECT_NE(all.find("units: imperial?"), std::string::npos) << all;
  EXPECT_NE(all.find("flight.speed_of_sound"), std::string::npos) << all;
  EXPECT_NE(all.find("rotor.radius = 31"), std::string::npos) << all;
}

// 12. A failed atomic write leaves no temporary behind (rename onto a folder; a full disk).
TEST(Reproducer, D12_FailedAtomicWriteLeavesNoTemporary) {
  const fs::path d = fresh("d12");
  fs::create_directories(d / "target/inside");
  EXPECT_THROW(io::write_file_atomic((d / "target").string(), "text"), FileError);
  EXPECT_TRUE(temporaries(d).empty());
  // A full disk as the process sees it (RLIMIT_FSIZE: writes past 1 KiB fail with EFBIG).
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    struct rlimit rl{1024, 1024};
    ::setrlimit(RLIMIT_FSIZE, &rl);
    try {
      io::write_file_atomic((d / "big.csv").string(), std::string(1 << 20, 'x'));
    } catch (const FileError& e) {
      ::_exit(std::string(e.what()).find("big.csv: room to write the file") != std::string::npos ? 42 : 43);
    }
    ::_exit(44);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 42);
  EXPECT_TRUE(temporaries(d).empty());
  EXPECT_FALSE(fs::exists(d / "big.csv"));
}

// Issue 15 §3: `run -o DIR` replaces an earlier run's folder whole (no stale disc maps), and
// `run` without -o names its folder after the case.
TEST(Reproducer, RunFolderReplacedWholeAndNamedAfterTheCase) {
  const fs::path d = fresh("runfolder");
  write(d / "deck.yaml", slurp(kRef));
  const std::vector<std::string> fast{"--set", "solution.max_revolutions=2", "--set", "solution.min_revolutions=2"};
  auto args = [&](std::vector<std::string> a) {
    a.insert(a.end(), fast.begin(), fast.end());
    return a;
  };
  ASSERT_EQ(run_cli(kCli, args({"run", "deck.yaml", "-q", "-o", "o"}), d).code, 0);
  ASSERT_TRUE(fs::exists(d / "o/disc_cn.csv"));
  ASSERT_EQ(run_cli(kCli, args({"run", "deck.yaml", "-q", "-o", "o", "--set", "outputs.disc_maps=false"}), d).code, 0);
  EXPECT_TRUE(fs::exists(d / "o/summary.json"));
  EXPECT_FALSE(fs::exists(d / "o/disc_cn.csv")) << "a disc map of the earlier run stayed beside the new one";
  EXPECT_TRUE(temporaries(d).empty());
  // Without -o: out/<deck>__<overrides>, different cases in different folders.
  ASSERT_EQ(run_cli(kCli, args({"run", "deck.yaml", "-q"}), d).code, 0);
  ASSERT_EQ(run_cli(kCli, args({"run", "deck.yaml", "-q", "--set", "controls.theta75_deg=12.2"}), d).code, 0);
  EXPECT_TRUE(fs::exists(d / "out/deck__max_revolutions=2__min_revolutions=2/summary.json"));
  EXPECT_TRUE(fs::exists(d / "out/deck__theta75_deg=12.2__max_revolutions=2__min_revolutions=2/summary.json"));
}

// A manoeuvre whose periodic start stops at its revolution limit says so: it begins from a
// state still settling (2 start revolutions cannot converge from the quasi-static start).
TEST(Reproducer, ManoeuvreUnsettledStartWarns) {
  const fs::path d = fresh("manstart");
  write(d / "deck.yaml", slurp(kRef));
  write(d / "m.csv", "time_s,airspeed_kt,theta75_deg\n0,120,14.2\n0.2,121,14.2\n");
  const auto r = run_cli(kCli, {"manoeuvre", "deck.yaml", "--motion", "m.csv", "-o", "out", "--start-revolutions", "2",
                                "--set", "solution.min_revolutions=2"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("the periodic start at the motion's first state did not converge"), std::string::npos) << r.err;
  const auto s = nlohmann::json::parse(slurp(d / "out/manoeuvre_summary.json"));
  EXPECT_FALSE(s["start_converged"].get<bool>());
}

// The UAC tables beyond their Mach scaling's last row (0.85) hold it: the airfoil commands say so.
TEST(Reproducer, AirfoilUacBeyondTableIvWarns) {
  const fs::path d = fresh("uacmach");
  const auto hi = run_cli(kCli, {"airfoil", "coeffs", "--model", "uac", "--mach", "0.9", "--alpha", "5"}, d);
  ASSERT_EQ(hi.code, 0) << hi.err;
  EXPECT_NE(hi.err.find("warning: --mach 0.9: beyond the UAC tables' Mach scaling (last row M = 0.85)"),
            std::string::npos)
      << hi.err;
  const auto in = run_cli(kCli, {"airfoil", "coeffs", "--model", "uac", "--mach", "0.8", "--alpha", "5"}, d);
  ASSERT_EQ(in.code, 0) << in.err;
  EXPECT_EQ(in.err.find("warning"), std::string::npos) << in.err;
}

// Issue 15 §4: no progress bar into redirected output (the study's "0/2 cases" lines).
TEST(Reproducer, StudyProgressOnlyOnATerminal) {
  const fs::path d = fresh("progress");
  write(d / "st.yaml", "blades: {a: " + kRef + ", b: " + kRef + "}\ntheta75_deg: [12.2]\naero: [uac, steady]\n"
                       "overrides: [solution.max_revolutions=2, solution.min_revolutions=2]\n");
  const auto r = run_cli(kCli, {"study", "st.yaml", "-o", "out", "-j", "2"}, d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("/4 cases"), std::string::npos) << r.err;  // a progress line ("0/4 cases"); warnings may count cases
  EXPECT_EQ(r.err.find('\r'), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("4 cases, 0 failed"), std::string::npos) << r.out;
}

}  // namespace
