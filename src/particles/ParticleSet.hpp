#pragma once
// The particle set, structure of arrays. Positions [m], velocities [m/s], pressure [Pa].
// Kinds (METHOD.md Sec. 3): inner and free-surface fluid; wall, paddle and structure boundary
// particles lying on the boundary with the outward normal of the fluid domain; dummy particles
// behind walls that only complete interpolation supports.
#include <cstdint>
#include <string>
#include <vector>

#include "core/Types.hpp"

namespace mlpgr::particles {

enum class Kind : std::uint8_t { Inner = 0, FreeSurface = 1, Wall = 2, Dummy = 3, Paddle = 4, Structure = 5 };

inline bool isFluid(Kind k) { return k == Kind::Inner || k == Kind::FreeSurface; }
inline bool isBoundary(Kind k) { return k == Kind::Wall || k == Kind::Paddle || k == Kind::Structure; }
const char* kindName(Kind k);

/// A named boundary patch (a wall, a paddle, a plate face) that dictionaries refer to.
struct Patch {
  std::string name;
  Kind kind = Kind::Wall;  ///< Wall, Paddle or Structure
};

class ParticleSet {
 public:
  std::vector<Vec2> position;
  std::vector<Vec2> velocity;
  std::vector<double> pressure;
  std::vector<Kind> kind;
  /// Outward unit normal of the fluid domain (boundary and dummy particles); zero for fluid.
  std::vector<Vec2> normal;
  std::vector<std::int64_t> id;
  /// Index into `patches` for boundary and dummy particles, -1 for fluid.
  std::vector<std::int32_t> patch;
  /// For dummy particles: index of the boundary particle they mirror; -1 otherwise.
  std::vector<std::int64_t> parent;
  std::vector<Patch> patches;

  std::size_t size() const { return position.size(); }
  bool empty() const { return position.empty(); }
  void resize(std::size_t n);
  void reserve(std::size_t n);
  /// Appends one particle; returns its index.
  std::size_t add(const Vec2& r, Kind k, const Vec2& n = Vec2::Zero(), std::int32_t patchIndex = -1);
  /// Index of the named patch, -1 if absent.
  int findPatch(const std::string& name) const;
  std::size_t count(Kind k) const;
  std::size_t fluidCount() const;
};

/// Gives every dummy particle the value of the boundary particle it mirrors (velocity, u*, flags).
template <class T>
void copyToDummies(const ParticleSet& set, std::vector<T>& values) {
  for (std::size_t i = 0; i < set.size(); ++i)
    if (set.kind[i] == Kind::Dummy && set.parent[i] >= 0)
      values[i] = values[static_cast<std::size_t>(set.parent[i])];
}

}  // namespace mlpgr::particles
