#include "fsi/ElasticPlate.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/Error.hpp"
#include "io/dictionary/KeySchema.hpp"
#include "solvers/Sampling.hpp"

namespace mlpgr::fsi {

using particles::Kind;

namespace {

int structurePatch(const beam::PlateConfig& config, const particles::ParticleSet& set) {
  std::vector<std::string> valid;
  for (const auto& p : set.patches)
    if (p.kind == Kind::Structure) valid.push_back(p.name);
  const int index = set.findPatch(config.patch);
  if (index >= 0 && set.patches[static_cast<std::size_t>(index)].kind == Kind::Structure) return index;
  std::string list;
  for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
  std::string message =
      "constant/structureProperties: plate '" + config.name + "': patch '" + config.patch + "' " +
      (index < 0 ? "does not exist" : "is not a structure patch (seed it with kind structure)") +
      "; structure patches of the case: " + (list.empty() ? "(none)" : list);
  if (const std::string near = io::nearestKey(config.patch, valid); index < 0 && !near.empty())
    message += "; did you mean '" + near + "'?";
  throw InputError(message);
}

Vec2 rotated(const Vec2& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y()};
}

std::vector<double> readNumbers(const io::Dictionary& state, const std::string& key, std::size_t size) {
  const io::Entry* e = state.findEntry(key);
  if (!e || e->tokens.size() != 1 || !e->tokens.front().isList())
    throw InputError("uniform/time: no list '" + key + "'; the run was written without this plate");
  e->used = true;
  std::vector<double> out;
  for (const auto& v : e->tokens.front().items()) out.push_back(v.asNumber());
  if (size > 0 && out.size() != size)
    throw InputError("uniform/time: '" + key + "' has " + std::to_string(out.size()) + " values, expected " +
                     std::to_string(size) + " (the case changed since it was written)");
  return out;
}

Eigen::VectorXd toVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

std::vector<double> toStd(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

}  // namespace

ElasticPlate::ElasticPlate(const beam::PlateConfig& config, const particles::ParticleSet& set, double spacing,
                           double rho, const Vec2& gravity)
    : config_(config),
      model_(beam::makeBeamModel(config, spacing)),
      integrator_(model_, config.alpha),
      tangent_(config.tangent()),
      lateral_(config.normal()),
      spacing_(spacing) {
  const int patch = structurePatch(config, set);
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (set.patch[i] != patch) continue;
    const Vec2 d = set.position[i] - config.base;
    const double s = d.dot(tangent_);
    if (s < -spacing || s > config.length + spacing)
      throw InputError("constant/structureProperties: plate '" + config.name + "': particle " +
                       std::to_string(set.id[i]) + " of patch '" + config.patch +
                       "' lies at s = " + std::to_string(s) + " m, off the plate [0, " +
                       std::to_string(config.length) + "] m (check base, direction and length)");
    members_.push_back(i);
    arc_.push_back(s);
    offset_.push_back(d.dot(lateral_));
    referenceNormal_.push_back(set.normal[i]);
  }
  if (members_.empty())
    throw InputError("constant/structureProperties: plate '" + config.name + "': patch '" + config.patch +
                     "' has no particles");
  checkFaces(set);
  for (std::size_t m = 0; m < members_.size(); ++m) {
    const int face = faceOf(referenceNormal_[m]);
    if (set.kind[members_[m]] == Kind::Structure && face != 0) faceMembers_[face > 0 ? 0 : 1].push_back(m);
  }
  for (auto& face : faceMembers_)
    std::sort(face.begin(), face.end(), [this](std::size_t a, std::size_t b) { return arc_[a] < arc_[b]; });
  setReferencePressure(set, rho, gravity);
  if (config.theory == beam::BeamTheory::Corotational) {
    corotational_ = std::make_unique<beam::CorotationalBeam>(beam::makeCorotationalBeam(config, spacing));
    corotationalHht_ = std::make_unique<beam::CorotationalHht>(*corotational_, config.alpha);
    deadLoad_ = corotational_->uniformDeadLoad(config.weightPerLength(gravity));
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dofCount());
    trialDisplacement_ = trialVelocity_ = zero;
    setFollowerLoad(set, referencePressure_);
    corotationalHht_->initialise(zero, zero, deadLoad_, follower_);
    return;
  }
  const double weight = config.weightPerLength(gravity).y();
  weightLoad_ = model_.loadFromFunction([weight](double) { return weight; });
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(dofCount());
  trialDisplacement_ = trialVelocity_ = zero;
  // A fresh start: the water is at rest with the hydrostatic pressure the seeding does not store.
  oldLoad_ = newLoad_ = pressureLoad(set, referencePressure_);
  integrator_.initialise(zero, zero, oldLoad_);
}

