#include "solvers/Forces.hpp"

#include <algorithm>

#include "core/Error.hpp"
#include "solvers/Sampling.hpp"

namespace mlpgr::solvers {

namespace {
const io::DictSchema& forcesSchema() {
  static const io::DictSchema schema = [] {
    io::DictSchema s;
    s.name = "functionObject::forces";
    s.doc =
        "Pressure force and moment per unit width of the fluid on patches, in "
        "postProcessing/<name>/<startTime>/forces.dat.";
    s.keys = {functionObjectTypeKey(),
              io::stringKey("patch", "\"\"", "One patch to integrate over (or use patches)."),
              io::typedKey("patches", io::KeyType::WordList, "()", "", "Patches to integrate over (summed)."),
              io::vectorKey("CofR", "(0 0)", "m", "Centre of rotation of the moment (x z)."),
              io::scalarKey("pRef", "0", "Pa", "Reference pressure subtracted from the particle pressures.")};
    for (auto& key : sampleControlKeys()) s.keys.push_back(std::move(key));
    return s;
  }();
  return schema;
}

/// `patch` and `patches` together, each name once; an error when neither names a patch.
std::vector<std::string> readPatchNames(io::DictReader& reader, std::string& single) {
  std::vector<std::string> names;
  single = reader.string("patch");
  if (!single.empty()) names.push_back(single);
  for (const auto& name : reader.wordList("patches"))
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  if (names.empty())
    reader.error("patches", "no patch given; expected 'patch <name>;' or 'patches (<name> ...);'");
  return names;
}

std::vector<int> resolvePatches(const particles::ParticleSet& set, const std::vector<std::string>& names,
                                std::string* problem) {
  std::vector<int> indices;
  for (const auto& name : names) {
    std::string message;
    const int index = findPatchOrExplain(set, name, &message);
    if (index < 0 && problem && problem->empty()) *problem = message;
    if (index >= 0) indices.push_back(index);
  }
  return indices;
}

std::vector<std::string> header(const std::string& name, const std::vector<std::string>& patches,
                                const Vec2& cofR, double pRef, double ds) {
  std::string list;
  for (const auto& p : patches) list += (list.empty() ? "" : " ") + p;
  return {"forces '" + name + "': pressure force and moment per unit width of the fluid on patches (" + list +
              ")",
          "F = sum (p - pRef) n ds over the patches' boundary particles, n outward from the fluid; "
          "My = sum (z - cz) Fx - (x - cx) Fz",
          "CofR " + formatPoint(cofR.x(), cofR.y()) + " m  pRef " + formatNumber(pRef) + " Pa  ds " +
              formatNumber(ds) + " m",
          "Time[s]  Fx[N/m]  Fz[N/m]  My[N*m/m]"};
}
}  // namespace

Forces::Forces(std::string name, io::DictReader& reader, const FunctionObjectContext& context)
    : SamplingFunctionObject(std::move(name), reader, context) {
  std::string single;
  patchNames_ = readPatchNames(reader, single);
  centreOfRotation_ = reader.vector("CofR");
  pRef_ = reader.scalar("pRef");
  bool allFound = true;
  if (const auto* set = particles()) {
    for (const auto& patch : patchNames_) {
      std::string message;
      if (findPatchOrExplain(*set, patch, &message) >= 0) continue;
      reader.error(patch == single ? "patch" : "patches", message);
      allFound = false;
    }
  }
  initialise({{"forces.dat", header(this->name(), patchNames_, centreOfRotation_, pRef_, spacing())}},
             allFound && !patchNames_.empty());
}

std::vector<std::vector<double>> Forces::sample(const particles::ParticleSet& set, double dx) const {
  std::string problem;
  const auto indices = resolvePatches(set, patchNames_, &problem);
  if (!problem.empty()) throw InputError("function object '" + name() + "': " + problem);
  const PatchLoad load = patchLoad(set, indices, dx, centreOfRotation_, pRef_);
  return {{load.force.x(), load.force.y(), load.moment}};
}

FunctionObjectType forcesType() {
  FunctionObjectType type;
  type.type = "forces";
  type.schema = &forcesSchema();
  type.create = [](const std::string& name, io::DictReader& reader, const FunctionObjectContext& context) {
    return std::make_unique<Forces>(name, reader, context);
  };
  return type;
}

}  // namespace mlpgr::solvers
