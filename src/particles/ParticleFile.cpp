#include "particles/ParticleFile.hpp"

#include <sstream>

#include "core/Error.hpp"

namespace mlpgr::particles {

namespace {

std::string joinPatchField(const std::vector<Patch>& patches, bool kinds) {
  std::string out;
  for (const Patch& p : patches) {
    if (!out.empty()) out += ' ';
    out += kinds ? kindName(p.kind) : p.name;
  }
  return out;
}

std::vector<std::string> splitWords(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

Kind kindFromName(const std::string& name, const std::string& source) {
  for (Kind k : {Kind::Inner, Kind::FreeSurface, Kind::Wall, Kind::Dummy, Kind::Paddle, Kind::Structure})
    if (name == kindName(k)) return k;
  throw IoError(source + ": unknown patch kind '" + name + "'");
}

template <class T>
const std::vector<T>& requireField(const std::map<std::string, std::vector<T>>& fields,
                                   const std::string& name, std::size_t n, const std::string& source) {
  auto it = fields.find(name);
  if (it == fields.end()) throw IoError(source + ": particle field '" + name + "' is missing");
  if (it->second.size() != n)
    throw IoError(source + ": particle field '" + name + "' has " + std::to_string(it->second.size()) +
                  " values for " + std::to_string(n) + " particles");
  return it->second;
}

}  // namespace

io::vtk::PolyData toPolyData(const ParticleSet& set, const ParticleFileHeader& header) {
  io::vtk::PolyData data;
  const std::size_t n = set.size();
  data.points = set.position;
  data.vectors["U"] = set.velocity;
  data.vectors["normal"] = set.normal;
  data.scalars["p"] = set.pressure;
  auto& kind = data.integers["kind"];
  kind.resize(n);
  for (std::size_t i = 0; i < n; ++i) kind[i] = static_cast<std::int64_t>(set.kind[i]);
  data.integers["id"] = set.id;
  auto& patch = data.integers["patch"];
  patch.assign(set.patch.begin(), set.patch.end());
  data.integers["parent"] = set.parent;
  data.fieldData["time"] = header.time;
  data.fieldData["spacing"] = header.spacing;
  data.fieldStrings["patchNames"] = joinPatchField(set.patches, false);
  data.fieldStrings["patchKinds"] = joinPatchField(set.patches, true);
  return data;
}

ParticleSet fromPolyData(const io::vtk::PolyData& data, ParticleFileHeader& header,
                         const std::string& source) {
  ParticleSet set;
  const std::size_t n = data.points.size();
  set.position = data.points;
  set.velocity = requireField(data.vectors, "U", n, source);
  set.normal = requireField(data.vectors, "normal", n, source);
  set.pressure = requireField(data.scalars, "p", n, source);
  const auto& kind = requireField(data.integers, "kind", n, source);
  set.kind.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (kind[i] < 0 || kind[i] > static_cast<std::int64_t>(Kind::Structure))
      throw IoError(source + ": particle " + std::to_string(i) + " has invalid kind " +
                    std::to_string(kind[i]));
    set.kind[i] = static_cast<Kind>(kind[i]);
  }
  set.id = requireField(data.integers, "id", n, source);
  const auto& patch = requireField(data.integers, "patch", n, source);
  set.patch.assign(patch.begin(), patch.end());
  set.parent = requireField(data.integers, "parent", n, source);
  auto fd = [&](const char* key) {
    auto it = data.fieldData.find(key);
    if (it == data.fieldData.end())
      throw IoError(source + ": field data '" + std::string(key) + "' is missing");
    return it->second;
  };
  header.time = fd("time");
  header.spacing = fd("spacing");
  auto str = [&](const char* key) {
    auto it = data.fieldStrings.find(key);
    return it == data.fieldStrings.end() ? std::string() : it->second;
  };
  const auto names = splitWords(str("patchNames"));
  const auto kinds = splitWords(str("patchKinds"));
  if (names.size() != kinds.size()) throw IoError(source + ": patchNames and patchKinds differ in length");
  for (std::size_t p = 0; p < names.size(); ++p)
    set.patches.push_back({names[p], kindFromName(kinds[p], source)});
  for (std::size_t i = 0; i < n; ++i)
    if (set.patch[i] >= static_cast<std::int32_t>(set.patches.size()))
      throw IoError(source + ": particle " + std::to_string(i) + " refers to patch " +
                    std::to_string(set.patch[i]) + " of " + std::to_string(set.patches.size()));
  return set;
}

void writeParticleFile(const std::filesystem::path& file, const ParticleSet& set,
                       const ParticleFileHeader& header, io::vtk::Format format) {
  io::vtk::writeVtp(file, toPolyData(set, header), format);
}

ParticleSet readParticleFile(const std::filesystem::path& file, ParticleFileHeader& header) {
  return fromPolyData(io::vtk::readVtp(file), header, file.string());
}

}  // namespace mlpgr::particles
