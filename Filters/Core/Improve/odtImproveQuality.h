// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file odtImproveQuality.h
 * @brief The quality measures of the mesh-improvement stage and the
 *        lexicographic comparison of cavities (Klingner & Shewchuk,
 *        "Aggressive tetrahedral mesh improvement", IMR 2007).
 *
 * A tetrahedron's quality is the smallest weighted sine of its six dihedral
 * angles, w(θ)·sin θ, with w = 1 for acute angles and w = `obtuseFactor` for
 * obtuse ones:
 *  - obtuseFactor = 1: the minimum sine. It punishes angles near 0° and near
 *    180° alike, so it raises the smallest angle but lets large angles stay
 *    up to 180° − (the smallest angle reached);
 *  - obtuseFactor < 1: Stellar's "biased" minimum sine, which ranks an
 *    obtuse angle as worse than an acute one of the same sine (Stellar's
 *    default factor is 0.75). With the factor sin(θmin)/sin(180° − θmax) the
 *    measure is ≥ sin θmin exactly when every dihedral angle is in
 *    [θmin, θmax]: for the targets 30° and 135° that is sin 30°/sin 45° =
 *    0.707, so "every tet above sin θmin" is the target itself.
 * Stellar explains its two published ranges (31°–149° and 23°–136°) by these
 * two objectives; the stage uses the first, then the second.
 *
 * sin θ at the edge ij is 3·V·l_ij / (2·A_k·A_l) (V the signed volume, l the
 * edge length, A_k and A_l the areas of the two faces at the edge), so it is
 * negative for an inverted tetrahedron and 0 for a flat one, and needs no
 * inverse trigonometry. Whether the angle is obtuse is the sign of the dot
 * product of the two faces' outward normals.
 *
 * Cavities are compared as Stellar compares them: an operation is an
 * improvement when the sorted qualities of the new tetrahedra beat those of
 * the old ones lexicographically (the worst first, then the second worst...),
 * by more than a relative tolerance, so that rounding never counts as
 * progress and no sequence of operations can cycle.
 */
#ifndef odtImproveQuality_h
#define odtImproveQuality_h

#include "odtTypes.h"

#include <array>
#include <vector>

namespace odt
{

/// The six edges of a tetrahedron (vertex slots), in a fixed order, and for
/// each the two other slots (the faces at the edge are those opposite them).
constexpr int TetEdges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
constexpr int TetEdgeOthers[6][2] = { { 2, 3 }, { 1, 3 }, { 1, 2 }, { 0, 3 }, { 0, 2 }, { 0, 1 } };
/// The faces opposite each slot, ordered so that their normals point out of
/// a positively oriented tetrahedron (and two tetrahedra sharing a face list
/// it in opposite orders).
constexpr int OppositeFaces[4][3] = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };

struct QualityMeasure
{
  /// Weight of the sine of an obtuse dihedral angle, in (0, 1]. 1: minimum sine.
  double obtuseFactor = 1.0;

  /// The minimum sine.
  static QualityMeasure MinimumSine() { return QualityMeasure{ 1.0 }; }
  /// The biased minimum sine whose threshold sin(minDegrees) is the target
  /// range [minDegrees, maxDegrees] (maxDegrees > 90).
  static QualityMeasure ForTargets(double minDegrees, double maxDegrees);

  /// The quality of the tetrahedron: in [−1, 1], 1 unreachable (the regular
  /// tetrahedron has sin 70.53° = 0.943), ≤ 0 when flat or inverted.
  double operator()(const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3) const;
  double operator()(const std::vector<Vec3>& points, const Tetrahedron& t) const
  {
    return (*this)(points[t[0]], points[t[1]], points[t[2]], points[t[3]]);
  }
  /// The six weighted sines, in the order of TetEdges.
  void WeightedSines(const Vec3& x0, const Vec3& x1, const Vec3& x2, const Vec3& x3, double sines[6]) const;
};

/// The threshold of a dihedral-angle target in quality units: sin(degrees).
double QualityThreshold(double degrees);

/**
 * The sorted (ascending) qualities of a set of tetrahedra, compared
 * lexicographically. `Improves(other)` is true when this profile is better
 * than `other`: at the first rank where they differ by more than
 * `relativeTolerance` × |quality|, this one is higher. Profiles of different
 * lengths are compared on their common ranks only.
 */
class QualityProfile
{
public:
  QualityProfile() = default;
  explicit QualityProfile(std::vector<double> qualities);
  static QualityProfile Of(
    const std::vector<Vec3>& points, const std::vector<Tetrahedron>& tets, const QualityMeasure& measure);

  double Worst() const { return this->Sorted.empty() ? 1.0 : this->Sorted.front(); }
  const std::vector<double>& Values() const { return this->Sorted; }
  bool Improves(const QualityProfile& other) const;

  /// Differences below this (relative) are rounding, not progress.
  static constexpr double RelativeTolerance = 1e-9;

private:
  std::vector<double> Sorted;
};

} // namespace odt

#endif
