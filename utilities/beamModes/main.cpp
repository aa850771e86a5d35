// beamModes: dry natural frequencies of every plate of constant/structureProperties, with the
// analytic Euler-Bernoulli values beside them for clamped-free plates, and on request the static
// deflection under still water to a given level (beam/StillWaterStatics: the quasi-static bound of a
// fluid-structure case).
#include <boost/program_options.hpp>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "beam/BeamConfig.hpp"
#include "beam/StillWaterStatics.hpp"
#include "core/Error.hpp"
#include "mlpgr/FluidConfig.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using mlpgr::beam::BeamModel;
using mlpgr::beam::PlateConfig;
using mlpgr::beam::SupportType;
using mlpgr::Vec2;

namespace {

const char* const usage =
    "Usage: beamModes [-case DIR] [-modes N] [-spacing DX]\n"
    "                 [-waterLevel Z [-waterSide SIDE] [-otherSideLevel Z2]] [-help]\n"
    "Prints, for each plate of DIR/constant/structureProperties, the bending stiffness EI, the mass\n"
    "per length m, the element count and the first N dry natural frequencies [Hz] of the beam model;\n"
    "for clamped-free plates also the analytic Euler-Bernoulli values (beta_n L = 1.8751, 4.6941, ...).\n"
    "  -case DIR     case directory (default: the current directory)\n"
    "  -modes N      number of modes (default 5)\n"
    "  -spacing DX   particle spacing [m] for plates with 'elements 0' (default: dx of\n"
    "                DIR/system/seedParticlesDict)\n"
    "  -waterLevel Z also the static deflection of each plate under still water up to z = Z [m] on\n"
    "                one face (rho and g of DIR/constant/physicalProperties, the plate's weight, its\n"
    "                theory: linear, or corotational with the pressure at the deflected depth)\n"
    "  -waterSide S  the face the water is on: negative (default) or positive, relative to the plate's\n"
    "                normal e_n = direction turned +90 degrees\n"
    "  -otherSideLevel Z2  water on the other face too, up to z = Z2 [m] (plates with faces both)\n"
    "  -help         print this help\n";

/// The n-th root (n >= 1) of cos(x) cosh(x) = -1, i.e. of cos(x) + 1/cosh(x) = 0, by bisection near
/// (n - 1/2) pi: beta_n L of a clamped-free Euler-Bernoulli beam.
double clampedFreeBetaL(int n) {
  const auto f = [](double x) { return std::cos(x) + 1.0 / std::cosh(x); };
  double lo = (n - 0.5) * mlpgr::pi - 0.4;
  double hi = (n - 0.5) * mlpgr::pi + 0.4;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(lo) * f(mid) <= 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

/// A single clamp at one end (free supports aside): the classic cantilever.
bool isClampedFree(const BeamModel& beam) {
  int clampedAtEnd = 0;
  for (const auto& s : beam.supports()) {
    if (s.type == SupportType::Free) continue;
    const int node = beam.nearestNode(s.position);
    if (s.type != SupportType::Clamped || (node != 0 && node != beam.elementCount())) return false;
    ++clampedAtEnd;
  }
  return clampedAtEnd == 1;
}

/// dx of system/seedParticlesDict, or 0 when there is none.
double caseSpacing(const fs::path& caseDir) {
  const fs::path file = caseDir / "system" / "seedParticlesDict";
  if (!fs::exists(file)) return 0.0;
  const auto dict = mlpgr::io::Dictionary::fromFile(file);
  const auto* entry = dict.findEntry("dx");
  if (entry == nullptr || entry->tokens.size() != 1 || !entry->tokens.front().isNumber()) return 0.0;
  return entry->tokens.front().asNumber();
}

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char buffer[160];
  std::snprintf(buffer, sizeof(buffer), pattern, a, b, c);
  return buffer;
}

void printPlate(const PlateConfig& plate, double spacing, int modeCount) {
  const BeamModel beam = mlpgr::beam::makeBeamModel(plate, spacing);
  std::cout << "plate " << plate.name << " (patch " << plate.patch << ", stiffness "
            << mlpgr::beam::stiffnessModelName(plate.stiffness) << ")\n"
            << format("  length %g m, thickness %g m\n", plate.length, plate.thickness)
            << format("  EI = %.6g N m per metre width\n", beam.bendingStiffness())
            << format("  m  = %.6g kg/m^2 (mass per length per metre width)\n", beam.massPerLength())
            << "  elements " << beam.elementCount() << ", free dofs " << beam.freeDofCount()
            << "\n  supports:";
  const char* separator = " ";
  for (const auto& s : beam.supports()) {
    std::cout << separator << mlpgr::beam::supportTypeName(s.type) << format(" at %g m", s.position)
              << format(" (acts at the node at %g m)", beam.nodePosition(beam.nearestNode(s.position)));
    separator = ", ";
  }
  std::cout << "\n";
  const auto frequencies = beam.naturalFrequencies(modeCount);
  const bool analytic = isClampedFree(beam);
  std::cout << (analytic
                    ? "  mode   f [Hz]          analytic clamped-free f [Hz]         relative difference\n"
                    : "  mode   f [Hz]\n");
  const double scale = std::sqrt(beam.bendingStiffness() / beam.massPerLength()) /
                       (2.0 * mlpgr::pi * plate.length * plate.length);
  for (std::size_t i = 0; i < frequencies.size(); ++i) {
    std::cout << format("  %4.0f   %-14.8g", static_cast<double>(i + 1), frequencies[i]);
    if (analytic) {
      const double betaL = clampedFreeBetaL(static_cast<int>(i + 1));
      const double exact = betaL * betaL * scale;
      std::cout << format("  %-14.8g (beta L = %.6f)", exact, betaL)
                << format("   %.3e", (frequencies[i] - exact) / exact);
    }
    std::cout << "\n";
  }
}

/// Still water on one face (and optionally on the other), or none (no -waterLevel).
struct WaterRequest {
  bool given = false;
  double level = 0.0;
  bool onPositiveSide = false;
  std::optional<double> otherSideLevel;
};

/// The plate's static deflection under the still water: about ten rows of s, displacement, net load.
void printStillWaterDeflection(const PlateConfig& plate, double spacing,
                               const mlpgr::beam::StillWater& water) {
  const auto d = mlpgr::beam::deflectionUnderStillWater(plate, spacing, water);
  std::cout << format("  still water to z = %g m on the ", water.level)
            << (water.onPositiveSide ? "+e_n" : "-e_n") << " face";
  if (water.otherSideLevel) std::cout << format(" and to z = %g m on the other", *water.otherSideLevel);
  std::cout << format(" (rho %g kg/m^3, |g| %g m/s^2), ", water.density, water.gravity.norm())
            << mlpgr::beam::beamTheoryName(plate.theory) << " theory, " << d.passes
            << (d.passes == 1 ? " pass" : " passes") << ":\n"
            << "    s [m]        dx [m]         dz [m]         net p along e_n [Pa]\n";
  const std::size_t last = d.arc.size() - 1;
  const std::size_t stride = std::max<std::size_t>(1, (last + 9) / 10);
  const auto printRow = [&](std::size_t i) {
    const Vec2 u = d.displacement[i] + Vec2(0.0, 0.0);  // + 0: no "-0" printed
    std::cout << format("    %-12.6g %-14.6e ", d.arc[i], u.x())
              << format("%-14.6e %.6g\n", u.y(), d.netLoad[i]);
  };
  for (std::size_t i = 0; i < last; i += stride) printRow(i);
  printRow(last);
}

mlpgr::beam::StillWater stillWater(const fs::path& caseDir, const WaterRequest& request) {
  mlpgr::io::Diagnostics diagnostics;
  std::vector<mlpgr::io::EffectiveSetting> settings;
  std::vector<std::shared_ptr<mlpgr::io::Dictionary>> dictionaries;
  const auto fluid = mlpgr::method::readFluidConfig(caseDir, diagnostics, settings, dictionaries);
  diagnostics.throwIfErrors();
  mlpgr::beam::StillWater water;
  water.level = request.level;
  water.density = fluid.physical.rho;
  water.gravity = fluid.physical.g;
  water.onPositiveSide = request.onPositiveSide;
  water.otherSideLevel = request.otherSideLevel;
  return water;
}

int run(const fs::path& caseDir, int modeCount, double spacing, const WaterRequest& water) {
  if (!fs::is_directory(caseDir))
    throw mlpgr::InputError("case directory " + caseDir.string() + " not found");
  if (!fs::exists(caseDir / "constant" / "structureProperties")) {
    throw mlpgr::InputError((caseDir / "constant" / "structureProperties").string() +
                            " not found: the case has no elastic plates");
  }
  mlpgr::io::Diagnostics diagnostics;
  std::vector<mlpgr::io::EffectiveSetting> settings;
  std::vector<std::shared_ptr<mlpgr::io::Dictionary>> dictionaries;
  const auto config = mlpgr::beam::readStructureProperties(caseDir, diagnostics, settings, dictionaries);
  diagnostics.throwIfErrors();
  if (spacing <= 0.0) spacing = caseSpacing(caseDir);
  const std::optional<mlpgr::beam::StillWater> still =
      water.given ? std::optional(stillWater(caseDir, water)) : std::nullopt;
  for (const auto& plate : config.plates) {
    printPlate(plate, spacing, modeCount);
    if (still) printStillWaterDeflection(plate, spacing, *still);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  po::options_description options("beamModes options");
  options.add_options()("help", "print this help and exit")(
      "case", po::value<std::string>()->default_value("."), "case directory")(
      "modes", po::value<int>()->default_value(5), "number of modes")(
      "spacing", po::value<double>()->default_value(0.0), "particle spacing [m]")(
      "waterLevel", po::value<double>(), "still-water level z [m]")(
      "waterSide", po::value<std::string>()->default_value("negative"), "negative or positive (e_n)")(
      "otherSideLevel", po::value<double>(), "still-water level on the other face z [m]");
  po::variables_map args;
  try {
    const int style = po::command_line_style::unix_style | po::command_line_style::allow_long_disguise;
    po::store(po::command_line_parser(argc, argv).options(options).style(style).run(), args);
    po::notify(args);
  } catch (const po::error& e) {
    std::cerr << "beamModes: " << e.what() << "\n" << usage;
    return 1;
  }
  if (args.count("help")) {
    std::cout << usage;
    return 0;
  }
  const int modes = args["modes"].as<int>();
  if (modes < 1) {
    std::cerr << "beamModes: -modes must be >= 1, got " << modes << "\n" << usage;
    return 1;
  }
  WaterRequest water;
  water.given = args.count("waterLevel") > 0;
  if (water.given) water.level = args["waterLevel"].as<double>();
  const std::string side = args["waterSide"].as<std::string>();
  if (side != "negative" && side != "positive") {
    std::cerr << "beamModes: -waterSide must be negative or positive, got '" << side << "'\n" << usage;
    return 1;
  }
  water.onPositiveSide = side == "positive";
  if (args.count("otherSideLevel")) {
    if (!water.given) {
      std::cerr << "beamModes: -otherSideLevel needs -waterLevel\n" << usage;
      return 1;
    }
    water.otherSideLevel = args["otherSideLevel"].as<double>();
  }
  try {
    return run(args["case"].as<std::string>(), modes, args["spacing"].as<double>(), water);
  } catch (const std::exception& e) {
    std::cerr << "beamModes: error:\n" << e.what() << "\n";
    return 1;
  }
}
