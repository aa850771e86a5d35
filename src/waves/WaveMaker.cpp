#include "waves/WaveMaker.hpp"

#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "io/dictionary/KeySchema.hpp"

namespace mlpgr::waves {

using particles::Kind;

namespace {

std::vector<std::string> paddlePatches(const particles::ParticleSet& set) {
  std::vector<std::string> names;
  for (const auto& p : set.patches)
    if (p.kind == Kind::Paddle) names.push_back(p.name);
  return names;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out.empty() ? "(none)" : out;
}

int paddlePatchIndex(const std::string& name, const particles::ParticleSet& set) {
  const int index = set.findPatch(name);
  const auto valid = paddlePatches(set);
  if (index >= 0 && set.patches[static_cast<std::size_t>(index)].kind == Kind::Paddle) return index;
  std::string message = "constant/waveMakerProperties: patch '" + name + "' ";
  message += index < 0 ? "does not exist" : "is not a paddle patch (seed it with kind paddle)";
  message += "; paddle patches of the case: " + joined(valid);
  if (const std::string near = io::nearestKey(name, valid); index < 0 && !near.empty())
    message += "; did you mean '" + near + "'?";
  throw InputError(message);
}

}  // namespace

std::unique_ptr<PaddleLaw> makePaddleLaw(const WaveMakerConfig& c, double gravity, double hingeDepth) {
  switch (c.motion) {
    case PaddleMotion::Solitary: {
      auto piston = std::make_unique<SolitaryPistonLaw>(c.waveHeight, c.depth, gravity, c.lambda);
      if (c.type == PaddleType::Piston) return piston;
      return std::make_unique<EqualVolumeFlapLaw>(std::move(piston), c.depth, hingeDepth);
    }
    case PaddleMotion::Regular:
      return std::make_unique<RegularWaveLaw>(
          c.type == PaddleType::Piston ? RegularWaveLaw::Paddle::Piston : RegularWaveLaw::Paddle::Flap,
          c.waveHeight, c.period, c.depth, gravity, c.rampTime, hingeDepth);
    case PaddleMotion::Table: return std::make_unique<TableLaw>(c.tableTimes, c.tableValues);
  }
  return nullptr;
}

WaveMaker::WaveMaker(const WaveMakerConfig& config, const particles::ParticleSet& set, double gravity)
    : config_(config) {
  const int patch = paddlePatchIndex(config.patch, set);
  Vec2 normalSum = Vec2::Zero();
  std::size_t lowest = set.size();
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (set.patch[i] != patch) continue;
    members_.push_back(i);
    if (set.kind[i] != Kind::Paddle) continue;
    normalSum += set.normal[i];
    if (lowest == set.size() || set.position[i].y() < set.position[lowest].y()) lowest = i;
  }
  if (lowest == set.size() || normalSum.norm() == 0.0)
    throw InputError("constant/waveMakerProperties: paddle patch '" + config.patch + "' has no particles");
  push_ = -normalSum.normalized();
  hinge_ = config.hinge.value_or(set.position[lowest]);
  rotationSign_ = push_.x() >= 0.0 ? -1.0 : 1.0;  // a flap leaning towards +x turns clockwise
  const double stillWaterLevel = set.position[lowest].y() + config.depth;
  const double hingeDepth = stillWaterLevel - hinge_.y();
  if (config.type == PaddleType::Flap && !(hingeDepth > 0.0))
    throw InputError("constant/waveMakerProperties: the flap hinge " + io::exactNumberText(hinge_.y()) +
                     " m is not below the still water level " + io::exactNumberText(stillWaterLevel) + " m");
  law_ = makePaddleLaw(config, gravity, hingeDepth);
}

PaddleState WaveMaker::lawAt(double time) const {
  const double t = time - config_.startTime;
  if (t <= 0.0) return {};
  return law_->at(t, current_);
}

void WaveMaker::move(double time, double dt, const particles::ParticleSet& set, std::vector<Vec2>& position,
                     std::vector<Vec2>& velocity, std::vector<Vec2>& normal) {
  next_ = lawAt(time + dt);
  const double dq = next_.q - current_.q;
  if (config_.type == PaddleType::Piston) {
    for (std::size_t i : members_) {
      position[i] = set.position[i] + dq * push_;
      velocity[i] = next_.rate * push_;
      normal[i] = set.normal[i];
    }
    return;
  }
  const double dphi = rotationSign_ * dq, omega = rotationSign_ * next_.rate;
  const double c = std::cos(dphi), s = std::sin(dphi);
  for (std::size_t i : members_) {
    const Vec2 r = set.position[i] - hinge_;
    const Vec2 rotated(c * r.x() - s * r.y(), s * r.x() + c * r.y());
    position[i] = hinge_ + rotated;
    velocity[i] = omega * Vec2(-rotated.y(), rotated.x());
    const Vec2& n = set.normal[i];
    normal[i] = Vec2(c * n.x() - s * n.y(), s * n.x() + c * n.y());
  }
}

void WaveMaker::writeState(io::Dictionary& state) const {
  state.setValue("waveMakerStroke", io::exactNumberText(current_.q));
  state.setValue("waveMakerRate", io::exactNumberText(current_.rate));
}

void WaveMaker::readState(const io::Dictionary& state) {
  const io::Entry* q = state.findEntry("waveMakerStroke");
  const io::Entry* rate = state.findEntry("waveMakerRate");
  if (!q || !rate)
    throw InputError(
        "uniform/time: no waveMakerStroke/waveMakerRate entries; the run was written without "
        "the wavemaker and cannot be continued with it");
  q->used = rate->used = true;
  current_ = {q->tokens.at(0).asNumber(), rate->tokens.at(0).asNumber()};
  next_ = current_;
}

std::string WaveMaker::report() const {
  std::ostringstream s;
  s.precision(6);
  if (config_.type == PaddleType::Piston)
    s << "waveMaker piston '" << config_.patch << "': x = " << current_.q << " m, u = " << current_.rate
      << " m/s";
  else
    s << "waveMaker flap '" << config_.patch << "': angle = " << current_.q * 180.0 / pi
      << " deg, rate = " << current_.rate * 180.0 / pi << " deg/s";
  return s.str();
}

}  // namespace mlpgr::waves
