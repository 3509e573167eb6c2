// Files as sinew reads and writes them: outputs replaced whole or not at all, with errors that
// name the path and say what to do; text files read whole.
#include "sinew/io/file.hpp"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "test_util.hpp"

namespace sinew {
namespace {

namespace fs = std::filesystem;

using test::TempDir;

std::string read_back(const fs::path& p) {
  Result<std::string> text = read_text_file(p.string());
  EXPECT_TRUE(text) << p;
  return text ? text.value() : std::string();
}

TEST(File, WritesReplaceTheFileWholeOrNotAtAll) {
  TempDir dir("sinew_file_write");
  const std::string path = (dir.path / "clip.xml").string();
  ASSERT_TRUE(write_file(path, "first"));
  ASSERT_TRUE(write_file(path, "second, longer"));
  EXPECT_EQ(read_back(path), "second, longer");
  EXPECT_EQ(dir.entries(), 1u);  // no temporary left
  const std::string missing = (dir.path / "no" / "such.xml").string();
  const Status bad = write_file(missing, "x");
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.errors().front().message,
            "cannot write '" + missing + "': No such file or directory; the folder '" +
                (dir.path / "no").string() + "' does not exist: create it, or write somewhere else");
  EXPECT_FALSE(fs::exists(dir.path / "no"));
  // A folder in the way: the rename fails, the folder stays and the temporary goes.
  fs::create_directories(dir.path / "taken.xml" / "inside");
  EXPECT_FALSE(write_file((dir.path / "taken.xml").string(), "x"));
  EXPECT_TRUE(fs::is_directory(dir.path / "taken.xml"));
  EXPECT_EQ(dir.entries(), 2u);
}

TEST(File, APendingFileAppearsOnlyWhenCommitted) {
  TempDir dir("sinew_file_pending");
  const fs::path out = dir.path / "frame.png";
  {
    PendingFile f(out.string());
    Result<std::FILE*> fp = f.open();
    ASSERT_TRUE(fp);
    std::fputs("half a picture", fp.value());
    // The temporary sits beside the output, hidden, with its extension (encoders go by it).
    EXPECT_EQ(fs::path(f.temp_path()).parent_path(), dir.path);
    EXPECT_EQ(fs::path(f.temp_path()).extension(), ".png");
    EXPECT_EQ(fs::path(f.temp_path()).filename().string()[0], '.');
    EXPECT_FALSE(fs::exists(out));
  }  // abandoned: nothing is left
  EXPECT_EQ(dir.entries(), 0u);
  {
    PendingFile f(out.string());
    ASSERT_TRUE(f.open());
    const Status st = f.fail("the encoder stopped");
    ASSERT_FALSE(st);
    EXPECT_EQ(st.errors().front().message, "cannot write '" + out.string() + "': the encoder stopped");
  }
  EXPECT_EQ(dir.entries(), 0u);
  {
    // Written by someone else (an encoder process) to temp_path(), then committed.
    PendingFile f(out.string());
    std::ofstream(f.temp_path()) << "whole";
    ASSERT_TRUE(f.commit());
  }
  EXPECT_EQ(read_back(out), "whole");
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(File, ASignalHandlerRemovesEveryPendingTemporaryAndNothingElse) {
  TempDir dir("sinew_file_signal");
  const fs::path done = dir.path / "done.glb";
  ASSERT_TRUE(write_file(done.string(), "whole"));
  PendingFile opened((dir.path / "a.png").string());
  Result<std::FILE*> fp = opened.open();
  ASSERT_TRUE(fp);
  std::fputs("half a picture", fp.value());
  std::fflush(fp.value());
  PendingFile external((dir.path / "b.mp4").string());  // written by an encoder process
  std::ofstream(external.temp_path()) << "half a video";
  ASSERT_EQ(dir.entries(), 3u);
  remove_pending_temporaries();  // what sinew's SIGINT handler calls
  EXPECT_EQ(dir.entries(), 1u);
  EXPECT_EQ(read_back(done), "whole");
  // The writers then fail rather than rename a file that is gone.
  EXPECT_FALSE(external.commit());
  EXPECT_FALSE(fs::exists(dir.path / "b.mp4"));
}

TEST(File, WritabilityIsCheckedBeforeAnyWork) {
  TempDir dir("sinew_file_check");
  EXPECT_TRUE(check_writable((dir.path / "out.glb").string()));
  EXPECT_EQ(dir.entries(), 0u);  // the probe is gone
  const Status folder = check_writable(dir.path.string());
  ASSERT_FALSE(folder);
  EXPECT_EQ(folder.errors().front().message, "'" + dir.path.string() + "' is a folder; name a file in it");
  const Status missing = check_writable((dir.path / "no" / "out.glb").string());
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.errors().front().message, "'" + (dir.path / "no" / "out.glb").string() + "': the folder '" +
                                                  (dir.path / "no").string() + "' does not exist");
  EXPECT_FALSE(check_writable("/dev/null"));  // a device is not replaced whole
}

TEST(File, TextFilesAreReadWholeOrRefused) {
  TempDir dir("sinew_file_read");
  const fs::path empty = dir.path / "empty.txt", binary = dir.path / "utf16.txt";
  std::ofstream(empty).flush();
  std::ofstream(binary, std::ios::binary) << std::string("a\0b", 3);
  const Result<std::string> e = read_text_file(empty.string());
  ASSERT_FALSE(e);
  EXPECT_EQ(format(e.errors().front()), empty.string() + ":1:1: error: the file is empty; expected a sinew text file (an XML document or a viewer script)");
  const Result<std::string> b = read_text_file(binary.string());
  ASSERT_FALSE(b);
  EXPECT_EQ(b.errors().front().loc.column, 2);
  EXPECT_NE(b.errors().front().message.find("NUL bytes"), std::string::npos);
  const Result<std::string> d = read_text_file(dir.path.string());
  ASSERT_FALSE(d);
  EXPECT_EQ(d.errors().front().message, "'" + dir.path.string() + "' is a directory, not a file");
  EXPECT_FALSE(read_text_file((dir.path / "none.txt").string()));
}

}  // namespace
}  // namespace sinew
