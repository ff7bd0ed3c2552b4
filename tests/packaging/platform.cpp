// Uses the installed phipack::platform: plans Scheithauer 2023's print farm (1000 each of CG1–CG3)
// by one call and checks that every platform is certified and the demand met.
#include <phipack/platform.hpp>

#include <cstdio>

int main() {
  const auto scene = phipack::platform::scheithauer2023_scene();
  phipack::platform::PlanOptions options;
  options.cutting_stock = false;  // the greedy plan of stage 3 alone: a fraction of a second
  const phipack::platform::PlanResult r = phipack::platform::plan(scene, options);
  bool met = true;
  for (std::size_t g = 0; g < scene.geometries.size(); ++g)
    met = met && r.plan.produced[g] >= scene.geometries[g].demand;
  std::printf("installed phipack::platform: %d platforms, %zu distinct, certified %s\n", r.plan.platforms,
              r.boards.size(), r.certified(scene.rho) ? "yes" : "no");
  return r.certified(scene.rho) && met && r.plan.platforms > 0 ? 0 : 1;
}
