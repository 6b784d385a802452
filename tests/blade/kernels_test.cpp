// The blade's array kernels (blade/kernels.hpp) against plain loops: the modal sums add the
// columns in order, so they equal a plain loop bit for bit; the fused sums of two and three
// vectors equal the single ones bit for bit (the step's results depend on it); the projection
// and the sum use four fixed partial sums, so they agree with a plain sum to rounding.
#include "blade/kernels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace bk = stallflutter::blade;

namespace {
struct Table {
  long rows, cols;
  std::vector<double> a;  // column-major
};
Table random_table(long rows, long cols, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  Table t{rows, cols, std::vector<double>(static_cast<std::size_t>(rows * cols))};
  for (double& v : t.a) v = u(rng);
  return t;
}
std::vector<double> random_vector(long n, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (double& v : x) v = u(rng);
  return x;
}
}  // namespace

TEST(Kernels, ModalSumsAddTheColumnsInOrderAndTheFusedSumsEqualTheSingleOnes) {
  std::mt19937_64 rng(5);
  // Row counts around the vector widths (the station and point counts of the decks: 20, 73).
  for (const long rows : {1L, 3L, 4L, 7L, 8L, 9L, 20L, 73L}) {
    const Table A = random_table(rows, 9, rng);
    const std::vector<double> x1 = random_vector(9, rng), x2 = random_vector(9, rng), x3 = random_vector(9, rng);
    for (const auto& [c0, nc] : {std::pair{0, 0}, std::pair{0, 1}, std::pair{1, 3}, std::pair{4, 3}, std::pair{0, 9}}) {
      std::vector<double> s1(rows), s2(rows), s3(rows), f1(rows), f2(rows), f3(rows), g1(rows), g2(rows);
      bk::modal_sum(A.a.data(), rows, rows, c0, nc, x1.data(), s1.data());
      bk::modal_sum(A.a.data(), rows, rows, c0, nc, x2.data(), s2.data());
      bk::modal_sum(A.a.data(), rows, rows, c0, nc, x3.data(), s3.data());
      bk::modal_sum3(A.a.data(), rows, rows, c0, nc, x1.data(), x2.data(), x3.data(), f1.data(), f2.data(), f3.data());
      bk::modal_sum2(A.a.data(), rows, rows, c0, nc, x1.data(), x2.data(), g1.data(), g2.data());
      for (long r = 0; r < rows; ++r) {
        double plain = 0.0;
        for (int k = 0; k < nc; ++k) plain = k == 0 ? A.a[(c0 + k) * rows + r] * x1[c0 + k] : plain + A.a[(c0 + k) * rows + r] * x1[c0 + k];
        EXPECT_EQ(s1[r], plain) << rows << " rows, column " << c0 << " + " << nc;
        EXPECT_EQ(f1[r], s1[r]);
        EXPECT_EQ(f2[r], s2[r]);
        EXPECT_EQ(f3[r], s3[r]);
        EXPECT_EQ(g1[r], s1[r]);
        EXPECT_EQ(g2[r], s2[r]);
      }
    }
  }
}

TEST(Kernels, ProjectionAndSumAgreeWithAPlainSumToRounding) {
  std::mt19937_64 rng(9);
  for (const long rows : {1L, 5L, 20L, 73L}) {
    const Table A = random_table(rows, 9, rng);
    const std::vector<double> g = random_vector(rows, rng);
    std::vector<double> F(9, 0.5);
    bk::project(A.a.data(), rows, rows, 2, 4, g.data(), F.data());
    for (int k = 0; k < 9; ++k) {
      double plain = 0.0, mag = 0.0;
      if (k >= 2 && k < 6)
        for (long r = 0; r < rows; ++r) {
          plain += A.a[k * rows + r] * g[r];
          mag += std::abs(A.a[k * rows + r] * g[r]);
        }
      // Reassociated sums of `rows` terms: within rows ulps of the sum of magnitudes.
      EXPECT_NEAR(F[k], 0.5 + plain, 1e-16 * (static_cast<double>(rows) * mag + 1.0)) << k;
    }
    double plain = 0.0, mag = 0.0;
    for (long r = 0; r < rows; ++r) {
      plain += g[r];
      mag += std::abs(g[r]);
    }
    EXPECT_NEAR(bk::sum(g.data(), rows), plain, 1e-16 * static_cast<double>(rows) * mag);
  }
}
