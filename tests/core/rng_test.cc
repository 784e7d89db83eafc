#include "uavtb/core/rng.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace uavtb {
namespace {

std::vector<std::uint64_t> Draw(Rng rng, int n) {
  std::vector<std::uint64_t> v;
  for (int i = 0; i < n; ++i) v.push_back(rng.NextU64());
  return v;
}

TEST(RngTest, SameNamesSameStream) {
  EXPECT_EQ(Draw(Rng(7, "inject.noise", "follower/nose"), 100),
            Draw(Rng(7, "inject.noise", "follower/nose"), 100));
}

TEST(RngTest, StreamsDifferBySeedStageAndInstance) {
  const auto base = Draw(Rng(7, "inject.noise", "follower/nose"), 4);
  EXPECT_NE(base, Draw(Rng(8, "inject.noise", "follower/nose"), 4));
  EXPECT_NE(base, Draw(Rng(7, "inject.blur", "follower/nose"), 4));
  EXPECT_NE(base, Draw(Rng(7, "inject.noise", "follower/tail"), 4));
  // The separator keeps concatenations apart.
  EXPECT_NE(Draw(Rng(7, "ab", "c"), 4), Draw(Rng(7, "a", "bc"), 4));
}

TEST(RngTest, DrawingFromOneStreamDoesNotShiftAnother) {
  Rng a(1, "a"), b(1, "b");
  const double b0 = Rng(1, "b").Uniform();
  for (int i = 0; i < 1000; ++i) a.Uniform();
  EXPECT_EQ(b.Uniform(), b0);
}

TEST(RngTest, StreamsAreUncorrelated) {
  Rng a(3, "stage", "x"), b(3, "stage", "y");
  const int n = 20000;
  double sab = 0, sa = 0, sb = 0, saa = 0, sbb = 0;
  for (int i = 0; i < n; ++i) {
    const double x = a.Uniform(), y = b.Uniform();
    sab += x * y;
    sa += x;
    sb += y;
    saa += x * x;
    sbb += y * y;
  }
  const double cov = sab / n - (sa / n) * (sb / n);
  const double r = cov / std::sqrt((saa / n - sa * sa / n / n) * (sbb / n - sb * sb / n / n));
  EXPECT_LT(std::abs(r), 0.03);  // ~4 sigma for n = 20000
}

TEST(RngTest, NormalMomentsAndUniformRange) {
  Rng rng(11, "moments");
  const int n = 50000;
  double s = 0, ss = 0;
  for (int i = 0; i < n; ++i) {
    const double x = rng.Normal(2.0, 3.0);
    s += x;
    ss += x * x;
  }
  const double mean = s / n, var = ss / n - mean * mean;
  EXPECT_NEAR(mean, 2.0, 0.06);
  EXPECT_NEAR(var, 9.0, 0.25);
  for (int i = 0; i < 1000; ++i) {
    const auto k = rng.UniformInt(-3, 3);
    EXPECT_GE(k, -3);
    EXPECT_LE(k, 3);
    const double u = rng.Uniform();
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

// Covers both branches: Knuth below mean 30, PTRS from 30 on.
TEST(RngTest, PoissonMeanAndVarianceEqualTheMean) {
  for (const double mean : {0.5, 4.0, 29.5, 30.0, 75.0, 1000.0}) {
    Rng rng(13, "poisson", std::to_string(mean));
    const int n = 200000;
    double s = 0, ss = 0;
    for (int i = 0; i < n; ++i) {
      const auto k = rng.Poisson(mean);
      ASSERT_GE(k, 0);
      s += static_cast<double>(k);
      ss += static_cast<double>(k) * static_cast<double>(k);
    }
    const double m = s / n, var = ss / n - m * m;
    // 5 sigma: sd(mean) = sqrt(mean / n), sd(var) ~ mean * sqrt((2 + 1 / mean) / n).
    EXPECT_NEAR(m, mean, 5 * std::sqrt(mean / n)) << "mean " << mean;
    EXPECT_NEAR(var, mean, 5 * mean * std::sqrt((2 + 1 / mean) / n)) << "mean " << mean;
  }
  Rng rng(13, "poisson");
  EXPECT_EQ(rng.Poisson(0), 0);
  EXPECT_EQ(rng.Poisson(-1), 0);
}

}  // namespace
}  // namespace uavtb
