// Writes the standard benchmark network as a structure program:
//   make_network B D [P] > network.phs      then      phigs bench network.phs [--points]
#include "standard_network.hpp"

#include <cstdio>
#include <cstdlib>
#include <iostream>

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::cerr << "usage: make_network B D [P]   (branching, depth, points per leaf; P defaults to 8)\n";
    return 2;
  }
  const int b = std::atoi(argv[1]), d = std::atoi(argv[2]), p = argc == 4 ? std::atoi(argv[3]) : 8;
  if (b < 1 || d < 1 || p < 0) {
    std::cerr << "make_network: B and D must be at least 1 and P at least 0\n";
    return 2;
  }
  std::cout << phigs::bench::networkProgram(phigs::bench::makeNetworkData({b, d, p}));
  return 0;
}
