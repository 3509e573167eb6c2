// sinew: the command-line tool over the library. Every subcommand uses only the public API.
#include <cstdio>
#include <exception>

#include "cli.hpp"

int main(int argc, char** argv) {
  using namespace sinew::cli;
  CLI::App app{"sinew: muscle-driven skeleton animation.\n"
               "Skeletons and clips are XML (docs/format.md). Exit status: 0 success, 2 bad input "
               "(files, content or arguments), 1 anything else.",
               "sinew"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "sinew 0.1.0");
  const Runner validate = add_validate(app);
  const Runner info = add_info(app);
  const Runner pose = add_pose(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "sinew: error: %s\nrun 'sinew --help' for usage\n", e.what());
    return kExitBadInput;
  }
  try {
    for (CLI::App* sub : app.get_subcommands()) {
      const std::string name = sub->get_name();
      if (name == "validate") return validate();
      if (name == "info") return info();
      if (name == "pose") return pose();
    }
    return kExitFailure;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sinew: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const InputError& e) {
    print_diagnostics(e.diagnostics);
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sinew: error: %s\n", e.what());
    return kExitFailure;
  }
}
