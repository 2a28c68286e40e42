// The private temporary name for a file that several processes or threads may write at once.
// Header-only, and it includes nothing of the framework, so that the DEM engine
// (components/dem/engine, the library tidesurf_dem_engine) writes its bed and checkpoint files
// atomically without linking the framework: this is the one piece of output_file it uses.
// output_file.hpp includes it, so the framework's writers see the same function.
#pragma once

#include <functional>
#include <string>
#include <thread>

#include <unistd.h>  // getpid (POSIX)

namespace tidesurf {

/// "<path>.tmp.<process>.<thread>": the temporary for a file in a cache that several
/// processes (MPI ranks) or threads may write at once; two writers never share one.
inline std::string private_temp_path(const std::string& path) {
  const std::size_t thread = std::hash<std::thread::id>{}(std::this_thread::get_id());
  return path + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(thread);
}

}  // namespace tidesurf
