// append_number (io/number_text.hpp) writes the text fmt writes for the output files' forms
// ({:.Nf}, {:.Ng}): the CSV files must not change by a byte when one replaces the other.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "io/number_text.hpp"

using stallflutter::io::append_number;

namespace {

std::string fmt_text(double v, bool fixed, int n) {
  return fixed ? fmt::format("{:.{}f}", v, n) : fmt::format("{:.{}g}", v, n);
}

void expect_same(double v) {
  for (int n : {0, 1, 4, 6, 7, 10, 17})
    for (bool fixed : {false, true}) {
      std::string s = "x";
      append_number(s, v, fixed, n);
      std::string expected = "x";
      expected += fmt_text(v, fixed, n);
      ASSERT_EQ(s, expected) << fmt::format("{:a} fixed={} n={}", v, fixed, n);
    }
}

}  // namespace

TEST(NumberText, SameTextAsFmt) {
  const double inf = std::numeric_limits<double>::infinity();
  // Edge cases: signed zeros, ties, powers of ten at the switch of %g to exponent form, the
  // extremes (1e300 fixed needs 300 digits, beyond the buffer: fmt then writes it), non-finite.
  for (double v : {0.0, -0.0, 0.5, 1.5, 2.5, -2.5, 0.125, 9.9999995, 99999.95, 1e-5, 1e-4, 9.9999999e-5, 1e6, 1e7,
                   1e16, 1e17, 1e21, 123456789.0, 1e300, -1e300, 5e-324, 2.2250738585072014e-308,
                   std::numeric_limits<double>::max(), inf, -inf, std::nan(""), -std::nan("")})
    expect_same(v);
  // Random bit patterns and values of the outputs' ranges.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t b = rng();
    double v;
    std::memcpy(&v, &b, sizeof v);
    if (std::isfinite(v) && std::abs(v) < 1e30) expect_same(v);
    expect_same(u(rng) * std::pow(10.0, static_cast<double>(i % 13 - 6)));
  }
}
