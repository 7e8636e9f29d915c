// Egocentric windows with MaskConfig::ego_coverage: every pixel holds the
// fraction of its area a channel covers. Window layout: ego_window.h.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "ego_window.h"
#include "flatslide/geometry.h"
#include "flatslide/masks.h"

namespace flatslide {
namespace {

using namespace ego_test;

MaskConfig coverage_window(int size = kR) { return centimetre_window(true, size); }

std::vector<float> window(const Scene& scene, const std::vector<ObjectState>& states, int k,
                          const MaskConfig& config = coverage_window()) {
  return ego_test::window(scene, states, k, config);
}

double plane_sum(const float* p, int r = kR) { return std::accumulate(p, p + r * r, 0.0); }

// Pixel (row, col) of a plane against a value, to 1e-5.
::testing::AssertionResult pixel_is(const float* p, int row, int col, double want) {
  const double got = p[row * kR + col];
  if (std::abs(got - want) < 1e-5) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "pixel (" << row << ", " << col << ") is " << got << ", expected " << want;
}

TEST(CoverageMasks, SquareOnPixelBoundariesCoversWholePixelsOnly) {
  // A 4 cm square at the window centre: rows and columns 13..16, exactly.
  Scene scene;
  scene.objects = {square(0.04)};
  const std::vector<float> w = window(scene, {at(0.0, 0.0)}, 0);
  const float* self = channel(w, EgoChannel::kSelf);
  for (int r = 0; r < kR; ++r) {
    for (int c = 0; c < kR; ++c) {
      const bool in = r >= 13 && r <= 16 && c >= 13 && c <= 16;
      ASSERT_TRUE(pixel_is(self, r, c, in ? 1.0 : 0.0));
    }
  }
}

TEST(CoverageMasks, HalfPixelShiftShowsAsHalfPixels) {
  // Neighbour 4 cm square centred 8.5 cm right: x in [0.065, 0.105], so
  // columns 21 and 25 are half covered, 22..24 fully, rows 13..16.
  Scene scene;
  scene.objects = {square(0.04), square(0.04)};
  const std::vector<float> w = window(scene, {at(0.0, 0.0), at(0.085, 0.0)}, 0);
  const float* others = channel(w, EgoChannel::kOthers);
  for (int r = 13; r <= 16; ++r) {
    EXPECT_TRUE(pixel_is(others, r, 20, 0.0));
    EXPECT_TRUE(pixel_is(others, r, 21, 0.5));
    for (int c = 22; c <= 24; ++c) EXPECT_TRUE(pixel_is(others, r, c, 1.0));
    EXPECT_TRUE(pixel_is(others, r, 25, 0.5));
    EXPECT_TRUE(pixel_is(others, r, 26, 0.0));
  }
  EXPECT_NEAR(plane_sum(others), 16.0, 1e-4);
}

TEST(CoverageMasks, EveryShapeAtAnyYawSumsToItsArea) {
  // A pixel sum is the covered area in pixels, also on a coarse grid and for
  // edges that cross many pixels; every value stays in [0, 1].
  for (int size : {8, 30}) {
    const double pixel_area = std::pow(0.30 / size, 2);
    for (ShapeKind kind : kAllShapeKinds) {
      for (double yaw : {0.0, 0.3, 1.1, 2.5}) {
        Scene scene;
        ObjectSpec o;
        o.shape = {kind, 0.08, 0.05, 0.015};
        scene.objects = {o};
        const std::vector<float> w = window(scene, {at(0.01, -0.02, yaw)}, 0, coverage_window(size));
        const float* self = channel(w, EgoChannel::kSelf, size);
        const double want = area(footprint(o.shape)) / pixel_area;
        EXPECT_NEAR(plane_sum(self, size), want, 1e-4 * want)
            << shape_name(kind) << " yaw " << yaw << " at " << size << " px";
        for (int i = 0; i < size * size; ++i) {
          ASSERT_GE(self[i], 0.0f);
          ASSERT_LE(self[i], 1.0f);
        }
      }
    }
  }
}

TEST(CoverageMasks, EachPixelMatchesDenseSampling) {
  // Sloped edges: every pixel of a turned shape's 8 px window against the
  // share of 100 x 100 sample points per pixel inside the footprint (exact
  // coverage is within 0.01 of that share; a rule that only got the total
  // right would be off by up to half a pixel along each edge).
  constexpr int kSize = 8, kSamples = 100;
  const double pixel = 0.30 / kSize;  // m
  for (ShapeKind kind : kAllShapeKinds) {
    Scene scene;
    ObjectSpec o;
    o.shape = {kind, 0.09, 0.06, 0.015};
    scene.objects = {o};
    const Pose2 pose{0.013, -0.021, 0.7};
    const std::vector<float> w =
        window(scene, {at(pose.x, pose.y, pose.yaw)}, 0, coverage_window(kSize));
    const float* self = channel(w, EgoChannel::kSelf, kSize);
    const Polygon poly = world_footprint(o.shape, pose);
    double worst = 0;
    for (int r = 0; r < kSize; ++r) {
      for (int c = 0; c < kSize; ++c) {
        int inside = 0;
        for (int i = 0; i < kSamples; ++i) {
          for (int j = 0; j < kSamples; ++j) {
            const Vec2 p{pose.x - 0.15 + (c + (j + 0.5) / kSamples) * pixel,
                         pose.y + 0.15 - (r + (i + 0.5) / kSamples) * pixel};
            inside += inner_clearance_convex(poly, p) >= 0 ? 1 : 0;
          }
        }
        worst = std::max(worst, std::abs(self[r * kSize + c] - inside / double(kSamples * kSamples)));
      }
    }
    EXPECT_LT(worst, 0.01) << shape_name(kind);
  }
}

TEST(CoverageMasks, NeighbourCutByTheWindowBorderCountsItsInsidePart) {
  // Neighbour centred on the window's right border (x = 0.15): its left half,
  // 2 x 4 cm, lies inside: 8 pixels, columns 28..29 fully.
  Scene scene;
  scene.objects = {square(0.04), square(0.04)};
  const std::vector<float> w = window(scene, {at(0.0, 0.0), at(0.15, 0.0)}, 0);
  const float* others = channel(w, EgoChannel::kOthers);
  EXPECT_NEAR(plane_sum(others), 8.0, 1e-4);
  for (int r = 13; r <= 16; ++r) {
    EXPECT_TRUE(pixel_is(others, r, 27, 0.0));
    EXPECT_TRUE(pixel_is(others, r, 28, 1.0));
    EXPECT_TRUE(pixel_is(others, r, 29, 1.0));
  }
}

TEST(CoverageMasks, TableEdgeInsideAPixelAndTheOffTablePart) {
  // Object at (0.205, 0): window x in [0.055, 0.355], the table edge
  // x = 0.20 is 14.5 px in. Self x in [0.185, 0.225]: columns 13..16.
  Scene scene;
  scene.objects = {square(0.04)};
  const std::vector<float> w = window(scene, {at(0.205, 0.0)}, 0);
  const float* table = channel(w, EgoChannel::kTable);
  const float* outside = channel(w, EgoChannel::kOutside);
  for (int r = 0; r < kR; ++r) {
    for (int c = 0; c <= 13; ++c) ASSERT_TRUE(pixel_is(table, r, c, 1.0));
    ASSERT_TRUE(pixel_is(table, r, 14, 0.5));
    for (int c = 15; c < kR; ++c) ASSERT_TRUE(pixel_is(table, r, c, 0.0));
  }
  for (int r = 13; r <= 16; ++r) {
    EXPECT_TRUE(pixel_is(outside, r, 13, 0.0));
    EXPECT_TRUE(pixel_is(outside, r, 14, 0.5));
    EXPECT_TRUE(pixel_is(outside, r, 15, 1.0));
    EXPECT_TRUE(pixel_is(outside, r, 16, 1.0));
  }
  EXPECT_NEAR(plane_sum(outside), 10.0, 1e-4);  // 2.5 x 4 cm off the table
}

TEST(CoverageMasks, BinaryAndCoverageAgreeOnWholeAndEmptyPixels) {
  // Where a square's sides lie on pixel centres or boundaries, the binary
  // (centre-inside) mask and the coverage agree on every fully covered or
  // empty pixel; the two renderers differ only in the value of split pixels.
  Scene scene;
  scene.objects = {square(0.04), square(0.05)};
  const std::vector<ObjectState> states = {at(0.0, 0.0), at(-0.09, 0.07)};
  MaskConfig binary = coverage_window();
  binary.ego_coverage = false;
  const std::vector<float> a = window(scene, states, 0, binary);
  const std::vector<float> b = window(scene, states, 0);
  const float* ob = channel(a, EgoChannel::kOthers);
  const float* oc = channel(b, EgoChannel::kOthers);
  int split = 0;
  for (int i = 0; i < kPlane; ++i) {
    if (oc[i] == 0.0f || oc[i] == 1.0f) {
      EXPECT_EQ(ob[i], oc[i]) << "pixel " << i;
    } else {
      ++split;
    }
  }
  EXPECT_GT(split, 0);  // the 5 cm square's sides fall mid-pixel
}

}  // namespace
}  // namespace flatslide
