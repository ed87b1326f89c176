// core/files: names that may become file names, atomic writes and whole-record appends.
#include "wsd/core/files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "wsd/core/errors.h"

namespace {

TEST(SafeFileName, KeepsPlainNamesAndRejectsPathsAndOddNames) {
  EXPECT_EQ(wsd::SafeFileName("j2-integral", "cfg", "planners[2].name"), "j2-integral");
  EXPECT_EQ(wsd::SafeFileName("rrt_star+0.5", "cfg", "k"), "rrt_star+0.5");
  for (const std::string name : {"a/b", "../x", "..", ".", "", "with space", "tab\there", "new\nline", "ü"}) {
    try {
      wsd::SafeFileName(name, "cfg.yaml", "planners[0].name");
      ADD_FAILURE() << "accepted '" << name << "'";
    } catch (const wsd::InputError& error) {
      EXPECT_EQ(error.source(), "cfg.yaml");
      EXPECT_EQ(error.key(), "planners[0].name");
      EXPECT_EQ(std::string(error.what()).find('\n'), std::string::npos);
    }
  }
  EXPECT_THROW(wsd::SafeFileName(std::string(wsd::kMaxFileNameLength + 1, 'a'), "cfg", "k"), wsd::InputError);
  EXPECT_NO_THROW(wsd::SafeFileName(std::string(wsd::kMaxFileNameLength, 'a'), "cfg", "k"));
}

TEST(AppendFile, AppendsWholeRecordsAndRefusesToRecreate) {
  const std::string path = (std::filesystem::temp_directory_path() / "wsd_append_test.csv").string();
  std::filesystem::remove(path);
  {
    wsd::AppendFile file(path, true);
    file.Append("a,b\n");
    file.Append("1,2\n");
    file.Close();
  }
  EXPECT_THROW(wsd::AppendFile(path, true), wsd::IoError);  // exclusive create
  {
    wsd::AppendFile file(path, false);
    file.Append("3,4\n");
    file.Close();
  }
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), "a,b\n1,2\n3,4\n");
  std::filesystem::remove(path);
}

TEST(WriteFileAtomically, ReplacesWholeAndLeavesNoTemporary) {
  const auto dir = std::filesystem::temp_directory_path() / "wsd_atomic_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "f.json").string();
  wsd::WriteFileAtomically(path, "one");
  wsd::WriteFileAtomically(path, "two");
  std::ifstream in(path);
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "two");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
  EXPECT_THROW(wsd::WriteFileAtomically((dir / "missing" / "f").string(), "x", "--out"), wsd::InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