int ElasticPlate::faceOf(const Vec2& normal) const {
  const double along = normal.dot(lateral_);
  return along > 1e-6 ? 1 : (along < -1e-6 ? -1 : 0);
}

void ElasticPlate::checkFaces(const particles::ParticleSet& set) const {
  // A face is told by the side its outward normal points to (the water lies on the other side); the
  // normals turn with the plate, so this holds on a restart from a deflected state too.
  std::size_t along = 0, against = 0;
  for (std::size_t i : members_) {
    if (set.kind[i] != Kind::Structure) continue;
    const int face = faceOf(set.normal[i]);
    along += face > 0 ? 1 : 0;
    against += face < 0 ? 1 : 0;
  }
  const std::string where = "constant/structureProperties: plate '" + config_.name + "': key 'faces': ";
  const std::string counts = std::to_string(against) + " structure particle(s) of patch '" + config_.patch +
                             "' have the water on the +e_n side of the plate and " + std::to_string(along) +
                             " on the -e_n side (e_n = direction turned +90 degrees)";
  if (twoSided() && (along == 0 || against == 0))
    throw InputError(where + "faces both expects structure particles on both faces, but " + counts +
                     "; seed the patch with 'fluidSide both; thickness <t>;' in system/seedParticlesDict, "
                     "or set faces one");
  if (!twoSided() && along > 0 && against > 0)
    throw InputError(where + "faces one expects the structure particles on one face, but " + counts +
                     "; set faces both for a plate with water on both faces");
}

void ElasticPlate::setReferencePressure(const particles::ParticleSet& set, double rho, const Vec2& gravity) {
  // Hydrostatic pressure of the initial (still or elevated) water column above each particle; the
  // surface heights in one pass over the particles per face.
  const auto columnPressure = [&](const particles::ParticleSet& water,
                                  const std::vector<std::size_t>& which) {
    std::vector<double> xs;
    for (std::size_t m : which) xs.push_back(set.position[members_[m]].x());
    const std::vector<double> tops = solvers::surfaceElevations(water, xs, 1.5 * spacing_);
    for (std::size_t k = 0; k < which.size(); ++k) {
      const double z = set.position[members_[which[k]]].y();
      const double depth = std::isfinite(tops[k]) ? std::max(0.0, tops[k] - z) : 0.0;
      referencePressure_[which[k]] = rho * gravity.norm() * depth;
    }
  };
  referencePressure_.assign(members_.size(), 0.0);
  std::vector<std::size_t> all(members_.size());
  for (std::size_t m = 0; m < members_.size(); ++m) all[m] = m;
  if (!twoSided()) {
    columnPressure(set, all);
    return;
  }
  // Two faces: a face's column is the water on its own side. The water on the other side is left out
  // where it lies level with the plate (a horizontal line through it meets the mid-line), so the two
  // columns beside a vertical plate stay apart while water above and below a horizontal plate is one
  // column.
  double zLow = std::min(config_.base.y(), (config_.base + config_.length * tangent_).y());
  double zHigh = std::max(config_.base.y(), (config_.base + config_.length * tangent_).y());
  for (std::size_t m = 0; m < members_.size(); ++m) {
    zLow = std::min(zLow, config_.base.y() + arc_[m] * tangent_.y());
    zHigh = std::max(zHigh, config_.base.y() + arc_[m] * tangent_.y());
  }
  for (const int face : {1, -1}) {
    std::vector<std::size_t> which;
    for (std::size_t m = 0; m < members_.size(); ++m)
      if (faceOf(referenceNormal_[m]) == face) which.push_back(m);
    particles::ParticleSet water = set;
    for (std::size_t j = 0; j < water.size(); ++j) {
      const Vec2& r = water.position[j];
      const bool otherSide = face * (r - config_.base).dot(lateral_) > 0.0;  // water lies at -face e_n
      if (particles::isFluid(water.kind[j]) && otherSide && r.y() >= zLow && r.y() <= zHigh && zHigh > zLow)
        water.kind[j] = Kind::Wall;
    }
    columnPressure(water, which);
  }
  std::vector<std::size_t> neither;
  for (std::size_t m = 0; m < members_.size(); ++m)
    if (faceOf(referenceNormal_[m]) == 0) neither.push_back(m);
  if (!neither.empty()) columnPressure(set, neither);
}

