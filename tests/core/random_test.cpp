#include "scout/core/random.hpp"

#include <gtest/gtest.h>

#include <array>

namespace scout {
namespace {

TEST(Rng, SameSeedSameSequence) {
  Rng a(42);
  Rng b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.uniformInt(0, 1000), b.uniformInt(0, 1000));
}

TEST(Rng, KnownFirstValuesArePlatformIndependent) {
  // std::mt19937_64 with the default seed 5489 has a standard-mandated 10000th
  // output; our own distributions build on its raw bits only.
  std::mt19937_64 reference;
  reference.discard(9999);
  EXPECT_EQ(reference(), 9981545732273789042ULL);
  Rng rng(5489);
  EXPECT_EQ(rng.bits(), 14514284786278117030ULL);
}

TEST(Rng, UniformIntStaysInRangeAndHitsEveryValue) {
  Rng rng(7);
  std::array<int, 6> counts{};
  for (int i = 0; i < 6000; ++i) {
    const auto v = rng.uniformInt(-2, 3);
    ASSERT_GE(v, -2);
    ASSERT_LE(v, 3);
    ++counts[static_cast<std::size_t>(v + 2)];
  }
  for (int c : counts) EXPECT_GT(c, 800);
}

TEST(Rng, Uniform01InHalfOpenUnitInterval) {
  Rng rng(3);
  double sum = 0;
  for (int i = 0; i < 10000; ++i) {
    const double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 10000, 0.5, 0.02);
}

TEST(DeriveSeed, DependsOnSeedAndSalt) {
  EXPECT_EQ(deriveSeed(1, 2), deriveSeed(1, 2));
  EXPECT_NE(deriveSeed(1, 2), deriveSeed(1, 3));
  EXPECT_NE(deriveSeed(1, 2), deriveSeed(2, 2));
}

}  // namespace
}  // namespace scout
