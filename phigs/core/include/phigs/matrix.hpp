#pragma once
/// \file Matrix types and the PHIGS transformation utilities (TRANSLATE 3, ROTATE X, BUILD
/// TRANSFORMATION MATRIX 3, EVALUATE VIEW ORIENTATION MATRIX 3, ...).
///
/// Conventions (ISO 9592, C binding): points are column vectors, p' = M·p; the translation is in
/// the last column. GLM stores matrices column-major (`m[col][row]`); the PHIGS C binding's
/// `Pmatrix3` is `[row][col]`. The only conversions between the two live here
/// (`fromRowMajor`, `toRowMajor`, `entry`). Computation is in double precision.
#include <phigs/error.hpp>

#include <array>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace phigs {

using Matrix4 = glm::dmat4;  ///< Pmatrix3: homogeneous 3D transformation
using Matrix3 = glm::dmat3;  ///< Pmatrix: homogeneous 2D transformation
using Point3 = glm::dvec3;
using Vector3 = glm::dvec3;
using Point2 = glm::dvec2;
using Vector2 = glm::dvec2;

/// Sixteen numbers in row-major order (m00 m01 m02 m03 m10 ...), as PHIGS prints matrices.
using RowMajor4 = std::array<double, 16>;
/// Nine numbers in row-major order.
using RowMajor3 = std::array<double, 9>;

Matrix4 fromRowMajor(const RowMajor4& values) noexcept;
Matrix3 fromRowMajor(const RowMajor3& values) noexcept;
RowMajor4 toRowMajor(const Matrix4& m) noexcept;
RowMajor3 toRowMajor(const Matrix3& m) noexcept;
/// Entry at PHIGS row `row`, column `col` (hides GLM's column-major indexing).
inline double entry(const Matrix4& m, int row, int col) noexcept { return m[col][row]; }
inline double& entry(Matrix4& m, int row, int col) noexcept { return m[col][row]; }
inline double entry(const Matrix3& m, int row, int col) noexcept { return m[col][row]; }
inline double& entry(Matrix3& m, int row, int col) noexcept { return m[col][row]; }

/// out = a·b, bit for bit what GLM's `a * b` gives (same products, summed in the same order,
/// no fused multiply-add), but with 256-bit vectors where the CPU has AVX (chosen once, at
/// run time). `out` may alias `a` or `b`. The one product on the traversal's hot path.
void multiply(Matrix4& out, const Matrix4& a, const Matrix4& b) noexcept;
/// The implementation `multiply` forwards to, chosen once. A loop of many products calls it
/// directly, saving the check of the choice and a second call per product.
using MultiplyFunction = void (*)(Matrix4& out, const Matrix4& a, const Matrix4& b) noexcept;
MultiplyFunction multiplyFunction() noexcept;

/// True when every entry is finite.
bool isFinite(const Matrix4& m) noexcept;
bool isFinite(const Matrix3& m) noexcept;

/// The 2D (3×3) matrix embedded into 4×4 as ISO 9592 specifies for SET LOCAL/GLOBAL
/// TRANSFORMATION: z passes through unchanged, row and column 2 are inserted.
Matrix4 expand2D(const Matrix3& m) noexcept;

// ---- 3D utilities (angles in radians, right-handed, counter-clockwise looking at the origin)
Matrix4 translate3(const Vector3& shift) noexcept;
Matrix4 scale3(const Vector3& factors) noexcept;
Matrix4 rotateX(double angle) noexcept;
Matrix4 rotateY(double angle) noexcept;
Matrix4 rotateZ(double angle) noexcept;
/// COMPOSE MATRIX 3: a·b (b applied first).
Matrix4 composeMatrix3(const Matrix4& a, const Matrix4& b) noexcept;
/// BUILD TRANSFORMATION MATRIX 3: T(shift)·T(fp)·Rz·Ry·Rx·S·T(−fp).
Matrix4 buildTransformationMatrix3(const Point3& fixedPoint, const Vector3& shift, double xAngle, double yAngle,
                                   double zAngle, const Vector3& scale) noexcept;
/// COMPOSE TRANSFORMATION MATRIX 3: BUILD(params)·m (m applied first).
Matrix4 composeTransformationMatrix3(const Matrix4& m, const Point3& fixedPoint, const Vector3& shift, double xAngle,
                                     double yAngle, double zAngle, const Vector3& scale) noexcept;

