#pragma once
// Cell-linked list for O(N) fixed-radius neighbour search (METHOD.md Sec. 3). Cells are squares of
// side >= the search radius [m]; a query visits the 3 x 3 block of cells around the point.
#include <cstdint>
#include <vector>

#include "core/Types.hpp"
#include "geometry/Barrier.hpp"

namespace mlpgr::particles {

class CellList {
 public:
  /// Sorts `points` into cells of side `cellSize` [m]. Buffers are reused between builds.
  void build(const std::vector<Vec2>& points, double cellSize);

  /// Calls f(j, dx, dz, distanceSquared) for every point j with |r_j - x| < radius (radius <= cellSize).
  template <class F>
  void forEachWithin(const Vec2& x, double radius, F&& f) const;

  double cellSize() const { return cellSize_; }
  const std::vector<Vec2>& points() const { return *points_; }

 private:
  int cellCoordX(double x) const;
  int cellCoordZ(double z) const;
  const std::vector<Vec2>* points_ = nullptr;
  double cellSize_ = 1.0;
  double x0_ = 0.0, z0_ = 0.0;
  int nx_ = 0, nz_ = 0;
  std::vector<std::int32_t> cellStart_;  ///< size nx*nz + 1
  std::vector<std::int32_t> sorted_;     ///< point indices ordered by cell
  std::vector<std::int32_t> cellOfPoint_;
  std::vector<std::int32_t> cursor_;
};

/// Neighbours of every point within a radius, in compressed rows (CSR). Rebuilt each step into the
/// same buffers; the query points are the cell list's own points. Includes the point itself.
///
/// With barriers (the mid-lines of plates wet on both faces), a pair whose joining segment crosses or
/// touches a barrier is left out of both rows, so each particle sees one side of a thin plate only;
/// segments passing around a barrier's end are kept. Only points inside a barrier's bounding box
/// widened by the radius are tested (a hidden pair has both points there); without barriers the build
/// is the plain one.
class NeighbourList {
 public:
  void build(const CellList& cells, double radius, const std::vector<geometry::Barrier>& barriers = {});
  std::size_t size() const { return offsets_.empty() ? 0 : offsets_.size() - 1; }
  const std::int32_t* begin(std::size_t i) const { return indices_.data() + offsets_[i]; }
  const std::int32_t* end(std::size_t i) const { return indices_.data() + offsets_[i + 1]; }
  std::size_t count(std::size_t i) const { return static_cast<std::size_t>(offsets_[i + 1] - offsets_[i]); }
  double radius() const { return radius_; }
  std::size_t totalPairs() const { return offsets_.empty() ? 0 : static_cast<std::size_t>(offsets_.back()); }
  /// Pairs (i, j), i != j, the last build left out because a barrier lies between them (each
  /// pair counted once per row, so twice in all).
  std::size_t hiddenPairs() const { return hidden_; }

 private:
  /// near_[i] = 1 when point i lies in the widened box of a barrier.
  void markNearBarriers(const std::vector<Vec2>& points, const std::vector<geometry::Barrier>& barriers);
  /// Lists the rows of each region in its room of indices_; false (some region ran out of room)
  /// leaves the list unusable and pairsPerRow_ raised for another try.
  template <class Hidden>
  bool fillRegions(const CellList& cells, double radius, bool filtered, const Hidden& hidden,
                   std::size_t& hiddenCount);
  /// Moves the regions together (in order) and makes offsets_ absolute.
  void joinRegions();
  /// The first of the `rows` rows that region b of `regions` lists (consecutive rows per region).
  static std::size_t firstRowOf(std::size_t b, std::size_t rows, std::size_t regions) {
    return rows * b / regions;
  }
  double radius_ = 0.0;
  std::size_t hidden_ = 0;
  std::vector<std::uint8_t> near_;
  std::vector<std::int64_t> offsets_;
  std::vector<std::int32_t> indices_;        ///< the rows, then unused room (grown only)
  std::vector<std::size_t> regionStart_;     ///< room of region b: [regionStart_[b], regionStart_[b + 1])
  std::vector<std::size_t> regionFill_;      ///< entries region b listed (more than its room: retry)
  double pairsPerRow_ = 0.0;                 ///< of the last build: sizes the rooms of the next
};

// ---- inline implementation ----

inline int CellList::cellCoordX(double x) const {
  int c = static_cast<int>((x - x0_) / cellSize_);
  return c < 0 ? 0 : (c >= nx_ ? nx_ - 1 : c);
}
inline int CellList::cellCoordZ(double z) const {
  int c = static_cast<int>((z - z0_) / cellSize_);
  return c < 0 ? 0 : (c >= nz_ ? nz_ - 1 : c);
}

template <class F>
void CellList::forEachWithin(const Vec2& x, double radius, F&& f) const {
  const double r2 = radius * radius;
  const auto& pts = *points_;
  const int cx = cellCoordX(x.x()), cz = cellCoordZ(x.y());
  const int xa = cx > 0 ? cx - 1 : 0, xb = cx + 1 < nx_ ? cx + 1 : nx_ - 1;
  const int za = cz > 0 ? cz - 1 : 0, zb = cz + 1 < nz_ ? cz + 1 : nz_ - 1;
  for (int iz = za; iz <= zb; ++iz) {
    const std::int32_t first = cellStart_[static_cast<std::size_t>(iz * nx_ + xa)];
    const std::int32_t last = cellStart_[static_cast<std::size_t>(iz * nx_ + xb + 1)];
    for (std::int32_t s = first; s < last; ++s) {
      const std::int32_t j = sorted_[static_cast<std::size_t>(s)];
      const double dx = pts[static_cast<std::size_t>(j)].x() - x.x();
      const double dz = pts[static_cast<std::size_t>(j)].y() - x.y();
      const double d2 = dx * dx + dz * dz;
      if (d2 < r2) f(j, dx, dz, d2);
    }
  }
}

}  // namespace mlpgr::particles
