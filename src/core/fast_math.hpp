#pragma once
// Elementary functions for the step's inner loops, accurate to a few units in the last place
// and without the library's rounding-mode save and restore: glibc's atan2 and sincos set and
// restore the SSE rounding mode on every call (two ldmxcsr), which was a fifth of a rotor step
// (docs/performance.md). They round differently from the library in the last bit or two, so a
// result that used the library moves at the 1e-16 level; the golden cases bound what that does
// to a run (tools/golden_diff.py).
#include <cmath>

namespace stallflutter::fastmath {

/// sin a and cos a by their Taylor series to a^15 and a^14, for |a| <= 0.5 rad (the caller's
/// guarantee): truncation below 3e-17 of the result. No branch, so loops over it vectorize.
inline void sin_cos_series(double a, double& s, double& c) {
  const double x = a * a;
  // 1/(2k+1)! and 1/(2k)!, k = 1..7, as rounded constants (products, not divisions).
  constexpr double s3 = -1.0 / 6, s5 = 1.0 / 120, s7 = -1.0 / 5040, s9 = 1.0 / 362880, s11 = -1.0 / 39916800,
                   s13 = 1.0 / 6227020800.0, s15 = -1.0 / 1307674368000.0;
  constexpr double c2 = -0.5, c4 = 1.0 / 24, c6 = -1.0 / 720, c8 = 1.0 / 40320, c10 = -1.0 / 3628800,
                   c12 = 1.0 / 479001600.0, c14 = -1.0 / 87178291200.0;
  s = a + a * x * (s3 + x * (s5 + x * (s7 + x * (s9 + x * (s11 + x * (s13 + x * s15))))));
  c = 1.0 + x * (c2 + x * (c4 + x * (c6 + x * (c8 + x * (c10 + x * (c12 + x * c14))))));
}

/// sin a and cos a: the series for |a| <= 0.5 rad (a lag slope, an elastic twist), the library
/// beyond and for NaN.
inline void sin_cos_small(double a, double& s, double& c) {
  if (!(std::abs(a) <= 0.5)) {
    s = std::sin(a);
    c = std::cos(a);
    return;
  }
  sin_cos_series(a, s, c);
}

/// sin and cos of (A + e) from sin A, cos A and a small e (angle addition; e by sin_cos_small).
inline void add_angle(double sA, double cA, double e, double& s, double& c) {
  double se, ce;
  sin_cos_small(e, se, ce);
  s = sA * ce + cA * se;
  c = cA * ce - sA * se;
}

/// atan(t) for |t| <= 1/32 (plus rounding) by its series to t^11: truncation below
/// t^13/13, 3e-21 of t.
inline double atan_small(double t) {
  constexpr double a3 = -1.0 / 3, a5 = 1.0 / 5, a7 = -1.0 / 7, a9 = 1.0 / 9, a11 = -1.0 / 11;
  const double x = t * t;
  return t + t * x * (a3 + x * (a5 + x * (a7 + x * (a9 + x * a11))));
}

namespace detail {
/// The four quadrant cases of atan2 as base + sign * atan(reduced), with base, for k = 0..16,
/// atan(k/16), pi/2 - atan(k/16), pi - atan(k/16) and pi/2 + atan(k/16) as a high and a low
/// double: hi + lo is the value to within 1e-19 (computed in x87 extended precision;
/// tests/core checks them against atanl). One table per case, so that the result is rounded
/// once.
inline constexpr double atan_base_hi[4][17] = {
    {
      0, 0.06241880999595735, 0.12435499454676144, 0.18534794999569476, 0.24497866312686414,
      0.30288486837497142, 0.35877067027057225, 0.41241044159738732, 0.46364760900080609,
      0.51238946031073773, 0.55859931534356244, 0.60228734613496415, 0.64350110879328437,
      0.68231655487474807, 0.71882999962162453, 0.75315128096219441, 0.78539816339744828},
    {
      1.5707963267948966, 1.5083775167989393, 1.4464413322481351, 1.3854483767992019, 1.3258176636680326,
      1.2679114584199251, 1.2120256565243244, 1.1583858851975093, 1.1071487177940904, 1.0584068664841588,
      1.0121970114513341, 0.96850898065993241, 0.92729521800161219, 0.88847977192014849, 0.85196632717327214,
      0.81764504583270226, 0.78539816339744828},
    {
      3.1415926535897931, 3.0791738435938361, 3.0172376590430319, 2.9562447035940984, 2.8966139904629289,
      2.8387077852148219, 2.7828219833192209, 2.7291822119924061, 2.677945044588987, 2.6292031932790554,
      2.5829933382462307, 2.5393053074548289, 2.4980915447965089, 2.459276098715045, 2.4227626539681686,
      2.3884413726275988, 2.3561944901923448},
    {
      1.5707963267948966, 1.6332151367908541, 1.695151321341658, 1.7561442767905915, 1.8157749899217608,
      1.873681195169868, 1.9295669970654687, 1.9832067683922838, 2.0344439357957027, 2.0831857871056343,
      2.129395642138459, 2.1730836729298608, 2.2142974355881808, 2.2531128816696446, 2.2896263264165211,
      2.3239476077570909, 2.3561944901923448}};
inline constexpr double atan_base_lo[4][17] = {
    {
      0, -1.548376227580861e-18, -3.1238575094738597e-18, 4.1741783640691921e-18, 1.0692943926138287e-17,
      -1.100465205072787e-17, -2.4611389315420951e-17, -1.588356182691264e-17, 2.268693045925918e-17,
      -2.5478751053409354e-17, -5.4752209710517974e-18, 2.9490299091605721e-17, 1.5829351718288365e-17,
      6.9388939039072284e-18, -2.1467203015212988e-17, -2.4231918555051024e-17, 3.06287113727155e-17},
    {
      6.1257422745431001e-17, -6.613633252161577e-18, 9.2157184661267877e-17, 1.5178830414797062e-18,
      -8.8254056840320061e-17, 7.2207864687534595e-17, 3.0357660829594124e-17, 2.1684043449710089e-17,
      9.4108748571741785e-17, 8.6736173798840355e-17, 6.6786853825107073e-17, 3.176712365382528e-17,
      4.5428071027142636e-17, 5.4318528841523772e-17, -2.8297676701871666e-17, -2.5532961162033629e-17,
      3.06287113727155e-17},
    {
      1.22514845490862e-16, -1.6740081543176188e-16, -6.8738417735580981e-17, 6.2883726004159257e-17,
      1.951563910473908e-16, -8.8470897274817162e-17, 9.1506663357776574e-17, -1.3921155894713877e-16,
      1.5525775109992423e-16, 1.478851763270228e-16, 1.2793585635328952e-16, 2.0404684886177193e-16,
      -4.3368086899420177e-18, 1.1557595158695477e-16, 1.4398204850607499e-16, 3.5778671692021646e-17,
      9.1940344226770776e-17},
    {
      6.1257422745431001e-17, -9.291612618200773e-17, 3.0357660829594124e-17, -1.0104764247564901e-16,
      -1.1275702593849246e-17, 5.0306980803327406e-17, 9.2157184661267877e-17, 1.0083080204115191e-16,
      2.8406096919120216e-17, 3.5778671692021646e-17, 5.5727991665754928e-17, -2.0383000842727483e-17,
      1.8821749714348357e-16, 6.8087896432089678e-17, 3.9898639947466563e-17, 1.4810201676151991e-16,
      9.1940344226770776e-17}};
}  // namespace detail

/// atan2(y, x) in (-pi, pi], within 2.5 units in the last place of the exact value (the library:
/// 0.5; tests/core). |y|/|x| or its inverse is reduced to t in [0, 1], then atan t = atan(k/16) +
/// atan((t - k/16)/(1 + t k/16)) with k the nearest sixteenth (|reduced| <= 1/32), and the
/// quadrant's base value is taken in two parts from a table. Zeros, infinities and NaN go to
/// the library.
inline double atan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const bool swap = ay > ax;
  const double num = swap ? ax : ay, den = swap ? ay : ax;
  if (!(num > 0.0) || !(den < HUGE_VAL)) return std::atan2(y, x);  // zero, NaN or infinite
  const double t = num / den;                                        // in (0, 1]
  const int k = static_cast<int>(t * 16.0 + 0.5);
  const double ck = k * (1.0 / 16);
  // t - k/16 is exact (Sterbenz) for k >= 1, so the reduced argument carries t's rounding only.
  const double p = atan_small(k == 0 ? t : (t - ck) / (1.0 + t * ck));
  // Cases: x > 0: atan t (or pi/2 - atan t when swapped); x < 0: pi - atan t (or pi/2 + atan t).
  const int c = x < 0.0 ? (swap ? 3 : 2) : (swap ? 1 : 0);
  const double sp = (c == 1 || c == 2) ? -p : p;
  const double r = detail::atan_base_hi[c][k] + (detail::atan_base_lo[c][k] + sp);
  return std::signbit(y) ? -r : r;
}

}  // namespace stallflutter::fastmath
