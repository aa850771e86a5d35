// The one list of schema accessors. A library declaring schemas is added in two places of this
// folder only: its target in MLPGR_SCHEMA_LIBRARIES (CMakeLists.txt), and, if it registers its
// schemas lazily (on first read) rather than at static initialisation, its accessors below.
// Statically registered schemas need nothing here: the libraries are linked whole, so their
// registrations run and io::SchemaRegistry lists them.
#include "SchemaSources.hpp"

#include <algorithm>

#include "beam/BeamConfig.hpp"
#include "coupling/CouplingConfig.hpp"
#include "fsi/PlateProbes.hpp"
#include "io/case/CaseStart.hpp"
#include "io/case/ControlDict.hpp"
#include "mlpgr/FluidConfig.hpp"
#include "seedParticles/SeedConfig.hpp"
#include "solvers/FunctionObject.hpp"
#include "waves/WaveMakerConfig.hpp"

namespace mlpgr::dictref {

void SchemaSet::add(const io::DictSchema* schema) {
  if (schema != nullptr && !contains(schema)) dictionaries.push_back(schema);
}

void SchemaSet::addFunctionObject(const std::string& type, const io::DictSchema* schema) {
  if (schema == nullptr) return;
  // A function object schema also registered in io::SchemaRegistry is listed once, as a function object.
  dictionaries.erase(std::remove(dictionaries.begin(), dictionaries.end(), schema), dictionaries.end());
  functionObjects.push_back({type, schema});
}

bool SchemaSet::contains(const io::DictSchema* schema) const {
  const auto isSchema = [&](const FunctionObjectSchema& f) { return f.schema == schema; };
  return std::find(dictionaries.begin(), dictionaries.end(), schema) != dictionaries.end() ||
         std::any_of(functionObjects.begin(), functionObjects.end(), isSchema);
}

namespace {

/// Schemas reached only through accessor functions (registered on first read, or never).
std::vector<const io::DictSchema*> accessorSchemas() {
  std::vector<const io::DictSchema*> schemas{
      // mlpgr::casedir
      &io::controlDictSchema(),
      &io::uniformTimeSchema(),
      // mlpgr::mlpgr (registered by readFluidConfig on its first call)
      &method::physicalPropertiesSchema(),
      &method::mlpgrSchemesSchema(),
      &method::freeSurfaceSchema(),
      &method::mlpgrSolutionSchema(),
      // mlpgr::coupling (the coupling {} sub-dictionary of mlpgrSolution)
      &coupling::couplingSchema(),
      // mlpgr::waves
      &waves::waveMakerPropertiesSchema(),
      // mlpgr::beam
      &beam::structurePropertiesSchema(),
      &beam::plateSchema(),
      &beam::supportSchema(),
  };
  // mlpgr::seeding (registered by registerSeedParticlesSchemas)
  for (const io::DictSchema* s : seeding::seedParticlesSchemas()) schemas.push_back(s);
  return schemas;
}

}  // namespace

SchemaSet collectSchemas() {
  fsi::registerPlateProbes();  // mlpgr::fsi registers its function object when the solver is made
  SchemaSet set;
  for (const io::DictSchema* s : accessorSchemas()) set.add(s);
  for (const io::DictSchema* s : io::SchemaRegistry::instance().all()) set.add(s);
  const auto& functionObjects = solvers::FunctionObjectRegistry::instance();
  for (const std::string& type : functionObjects.types())
    set.addFunctionObject(type, functionObjects.find(type)->schema);
  return set;
}

}  // namespace mlpgr::dictref
