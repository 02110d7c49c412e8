#include <phigs/compose.hpp>
#include <phigs/matrix.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

using namespace phigs;

namespace {

void expectMatrixNear(const Matrix4& a, const Matrix4& b, double tolerance = 1e-12) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(entry(a, r, c), entry(b, r, c), tolerance) << "at [" << r << "][" << c << "]";
}

Point3 apply(const Matrix4& m, const Point3& p) { return transformPoint3(p, m).value; }

}  // namespace

TEST(Matrix, RowMajorConversionPutsTranslationInTheLastColumn) {
  const RowMajor4 values{1, 0, 0, 5, 0, 1, 0, 6, 0, 0, 1, 7, 0, 0, 0, 1};
  const Matrix4 m = fromRowMajor(values);
  EXPECT_EQ(entry(m, 0, 3), 5);
  EXPECT_EQ(entry(m, 2, 3), 7);
  EXPECT_EQ(m, translate3({5, 6, 7}));
  EXPECT_EQ(toRowMajor(m), values);
}

TEST(Matrix, RowMajor3RoundTrips) {
  const RowMajor3 values{1, 2, 3, 4, 5, 6, 7, 8, 9};
  EXPECT_EQ(toRowMajor(fromRowMajor(values)), values);
  EXPECT_EQ(fromRowMajor(values)[2][0], 3);  // GLM column 2, row 0
}

TEST(Matrix, TranslateScaleAndRotateFollowTheCBindingLayout) {
  EXPECT_EQ(apply(translate3({1, 2, 3}), {1, 1, 1}), Point3(2, 3, 4));
  EXPECT_EQ(apply(scale3({2, 3, 4}), {1, 1, 1}), Point3(2, 3, 4));
  const double quarter = std::numbers::pi / 2;
  const Point3 z = apply(rotateZ(quarter), {1, 0, 0});  // counter-clockwise about +z
  EXPECT_NEAR(z.x, 0, 1e-15);
  EXPECT_NEAR(z.y, 1, 1e-15);
  const Point3 x = apply(rotateX(quarter), {0, 1, 0});
  EXPECT_NEAR(x.z, 1, 1e-15);
  const Point3 y = apply(rotateY(quarter), {0, 0, 1});
  EXPECT_NEAR(y.x, 1, 1e-15);
  EXPECT_NEAR(entry(rotateX(0.3), 1, 2), -std::sin(0.3), 1e-15);
  EXPECT_NEAR(entry(rotateY(0.3), 0, 2), std::sin(0.3), 1e-15);
  EXPECT_NEAR(entry(rotateZ(0.3), 0, 1), -std::sin(0.3), 1e-15);
}

TEST(Matrix, ComposeMatrixAppliesTheSecondArgumentFirst) {
  const Matrix4 m = composeMatrix3(translate3({1, 0, 0}), scale3({2, 2, 2}));
  EXPECT_EQ(apply(m, {1, 0, 0}), Point3(3, 0, 0));
}

TEST(Matrix, BuildTransformationMatrixMatchesTheProductFormulaWithPvtParameters) {
  const Point3 fp(-1.12, 2.23, 3.34);
  const Vector3 shift(6.7, 8.9, 10.11), s(0.0023, -636.34, 2.2);
  const double ax = 7.6, ay = -5.4, az = 3.2;
  const Matrix4 expected =
      translate3(shift) * translate3(fp) * rotateZ(az) * rotateY(ay) * rotateX(ax) * scale3(s) * translate3(-fp);
  expectMatrixNear(buildTransformationMatrix3(fp, shift, ax, ay, az, s), expected, 1e-9);
  const Matrix4 m = rotateX(0.4) * translate3({1, 2, 3});
  expectMatrixNear(composeTransformationMatrix3(m, fp, shift, ax, ay, az, s), expected * m, 1e-9);
}

