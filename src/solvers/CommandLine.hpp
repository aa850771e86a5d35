#pragma once
// Command-line parsing shared by the programs of the solvers library (mlpgrFsiFoam, checkCase,
// mlpgrProbes, sampleFreeSurface): OpenFOAM-style single-dash long options ("-case DIR"; "--case"
// works too), unknown options and stray arguments reported by name. Internal to src/solvers.
#include <boost/program_options.hpp>
#include <string>

namespace mlpgr::solvers {

/// Parses argv against `table` into `values`; returns "" on success, else the error message
/// ("unknown option '-x'", "unexpected argument 'y'", or Boost's own message).
std::string parseFoamStyleOptions(int argc, char** argv,
                                  const boost::program_options::options_description& table,
                                  boost::program_options::variables_map& values);

}  // namespace mlpgr::solvers
