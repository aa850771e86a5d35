// seedParticles: the initial particles of a case from system/seedParticlesDict (see README.md).
#include <boost/program_options.hpp>
#include <exception>
#include <iostream>

#include "seedParticles/SeedCase.hpp"

namespace po = boost::program_options;

namespace {
const char* const usage =
    "Usage: seedParticles [-case DIR] [-dict FILE] [-ascii] [-help]\n"
    "Seeds the initial particles of a case from DIR/system/seedParticlesDict and writes\n"
    "DIR/0/particles.vtp (atomically; nothing is written if the input has an error).\n"
    "  -case DIR    case directory (default: the current directory)\n"
    "  -dict FILE   read this dictionary instead of DIR/system/seedParticlesDict\n"
    "  -ascii       write the .vtp file in ASCII instead of binary\n"
    "  -help        print this help\n"
    "The dictionary format is described in utilities/seedParticles/README.md.\n";
}  // namespace

int main(int argc, char** argv) {
  po::options_description options("seedParticles options");
  options.add_options()("help", "print this help and exit")(
      "case", po::value<std::string>()->default_value("."), "case directory")(
      "dict", po::value<std::string>(), "dictionary file instead of <case>/system/seedParticlesDict")(
      "ascii", "write the .vtp in ASCII instead of binary");
  po::variables_map args;
  try {
    const int style = po::command_line_style::unix_style | po::command_line_style::allow_long_disguise;
    po::store(po::command_line_parser(argc, argv).options(options).style(style).run(), args);
    po::notify(args);
  } catch (const po::error& e) {
    std::cerr << "seedParticles: " << e.what() << "\n" << usage;
    return 1;
  }
  if (args.count("help")) {
    std::cout << usage;
    return 0;
  }
  mlpgr::seeding::SeedCaseOptions seedOptions;
  seedOptions.caseDir = args["case"].as<std::string>();
  if (args.count("dict")) seedOptions.dictionary = args["dict"].as<std::string>();
  if (args.count("ascii")) seedOptions.format = mlpgr::io::vtk::Format::Ascii;
  try {
    mlpgr::seeding::seedCase(seedOptions);
  } catch (const std::exception& e) {
    std::cerr << "seedParticles: error: nothing written.\n" << e.what() << "\n";
    return 1;
  }
  return 0;
}