TEST(Matrix, BuildTransformationMatrixKeepsTheFixedPointFixed) {
  const Point3 fp(1, 2, 3);
  const Matrix4 m = buildTransformationMatrix3(fp, {0, 0, 0}, 0.3, 0.2, 0.1, {2, 3, 4});
  const Point3 p = apply(m, fp);
  EXPECT_NEAR(p.x, 1, 1e-12);
  EXPECT_NEAR(p.y, 2, 1e-12);
  EXPECT_NEAR(p.z, 3, 1e-12);
}

TEST(Matrix, TwoDimensionalUtilitiesMatchTheirThreeDimensionalForms) {
  EXPECT_EQ(expand2D(translate({1, 2})), translate3({1, 2, 0}));
  EXPECT_EQ(expand2D(scale({2, 3})), scale3({2, 3, 1}));
  expectMatrixNear(expand2D(rotate(0.7)), rotateZ(0.7));
  const Point2 fp(1, 1);
  const Matrix3 b = buildTransformationMatrix(fp, {2, 0}, 0.5, {2, 2});
  const Matrix3 expected = translate({2, 0}) * translate(fp) * rotate(0.5) * scale({2, 2}) * translate(-fp);
  expectMatrixNear(expand2D(b), expand2D(expected));
  expectMatrixNear(expand2D(composeTransformationMatrix(rotate(0.1), fp, {2, 0}, 0.5, {2, 2})),
                   expand2D(expected * rotate(0.1)));
  EXPECT_EQ(composeMatrix(translate({1, 0}), scale({2, 2})), translate({1, 0}) * scale({2, 2}));
}

TEST(Matrix, Expand2DInsertsTheZRowAndColumnAsIsoSpecifies) {
  const Matrix3 m = fromRowMajor(RowMajor3{1, 2, 3, 4, 5, 6, 7, 8, 9});
  const RowMajor4 expected{1, 2, 0, 3, 4, 5, 0, 6, 0, 0, 1, 0, 7, 8, 0, 9};
  EXPECT_EQ(toRowMajor(expand2D(m)), expected);
}

TEST(Matrix, TransformPointDividesByW) {
  Matrix4 m(1.0);
  entry(m, 3, 3) = 2;
  EXPECT_EQ(transformPoint3({2, 4, 6}, m).value, Point3(1, 2, 3));
  entry(m, 3, 3) = 0;
  EXPECT_EQ(transformPoint3({2, 4, 6}, m).error, ErrorCode::PointAtInfinity);
  Matrix3 m2(1.0);
  m2[2][2] = 0;
  EXPECT_EQ(transformPoint({1, 1}, m2).error, ErrorCode::PointAtInfinity);
  EXPECT_EQ(transformPoint({1, 1}, translate({1, 2})).value, Point2(2, 3));
}

TEST(ComposeLocalTransformation, PreconcatenateAppliesTheNewMatrixFirst) {
  // L = T(1,0,0), T = S(2,2,2): L·T maps (1,0,0) → scale → (2,0,0) → translate → (3,0,0).
  const Matrix4 l = translate3({1, 0, 0}), t = scale3({2, 2, 2});
  EXPECT_EQ(apply(composeLocalTransformation(l, t, ComposeType::Preconcatenate), {1, 0, 0}), Point3(3, 0, 0));
}

TEST(ComposeLocalTransformation, PostconcatenateAppliesTheNewMatrixAfter) {
  const Matrix4 l = translate3({1, 0, 0}), t = scale3({2, 2, 2});
  EXPECT_EQ(apply(composeLocalTransformation(l, t, ComposeType::Postconcatenate), {1, 0, 0}), Point3(4, 0, 0));
}

TEST(ComposeLocalTransformation, ReplaceDiscardsTheCurrentLocal) {
  EXPECT_EQ(composeLocalTransformation(translate3({1, 0, 0}), scale3({2, 2, 2}), ComposeType::Replace),
            scale3({2, 2, 2}));
}

