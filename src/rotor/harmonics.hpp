#pragma once
// Harmonic analysis of a periodic channel over whole revolutions (harmonics.csv):
//   x(psi) = A_0 + sum_{n>=1} A_n cos(n psi - phi_n),
// A_n >= 0 and phi_n in (-180, 180] deg, from samples at equal azimuth steps covering an integer
// number of revolutions (the discrete Fourier sums are then exact for every harmonic below the
// Nyquist order, steps/rev / 2).
#include <cstddef>
#include <vector>

namespace stallflutter::rotor {

struct Harmonic {
  int n = 0;               ///< harmonic (per rev)
  double amplitude = 0;    ///< A_n (A_0: the mean), the channel's unit
  double phase_deg = 0;    ///< phi_n, deg (0 for n = 0)
};

/// Harmonics 0..nmax (at most below the Nyquist order) of samples x at azimuths psi (rad, equal
/// steps over whole revolutions; any start).
std::vector<Harmonic> harmonic_analysis(const std::vector<double>& psi, const std::vector<double>& x, int nmax);

/// cos(n psi_i) and sin(n psi_i) of harmonic_analysis for one set of azimuths, computed once for
/// every channel sampled there (harmonics.csv: hundreds of channels on one azimuth grid).
struct HarmonicBasis {
  std::size_t samples = 0;  ///< M, samples per channel
  int orders = 0;           ///< harmonics 0..orders-1 (nmax, at most below the Nyquist order, plus one)
  std::vector<double> c;    ///< cos(n psi_i) at n * M + i, -
  std::vector<double> s;    ///< sin(n psi_i) at n * M + i, -
};
HarmonicBasis harmonic_basis(const std::vector<double>& psi, int nmax);
/// harmonic_analysis(psi, x, nmax) with the basis of psi and nmax (the same sums, the same
/// result to the bit); x must have the basis's sample count (else the harmonics of its first
/// min(M, x.size()) samples are computed from psi as harmonic_analysis does).
std::vector<Harmonic> harmonic_analysis(const HarmonicBasis& basis, const std::vector<double>& psi,
                                        const std::vector<double>& x, int nmax);

/// The sum of the harmonics at psi (rad).
double harmonic_sum(const std::vector<Harmonic>& h, double psi);

}  // namespace stallflutter::rotor
