// sinew: the command-line tool over the library. Every subcommand uses only the public API.
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <exception>
#include <string_view>

#include "cli.hpp"
#include "signals.hpp"
#include "sinew/io/text.hpp"
#include "sinew/version.hpp"

namespace {

// A broken invariant inside the library is a bug: say so and exit with status 1, not abort.
[[noreturn]] void on_assert(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "sinew: error: internal error (please report): '%s' failed at %s:%d\n",
               condition, file, line);
  std::fflush(stderr);
  std::_Exit(sinew::cli::kExitFailure);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sinew::cli;
  sinew::set_assert_handler(on_assert);
  std::signal(SIGPIPE, SIG_IGN);  // a closed pipe is a write error (exit 1), not a kill
  install_signal_handlers();       // SIGINT, SIGTERM, SIGHUP: no temporary file left behind
  CLI::App app{"sinew: muscle-driven skeleton animation.\n"
               "Skeletons, clips and physics scenes are XML (docs/format.md). Exit status: 0 success, 2 bad input "
               "(files, content or arguments, or work over the --max-work cap), 1 anything else; killed by SIGINT, SIGTERM "
               "or SIGHUP it leaves no temporary or half-written file and dies of that signal (docs/format.md, \"The command line\").",
               "sinew"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "sinew " SINEW_VERSION_STRING);
  const std::vector<std::pair<std::string, Runner>> commands = {
      {"validate", add_validate(app)}, {"info", add_info(app)}, {"pose", add_pose(app)},
      {"render", add_render(app)}, {"export", add_export(app)}, {"view", add_view(app)},
      {"simulate", add_simulate(app)}};

  // An empty or blank argument is never a path, a number or a name: refused before any work (a
  // blank path would otherwise stand for the bundled model, or for a file that cannot be found).
  for (int i = 1; i < argc; ++i) {
    if (std::string_view(argv[i]).find_first_not_of(" \t\r\n") != std::string_view::npos) continue;
    const std::string after = i > 1 ? " (after '" + sinew::escape_controls(argv[i - 1]) + "')" : "";
    std::fprintf(stderr, "sinew: error: argument %d%s is empty; give a file path or a value there, or leave it out\n",
                 i, after.c_str());
    return kExitBadInput;
  }

  // An unknown first word is a mistyped command, not a stray argument.
  if (argc > 1 && argv[1][0] != '-') {
    std::vector<std::string> names;
    for (const auto& [name, run] : commands) names.push_back(name);
    if (std::find(names.begin(), names.end(), argv[1]) == names.end()) {
      std::fprintf(stderr, "sinew: error: unknown command '%s'%s; the commands are %s (see sinew --help)\n",
                   sinew::escape_controls(argv[1]).c_str(), sinew::did_you_mean(argv[1], names).c_str(),
                   sinew::text::join(names).c_str());
      return kExitBadInput;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    const std::string cmd = argc > 1 && argv[1][0] != '-' ? std::string(" ") + argv[1] : "";
    std::fprintf(stderr, "sinew: error: %s\nrun 'sinew%s --help' for usage\n", e.what(), cmd.c_str());
    return kExitBadInput;
  }
  int status = kExitFailure;
  try {
    for (const auto& [name, run] : commands) {
      if (app.got_subcommand(name)) status = run();
    }
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sinew: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const InputError& e) {
    print_diagnostics(e.diagnostics);
    return kExitBadInput;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "sinew: error: out of memory\n");
    return kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sinew: error: %s\n", e.what());
    return kExitFailure;
  }
  // Output that did not reach its destination (a full disk, a closed pipe) is a failure.
  if (std::fflush(stdout) != 0 || std::ferror(stdout)) {
    std::fprintf(stderr, "sinew: error: cannot write to standard output: %s\n", std::strerror(errno));
    return kExitFailure;
  }
  return status;
}