TEST(ViewOrientation, MapsTheViewReferencePointToTheOriginWithNTowardsTheViewer) {
  const auto r = evaluateViewOrientationMatrix3({1, 2, 3}, {0, 0, 1}, {0, 1, 0});
  ASSERT_TRUE(r);
  EXPECT_EQ(apply(r.value, {1, 2, 3}), Point3(0, 0, 0));
  EXPECT_EQ(apply(r.value, {2, 2, 3}), Point3(1, 0, 0));  // u = x
  const auto side = evaluateViewOrientationMatrix3({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  ASSERT_TRUE(side);
  // n = +x, v = +y, u = vup × vpn = y × x = −z
  const Point3 p = apply(side.value, {0, 0, -1});
  EXPECT_NEAR(p.x, 1, 1e-15);
  EXPECT_NEAR(p.y, 0, 1e-15);
}

TEST(ViewOrientation, ReportsZeroAndParallelVectors) {
  EXPECT_EQ(evaluateViewOrientationMatrix3({0, 0, 0}, {0, 0, 0}, {0, 1, 0}).error, ErrorCode::ViewPlaneNormalZero);
  EXPECT_EQ(evaluateViewOrientationMatrix3({0, 0, 0}, {0, 0, 1}, {0, 0, 0}).error, ErrorCode::ViewUpVectorZero);
  EXPECT_EQ(evaluateViewOrientationMatrix3({0, 0, 0}, {0, 0, 1}, {0, 0, 3}).error, ErrorCode::ViewUpParallelToNormal);
}

TEST(ViewMapping, ParallelMapsTheWindowOntoTheViewportAndBackFrontOntoZ) {
  ViewMapping3 map;
  map.umin = -2;
  map.umax = 2;
  map.vmin = -1;
  map.vmax = 1;
  map.projectionViewport = {0, 1, 0, 0.5, 0, 1};
  map.projectionReferencePoint = {0, 0, 10};
  map.viewPlaneDistance = 0;
  map.backPlaneDistance = -5;
  map.frontPlaneDistance = 5;
  const auto r = evaluateViewMappingMatrix3(map);
  ASSERT_TRUE(r);
  const Point3 low = apply(r.value, {-2, -1, -5}), high = apply(r.value, {2, 1, 5});
  EXPECT_NEAR(low.x, 0, 1e-12);
  EXPECT_NEAR(low.y, 0, 1e-12);
  EXPECT_NEAR(low.z, 0, 1e-12);
  EXPECT_NEAR(high.x, 1, 1e-12);
  EXPECT_NEAR(high.y, 0.5, 1e-12);
  EXPECT_NEAR(high.z, 1, 1e-12);
}

TEST(ViewMapping, ObliqueParallelShearsAlongPrpToWindowCentre) {
  ViewMapping3 map;  // window [0,1]², PRP straight above (0,0): direction of projection oblique
  map.projectionReferencePoint = {0, 0, 1};
  map.viewPlaneDistance = 0;
  map.backPlaneDistance = -1;
  map.frontPlaneDistance = 0;
  const auto r = evaluateViewMappingMatrix3(map);
  ASSERT_TRUE(r);
  // A point one unit behind the view plane on the line from PRP through the window centre
  // projects onto the window centre.
  const Point3 behind = apply(r.value, {0.5 + 0.5, 0.5 + 0.5, -1});
  EXPECT_NEAR(behind.x, 0.5, 1e-12);
  EXPECT_NEAR(behind.y, 0.5, 1e-12);
}

TEST(ViewMapping, PerspectiveProjectsTowardsThePrp) {
  ViewMapping3 map;
  map.umin = -1;
  map.umax = 1;
  map.vmin = -1;
  map.vmax = 1;
  map.projection = ProjectionType::Perspective;
  map.projectionReferencePoint = {0, 0, 2};
  map.viewPlaneDistance = 0;
  map.backPlaneDistance = -2;
  map.frontPlaneDistance = 1;
  const auto r = evaluateViewMappingMatrix3(map);
  ASSERT_TRUE(r);
  // On the view plane, window corners go to viewport corners.
  const Point3 corner = apply(r.value, {1, 1, 0});
  EXPECT_NEAR(corner.x, 1, 1e-12);
  EXPECT_NEAR(corner.y, 1, 1e-12);
  // Twice as far from the PRP (n = −2) appears half as large.
  const Point3 far = apply(r.value, {1, 1, -2});
  EXPECT_NEAR(far.x, 0.75, 1e-12);
  EXPECT_NEAR(far.z, 0, 1e-12);                        // back plane → zmin
  EXPECT_NEAR(apply(r.value, {0, 0, 1}).z, 1, 1e-12);  // front plane → zmax
}

TEST(ViewMapping, ReportsEveryInvalidParameterWithItsIsoNumber) {
  auto with = [](auto change) {
    ViewMapping3 m;
    m.projectionReferencePoint = {0.5, 0.5, 5};
    change(m);
    return evaluateViewMappingMatrix3(m).error;
  };
  EXPECT_EQ(with([](ViewMapping3&) {}), ErrorCode::None);
  EXPECT_EQ(with([](ViewMapping3& m) { m.umin = 1; }), ErrorCode::WindowInvalid);
  EXPECT_EQ(with([](ViewMapping3& m) { m.projectionViewport.xmin = 1; }), ErrorCode::ViewportInvalid);
  EXPECT_EQ(with([](ViewMapping3& m) { m.projectionViewport.xmax = 2; }), ErrorCode::ProjectionViewportOutsideNpc);
  EXPECT_EQ(with([](ViewMapping3& m) { m.frontPlaneDistance = -1; }), ErrorCode::BackPlaneInFrontOfFrontPlane);
  EXPECT_EQ(with([](ViewMapping3& m) { m.frontPlaneDistance = 0; }), ErrorCode::FrontEqualsBackPlane);
  EXPECT_EQ(with([](ViewMapping3& m) { m.projectionReferencePoint.z = 0; }),
            ErrorCode::ProjectionReferencePointOnViewPlane);
  EXPECT_EQ(with([](ViewMapping3& m) {
              m.projection = ProjectionType::Perspective;
              m.projectionReferencePoint.z = 0.5;
            }),
            ErrorCode::ProjectionReferencePointBetweenPlanes);
}

namespace {
/// The 3×3 matrix of the x, y and w rows and columns of a 4×4 one.
Matrix3 planePart(const Matrix4& m) {
  Matrix3 out(1.0);
  const int keep[3] = {0, 1, 3};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) entry(out, r, c) = entry(m, keep[r], keep[c]);
  return out;
}
void expectNear(const Matrix3& a, const Matrix3& b) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(entry(a, r, c), entry(b, r, c), 1e-12) << r << "," << c;
}
}  // namespace

