#include "rotor/harmonics.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "core/units.hpp"

namespace stallflutter::rotor {

namespace {

// Harmonics strictly below the Nyquist order of M samples over whole revolutions, at most nmax.
int top_order(const std::vector<double>& psi, std::size_t M, int nmax) {
  // Revolutions covered: the azimuth span plus one step.
  const double span = M > 1 ? std::abs(psi[M - 1] - psi[0]) * static_cast<double>(M) / static_cast<double>(M - 1) : 2 * units::pi;
  const double revs = std::max(1.0, std::round(span / (2 * units::pi)));
  const int nyq = static_cast<int>(std::floor((static_cast<double>(M) / revs - 1) / 2));  // strictly below Nyquist
  return std::min(nmax, nyq);
}

}  // namespace

HarmonicBasis harmonic_basis(const std::vector<double>& psi, int nmax) {
  HarmonicBasis b;
  b.samples = psi.size();
  if (b.samples == 0) return b;
  b.orders = std::max(0, top_order(psi, b.samples, nmax) + 1);
  b.c.resize(static_cast<std::size_t>(b.orders) * b.samples);
  b.s.resize(b.c.size());
  for (int n = 0; n < b.orders; ++n)
    for (std::size_t i = 0; i < b.samples; ++i) {
      b.c[n * b.samples + i] = std::cos(n * psi[i]);
      b.s[n * b.samples + i] = std::sin(n * psi[i]);
    }
  return b;
}

std::vector<Harmonic> harmonic_analysis(const HarmonicBasis& basis, const std::vector<double>& psi,
                                        const std::vector<double>& x, int nmax) {
  const std::size_t M = std::min(psi.size(), x.size());
  if (M != basis.samples || M != psi.size()) return harmonic_analysis(psi, x, nmax);
  std::vector<Harmonic> out;
  if (M == 0) return out;
  const int top = std::min(top_order(psi, M, nmax), basis.orders - 1);
  for (int n = 0; n <= top; ++n) {
    double a = 0, b = 0;
    const double* cn = basis.c.data() + n * M;
    const double* sn = basis.s.data() + n * M;
    for (std::size_t i = 0; i < M; ++i) {
      a += x[i] * cn[i];
      b += x[i] * sn[i];
    }
    Harmonic h;
    h.n = n;
    if (n == 0) {
      h.amplitude = a / static_cast<double>(M);
    } else {
      a *= 2.0 / static_cast<double>(M);
      b *= 2.0 / static_cast<double>(M);
      h.amplitude = std::hypot(a, b);
      h.phase_deg = h.amplitude > 0 ? std::atan2(b, a) / units::deg : 0.0;
    }
    out.push_back(h);
  }
  return out;
}

std::vector<Harmonic> harmonic_analysis(const std::vector<double>& psi, const std::vector<double>& x, int nmax) {
  const std::size_t M = std::min(psi.size(), x.size());
  if (M == 0) return {};
  if (M == psi.size()) return harmonic_analysis(harmonic_basis(psi, nmax), psi, x, nmax);
  const std::vector<double> head(psi.begin(), psi.begin() + static_cast<std::ptrdiff_t>(M));
  return harmonic_analysis(harmonic_basis(head, nmax), head, x, nmax);
}

double harmonic_sum(const std::vector<Harmonic>& h, double psi) {
  double s = 0;
  for (const auto& k : h) s += k.n == 0 ? k.amplitude : k.amplitude * std::cos(k.n * psi - k.phase_deg * units::deg);
  return s;
}

}  // namespace stallflutter::rotor
