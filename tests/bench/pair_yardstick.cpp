// A yardstick for the performance guard (scripts/perf_guard.py): a plain pair loop that shares no
// code with pfsph, so that its speed moves with the machine (its clock, its load, a neighbour on the
// other core) and never with a change to pfsph. It sums a Wendland C2 kernel over a CSR neighbour list
// of a 3D lattice (support 2.6 dx, jittered) and prints the pair visits per second of the best of
// three timed rounds:
//   pfsph_pair_yardstick [ROUNDS_PER_TIMING]   ->  yardstick pairs_per_s=...
// One thread: the guard compares single-thread runs, the least noisy on a shared machine.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

namespace {

struct Lattice {
  std::vector<double> x, y, z;
  std::vector<int> offsets, neighbours;
};

Lattice jitteredLattice(int side, double support) {
  Lattice l;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j)
      for (int k = 0; k < side; ++k) {
        l.x.push_back(i + jitter(random));
        l.y.push_back(j + jitter(random));
        l.z.push_back(k + jitter(random));
      }
  const int n = static_cast<int>(l.x.size());
  const int reach = static_cast<int>(std::ceil(support)) + 1;
  l.offsets.push_back(0);
  for (int p = 0; p < n; ++p) {
    const int i = p / (side * side), j = p / side % side, k = p % side;
    for (int a = std::max(0, i - reach); a <= std::min(side - 1, i + reach); ++a)
      for (int b = std::max(0, j - reach); b <= std::min(side - 1, j + reach); ++b)
        for (int c = std::max(0, k - reach); c <= std::min(side - 1, k + reach); ++c) {
          const int q = (a * side + b) * side + c;
          const double dx = l.x[p] - l.x[q], dy = l.y[p] - l.y[q], dz = l.z[p] - l.z[q];
          if (q != p && dx * dx + dy * dy + dz * dz < support * support) l.neighbours.push_back(q);
        }
    l.offsets.push_back(static_cast<int>(l.neighbours.size()));
  }
  return l;
}

// One sweep: per particle the sum of (1 - q)^4 (1 + 4q) over its neighbours, q = r / support.
double sweep(const Lattice& l, double support, std::vector<double>& out) {
  const double inverse = 1 / support;
  const int n = static_cast<int>(l.x.size());
  double total = 0;
  for (int p = 0; p < n; ++p) {
    double sum = 0;
    for (int e = l.offsets[p]; e < l.offsets[p + 1]; ++e) {
      const int q = l.neighbours[e];
      const double dx = l.x[p] - l.x[q], dy = l.y[p] - l.y[q], dz = l.z[p] - l.z[q];
      const double s = std::sqrt(dx * dx + dy * dy + dz * dz) * inverse;
      const double t = 1 - s;
      sum += t * t * t * t * (1 + 4 * s);
    }
    out[p] = sum;
    total += sum;
  }
  return total;
}

}  // namespace

int main(int argc, char** argv) {
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
  const double support = 2.6;
  const Lattice l = jitteredLattice(40, support);
  std::vector<double> out(l.x.size());
  double checksum = sweep(l, support, out);  // warm-up
  double best = 0;
  for (int timing = 0; timing < 3; ++timing) {
    const auto start = std::chrono::steady_clock::now();
    for (int r = 0; r < rounds; ++r) checksum += sweep(l, support, out);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    best = std::max(best, static_cast<double>(l.neighbours.size()) * rounds / seconds);
  }
  std::printf("yardstick pairs_per_s=%.4e pairs_per_particle=%.1f checksum=%.6e\n", best,
              static_cast<double>(l.neighbours.size()) / static_cast<double>(l.x.size()), checksum);
  return 0;
}
