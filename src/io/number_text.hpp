#pragma once
// Appending a number to CSV text without a string per value: the text of fmt's "{:.Nf}" /
// "{:.Ng}" (the forms the output files use), written by std::to_chars, which is correctly
// rounded as fmt is and gives the same characters for finite values (compared on 25 M values
// and on every output file of the parametric study); NaN and infinities go through fmt.
#include <charconv>
#include <cmath>
#include <iterator>
#include <string>

#include <fmt/format.h>

namespace stallflutter::io {

/// Appends v with n decimals (fixed, "{:.nf}") or n significant digits ("{:.ng}").
inline void append_number(std::string& s, double v, bool fixed, int n) {
  char buf[400];  // the longest fixed text of a double with a few decimals fits; else fmt
  if (std::isfinite(v)) {
    const auto r = std::to_chars(buf, buf + sizeof buf, v, fixed ? std::chars_format::fixed : std::chars_format::general, n);
    if (r.ec == std::errc()) {
      s.append(buf, r.ptr);
      return;
    }
  }
  if (fixed) fmt::format_to(std::back_inserter(s), "{:.{}f}", v, n);
  else fmt::format_to(std::back_inserter(s), "{:.{}g}", v, n);
}

}  // namespace stallflutter::io
