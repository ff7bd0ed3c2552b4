// The data of the pouring reference: Z. Duriagina, A. Pankratov, T. Romanova, I. Litvinchev,
// J. Bennell, I. Lemishka, S. Maximov, "Optimized Packing Titanium Alloy Powder Particles",
// Computation 11(2):22, 2023, doi:10.3390/computation11020022 ("Duriagina 2023" below).
//
// Table 1: the measured size distributions of three powder fractions (average Feret diameter in
// µm and the count of particles behind each percentage); Table 2: the filling factors measured and
// computed there for a 2000³ µm container.
#pragma once

#include <stdexcept>
#include <utility>
#include <vector>

namespace phipack::pour {

struct SizeClass {
  double feret;  ///< average Feret diameter (= mean width), container units
  double share;  ///< fraction of the particles
};

/// Duriagina 2023, Table 1: fraction 1, 2 or 3, shares from the particle counts.
inline std::vector<SizeClass> duriagina2023_fraction(int fraction) {
  std::vector<std::pair<double, int>> c;
  switch (fraction) {
    case 1:
      c = {{96.6, 1}, {156.9, 2}, {199.7, 12}, {214.5, 17}, {228.3, 5}, {241.3, 6}};
      break;
    case 2:
      c = {{178.8, 14}, {183.4, 7}, {187.6, 18}, {193.6, 14}, {200.1, 20}};
      break;
    case 3:
      c = {{75.9, 5}, {92.3, 3}, {106.2, 7}, {118.4, 6}, {129.5, 5}, {139.8, 2}, {149.3, 7}, {158.3, 20}, {166.8, 21}};
      break;
    default:
      throw std::invalid_argument("Duriagina 2023's Table 1 has fractions 1, 2 and 3");
  }
  int total = 0;
  for (const auto& [d, n] : c) total += n;
  std::vector<SizeClass> out;
  for (const auto& [d, n] : c) out.push_back({d, double(n) / total});
  return out;
}

/// Duriagina 2023, Table 2: the filling factors of a 2000³ µm container, as fractions.
struct FillingFactors {
  double experimental;
  double computed;
};
inline FillingFactors duriagina2023_filling_factor(int fraction) {
  switch (fraction) {
    case 1:
      return {0.6207, 0.5943};
    case 2:
      return {0.6718, 0.6221};
    case 3:
      return {0.7356, 0.6877};
    default:
      throw std::invalid_argument("Duriagina 2023's Table 2 has fractions 1, 2 and 3");
  }
}

}  // namespace phipack::pour
