// The step's elementary functions (core/fast_math.hpp) against the C library in extended
// precision (atanl, sinl, cosl, whose own error is about 1e-19, far below what is tested).
#include "core/fast_math.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace fm = stallflutter::fastmath;

namespace {
// Error in units of the last place of the exact value's double.
double ulps(double got, long double exact) {
  const double e = static_cast<double>(exact);
  const double ulp = std::nextafter(std::abs(e), HUGE_VAL) - std::abs(e);
  return static_cast<double>(std::abs(static_cast<long double>(got) - exact) / ulp);
}
}  // namespace

TEST(FastMath, AtanTableIsAtanOfSixteenthsToExtendedPrecision) {
  const long double pi = 3.141592653589793238462643383279502884L;
  for (int k = 0; k <= 16; ++k) {
    const long double a = std::atan(static_cast<long double>(k) / 16.0L);
    const long double want[4] = {a, pi / 2 - a, pi - a, pi / 2 + a};
    for (int c = 0; c < 4; ++c) {
      const long double t = static_cast<long double>(fm::detail::atan_base_hi[c][k]) + fm::detail::atan_base_lo[c][k];
      // extended precision's own resolution: 2^-64 of pi is 1.7e-19
      EXPECT_LE(std::abs(t - want[c]), 4e-19L) << "case " << c << ", k = " << k;
    }
  }
}

TEST(FastMath, Atan2WithinTwoAndAHalfUlpOfTheExactValueInEveryQuadrant) {
  // Random directions and magnitudes over many decades, and the rotor's case: u_T >> u_P.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> ang(-3.2, 3.2), mag(-30.0, 30.0), small(-0.3, 0.3);
  double worst = 0.0;
  for (int i = 0; i < 400000; ++i) {
    const double r = std::exp(mag(rng));
    const double a = i % 2 ? ang(rng) : small(rng);
    const double y = r * std::sin(a), x = r * std::cos(a);
    const double got = fm::atan2(y, x);
    const long double exact = std::atan2(static_cast<long double>(y), static_cast<long double>(x));
    worst = std::max(worst, ulps(got, exact));
  }
  // The reduction carries the rounding of t = |y|/|x| (0.5 ulp of t; t is up to 1.27 times the
  // result, so up to one ulp of a result just above a power of two), the division of the
  // reduced argument and the series (0.25 ulp each at most, |reduced| <= 1/32 against the
  // result's 1/32 and up) and the one rounding of the sum (0.5 ulp): 2.5 units bound them. The
  // library is within 0.5; the difference is a few 1e-17 rad.
  EXPECT_LE(worst, 2.5);
  // Where the reduction switches interval (t at odd 32nds) and at t = 1.
  for (int j = 1; j <= 32; ++j) {
    for (const double d : {-1e-15, 0.0, 1e-15}) {
      const double y = j / 32.0 + d, x = 1.0;
      EXPECT_LE(ulps(fm::atan2(y, x), std::atan2(static_cast<long double>(y), 1.0L)), 2.5) << y;
      EXPECT_LE(ulps(fm::atan2(x, y), std::atan2(1.0L, static_cast<long double>(y))), 2.5) << y;
    }
  }
}

TEST(FastMath, Atan2SpecialValuesAreTheLibrarys) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  for (const double y : {0.0, -0.0, 1.0, -1.0, inf, -inf})
    for (const double x : {0.0, -0.0, 1.0, -1.0, inf, -inf}) {
      const double a = fm::atan2(y, x), b = std::atan2(y, x);
      EXPECT_EQ(a, b) << y << ", " << x;
      EXPECT_EQ(std::signbit(a), std::signbit(b)) << y << ", " << x;
    }
  EXPECT_TRUE(std::isnan(fm::atan2(nan, 1.0)));
  EXPECT_TRUE(std::isnan(fm::atan2(1.0, nan)));
  // Opposite sides of the cut at pi: +0 and -0 of y give +pi and -pi.
  EXPECT_GT(fm::atan2(1e-300, -1.0), 3.14);
  EXPECT_LT(fm::atan2(-1e-300, -1.0), -3.14);
}

TEST(FastMath, SmallAngleSinCosWithinOneUlp) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> a(-0.5, 0.5), dec(-20.0, 0.0);
  double worst_s = 0.0, worst_c = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double x = i % 2 ? a(rng) : std::copysign(std::pow(10.0, dec(rng)), a(rng));
    double s, c;
    fm::sin_cos_small(x, s, c);
    worst_s = std::max(worst_s, ulps(s, std::sin(static_cast<long double>(x))));
    worst_c = std::max(worst_c, ulps(c, std::cos(static_cast<long double>(x))));
  }
  // Truncation is below 3e-17 of the result; the Horner sums add under one unit.
  EXPECT_LE(worst_s, 1.0);
  EXPECT_LE(worst_c, 1.0);
  // Beyond 0.5 rad, and for NaN, the library's own values.
  double s, c;
  fm::sin_cos_small(2.0, s, c);
  EXPECT_EQ(s, std::sin(2.0));
  EXPECT_EQ(c, std::cos(2.0));
  fm::sin_cos_small(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

TEST(FastMath, AngleAdditionMatchesTheSum) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> A(-6.3, 6.3), e(-0.5, 0.5);
  double worst = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double a = A(rng), d = e(rng);
    double s, c;
    fm::add_angle(std::sin(a), std::cos(a), d, s, c);
    const long double t = static_cast<long double>(a) + d;
    worst = std::max({worst, static_cast<double>(std::abs(s - std::sin(t))), static_cast<double>(std::abs(c - std::cos(t)))});
  }
  EXPECT_LE(worst, 4e-16);  // a few roundings of values of order 1 (sin A, cos A are themselves rounded)
}