Vec2 ElasticPlate::midLinePoint(double s) const {
  const double clamped = std::clamp(s, 0.0, config_.length);
  if (!corotational_)
    return config_.base + s * tangent_ + model_.deflectionAt(trialDisplacement_, clamped) * lateral_;
  const double angle = corotational_->rotationAt(trialDisplacement_, clamped);
  const Vec2 t(std::cos(angle), std::sin(angle));
  return config_.base + toGlobal(corotational_->positionAt(trialDisplacement_, clamped) + (s - clamped) * t);
}

geometry::Barrier ElasticPlate::midLine() const {
  double first = 0.0, last = config_.length;
  for (double s : arc_) {
    first = std::min(first, s);
    last = std::max(last, s);
  }
  const int parts = std::max(1, static_cast<int>(std::ceil((last - first) / spacing_ - 1e-9)));
  std::vector<Vec2> points;
  for (int k = 0; k <= parts; ++k) points.push_back(midLinePoint(first + (last - first) * k / parts));
  return geometry::Barrier(std::move(points));
}

void ElasticPlate::setPointLoads(const particles::ParticleSet& set, const std::vector<double>& memberPressure,
                                 bool undeformedNormals) {
  loadArc_.clear();
  loadQ_.clear();
  loadDs_.clear();
  const bool dynamic = config_.load == beam::LoadKind::DynamicPressure;
  for (std::size_t m = 0; m < members_.size(); ++m) {
    const std::size_t i = members_[m];
    if (set.kind[i] != Kind::Structure) continue;
    // The fluid pushes along its outward normal (into the plate); its share along e_n loads the beam.
    const double p = memberPressure[m] - (dynamic ? referencePressure_[m] : 0.0);
    const Vec2& normal = undeformedNormals ? referenceNormal_[m] : set.normal[i];
    loadArc_.push_back(std::clamp(arc_[m], 0.0, config_.length));
    loadQ_.push_back(p * normal.dot(lateral_));
    loadDs_.push_back(spacing_);
  }
}

void ElasticPlate::setFollowerLoad(const particles::ParticleSet& set,
                                   const std::vector<double>& memberPressure) {
  // As the linear load, with the undeformed normal: the particle normal turns with the plate, so
  // n.e_n(deformed) = n_ref.e_n; the beam applies q along its deformed normal.
  setPointLoads(set, memberPressure, true);
  corotational_->followerLoad(loadArc_, loadQ_, loadDs_, follower_);
}

double ElasticPlate::distributedLoadAt(double s) const {
  // Hat functions of half-width one spacing around each point load: on evenly spaced particles
  // they sum to one, so a uniform pressure is returned exactly (both faces add up).
  double q = 0.0;
  for (std::size_t k = 0; k < loadArc_.size(); ++k) {
    const double weight = 1.0 - std::abs(s - loadArc_[k]) / spacing_;
    if (weight > 0.0) q += loadQ_[k] * loadDs_[k] * weight / spacing_;
  }
  return q;
}

const beam::BeamState& ElasticPlate::committed() const {
  return corotational_ ? corotationalHht_->state() : integrator_.state();
}