TEST(ViewOrientation2D, IsTheThreeDMatrixForAViewPlaneNormalAlongZ) {
  for (const Vector2 up : {Vector2(0, 1), Vector2(1, 1), Vector2(-3, 0.5), Vector2(0, -2)}) {
    const auto flat = evaluateViewOrientationMatrix({2, -1}, up);
    const auto full = evaluateViewOrientationMatrix3({2, -1, 0}, {0, 0, 1}, {up.x, up.y, 0});
    ASSERT_TRUE(flat);
    ASSERT_TRUE(full);
    expectNear(flat.value, planePart(full.value));
    EXPECT_EQ(expand2D(flat.value), full.value) << "z passes through both";
  }
  const auto r = evaluateViewOrientationMatrix({1, 1}, {1, 0});  // up = +x: +x turns to +v
  const Result<Point2> p = transformPoint({2, 1}, r.value);
  EXPECT_NEAR(p.value.x, 0, 1e-15);
  EXPECT_NEAR(p.value.y, 1, 1e-15);
}

TEST(ViewOrientation2D, AZeroViewUpVectorIsError160) {
  EXPECT_EQ(evaluateViewOrientationMatrix({0, 0}, {0, 0}).error, ErrorCode::ViewUpVectorZero);
  EXPECT_EQ(static_cast<int>(ErrorCode::ViewUpVectorZero), 160);
}

