// The `phigs` executable: all logic lives in the phigs_cli library (testable), see cli.hpp.
#include <phigs/cli/cli.hpp>

#include <iostream>

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  const std::vector<std::string> args(argv + 1, argv + argc);
  return phigs::cli::runCli(args, phigs::cli::Streams{std::cin, std::cout, std::cerr});
}
