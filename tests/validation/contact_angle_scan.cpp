// The static contact angles of the report (scripts/validation/static.py): one sessile drop per
// call, the harness and measurement (sessile_drop.hpp), as one CSV row on stdout:
//   contact_angle_scan THETA0_DEG R0/dx END_TIME [PROFILE.csv|- [H_PF/dx]]
// H_PF/dx is the pairwise cutoff (default 4; the full-resolution tests run R0/dx = 16 at 8). The row
// holds an outcome and the columns of the validation test's contact_angles_R<n>.csv
// (sessile::contactAngleCsvHeader), so scripts/plot_contact_angles.py draws a scan's drops as well;
// PROFILE.csv receives the drop's final particles. A run that the solver's stability guard stops
// prints its message as the outcome instead of numbers.
#include <cstdlib>
#include <iostream>
#include <string>

#include "sessile_drop.hpp"

int main(int argc, char** argv) {
  constexpr const char* usage = "contact_angle_scan THETA0_DEG R0/dx END_TIME [PROFILE.csv|- [H_PF/dx]]";
  if (argc < 4 || argc > 6) {
    std::cerr << "usage: " << usage << "\n";
    return 2;
  }
  const double theta = std::atof(argv[1]), radiusOverDx = std::atof(argv[2]), endTime = std::atof(argv[3]);
  sessile::SessileOptions options;
  if (argc > 5) options.cutoffOverDx = std::atof(argv[5]);
  if (!(theta > 0 && theta < 180) || !(radiusOverDx >= 4) || !(endTime > 0) || !(options.cutoffOverDx >= 2)) {
    std::cerr << "contact_angle_scan: THETA0_DEG in (0, 180), R0/dx >= 4, END_TIME > 0, H_PF/dx >= 2 (usage: " << usage << ")\n";
    return 2;
  }
  if (argc > 4 && std::string(argv[4]) != "-") options.profileCsv = argv[4];
  std::cout << "outcome,guard_bounces,unstable_step,message," << sessile::contactAngleCsvHeader() << "\n";
  try {
    const auto r = sessile::runSessileDrop(theta, radiusOverDx, endTime, options);
    std::cout << "completed," << r.guardBounces << ",,\"\",";
    sessile::writeContactAngleRow(std::cout, theta, r, options.profileCsv);
    std::cout << "\n";
  } catch (const sph::UnstableRunError& e) {
    std::string message = e.what();
    for (auto& c : message)
      if (c == '"' || c == '\n') c = '\'';
    std::cout << "unstable,," << e.step() << ",\"" << message << "\"\n";
  }
  return 0;
}
