// tidesurf: tidally driven resurfacing of small bodies during planetary flybys.
#include "apps/cli.hpp"

int main(int argc, char** argv) { return tidesurf::cli::main(argc, argv); }
