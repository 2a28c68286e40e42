// Running one of the project's matplotlib scripts (scripts/plots/*.py) from a component.
// A missing plotting stack is the caller's decision (a note or an error), never a crash: every
// function here reports by return value.
#pragma once

#include <string>
#include <vector>

namespace tidesurf {

/// The python interpreter with matplotlib and numpy, or "" (tries `preferred`,
/// $TIDESURF_PYTHON, python3, /usr/bin/python3: a pyenv python3 on PATH often lacks them).
std::string find_plot_python(const std::string& preferred = "");

/// $TIDESURF_PLOTS_DIR, else PREFIX/share/tidesurf/scripts/plots of an installed tree, else
/// scripts/plots of this source tree.
std::string plots_dir();

/// Runs `python script args...`, its output going to `log_file` ("" = discarded). Returns ""
/// on success, otherwise one line saying why: no python with matplotlib, or the exit status
/// and the last lines of the log.
std::string run_plot_script(const std::string& script, const std::vector<std::string>& args,
                            const std::string& log_file = "", const std::string& python = "");

/// `s` quoted for /bin/sh.
std::string shell_quote(const std::string& s);

}  // namespace tidesurf
