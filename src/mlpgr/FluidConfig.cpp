#include "mlpgr/FluidConfig.hpp"

#include <filesystem>

#include "core/Error.hpp"

namespace mlpgr::method {

using io::KeyType;

const char* updateSchemeName(UpdateScheme s) {
  switch (s) {
    case UpdateScheme::PG: return "PG";
    case UpdateScheme::MPG: return "MPG";
    case UpdateScheme::IMLPG_R: return "IMLPG_R";
  }
  return "?";
}

const io::DictSchema& physicalPropertiesSchema() {
  static const io::DictSchema schema{
      "physicalProperties",
      "constant/physicalProperties",
      "Fluid properties and gravity.",
      {io::scalarKey("rho", "1000", "kg/m^3", "Fluid density", 0.0, 1e6, true),
       io::scalarKey("nu", "0", "m^2/s", "Kinematic viscosity; 0 skips the viscous term (paper cases)", 0.0,
                     1.0),
       io::vectorKey("g", "(0 -9.81)", "m/s^2", "Gravitational acceleration (x z)")}};
  return schema;
}

const io::DictSchema& freeSurfaceSchema() {
  static const io::DictSchema schema{
      "mlpgrSchemes::freeSurface",
      "",
      "Free-surface identification (METHOD.md Sec. 7).",
      {io::wordKey("identification", "everyStep", {"everyStep", "fixed"},
                   "Re-identify surface particles every step (breaking waves) or keep the initial set"),
       io::scalarKey("radius", "2.1", "dx", "Neighbourhood radius for the imbalance test", 1.0, 5.0),
       io::scalarKey("sumThreshold", "0.23", "-",
                     "|sum of unit vectors to neighbours| / count above which a "
                     "particle is a surface candidate",
                     0.0, 1.0),
       io::scalarKey("scanRadius", "1.6", "dx", "Radius of the empty-cone confirmation scan", 0.5, 5.0),
       io::scalarKey("coneHalfAngle", "45", "deg",
                     "Half-angle of the empty cone around the outward direction", 5.0, 89.0),
       io::integerKey("minNeighbours", "7",
                      "Particles with fewer neighbours within radius are always surface (droplets, spray)", 0,
                      100),
       io::boolKey("upwardScan", "no",
                   "Also flag a particle with no neighbour in the cone above it (against gravity): thin "
                   "layers on a sloping bed, whose imbalance points sideways"),
       io::boolKey("ignoreDroplets", "no",
                   "Neighbours that are droplets themselves (fewer than minNeighbours neighbours) do not "
                   "count: a spray particle flying past does not make a surface particle inner")}};
  return schema;
}

const io::DictSchema& mlpgrSchemesSchema() {
  static const io::DictSchema schema{
      "mlpgrSchemes",
      "system/mlpgrSchemes",
      "Discretisation of the IMLPG_R method.",
      {io::wordKey("updateScheme", "IMLPG_R", {"PG", "MPG", "IMLPG_R"},
                   "Velocity and position update (paper Sec. 2.3)"),
       io::wordKey("positionUpdate", "endVelocity", {"endVelocity", "trapezoidal"},
                   "Particle path over a step: endVelocity r + u^{n+1} dt (the paper, first order in dt); "
                   "trapezoidal r + (u^n + u^{n+1}) dt/2 (second order in dt: a solitary wave keeps 2 % more "
                   "height at dx/dt = 5 m/s)"),
       io::wordKey(
           "mlsBasis", "linear", {"linear", "quadratic"},
           "MLS basis of the pressure equation (quadratic: more accurate on a still cloud, unstable in "
           "violent flow)"),
       io::integerKey("circlePoints", "8", "Points K on the Rankine-source circle", 3, 64),
       io::scalarKey("rankineRadius", "0.5", "dx", "Radius R_i of the Rankine-source circle", 0.05, 1.5,
                     true),
       io::scalarKey("mlsSupportLinear", "2.1", "dx", "MLS support radius with the linear basis", 1.2, 5.0),
       io::scalarKey("mlsSupportQuadratic", "2.6", "dx", "MLS support radius with the quadratic basis", 1.5,
                     6.0),
       io::scalarKey("gradientSupport", "2.1", "dx", "SFDI pressure-gradient support radius (Eqs. 15-16)",
                     1.2, 5.0),
       io::scalarKey("interpolationSupport", "2.1", "dx",
                     "IMLPG_R velocity interpolation support (Eqs. 21-23)", 1.2, 5.0),
       io::scalarKey("interpolationAlpha", "2", "-", "alpha of the Gaussian weight (Eq. 21)", 0.1, 10.0),
       io::scalarKey("interpolationSmoothing", "1", "-",
                     "Share of the smoothed IMLPG_R estimate (Eq. 23, 1: the paper); the rest is the Taylor "
                     "step u_I + grad u . (r_hat - r_I), which does not damp waves",
                     0.0, 1.0),
       io::scalarKey(
           "densityWeight", "0", "-",
           "alpha of paper Eq. 9: share of the density-invariance source "
           "(particle compression) in the pressure equation (Ma & Zhou 2009: 0.1-0.2; the paper: 0)",
           0.0, 1.0),
       io::scalarKey(
           "wetRadius", "2", "dx",
           "A boundary particle with a fluid particle this far in front of it "
           "(along its normal, within 0.55 dx across) is wet (Neumann row); dry ones have p = 0 and stay "
           "out of interpolations",
           0.5, 4.0),
       io::scalarKey("wallClearance", "0.5", "dx",
                     "Fluid particles closer to a wall than this are put back "
                     "(0: off)",
                     0.0, 1.0),
       io::scalarKey("minSeparation", "0.5", "dx",
                     "Two fluid particles closer than this are pushed apart to it (a clumped pair makes "
                     "the SFDI gradient singular; 0 disables)",
                     0.0, 0.9),
       io::scalarKey("predictorSeparation", "0", "dx",
                     "Fluid pairs that the predictor brings closer than this (r* = r^n + u* dt) lose the "
                     "approach that does it from u*: an inelastic collision, momentum kept (Lee et al. "
                     "2011); a pair closing in one step gets opposite spurious pressures (0: off)",
                     0.0, 0.9),
       io::scalarKey("cavitationPressure", "-99000", "Pa",
                     "An inner particle whose solved pressure falls below this gauge pressure (water "
                     "at 1 atm cannot go below its vapour pressure: about -99 kPa) becomes a free-surface "
                     "particle (p = 0; for the step, or for good with identification fixed) and the step's "
                     "pressure is solved again; such a value is an ill-supported row, not physics (0: off)",
                     -1e9, 0.0),
       io::scalarKey("particleShifting", "0", "-",
                     "A of the Fickian particle shift dr = -A h |u| dt grad C (Lind et al. 2012), tangential "
                     "at the surface and walls; keeps breaking crests ordered (0: off; Lind et al. use 2)",
                     0.0, 10.0),
       io::scalarKey("domainMargin", "10", "dx",
                     "A particle this far outside the walls' bounding box stops the run", 1.0, 1e6),
       io::typedKey("freeSurface", KeyType::Dict, "{}", "", "Free-surface identification",
                    "mlpgrSchemes::freeSurface")}};
  return schema;
}

const io::DictSchema& mlpgrSolutionSchema() {
  static const io::DictSchema schema{
      "mlpgrSolution",
      "system/mlpgrSolution",
      "Linear solver of the pressure equation (paper Eq. 14).",
      {io::wordKey("pressureSolver", "UMFPACK", linalg::solverKindWords(), "Sparse solver of A P = B"),
       io::scalarKey("tolerance", "1e-10", "-",
                     "Relative residual of the Krylov solvers (and of GMRES with a reused LU)", 0.0, 1.0,
                     true),
       io::integerKey("maxIterations", "1000", "Krylov iteration limit", 1, 1000000),
       io::scalarKey("ilutDropTolerance", "1e-4", "-", "ILUT drop tolerance (Krylov preconditioner)", 0.0,
                     1.0),
       io::integerKey("ilutFillFactor", "10", "ILUT fill factor", 1, 1000),
       io::integerKey("gmresRestart", "50", "GMRES restart length", 1, 10000),
       io::wordKey("krylovSolver", "GMRES", linalg::amgKrylovWords(),
                   "pressureSolver BoomerAMG only: the Krylov method around the AMG preconditioner, "
                   "GMRES(gmresRestart) or BiCGSTAB (7 vectors instead of gmresRestart + 2: less memory, "
                   "two V-cycles per iteration)"),
       io::wordKey("smoother", "GaussSeidel", linalg::amgSmootherWords(),
                   "pressureSolver BoomerAMG only: the V-cycle's smoother, hybrid Gauss-Seidel forward down "
                   "and backward up (GaussSeidel), or a forward and a backward sweep each way "
                   "(symGaussSeidel: half the GMRES iterations and 22 % less per step on the breaking "
                   "wave's impact, 6 % more on a calm tank; benchmarks/README.md)"),
       io::integerKey("reuseFactorisation", "0",
                      "UMFPACK and KLU: a numeric LU may serve up to this many later steps as the "
                      "preconditioner of GMRES (to tolerance) on their pressure matrices; BoomerAMG: the "
                      "AMG hierarchy may serve up to this many later steps (their own matrix on the finest "
                      "level). 0: factorise or set up every step; with reuse a restart continues the run "
                      "to the tolerance, not bitwise",
                      0, 1000000),
       io::integerKey("reuseIterations", "5",
                      "With reuseFactorisation: a solve with a kept LU or hierarchy needing more iterations "
                      "than this makes the next step factorise or set up afresh (at most max(2 "
                      "reuseIterations, 10) iterations, then a fresh one at once). BoomerAMG needs 10-25 "
                      "iterations with a fresh hierarchy: set this above that",
                      1, 1000),
       io::boolKey("backgroundFactorisation", "yes",
                   "UMFPACK and KLU with reuseFactorisation: the step whose kept LU is due for renewal is "
                   "still solved with it while its own matrix is factorised on a thread of its own (the "
                   "step's other work runs on one thread fewer meanwhile, or, with one thread, beside it on "
                   "another core); that LU serves from the next step. The old LU is held meanwhile: peak "
                   "memory +20 % at 16,841 particles, +52 % at 65,681. no: that step factorises first "
                   "and solves directly"),
       io::scalarKey("maxRelativeResidual", "1e-6", "-",
                     "A pressure solve with a larger residual stops the run", 0.0, 1.0, true),
       io::typedKey("coupling", io::KeyType::Dict, "{}", "",
                    "Fluid-structure coupling iteration (read only when the case has plates)",
                    "mlpgrSolution::coupling")}};
  return schema;
}

namespace {

PhysicalProperties readPhysical(const io::Dictionary& dict, io::Diagnostics& diagnostics,
                                std::vector<io::EffectiveSetting>& settings) {
  io::DictReader r(dict, physicalPropertiesSchema(), diagnostics);
  PhysicalProperties p;
  p.rho = r.scalar("rho");
  p.nu = r.scalar("nu");
  p.g = r.vector("g");
  r.finish();
  io::appendSettings(settings, r, "physicalProperties/");
  return p;
}

SchemeSettings readSchemes(const io::Dictionary& dict, io::Diagnostics& diagnostics,
                           std::vector<io::EffectiveSetting>& settings) {
  io::DictReader r(dict, mlpgrSchemesSchema(), diagnostics);
  SchemeSettings s;
  const std::string scheme = r.word("updateScheme");
  s.update = scheme == "PG" ? UpdateScheme::PG : scheme == "MPG" ? UpdateScheme::MPG : UpdateScheme::IMLPG_R;
  s.positionUpdate =
      r.word("positionUpdate") == "trapezoidal" ? PositionUpdate::Trapezoidal : PositionUpdate::EndVelocity;
  s.basis = r.word("mlsBasis") == "linear" ? MlsBasis::Linear : MlsBasis::Quadratic;
  s.circlePoints = static_cast<int>(r.integer("circlePoints"));
  s.rankineRadius = r.scalar("rankineRadius");
  const double supportLinear = r.scalar("mlsSupportLinear");
  const double supportQuadratic = r.scalar("mlsSupportQuadratic");
  s.mlsSupport = s.basis == MlsBasis::Linear ? supportLinear : supportQuadratic;
  s.gradientSupport = r.scalar("gradientSupport");
  s.interpolationSupport = r.scalar("interpolationSupport");
  s.interpolationAlpha = r.scalar("interpolationAlpha");
  s.interpolationSmoothing = r.scalar("interpolationSmoothing");
  s.densityWeight = r.scalar("densityWeight");
  s.wetRadius = r.scalar("wetRadius");
  s.wallClearance = r.scalar("wallClearance");
  s.minSeparation = r.scalar("minSeparation");
  s.predictorSeparation = r.scalar("predictorSeparation");
  s.cavitationPressure = r.scalar("cavitationPressure");
  s.particleShifting = r.scalar("particleShifting");
  s.domainMargin = r.scalar("domainMargin");
  const io::Dictionary* fs = r.dict("freeSurface");
  r.finish();
  io::appendSettings(settings, r, "mlpgrSchemes/");
  const io::Dictionary empty("freeSurface");
  io::DictReader f(fs ? *fs : empty, freeSurfaceSchema(), diagnostics);
  s.surface =
      f.word("identification") == "fixed" ? SurfaceIdentification::Fixed : SurfaceIdentification::EveryStep;
  s.freeSurface.radius = f.scalar("radius");
  s.freeSurface.sumThreshold = f.scalar("sumThreshold");
  s.freeSurface.scanRadius = f.scalar("scanRadius");
  s.freeSurface.coneHalfAngle = f.scalar("coneHalfAngle");
  s.freeSurface.minNeighbours = static_cast<int>(f.integer("minNeighbours"));
  s.freeSurface.upwardScan = f.flag("upwardScan");
  s.freeSurface.ignoreDroplets = f.flag("ignoreDroplets");
  f.finish();
  io::appendSettings(settings, f, "mlpgrSchemes/freeSurface/");
  return s;
}

SolutionSettings readSolution(const io::Dictionary& dict, io::Diagnostics& diagnostics,
                              std::vector<io::EffectiveSetting>& settings) {
  io::DictReader r(dict, mlpgrSolutionSchema(), diagnostics);
  SolutionSettings s;
  s.solver.kind = linalg::solverKindFromWord(r.word("pressureSolver"));
  s.solver.tolerance = r.scalar("tolerance");
  s.solver.maxIterations = static_cast<int>(r.integer("maxIterations"));
  s.solver.ilutDropTolerance = r.scalar("ilutDropTolerance");
  s.solver.ilutFillFactor = static_cast<int>(r.integer("ilutFillFactor"));
  s.solver.gmresRestart = static_cast<int>(r.integer("gmresRestart"));
  s.solver.reuseFactorisation = static_cast<int>(r.integer("reuseFactorisation"));
  s.solver.reuseIterations = static_cast<int>(r.integer("reuseIterations"));
  s.solver.backgroundFactorisation = r.flag("backgroundFactorisation");
  s.solver.amgKrylov = linalg::amgKrylovFromWord(r.word("krylovSolver"));
  if (const std::string why = linalg::amgKrylovProblem(s.solver); !why.empty()) {
    r.error("krylovSolver", why);
    s.solver.amgKrylov = linalg::AmgKrylov::Gmres;
  }
  s.solver.amgSmoother = linalg::amgSmootherFromWord(r.word("smoother"));
  if (const std::string why = linalg::amgSmootherProblem(s.solver); !why.empty()) {
    r.error("smoother", why);
    s.solver.amgSmoother = linalg::AmgSmoother::GaussSeidel;
  }
  if (const std::string why = linalg::reuseFactorisationProblem(s.solver); !why.empty()) {
    r.error("reuseFactorisation", why);
    s.solver.reuseFactorisation = 0;
  }
  s.maxRelativeResidual = r.scalar("maxRelativeResidual");
  r.finish();
  io::appendSettings(settings, r, "mlpgrSolution/");
  return s;
}

/// mlsBasis quadratic (mlpgrSchemes) with pressureSolver BoomerAMG (mlpgrSolution): a warning at the
/// pressureSolver entry, so that checkCase reports it too. Measured where the warning says (test
/// FluidSolverBasisWarning).
void warnIfAmgOnQuadraticBasis(const FluidConfig& config, const io::Dictionary& solution,
                               io::Diagnostics& diagnostics) {
  if (config.schemes.basis != MlsBasis::Quadratic || config.solution.solver.kind != linalg::SolverKind::BoomerAmg)
    return;
  const io::Entry* entry = solution.findEntry("pressureSolver");
  diagnostics.warning(entry ? entry->position : solution.position(),
                      "mlsBasis quadratic with pressureSolver BoomerAMG: the AMG converges poorly or not at "
                      "all on the quadratic basis's rows (206 GMRES iterations for a still tank's first solve "
                      "against 16 on the linear basis; a non-finite iterate on the tank of caseBenchmark 3 "
                      "BoomerAMG 0.05 quadratic); UMFPACK, KLU, GMRES and BiCGSTAB solve them");
}

}  // namespace

FluidConfig readFluidConfig(const std::filesystem::path& caseDir, io::Diagnostics& diagnostics,
                            std::vector<io::EffectiveSetting>& settings,
                            std::vector<std::shared_ptr<io::Dictionary>>& dictionaries) {
  static const bool registered = [] {
    auto& registry = io::SchemaRegistry::instance();
    registry.add(&physicalPropertiesSchema());
    registry.add(&mlpgrSchemesSchema());
    registry.add(&freeSurfaceSchema());
    registry.add(&mlpgrSolutionSchema());
    return true;
  }();
  (void)registered;
  FluidConfig config;
  auto physical = io::loadDictionaryIfPresent(caseDir / "constant" / "physicalProperties", diagnostics);
  auto schemes = io::loadDictionaryIfPresent(caseDir / "system" / "mlpgrSchemes", diagnostics);
  auto solution = io::loadDictionaryIfPresent(caseDir / "system" / "mlpgrSolution", diagnostics);
  config.physical = readPhysical(*physical, diagnostics, settings);
  config.schemes = readSchemes(*schemes, diagnostics, settings);
  config.solution = readSolution(*solution, diagnostics, settings);
  warnIfAmgOnQuadraticBasis(config, *solution, diagnostics);
  dictionaries.push_back(physical);
  dictionaries.push_back(schemes);
  dictionaries.push_back(solution);
  return config;
}

}  // namespace mlpgr::method
