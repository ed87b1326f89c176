#include "wsd/core/monomials.h"

#include <gtest/gtest.h>

namespace wsd {
namespace {

TEST(MonomialBasisTest, CountsAndGradedOrder) {
  EXPECT_EQ(MonomialBasis(3, 8).size(), 165);  // C(11, 3)
  EXPECT_EQ(MonomialBasis(2, 4).size(), 15);
  const MonomialBasis basis(3, 2);
  // Degree 0, then x y z, then x² xy xz y² yz z².
  const std::vector<Exponent> expected = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {2, 0, 0},
                                          {1, 1, 0}, {1, 0, 1}, {0, 2, 0}, {0, 1, 1}, {0, 0, 2}};
  ASSERT_EQ(basis.exponents(), expected);
  for (int i = 0; i < basis.size(); ++i) EXPECT_EQ(basis.Index(basis.exponent(i)), i);
  EXPECT_EQ(basis.Index(3, 0, 0), -1);
  EXPECT_EQ(MonomialBasis(2, 3).Index(0, 0, 1), -1);
  EXPECT_EQ(basis.DegreeBegin(2), 4);
  EXPECT_EQ(basis.DegreeEnd(2), 10);
}

}  // namespace
}  // namespace wsd
