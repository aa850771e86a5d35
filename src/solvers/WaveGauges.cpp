#include "solvers/WaveGauges.hpp"

#include "solvers/Sampling.hpp"

namespace mlpgr::solvers {

namespace {
const io::DictSchema& waveGaugesSchema() {
  static const io::DictSchema schema = [] {
    io::DictSchema s;
    s.name = "functionObject::waveGauges";
    s.doc =
        "Free-surface elevation at vertical gauge lines, in postProcessing/<name>/<startTime>/"
        "surfaceElevation.dat.";
    s.keys = {
        functionObjectTypeKey(),
        io::typedKey("positions", io::KeyType::ScalarList, std::nullopt, "m",
                     "x of the vertical gauge lines."),
        io::scalarKey("halfWidth", "0", "m",
                      "Half width of the window around each gauge line; 0: one particle spacing dx.", 0.0)};
    for (auto& key : sampleControlKeys()) s.keys.push_back(std::move(key));
    return s;
  }();
  return schema;
}

std::vector<std::string> header(const std::string& name, const std::vector<double>& positions,
                                double halfWidth) {
  std::vector<std::string> lines{
      "waveGauges '" + name + "': free-surface elevation z [m] at vertical gauge lines",
      "z: linear in x between the topmost free-surface particles left and right of the line within "
      "halfWidth (2 halfWidth if none; the topmost fluid particle if none is flagged); nan: no fluid",
      "halfWidth " + formatNumber(halfWidth) + " m"};
  std::string columns = "Time[s]";
  for (std::size_t g = 0; g < positions.size(); ++g) {
    lines.push_back("gauge " + std::to_string(g) + "  x = " + formatNumber(positions[g]) + " m");
    columns += "  gauge" + std::to_string(g) + "[m]";
  }
  lines.push_back(columns);
  return lines;
}
}  // namespace

WaveGauges::WaveGauges(std::string name, io::DictReader& reader, const FunctionObjectContext& context)
    : SamplingFunctionObject(std::move(name), reader, context) {
  positions_ = reader.scalarList("positions");
  if (positions_.empty() && reader.found("positions"))
    reader.error("positions",
                 "no gauge positions given; expected the x of at least one gauge, e.g. (1 2.5) [m]");
  const double given = reader.scalar("halfWidth");
  halfWidth_ = given > 0.0 ? given : gaugeHalfWidthFactor * spacing();
  if (const auto* set = particles()) {
    const BoundingBox box = boundingBox(*set);
    for (double x : positions_)
      if (!box.containsX(x))
        reader.diagnostics().warning(reader.positionOf("positions"),
                                     "waveGauges '" + this->name() + "': gauge x = " + formatNumber(x) +
                                         " m is outside the particles' " + "x range [" +
                                         formatNumber(box.lower.x()) + ", " + formatNumber(box.upper.x()) +
                                         "] m");
  }
  initialise({{"surfaceElevation.dat", header(this->name(), positions_, halfWidth_)}});
}

std::vector<std::vector<double>> WaveGauges::sample(const particles::ParticleSet& set, double dx) const {
  const double w = halfWidth_ > 0.0 ? halfWidth_ : gaugeHalfWidthFactor * dx;
  return {surfaceElevations(set, positions_, w, SideTops::SurfaceFirst)};
}

FunctionObjectType waveGaugesType() {
  FunctionObjectType type;
  type.type = "waveGauges";
  type.schema = &waveGaugesSchema();
  type.create = [](const std::string& name, io::DictReader& reader, const FunctionObjectContext& context) {
    return std::make_unique<WaveGauges>(name, reader, context);
  };
  return type;
}

}  // namespace mlpgr::solvers
