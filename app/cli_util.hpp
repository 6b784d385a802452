#pragma once
// Small helpers the sub-commands share: warnings on stderr, the list of failed cases of a
// sweep or study, the default output folder of a single run.
#include <algorithm>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include <filesystem>

#include <fmt/format.h>

#include "sweep/sweep.hpp"

namespace stallflutter::app {

/// "stallflutter: warning: ..." on stderr, one line each.
inline void print_warnings(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << "stallflutter: warning: " << w << "\n";
}

/// Warnings of many cases, each kind once with the number of cases that gave it: texts that
/// differ only in their numbers (steps at the iteration limit, 10 of 7920 against 3 of 7920) are
/// one kind, printed with the first case's numbers.
inline void print_case_warnings(const std::vector<std::vector<std::string>>& per_case) {
  auto kind = [](const std::string& w) {
    std::string k;
    for (std::size_t i = 0; i < w.size(); ++i) {
      const bool num = (w[i] >= '0' && w[i] <= '9') || (w[i] == '.' && i + 1 < w.size() && w[i + 1] >= '0' && w[i + 1] <= '9');
      if (!num) k += w[i];
      else if (k.empty() || k.back() != '#') k += '#';
    }
    return k;
  };
  struct Kind {
    int cases = 0;       // cases that gave it
    std::string first;   // the first case's text
    bool varies = false;  // a later case's numbers differ
  };
  std::map<std::string, Kind> kinds;
  std::vector<std::string> order;
  for (const auto& ws : per_case) {
    std::vector<std::string> seen;  // a case counts once per kind (a run of several passes warns per pass)
    for (const auto& w : ws) {
      const std::string k = kind(w);
      if (std::find(seen.begin(), seen.end(), k) != seen.end()) continue;
      seen.push_back(k);
      Kind& e = kinds[k];
      if (e.cases++ == 0) {
        order.push_back(k);
        e.first = w;
      } else if (w != e.first) {
        e.varies = true;
      }
    }
  }
  for (const auto& k : order) {
    const Kind& e = kinds[k];
    std::cerr << fmt::format("stallflutter: warning ({} case{}{}): {}\n", e.cases, e.cases == 1 ? "" : "s",
                             e.varies ? ", numbers of the first; each case's summary.json has its own" : "", e.first);
  }
}

/// The first `most` failed cases, "  <id>: <message>", for the error that ends a sweep or study.
inline std::string failure_list(const std::vector<std::pair<std::string, std::string>>& failed, std::size_t most = 10) {
  std::string s;
  for (std::size_t i = 0; i < failed.size() && i < most; ++i)
    s += fmt::format("\n  {}: {}", failed[i].first, failed[i].second);
  if (failed.size() > most) s += fmt::format("\n  ... and {} more", failed.size() - most);
  return s;
}

/// Default output folder of a single run: out/<deck stem>[__<overrides>][__<extra>], named
/// after the case (the sweep's case-id rules: filesystem-safe, exact), so that runs of different
/// cases never share a folder and a rerun of the same case replaces its own.
inline std::string default_output(const std::string& deck, const std::vector<std::string>& sets,
                                  const std::string& extra = "") {
  std::vector<std::pair<std::string, std::string>> ov;
  std::map<std::string, int> last_count;
  auto last = [](const std::string& k) { return k.substr(k.rfind('.') + 1); };
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    ov.emplace_back(s.substr(0, eq), eq == std::string::npos ? std::string() : s.substr(eq + 1));
    ++last_count[last(ov.back().first)];
  }
  std::vector<std::string> keys;
  for (const auto& [k, v] : ov) keys.push_back(last_count[last(k)] == 1 ? last(k) : k);
  std::string name = std::filesystem::path(deck).stem().string();
  if (!ov.empty()) name += "__" + sweep::case_id(ov, keys);
  if (!extra.empty()) name += "__" + extra;
  return (std::filesystem::path("out") / sweep::safe_folder_name(name)).string();
}

}  // namespace stallflutter::app
