// Hand-made polygons for the geometry tables, and a vertex-list comparison.
#pragma once

#include <gtest/gtest.h>

#include "flatslide/geometry.h"

namespace flatslide::testing {

// [0,1] x [0,1], counter-clockwise from the origin.
inline Polygon unit_square() { return {{0, 0}, {1, 0}, {1, 1}, {0, 1}}; }
// The same square clockwise.
inline Polygon unit_square_cw() { return {{0, 0}, {0, 1}, {1, 1}, {1, 0}}; }
// |x| + |y| <= 1: a square of side sqrt(2) turned 45 degrees, area 2.
inline Polygon diamond() { return {{1, 0}, {0, 1}, {-1, 0}, {0, -1}}; }
// [0,2] x [0,2] without [1,2] x [1,2]: area 3, not convex.
inline Polygon l_shape() { return {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}; }
// [0,3] x [0,2] without the notch [1,2] x [1,2]: area 5, two prongs.
inline Polygon u_shape() {
  return {{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
}

// Same vertices in the same order, each coordinate within `tol`.
inline void expect_same_vertices(const Polygon& got, const Polygon& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (size_t i = 0; i < got.size(); ++i) {
    SCOPED_TRACE("vertex " + std::to_string(i));
    EXPECT_NEAR(got[i].x, want[i].x, tol);
    EXPECT_NEAR(got[i].y, want[i].y, tol);
  }
}

}  // namespace flatslide::testing