// ---- 2D utilities
Matrix3 translate(const Vector2& shift) noexcept;
Matrix3 scale(const Vector2& factors) noexcept;
Matrix3 rotate(double angle) noexcept;
Matrix3 composeMatrix(const Matrix3& a, const Matrix3& b) noexcept;
/// BUILD TRANSFORMATION MATRIX: T(shift)·T(fp)·R·S·T(−fp).
Matrix3 buildTransformationMatrix(const Point2& fixedPoint, const Vector2& shift, double angle,
                                  const Vector2& scale) noexcept;
Matrix3 composeTransformationMatrix(const Matrix3& m, const Point2& fixedPoint, const Vector2& shift, double angle,
                                    const Vector2& scale) noexcept;

/// A value or the ISO error that prevented it (the C binding's `error_ind` out-parameter).
template <class T>
struct Result {
  ErrorCode error = ErrorCode::None;
  T value{};
  explicit operator bool() const noexcept { return error == ErrorCode::None; }
};

/// TRANSFORM POINT 3: (M·(x,y,z,1)) divided by w. Error PointAtInfinity when w is 0.
Result<Point3> transformPoint3(const Point3& p, const Matrix4& m) noexcept;
/// TRANSFORM POINT (2D).
Result<Point2> transformPoint(const Point2& p, const Matrix3& m) noexcept;

/// EVALUATE VIEW ORIENTATION MATRIX 3: world → view reference coordinates (errors 159-161).
Result<Matrix4> evaluateViewOrientationMatrix3(const Point3& viewReferencePoint, const Vector3& viewPlaneNormal,
                                               const Vector3& viewUpVector) noexcept;

/// An axis-aligned box, used for windows, viewports and clipping limits.
struct Limit3 {
  double xmin = 0, xmax = 1, ymin = 0, ymax = 1, zmin = 0, zmax = 1;
  bool operator==(const Limit3&) const = default;
};

enum class ProjectionType { Parallel = 0, Perspective = 1 };

/// Pview_map3: view volume in VRC and the projection viewport in NPC.
struct ViewMapping3 {
  double umin = 0, umax = 1, vmin = 0, vmax = 1;  ///< window in VRC (u, v)
  Limit3 projectionViewport{};                    ///< in NPC
  ProjectionType projection = ProjectionType::Parallel;
  Point3 projectionReferencePoint{0.5, 0.5, 5.0};  ///< PRP in VRC
  double viewPlaneDistance = 0;
  double backPlaneDistance = 0;
  double frontPlaneDistance = 1;
  bool operator==(const ViewMapping3&) const = default;
};

/// EVALUATE VIEW MAPPING MATRIX 3: VRC → NPC (errors 151, 152, 155, 158, 162-164).
Result<Matrix4> evaluateViewMappingMatrix3(const ViewMapping3& mapping) noexcept;

/// An axis-aligned rectangle (Plimit): 2D windows, viewports and clipping limits.
struct Limit2 {
  double xmin = 0, xmax = 1, ymin = 0, ymax = 1;
  bool operator==(const Limit2&) const = default;
};

/// EVALUATE VIEW ORIENTATION MATRIX (2D): world → view reference coordinates in the plane:
/// the view reference point goes to the origin and the view up vector along +v (error 160).
/// It is the 3D matrix for a view plane normal (0, 0, 1) without its z row and column.
Result<Matrix3> evaluateViewOrientationMatrix(const Point2& viewReferencePoint, const Vector2& viewUpVector) noexcept;

/// Pview_map: the 2D view mapping, window (VRC) → projection viewport (NPC).
struct ViewMapping {
  double umin = 0, umax = 1, vmin = 0, vmax = 1;
  Limit2 projectionViewport{};
  bool operator==(const ViewMapping&) const = default;
};

/// EVALUATE VIEW MAPPING MATRIX (2D): window → viewport, scaled separately in u and v
/// (errors 151 window, 152 viewport, 155 viewport outside NPC).
Result<Matrix3> evaluateViewMappingMatrix(const ViewMapping& mapping) noexcept;

}  // namespace phigs
