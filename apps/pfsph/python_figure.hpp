#pragma once
//! Figures are drawn by the Python scripts in scripts/ with Debian's python3-matplotlib (Agg backend):
//! the C++ writes CSV and HDF5, the scripts read them. This runs one such script.
#include <string>
#include <vector>

namespace pfsph_app {

//! Runs /usr/bin/python3 scripts/<script> with the arguments (each shell-quoted). Returns the exit
//! status; on failure prints an error naming the command and the package that may be missing.
int runFigureScript(const std::string& script, const std::vector<std::string>& arguments);

}  // namespace pfsph_app
