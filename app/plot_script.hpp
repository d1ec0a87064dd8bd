#pragma once
// The plot scripts (app/plots/, installed in data_folder()/plots): run with the system Python,
// started with its arguments (no shell, so a folder name needs no quoting).
#include <string>
#include <vector>

namespace sph::app {

// Runs /usr/bin/python3 data_folder()/plots/SCRIPT ARGS...; `quiet` sends its output to
// /dev/null. Its exit status (127 when Python cannot be started, 1 when it dies of a signal).
int run_plot_script(const std::string& script, const std::vector<std::string>& args, bool quiet);

}  // namespace sph::app
