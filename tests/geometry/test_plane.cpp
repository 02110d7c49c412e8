// The plane of an area: Newell's normal, the fallback for areas whose parts cancel, none for a
// line.
#include <phigs/geometry/plane.hpp>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

using namespace phigs;
using namespace phigs::geometry;

TEST(AreaNormal, OfACounterClockwiseSquareIsTwiceItsAreaAlongZ) {
  const Vector3 n = areaNormal({{{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0}}});
  EXPECT_EQ(n, Vector3(0, 0, 8));
  EXPECT_EQ(areaNormal({{{0, 0, 0}, {0, 2, 0}, {2, 2, 0}, {2, 0, 0}}}), Vector3(0, 0, -8));
}

TEST(AreaNormal, OfABowTieWhoseLobesCancelIsStillThePlanesNormal) {
  // Two equal lobes wound opposite ways: Newell's vector is zero, the plane is y = 1.
  const Vector3 n = areaNormal({{{0, 1, 0}, {2, 1, 2}, {2, 1, 0}, {0, 1, 2}}});
  ASSERT_GT(glm::length(n), 0.0);
  EXPECT_NEAR(std::abs(glm::normalize(n).y), 1.0, 1e-12);
}

TEST(AreaNormal, OfCollinearPointsOrNoneIsZero) {
  EXPECT_EQ(areaNormal({{{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}}), Vector3(0.0));
  EXPECT_EQ(areaNormal({}), Vector3(0.0));
}
