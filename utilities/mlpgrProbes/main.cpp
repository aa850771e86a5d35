// mlpgrProbes: the waveGauges, probes and forces function objects computed afterwards from the
// written time directories (see README.md).
#include "solvers/PostProcess.hpp"

int main(int argc, char** argv) { return mlpgr::solvers::mlpgrProbesMain(argc, argv); }
