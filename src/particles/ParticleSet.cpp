#include "particles/ParticleSet.hpp"

#include <algorithm>

namespace mlpgr::particles {

const char* kindName(Kind k) {
  switch (k) {
    case Kind::Inner: return "inner";
    case Kind::FreeSurface: return "freeSurface";
    case Kind::Wall: return "wall";
    case Kind::Dummy: return "dummy";
    case Kind::Paddle: return "paddle";
    case Kind::Structure: return "structure";
  }
  return "unknown";
}

void ParticleSet::resize(std::size_t n) {
  position.resize(n, Vec2::Zero());
  velocity.resize(n, Vec2::Zero());
  pressure.resize(n, 0.0);
  kind.resize(n, Kind::Inner);
  normal.resize(n, Vec2::Zero());
  id.resize(n, 0);
  patch.resize(n, -1);
  parent.resize(n, -1);
}

void ParticleSet::reserve(std::size_t n) {
  position.reserve(n);
  velocity.reserve(n);
  pressure.reserve(n);
  kind.reserve(n);
  normal.reserve(n);
  id.reserve(n);
  patch.reserve(n);
  parent.reserve(n);
}

std::size_t ParticleSet::add(const Vec2& r, Kind k, const Vec2& n, std::int32_t patchIndex) {
  const std::size_t i = size();
  position.push_back(r);
  velocity.push_back(Vec2::Zero());
  pressure.push_back(0.0);
  kind.push_back(k);
  normal.push_back(n);
  id.push_back(static_cast<std::int64_t>(i));
  patch.push_back(patchIndex);
  parent.push_back(-1);
  return i;
}

int ParticleSet::findPatch(const std::string& name) const {
  for (std::size_t i = 0; i < patches.size(); ++i)
    if (patches[i].name == name) return static_cast<int>(i);
  return -1;
}

std::size_t ParticleSet::count(Kind k) const {
  return static_cast<std::size_t>(std::count(kind.begin(), kind.end(), k));
}

std::size_t ParticleSet::fluidCount() const {
  return static_cast<std::size_t>(std::count_if(kind.begin(), kind.end(), [](Kind k) { return isFluid(k); }));
}

}  // namespace mlpgr::particles
