// Deck plausibility warnings (io/plausibility.hpp): each implausible setting of the reliability
// review gets its warning naming the key; the shipped decks get none but the lag damper's
// (the report's blades have none, and the analysis says what that does).
#include <gtest/gtest.h>

#include <filesystem>

#include "io/plausibility.hpp"
#include "io/rotor_deck.hpp"

using namespace stallflutter;

namespace {

const std::string kSrc = STALLFLUTTER_SOURCE_DIR;
const std::string kRef = kSrc + "/examples/sweeps/reference_run.yaml";

std::string warnings_of(const std::vector<std::string>& sets) {
  std::string all;
  for (const auto& w : io::plausibility_warnings(io::load_rotor_deck(kRef, sets))) all += w + "\n";
  return all;
}

TEST(Plausibility, ReferenceDeckHasNoWarnings) { EXPECT_EQ(warnings_of({}), ""); }

TEST(Plausibility, EachImplausibleSettingIsNamed) {
  struct Case {
    std::vector<std::string> sets;
    const char* key;
  };
  const std::vector<Case> cases{
      {{"flight.mu=0.7"}, "flight.mu = 0.7"},
      // The Reference Blade's tip Mach 0.593 at mu = 0.45: 0.860 on the advancing side, past Table
      // IV's last row (0.85) and below the transonic warning.
      {{"flight.mu=0.45"}, "UAC section Mach number up to 0.860 on the advancing side, beyond the unsteady tables' "
                           "Mach scaling (last row M = 0.85)"},
      // Hover with a tip Mach number of 0.99 (1105 ft/s at the deck's 1116.45 ft/s).
      {{"flight.mu=0", "rotor.tip_speed=1105"}, "advancing-tip Mach number (1 + mu) Omega R / a = 0.990"},
      {{"rotor.tip_speed=1"}, "rotor tip speed Omega R = 0.3048 m/s"},
      {{"inflow.model=prescribed", "inflow.lambda=-0.5"}, "inflow.lambda = -0.5"},
      {{"rotor.lag_damper=0"}, "rotor.lag_damper = 0"},
      {{"blade.stations=[{r_R: 0.034, mass_per_length: 0.2, torsional_inertia_per_length: 0.05, EI_flap: 2e5, "
        "EI_edge: 2e6, GJ: 3e5, cg_offset_c: 0.0, elastic_axis: 0.0}, {r_R: 1.0, mass_per_length: 0.2, "
        "torsional_inertia_per_length: 0.05, EI_flap: 2e5, EI_edge: 2e6, GJ: 3e5, cg_offset_c: 0.0, elastic_axis: 0.0}]"},
       "blade.stations[0].elastic_axis = 0 (2 station(s)"},
      {{"units=SI"}, "flight.density = 0.002377 kg/m^3"},
      {{"units=SI"}, "flight.speed_of_sound = 1116 m/s"},
      {{"units=SI"}, "rotor.radius = 31 m"},
      {{"units=SI"}, "mass_per_length = 0.233 kg/m"},
  };
  for (const auto& c : cases) {
    const std::string w = warnings_of(c.sets);
    EXPECT_NE(w.find(c.key), std::string::npos) << "expected '" << c.key << "' in:\n" << w;
  }
}

TEST(Plausibility, ShippedDecksWarnOnlyOfTheMissingLagDamperAndTheS61FMach) {
  for (const auto& e : std::filesystem::directory_iterator(kSrc + "/examples"))
    for (const auto& f : std::filesystem::directory_iterator(e.path())) {
      if (f.path().extension() != ".yaml") continue;
      const auto text = f.path().string();
      if (text.find("study") != std::string::npos || text.find("sensitivity") != std::string::npos ||
          text.find("onset_map") != std::string::npos || text.find("s61f_blade") != std::string::npos)
        continue;  // study and sweep files, and the blade-only S-61F deck
      // The S-61F flight-test cases (mu 0.47) also reach M 0.87 with the UAC tables.
      const bool s61f = text.find("s61f_case") != std::string::npos;
      for (const auto& w : io::plausibility_warnings(io::load_rotor_deck(text)))
        EXPECT_TRUE(w.rfind("rotor.lag_damper = 0", 0) == 0 ||
                    (s61f && w.rfind("UAC section Mach number up to 0.87", 0) == 0))
            << f.path() << ": " << w;
    }
}

}  // namespace
