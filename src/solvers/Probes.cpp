#include "solvers/Probes.hpp"

#include <algorithm>

#include "solvers/Sampling.hpp"

namespace mlpgr::solvers {

namespace {
const std::vector<std::string>& knownFields() {
  static const std::vector<std::string> fields{"p", "U"};
  return fields;
}

const io::DictSchema& probesSchema() {
  static const io::DictSchema schema = [] {
    io::DictSchema s;
    s.name = "functionObject::probes";
    s.doc =
        "Pressure and velocity interpolated at points, in postProcessing/<name>/<startTime>/p.dat and U.dat.";
    s.keys = {
        functionObjectTypeKey(),
        io::typedKey("probeLocations", io::KeyType::VectorList, std::nullopt, "m",
                     "The probe points ((x z) ...)."),
        io::typedKey("fields", io::KeyType::WordList, "(p U)", "", "Fields to sample: p [Pa], U [m/s]."),
        io::scalarKey("radius", "0", "m", "Support radius of the interpolation; 0: 2.1 particle spacings dx.",
                      0.0)};
    for (auto& key : sampleControlKeys()) s.keys.push_back(std::move(key));
    return s;
  }();
  return schema;
}

std::vector<std::string> validFields(io::DictReader& reader) {
  std::vector<std::string> fields;
  for (const auto& field : reader.wordList("fields")) {
    if (std::find(knownFields().begin(), knownFields().end(), field) == knownFields().end()) {
      std::string message = "unknown field '" + field + "'; valid fields: p, U";
      if (const std::string near = io::nearestKey(field, knownFields()); !near.empty())
        message += "; did you mean '" + near + "'?";
      reader.error("fields", message);
      continue;
    }
    if (std::find(fields.begin(), fields.end(), field) == fields.end()) fields.push_back(field);
  }
  if (fields.empty() && reader.found("fields"))
    reader.error("fields", "no fields given; expected (p), (U) or (p U)");
  return fields;
}

std::vector<std::string> locationLines(const std::vector<Vec2>& locations) {
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < locations.size(); ++i)
    lines.push_back("probe " + std::to_string(i) + "  " + formatPoint(locations[i].x(), locations[i].y()) +
                    " m");
  return lines;
}

SampleFileSpec fileFor(const std::string& field, const std::string& name, const std::vector<Vec2>& locations,
                       double radius) {
  const bool pressure = field == "p";
  SampleFileSpec spec{
      field + ".dat",
      {"probes '" + name +
           "': " + (pressure ? std::string("pressure p [Pa]") : std::string("velocity U = (Ux, Uz) [m/s]")) +
           " at points",
       "linear MLS of the fluid and boundary particles (not Dummy) with the quartic spline over "
       "radius " +
           formatNumber(radius) +
           " m (Shepard where the fit is singular); nan: no particle "
           "within the radius"}};
  for (auto& line : locationLines(locations)) spec.header.push_back(std::move(line));
  std::string columns = "Time[s]";
  for (std::size_t i = 0; i < locations.size(); ++i) {
    const std::string n = std::to_string(i);
    columns += pressure ? "  p" + n + "[Pa]" : "  Ux" + n + "[m/s]  Uz" + n + "[m/s]";
  }
  spec.header.push_back(columns);
  return spec;
}
}  // namespace

Probes::Probes(std::string name, io::DictReader& reader, const FunctionObjectContext& context)
    : SamplingFunctionObject(std::move(name), reader, context) {
  locations_ = reader.vectorList("probeLocations");
  if (locations_.empty() && reader.found("probeLocations"))
    reader.error("probeLocations",
                 "no probe locations given; expected at least one point, e.g. ((1 0.5)) [m]");
  fields_ = validFields(reader);
  radius_ = reader.scalar("radius");
  if (const auto* set = particles()) {
    const BoundingBox box = boundingBox(*set);
    for (const Vec2& point : locations_)
      if (!box.contains(point))
        reader.diagnostics().warning(
            reader.positionOf("probeLocations"),
            "probes '" + this->name() + "': probe " + formatPoint(point.x(), point.y()) +
                " m is outside the particles' bounding box " + formatPoint(box.lower.x(), box.lower.y()) +
                " - " + formatPoint(box.upper.x(), box.upper.y()) + " m");
  }
  const double radius = radius_ > 0.0 ? radius_ : probeRadiusFactor * spacing();
  std::vector<SampleFileSpec> specs;
  for (const auto& field : fields_) specs.push_back(fileFor(field, this->name(), locations_, radius));
  initialise(std::move(specs));
}

std::vector<std::vector<double>> Probes::sample(const particles::ParticleSet& set, double dx) const {
  const ProbeSampler sampler(set, radius_ > 0.0 ? radius_ : probeRadiusFactor * dx);
  std::vector<ProbeValue> values;
  values.reserve(locations_.size());
  for (const Vec2& point : locations_) values.push_back(sampler.at(point));
  std::vector<std::vector<double>> rows;
  for (const auto& field : fields_) {
    std::vector<double> row;
    for (const auto& v : values) {
      if (field == "p") {
        row.push_back(v.p);
      } else {
        row.push_back(v.U.x());
        row.push_back(v.U.y());
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

FunctionObjectType probesType() {
  FunctionObjectType type;
  type.type = "probes";
  type.schema = &probesSchema();
  type.create = [](const std::string& name, io::DictReader& reader, const FunctionObjectContext& context) {
    return std::make_unique<Probes>(name, reader, context);
  };
  return type;
}

}  // namespace mlpgr::solvers
