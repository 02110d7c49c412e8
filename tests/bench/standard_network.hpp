#pragma once
/// \file The standard benchmark network of issue 5 (parameters B, D, P), the naive baseline
/// that results are compared against, and the T1/T2 checksum observer.
///
/// Level d = 0..D-1 is structure d+1 and holds B repetitions of SET LOCAL TRANSFORMATION 3
/// (M(d,i), REPLACE) + EXECUTE STRUCTURE (d+2); the leaf, structure D+1, holds one POLYLINE 3
/// of P points. So there are B^D leaf instances but only D+1 structures.
#include <phigs/phigs.hpp>
#include <phigs/checksum_observer.hpp>
#include <phigs/traverser.hpp>

#include <string>
#include <vector>

namespace phigs::bench {

/// Shape of the standard network.
struct NetworkShape {
  int branching = 10;  ///< B
  int depth = 5;       ///< D
  int points = 8;      ///< P, points of the leaf polyline
};

/// The data of the standard network, exactly as stored (entries already rounded to float).
struct NetworkData {
  NetworkShape shape;
  std::vector<std::vector<Matrix4>> matrices;  ///< matrices[d][i] = M(d, i)
  std::vector<Point3> leafPoints;
};

/// frac(x) = x − floor(x).
double frac(double x);
/// M(d, i): rotation about the normalised axis, then translation; entries rounded to float.
Matrix4 standardMatrix(int d, int i);
/// Leaf point k = (0.3 cos 0.9k, 0.3 sin 0.9k, 0.1k), rounded to float.
Point3 standardPoint(int k);
/// All matrices and leaf points of a shape.
NetworkData makeNetworkData(const NetworkShape& shape);

/// The root structure (level 0).
inline constexpr StructureId rootStructure{1};
/// Builds the network with the PHIGS editing functions (the store must not hold ids 1..D+1).
void buildNetwork(Phigs& phigs, const NetworkData& data);
/// The same network as a structure program with explicit 16-number matrices, posting the root
/// on workstation 1.
std::string networkProgram(const NetworkData& data);

/// Checksums of the two workloads (the library's benchmark observer computes them).
using Checksums = TraversalChecksums;

/// The naive baseline: a hand-written recursive GLM loop over the same matrices and points.
Checksums baselineTraversal(const NetworkData& data, bool transformPoints);

/// T1 (transformPoints false) or T2 with the real traverser from `root`.
Checksums phigsTraversal(const StructureStore& store, StructureId root, bool transformPoints);

}  // namespace phigs::bench
