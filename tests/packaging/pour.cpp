// Uses the installed phipack::pour: pours Duriagina 2023's fraction 3 into a small box by one call.
#include <phipack/pour.hpp>

#include <cstdio>

int main() {
  phipack::pour::Options o;
  o.classes = phipack::pour::duriagina2023_fraction(3);
  o.container = {400, 400, 300};
  o.trials = 5;
  o.monte_carlo.sweeps = 200;  // the default compaction, shortened: this checks the installation
  const phipack::pour::PourResult r = phipack::pour::pour(o);
  std::printf("installed phipack::pour: %zu particles, filling factor %.4f, certified %s\n", r.kept.size(),
              r.filling_factor, r.certified() ? "yes" : "no");
  return r.certified() && r.kept.size() > 10 && r.filling_factor > 0.3 ? 0 : 1;
}
