// Arguments the tool refuses before any work: an empty or blank argument, wherever it stands, is
// an error (exit 2) that names it, and nothing is written.
#include <sys/wait.h>

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "cli_run.hpp"

namespace {

const std::string kModels = SINEW_MODELS_DIR;

TEST(CliArguments, AnEmptyOrBlankArgumentIsAnErrorEverywhere) {
  namespace fs = std::filesystem;
  const fs::path out = fs::temp_directory_path() / "sinew_args_test.png";
  fs::remove(out);
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"render '' -o " + out.string(), "argument 2 (after 'render') is empty"},
      {"render ' ' -o " + out.string(), "argument 2 (after 'render') is empty"},
      {"render " + kModels + "/arm.xml -o ''", "argument 4 (after '-o') is empty"},
      {"validate " + kModels + "/arm.xml '\t'", "argument 3 (after '" + kModels + "/arm.xml') is empty"},
      {"simulate ''", "argument 2 (after 'simulate') is empty"},
      {"pose " + kModels + "/human.xml --animation '' --time 1", "argument 4 (after '--animation') is empty"},
      {"''", "argument 1 is empty"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    const sinew::test::CliRun r = sinew::test::run_sinew_stderr(c.args);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.out.find("sinew: error: " + c.message + "; give a file path or a value there, or leave it out"),
              std::string::npos)
        << r.out;
    EXPECT_FALSE(fs::exists(out));
  }
}

}  // namespace
