#include "python_figure.hpp"

#include <cstdlib>
#include <filesystem>
#include <iostream>

namespace pfsph_app {

namespace {
std::string shellQuoted(const std::string& s) {
  std::string q(1, '\'');
  for (const char c : s) {
    if (c == '\'') q.append("'\\''");  // close the quote, an escaped quote, reopen
    else q.push_back(c);
  }
  q.push_back('\'');
  return q;
}
}  // namespace

int runFigureScript(const std::string& script, const std::vector<std::string>& arguments) {
  // Debian's interpreter, not whatever python3 is first on PATH: the packages are installed for it.
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string temporaries.
  std::string command = "/usr/bin/python3";
  command.append(" ").append(shellQuoted((std::filesystem::path(PFSPH_SCRIPT_DIR) / script).string()));
  for (const auto& a : arguments) command.append(" ").append(shellQuoted(a));
  const int status = std::system(command.c_str());
  if (status != 0)
    std::cerr << "pfsph: error: drawing failed (" << command
              << "); are python3-matplotlib, python3-numpy and python3-h5py installed (scripts/install-deps.sh)?\n";
  return status == 0 ? 0 : 1;
}

}  // namespace pfsph_app
