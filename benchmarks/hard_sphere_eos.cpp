// The NPT sampler against the hard-sphere equation of state: N spheres on a simple cubic lattice
// at 0.21, quick-compressed to 0.35, then npt_compress at a fixed reduced pressure βP·v (greedy
// compression and squeeze off) in runs of 20 sweeps. After 150 runs (3000 sweeps: the volume
// relaxes in about 10³ sweeps at N = 216, each compression being limited by the closest pair),
// every run's density and scale distribution are recorded. Prints, per pressure, the mean
// density (with the standard error of blocks of 30 runs) beside Carnahan & Starling's, and the
// pressure the scale distribution measures beside the one imposed.
//
//   phipack-hard-sphere-eos [runs=300] [N=216] [pressures=1,3,4.5,6]
#include "support/hard_spheres.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace {

void measure(double pressure, int runs, long n) {
  phipack::ScaleHistogram sdf;  // takes the bins of the first snapshot added
  std::vector<double> blocks;
  double block = 0;
  int in_block = 0;
  const auto packing = ref::sample_hard_spheres(pressure, n, 0.35, 150, runs, [&](const auto& snapshot) {
    sdf.add(phipack::scale_histogram(snapshot, 0.05, 50));
    block += phipack::density(snapshot);
    if (++in_block == 30) {
      blocks.push_back(block / 30);
      block = 0;
      in_block = 0;
    }
  });
  double mean = 0, var = 0;
  for (double b : blocks) mean += b / double(blocks.size());
  for (double b : blocks) var += (b - mean) * (b - mean) / double(std::max<std::size_t>(1, blocks.size() - 1));
  std::printf("| %.2f | %ld | %d | %.4f ± %.4f | %.4f | %.3f | %.1f | %s |\n", pressure, n, 20 * runs,
              sdf.density_sum / double(sdf.packings), std::sqrt(var / double(blocks.size())),
              ref::carnahan_starling_density(pressure), sdf.reduced_pressure(), sdf.at_zero(),
              phipack::certify(packing).holds() ? "yes" : "NO");
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 300;
  const long n = argc > 2 ? std::atol(argv[2]) : 216;
  std::vector<double> pressures;
  std::stringstream list(argc > 3 ? argv[3] : "1,3,4.5,6");
  for (std::string item; std::getline(list, item, ',');) pressures.push_back(std::atof(item.c_str()));
  bool bad = runs < 30 || n < 8;
  for (double p : pressures) bad = bad || !(p > 0 && std::isfinite(p));
  if (bad || pressures.empty()) {
    std::fprintf(stderr, "usage: phipack-hard-sphere-eos [runs ≥ 30] [N ≥ 8] [pressures > 0, comma-separated]\n");
    return 2;
  }
  std::printf("| βP·v | N | sweeps measured | density | Carnahan-Starling | βP·v by the SDF | s(0+) | certified |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for (double p : pressures) measure(p, runs, n);
}
