// sampleFreeSurface: the free-surface particles (x z p sorted by x) of written time directories
// (see README.md).
#include "solvers/PostProcess.hpp"

int main(int argc, char** argv) { return mlpgr::solvers::sampleFreeSurfaceMain(argc, argv); }