const std::vector<double>& ElasticPlate::memberPressures(const particles::ParticleSet& set,
                                                         const std::vector<std::uint8_t>& wet) {
  memberPressure_.clear();
  for (std::size_t i : members_) memberPressure_.push_back(set.pressure[i]);
  if (!airFoundThisStep_) {
    memberInAir_.assign(members_.size(), 0);
    const auto inAir = [&](std::size_t m) { return wet[members_[m]] != 0 && memberPressure_[m] < 0.0; };
    for (const auto& face : faceMembers_) {
      for (std::size_t k = 0; k < face.size(); ++k) {
        if (wet[members_[face[k]]] != 0) continue;
        for (std::size_t j = k; j-- > 0 && inAir(face[j]);) memberInAir_[face[j]] = 1;
        for (std::size_t j = k + 1; j < face.size() && inAir(face[j]); ++j) memberInAir_[face[j]] = 1;
      }
    }
    airFoundThisStep_ = true;
  }
  for (std::size_t m = 0; m < members_.size(); ++m)
    if (memberInAir_[m]) memberPressure_[m] = 0.0;
  return memberPressure_;
}

Eigen::VectorXd ElasticPlate::pressureLoad(const particles::ParticleSet& set,
                                           const std::vector<std::uint8_t>& wet) {
  return pressureLoad(set, memberPressures(set, wet));
}

Eigen::VectorXd ElasticPlate::pressureLoad(const particles::ParticleSet& set,
                                           const std::vector<double>& memberPressure) {
  setPointLoads(set, memberPressure, false);
  return model_.loadFromPointPressures(loadArc_, loadQ_, loadDs_) + weightLoad_;
}

Eigen::VectorXd ElasticPlate::predictor(double dt) const {
  const auto& st = committed();
  return st.displacement + dt * st.velocity + 0.5 * dt * dt * st.acceleration;
}

void ElasticPlate::setTrial(const Eigen::VectorXd& displacement, double dt) {
  const auto& st = committed();
  const double beta = corotational_ ? corotationalHht_->beta() : integrator_.beta();
  const double gamma = corotational_ ? corotationalHht_->gamma() : integrator_.gamma();
  trialDisplacement_ = displacement;
  trialVelocity_ = gamma / (beta * dt) * (displacement - st.displacement) +
                   (1.0 - gamma / beta) * st.velocity + dt * (1.0 - gamma / (2.0 * beta)) * st.acceleration;
}

void ElasticPlate::holdStill() {
  trialDisplacement_ = committed().displacement;
  trialVelocity_ = Eigen::VectorXd::Zero(dofCount());
}

void ElasticPlate::startInEquilibrium(const particles::ParticleSet& set, const std::vector<std::uint8_t>& wet) {
  const Eigen::VectorXd rest = Eigen::VectorXd::Zero(dofCount());
  if (corotational_) {
    // The follower load turns with the plate: Newton's method from u = 0 in load increments.
    constexpr int kLoadSteps = 10;
    setFollowerLoad(set, memberPressures(set, wet));
    trialDisplacement_ = corotational_->solveStatic(deadLoad_, follower_, kLoadSteps);
    corotationalHht_->initialise(trialDisplacement_, rest, deadLoad_, follower_);
  } else {
    oldLoad_ = newLoad_ = pressureLoad(set, wet);
    trialDisplacement_ = model_.solveStatic(oldLoad_);
    integrator_.initialise(trialDisplacement_, rest, oldLoad_);
  }
  trialVelocity_ = rest;
  airFoundThisStep_ = false;  // the first step finds its own water line
}

Eigen::VectorXd ElasticPlate::structureStep(const particles::ParticleSet& set,
                                            const std::vector<std::uint8_t>& wet, double dt) {
  if (corotational_) {
    setFollowerLoad(set, memberPressures(set, wet));
    const beam::BeamState& next = corotationalHht_->step(dt, deadLoad_, follower_);
    trialDisplacement_ = next.displacement;
    trialVelocity_ = next.velocity;
    return trialDisplacement_;
  }
  newLoad_ = pressureLoad(set, wet);
  const beam::BeamState next = integrator_.step(dt, newLoad_, oldLoad_);
  trialDisplacement_ = next.displacement;
  trialVelocity_ = next.velocity;
  return trialDisplacement_;
}

