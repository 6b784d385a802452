#include "inflow/inflow_map.hpp"

#include <algorithm>
#include <cmath>

#include "core/units.hpp"

namespace stallflutter::inflow {

namespace {
void bracket_r(const std::vector<double>& r, double v, std::size_t& i, double& t) {
  if (r.size() < 2 || v <= r.front()) { i = 0; t = 0; return; }
  if (v >= r.back()) { i = r.size() - 2; t = 1; return; }
  i = static_cast<std::size_t>(std::upper_bound(r.begin(), r.end(), v) - r.begin()) - 1;
  t = (v - r[i]) / (r[i + 1] - r[i]);
}
}  // namespace

double InflowMap::at(double rr, double ps) const {
  const std::size_t np = psi.size();
  if (np == 0 || r_R.empty()) return 0.0;
  std::size_t i;
  double t;
  bracket_r(r_R, rr, i, t);
  const std::size_t i1 = r_R.size() > 1 ? i + 1 : i;
  const double two_pi = 2 * units::pi;
  double p = ps >= 0.0 && ps < two_pi ? ps : std::fmod(ps, two_pi);  // fmod is the identity in range
  if (p < 0) p += two_pi;
  const double dpsi_step = two_pi / np;
  double x = (p - psi.front()) / dpsi_step;
  if (x < 0) x += np;
  const std::size_t k = static_cast<std::size_t>(x) % np, k1 = (k + 1) % np;
  const double s = x - std::floor(x);
  auto row = [&](std::size_t kk) { return (1 - t) * lambda(kk, i) + t * lambda(kk, i1); };
  return (1 - s) * row(k) + s * row(k1);
}

double InflowMap::dpsi(double rr, double ps) const {
  const double h = 2 * units::pi / std::max<std::size_t>(psi.size(), 1);
  return (at(rr, ps + 0.5 * h) - at(rr, ps - 0.5 * h)) / h;
}

double InflowMap::mean() const {
  double s = 0, w = 0;
  for (Eigen::Index k = 0; k < lambda.rows(); ++k)
    for (std::size_t i = 0; i < r_R.size(); ++i) {
      s += lambda(k, i) * r_R[i];
      w += r_R[i];
    }
  return w > 0 ? s / w : 0.0;
}

}  // namespace stallflutter::inflow
