#include "standard_network.hpp"

#include <cmath>
#include <cstdio>
#include <glm/vec4.hpp>

namespace phigs::bench {

double frac(double x) { return x - std::floor(x); }

namespace {
/// Rounds to the nearest float. Through a volatile: GCC 12 at -O3 drops the double → float →
/// double round trip when it vectorises the callers (seen in standardPoint), which would make
/// the network depend on the compiler.
double toFloat(double v) {
  volatile float rounded = static_cast<float>(v);
  return static_cast<double>(rounded);
}

/// Rodrigues' rotation by `angle` about the unit `axis` (right-handed, column vectors).
Matrix4 rotationAbout(const Vector3& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  Matrix4 r(1.0);
  entry(r, 0, 0) = t * x * x + c;
  entry(r, 0, 1) = t * x * y - s * z;
  entry(r, 0, 2) = t * x * z + s * y;
  entry(r, 1, 0) = t * x * y + s * z;
  entry(r, 1, 1) = t * y * y + c;
  entry(r, 1, 2) = t * y * z - s * x;
  entry(r, 2, 0) = t * x * z - s * y;
  entry(r, 2, 1) = t * y * z + s * x;
  entry(r, 2, 2) = t * z * z + c;
  return r;
}

void appendNumber(std::string& out, double v) {
  char buffer[32];
  // 17 significant digits: the decimal text reads back as exactly the same double.
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  out += buffer;
}
}  // namespace

Matrix4 standardMatrix(int d, int i) {
  const double di = d, ii = i;
  const double angle = 0.05 + 0.30 * frac(0.6180339887498949 * ii + 0.4142135623730950 * di);
  Vector3 axis(0.2 + frac(0.3819660112501051 * ii + 0.7071067811865476 * di),
               0.2 + frac(0.2360679774997897 * ii + 0.1732050807568877 * di),
               0.2 + frac(0.1458980337503155 * ii + 0.2645751311064591 * di));
  axis /= std::sqrt(axis.x * axis.x + axis.y * axis.y + axis.z * axis.z);
  const Vector3 shift(0.5 + frac(0.7548776662466927 * ii + 0.31 * di), 0.5 + frac(0.5698402909980532 * ii + 0.53 * di),
                      0.5 + frac(0.4142135623730950 * ii + 0.97 * di));
  // Rotation first, then translation: M = T · R.
  Matrix4 m = rotationAbout(axis, angle);
  entry(m, 0, 3) = shift.x;
  entry(m, 1, 3) = shift.y;
  entry(m, 2, 3) = shift.z;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) entry(m, r, c) = toFloat(entry(m, r, c));
  return m;
}

Point3 standardPoint(int k) {
  const double kk = k;
  return {toFloat(0.3 * std::cos(0.9 * kk)), toFloat(0.3 * std::sin(0.9 * kk)), toFloat(0.1 * kk)};
}

NetworkData makeNetworkData(const NetworkShape& shape) {
  NetworkData data;
  data.shape = shape;
  data.matrices.resize(static_cast<std::size_t>(shape.depth));
  for (int d = 0; d < shape.depth; ++d) {
    auto& level = data.matrices[static_cast<std::size_t>(d)];
    level.reserve(static_cast<std::size_t>(shape.branching));
    for (int i = 0; i < shape.branching; ++i) level.push_back(standardMatrix(d, i));
  }
  for (int k = 0; k < shape.points; ++k) data.leafPoints.push_back(standardPoint(k));
  return data;
}

void buildNetwork(Phigs& phigs, const NetworkData& data) {
  const int depth = data.shape.depth;
  for (int d = 0; d < depth; ++d) {
    phigs.openStructure(StructureId{d + 1});
    for (const Matrix4& m : data.matrices[static_cast<std::size_t>(d)]) {
      phigs.setLocalTransformation3(m, ComposeType::Replace);
      phigs.executeStructure(StructureId{d + 2});
    }
    phigs.closeStructure();
  }
  phigs.openStructure(StructureId{depth + 1});
  phigs.polyline3(data.leafPoints);
  phigs.closeStructure();
}

std::string networkProgram(const NetworkData& data) {
  const NetworkShape& shape = data.shape;
  std::string out;
  out += "// Standard benchmark network: B = " + std::to_string(shape.branching) +
         ", D = " + std::to_string(shape.depth) + ", P = " + std::to_string(shape.points) + "\n";
  for (int d = 0; d < shape.depth; ++d) {
    const auto& level = data.matrices[static_cast<std::size_t>(d)];
    for (std::size_t i = 0; i < level.size(); ++i) {
      out += "MATRIX M" + std::to_string(d) + "_" + std::to_string(i) + " = [";
      const RowMajor4 values = toRowMajor(level[i]);
      for (std::size_t k = 0; k < values.size(); ++k) {
        if (k) out += ' ';
        appendNumber(out, values[k]);
      }
      out += "]\n";
    }
  }
  for (int d = 0; d < shape.depth; ++d) {
    out += "OPEN STRUCTURE (" + std::to_string(d + 1) + ")\n";
    const auto& level = data.matrices[static_cast<std::size_t>(d)];
    for (std::size_t i = 0; i < level.size(); ++i) {
      out += "SET LOCAL TRANSFORMATION 3 (M" + std::to_string(d) + "_" + std::to_string(i) + ", REPLACE)\n";
      out += "EXECUTE STRUCTURE (" + std::to_string(d + 2) + ")\n";
    }
    out += "CLOSE STRUCTURE\n";
  }
  out += "OPEN STRUCTURE (" + std::to_string(shape.depth + 1) + ")\nPOLYLINE 3 (";
  for (std::size_t k = 0; k < data.leafPoints.size(); ++k) {
    const Point3& p = data.leafPoints[k];
    out += k ? ", (" : "(";
    appendNumber(out, p.x);
    out += ", ";
    appendNumber(out, p.y);
    out += ", ";
    appendNumber(out, p.z);
    out += ')';
  }
  out += ")\nCLOSE STRUCTURE\nPOST STRUCTURE (1)\n";
  return out;
}

namespace {
struct Baseline {
  const NetworkData& data;
  bool transformPoints;
  Checksums sums;

  void visit(std::size_t level, const Matrix4& composite) {
    if (level == data.matrices.size()) {
      ++sums.instances;
      sums.composite += composite[3][0] + composite[3][1] + composite[3][2];
      if (transformPoints)
        for (const Point3& p : data.leafPoints) {
          const glm::dvec4 w = composite * glm::dvec4(p, 1.0);
          sums.points += w.x + w.y + w.z;
        }
      return;
    }
    for (const Matrix4& m : data.matrices[level]) visit(level + 1, composite * m);
  }
};
}  // namespace

Checksums baselineTraversal(const NetworkData& data, bool transformPoints) {
  Baseline b{data, transformPoints, {}};
  b.visit(0, Matrix4(1.0));
  return b.sums;
}

Checksums phigsTraversal(const StructureStore& store, StructureId root, bool transformPoints) {
  ChecksumObserver observer(transformPoints);
  Traverser(store).traverse(root, observer);
  return observer.checksums();
}

}  // namespace phigs::bench