void ElasticPlate::move(double, double, const particles::ParticleSet&, std::vector<Vec2>& position,
                        std::vector<Vec2>& velocity, std::vector<Vec2>& normal) {
  if (corotational_) {
    moveCorotational(position, velocity, normal);
    return;
  }
  for (std::size_t m = 0; m < members_.size(); ++m) {
    const std::size_t i = members_[m];
    const double s = std::clamp(arc_[m], 0.0, config_.length);
    const double w = model_.deflectionAt(trialDisplacement_, s);
    position[i] = config_.base + arc_[m] * tangent_ + (offset_[m] + w) * lateral_;
    velocity[i] = model_.velocityAt(trialVelocity_, s) * lateral_;
    normal[i] = rotated(referenceNormal_[m], std::atan(model_.rotationAt(trialDisplacement_, s)));
  }
}

void ElasticPlate::moveCorotational(std::vector<Vec2>& position, std::vector<Vec2>& velocity,
                                    std::vector<Vec2>& normal) const {
  const beam::CorotationalBeam& beam = *corotational_;
  for (std::size_t m = 0; m < members_.size(); ++m) {
    const std::size_t i = members_[m];
    const double s = std::clamp(arc_[m], 0.0, config_.length);
    const double beyond = arc_[m] - s;  // particles past an end continue along the end tangent
    const double angle = beam.rotationAt(trialDisplacement_, s);
    const double rate = beam.angularVelocityAt(trialDisplacement_, trialVelocity_, s);
    const Vec2 t(std::cos(angle), std::sin(angle)), n(-t.y(), t.x());  // deformed, beam frame
    const Vec2 local = beam.positionAt(trialDisplacement_, s) + beyond * t + offset_[m] * n;
    const Vec2 localVelocity =
        beam.velocityAt(trialDisplacement_, trialVelocity_, s) + rate * (beyond * n - offset_[m] * t);
    position[i] = config_.base + toGlobal(local);
    velocity[i] = toGlobal(localVelocity);
    normal[i] = rotated(referenceNormal_[m], angle);
  }
}

void ElasticPlate::accept() {
  airFoundThisStep_ = false;
  if (corotational_) {
    corotationalHht_->commit();
    return;
  }
  integrator_.commit();
  oldLoad_ = newLoad_;
}

double ElasticPlate::deflectionAt(double s) const {
  if (corotational_) return displacementAt(s).dot(lateral_);
  return model_.deflectionAt(integrator_.state().displacement, std::clamp(s, 0.0, config_.length));
}

Vec2 ElasticPlate::displacementAt(double s) const {
  const double clamped = std::clamp(s, 0.0, config_.length);
  if (!corotational_) return model_.deflectionAt(integrator_.state().displacement, clamped) * lateral_;
  return toGlobal(corotational_->displacementAt(corotationalHht_->state().displacement, clamped));
}

std::string ElasticPlate::writeCorotationalVtp(const std::filesystem::path& dir,
                                               io::vtk::Format format) const {
  const beam::CorotationalBeam& beam = *corotational_;
  const auto& st = corotationalHht_->state();
  const int samples = 4 * beam.elementCount();
  io::vtk::PolyData data;
  std::vector<double> deflection, moment, rotation, load;
  std::vector<Vec2> displacement, velocity;
  std::vector<std::int64_t> line;
  for (int k = 0; k <= samples; ++k) {
    const double s = config_.length * k / samples;
    const Vec2 d = toGlobal(beam.displacementAt(st.displacement, s));
    data.points.push_back(config_.base + s * tangent_ + d);
    displacement.push_back(d);
    deflection.push_back(d.dot(lateral_));
    velocity.push_back(toGlobal(beam.velocityAt(st.displacement, st.velocity, s)));
    moment.push_back(beam.bendingMomentAt(st.displacement, s));
    rotation.push_back(beam.rotationAt(st.displacement, s));
    load.push_back(distributedLoadAt(s));
    line.push_back(k);
  }
  data.scalars["deflection"] = deflection;
  data.scalars["bendingMoment"] = moment;
  data.scalars["load"] = load;
  data.scalars["rotation"] = rotation;
  data.vectors["displacement"] = displacement;
  data.vectors["velocity"] = velocity;
  data.lines.push_back(line);
  const std::string name = "structure_" + config_.name + ".vtp";
  io::vtk::writeVtp(dir / name, data, format);
  return name;
}

