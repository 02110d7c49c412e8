// The `phigs` executable: all logic lives in the phigs_cli library (testable), see cli.hpp.
#include <phigs/cli/cli.hpp>
#include <phigs/files/output_file.hpp>

#include <iostream>

#include <unistd.h>

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  // Standard output through a buffer that remembers why a write failed, so that runCli's final
  // check can say "No space left on device" however long ago the failing write was.
  phigs::files::OutputBuffer standardOutput(STDOUT_FILENO);
  std::ostream out(&standardOutput);
  const std::vector<std::string> args(argv + 1, argv + argc);
  return phigs::cli::runCli(args, phigs::cli::Streams{std::cin, out, std::cerr});
}
