// The tidesurf command line, with this project's components linked in (their TIDESURF_REGISTER
// lines run before main).
#include "apps/cli.hpp"

int main(int argc, char** argv) { return tidesurf::cli::main(argc, argv); }