std::string ElasticPlate::writeVtp(const std::filesystem::path& dir, io::vtk::Format format) const {
  if (corotational_) return writeCorotationalVtp(dir, format);
  const auto& st = integrator_.state();
  const int samples = 4 * model_.elementCount();
  io::vtk::PolyData data;
  std::vector<double> deflection, speed, moment, load;
  std::vector<std::int64_t> line;
  for (int k = 0; k <= samples; ++k) {
    const double s = config_.length * k / samples;
    const double w = model_.deflectionAt(st.displacement, s);
    data.points.push_back(config_.base + s * tangent_ + w * lateral_);
    deflection.push_back(w);
    speed.push_back(model_.velocityAt(st.velocity, s));
    moment.push_back(model_.bendingMomentAt(st.displacement, s));
    load.push_back(distributedLoadAt(s));
    line.push_back(k);
  }
  data.scalars["deflection"] = deflection;
  data.scalars["velocity"] = speed;
  data.scalars["bendingMoment"] = moment;
  data.scalars["load"] = load;
  data.lines.push_back(line);
  const std::string name = "structure_" + config_.name + ".vtp";
  io::vtk::writeVtp(dir / name, data, format);
  return name;
}

void ElasticPlate::writeState(io::Dictionary& state) const {
  if (corotational_) {
    state.setValue(key("corotationalState"), io::exactNumberListText(corotationalHht_->stateVector()));
  } else {
    state.setValue(key("beamState"), io::exactNumberListText(integrator_.stateVector()));
    state.setValue(key("load"), io::exactNumberListText(toStd(oldLoad_)));
  }
  state.setValue(key("arc"), io::exactNumberListText(arc_));
  state.setValue(key("offset"), io::exactNumberListText(offset_));
  state.setValue(key("referencePressure"), io::exactNumberListText(referencePressure_));
  std::vector<double> normals;
  for (const Vec2& n : referenceNormal_) normals.insert(normals.end(), {n.x(), n.y()});
  state.setValue(key("referenceNormal"), io::exactNumberListText(normals));
}

void ElasticPlate::readState(const io::Dictionary& state) {
  const std::size_t n = members_.size();
  if (corotational_) {
    corotationalHht_->setStateVector(
        readNumbers(state, key("corotationalState"), 4 * static_cast<std::size_t>(dofCount())));
  } else {
    integrator_.setStateVector(
        readNumbers(state, key("beamState"), 3 * static_cast<std::size_t>(dofCount())));
    oldLoad_ = newLoad_ = toVector(readNumbers(state, key("load"), static_cast<std::size_t>(dofCount())));
  }
  arc_ = readNumbers(state, key("arc"), n);
  offset_ = readNumbers(state, key("offset"), n);
  referencePressure_ = readNumbers(state, key("referencePressure"), n);
  const auto normals = readNumbers(state, key("referenceNormal"), 2 * n);
  for (std::size_t m = 0; m < n; ++m) referenceNormal_[m] = Vec2(normals[2 * m], normals[2 * m + 1]);
  trialDisplacement_ = committed().displacement;
  trialVelocity_ = committed().velocity;
}

std::string ElasticPlate::report() const {
  std::ostringstream s;
  s.precision(5);
  if (corotational_) {
    const Vec2 tip = displacementAt(config_.length);
    s << "plate '" << config_.name << "' (corotational): tip displacement (" << tip.x() << " " << tip.y()
      << ") m, " << corotationalHht_->lastIterations() << " Newton iterations in the last step";
    return s.str();
  }
  s << "plate '" << config_.name << "': w(L/2) = " << deflectionAt(0.5 * config_.length)
    << " m, w(L) = " << deflectionAt(config_.length) << " m";
  return s.str();
}

}  // namespace mlpgr::fsi
