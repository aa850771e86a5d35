#include "solvers/CommandLine.hpp"

namespace mlpgr::solvers {

namespace po = boost::program_options;

std::string parseFoamStyleOptions(int argc, char** argv, const po::options_description& table,
                                  po::variables_map& values) {
  namespace style = po::command_line_style;
  try {
    const auto parsed = po::command_line_parser(argc, argv)
                            .options(table)
                            .style(style::allow_long | style::long_allow_next | style::long_allow_adjacent |
                                   style::allow_long_disguise)
                            .allow_unregistered()
                            .run();
    const auto unknown = po::collect_unrecognized(parsed.options, po::include_positional);
    if (!unknown.empty())
      return std::string(unknown.front().starts_with("-") ? "unknown option '" : "unexpected argument '") +
             unknown.front() + "'";
    po::store(parsed, values);
    po::notify(values);
  } catch (const po::error& error) {
    return error.what();
  }
  return "";
}

}  // namespace mlpgr::solvers