TEST(ViewMapping2D, MapsTheWindowOntoTheViewportLikeTheParallelThreeDMapping) {
  const ViewMapping flat{-2, 2, -1, 1, {0.1, 0.9, 0.2, 0.6}};
  const auto r = evaluateViewMappingMatrix(flat);
  ASSERT_TRUE(r);
  EXPECT_NEAR(transformPoint({-2, -1}, r.value).value.x, 0.1, 1e-12);
  EXPECT_NEAR(transformPoint({2, 1}, r.value).value.y, 0.6, 1e-12);
  ViewMapping3 full;
  full.umin = -2;
  full.umax = 2;
  full.vmin = -1;
  full.vmax = 1;
  full.projectionViewport = {0.1, 0.9, 0.2, 0.6, 0, 1};
  full.projectionReferencePoint = {0, 0, 1};  // above the window centre: no shear
  full.viewPlaneDistance = 0;
  full.backPlaneDistance = -1;
  full.frontPlaneDistance = 0;
  const auto three = evaluateViewMappingMatrix3(full);
  ASSERT_TRUE(three);
  expectNear(r.value, planePart(three.value));
}

TEST(ViewMapping2D, ReportsAnInvalidWindowViewportOrAViewportOutsideNpc) {
  auto with = [](auto change) {
    ViewMapping m;
    change(m);
    return evaluateViewMappingMatrix(m).error;
  };
  EXPECT_EQ(with([](ViewMapping&) {}), ErrorCode::None);
  EXPECT_EQ(with([](ViewMapping& m) { m.vmax = m.vmin; }), ErrorCode::WindowInvalid);
  EXPECT_EQ(with([](ViewMapping& m) { m.projectionViewport.ymin = 1; }), ErrorCode::ViewportInvalid);
  EXPECT_EQ(with([](ViewMapping& m) { m.projectionViewport.xmin = -0.5; }), ErrorCode::ProjectionViewportOutsideNpc);
}

TEST(Matrix, IsFiniteRejectsNanAndInfinity) {
  Matrix4 m(1.0);
  EXPECT_TRUE(isFinite(m));
  entry(m, 1, 2) = std::nan("");
  EXPECT_FALSE(isFinite(m));
  Matrix3 m3(1.0);
  m3[0][1] = INFINITY;
  EXPECT_FALSE(isFinite(m3));
}

TEST(Matrix, MultiplyIsBitForBitGlmsProductAndMayAliasItsFactors) {
  // The traversal's product must round exactly as `a * b` does (no fused multiply-add), so
  // results do not depend on the CPU the vector path was chosen for.
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> value(-10.0, 10.0);
  auto randomMatrix = [&] {
    Matrix4 m;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m[c][r] = value(random);
    return m;
  };
  for (int i = 0; i < 1000; ++i) {
    const Matrix4 a = randomMatrix(), b = randomMatrix();
    const Matrix4 expected = a * b;
    Matrix4 out(0.0);
    multiply(out, a, b);
    ASSERT_EQ(std::memcmp(&out, &expected, sizeof out), 0) << "case " << i;
    Matrix4 left = a;
    multiply(left, left, b);  // out aliases a
    ASSERT_EQ(std::memcmp(&left, &expected, sizeof left), 0) << "case " << i;
    Matrix4 right = b;
    multiply(right, a, right);  // out aliases b
    ASSERT_EQ(std::memcmp(&right, &expected, sizeof right), 0) << "case " << i;
  }
}
