// untangle-cli: the whole job without a window. See usage() in options.cc.
#include <cstdio>
#include <string>

#include "cli/commands.h"
#include "cli/make_commands.h"
#include "cli/options.h"
#include "cli/report.h"

int main(int argc, char** argv) {
  using namespace untangle::cli;
  if (argc >= 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h" || std::string(argv[1]) == "help")) {
    std::printf("%s", usage());
    return kExitOk;
  }
  std::string error;
  const auto options = parse_options(argc, argv, error);
  if (!options) {
    std::fprintf(stderr, "untangle-cli: %s\n%s", error.c_str(), usage());
    return kExitBadInput;
  }
  if (options->command == "unfold") return run_unfold(*options);
  if (options->command == "interpolate") return run_interpolate(*options);
  if (options->command == "verify") return run_verify(*options);
  if (options->command == "info") return run_info(*options);
  if (options->command == "repair") return run_repair(*options);
  if (options->command == "import-bvh") return run_import_bvh(*options);
  if (options->command == "export-vtk") return run_export_vtk(*options);
  if (options->command == "make-character") return run_make_character(*options);
  if (options->command == "make-poses") return run_make_poses(*options);
  std::fprintf(stderr, "untangle-cli: unknown command '%s'\n%s", options->command.c_str(), usage());
  return kExitBadInput;
}
