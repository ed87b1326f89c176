// core/files' one rule for files (docs/limits.md, "Files"): inputs must be regular files (checked
// before a byte is read, so a FIFO never blocks), results-folder files and outputs are never a
// symlink or a special file, an output is never one of the inputs, and a results folder has one
// writer (FolderLock). core/xml_guard bounds the nesting of XML before it is parsed.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "wsd/core/errors.h"
#include "wsd/core/files.h"
#include "wsd/core/xml_guard.h"

namespace {

namespace fs = std::filesystem;

class FileRuleTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("wsd_file_rule_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  std::string Make(const std::string& name, const std::string& text) const {
    std::ofstream(Path(name)) << text;
    return Path(name);
  }
  static std::string Read(const std::string& path) {
    std::stringstream text;
    text << std::ifstream(path).rdbuf();
    return text.str();
  }
  // The message of the InputError `call` throws ("" when it throws none).
  template <typename Call>
  static std::string InputErrorOf(Call call) {
    try {
      call();
    } catch (const wsd::InputError& error) {
      return error.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(FileRuleTest, InputFilesMustBeRegularAndAreCheckedBeforeReading) {
  const std::string file = Make("config.yaml", "a: 1\n");
  const std::string link = Path("link.yaml");
  fs::create_symlink(file, link);
  const std::string fifo = Path("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  auto read = [](const std::string& path) { return wsd::ReadFileAtMost(path, 1024, "folder", "unreadable", "large"); };
  EXPECT_EQ(read(file), "a: 1\n");
  EXPECT_EQ(read(link), "a: 1\n");  // an input may be a symlink to a regular file
  // A FIFO with no writer would block open(2) or read(2) for ever without the check.
  EXPECT_NE(InputErrorOf([&] { read(fifo); }).find("is a FIFO"), std::string::npos);
  EXPECT_NE(InputErrorOf([&] { read("/dev/zero"); }).find("is a device"), std::string::npos);
  EXPECT_NE(InputErrorOf([&] { read(dir_.string()); }).find("folder"), std::string::npos);
  EXPECT_NE(InputErrorOf([&] { read(Path("absent")); }).find("unreadable"), std::string::npos);
  EXPECT_NE(InputErrorOf([&] { wsd::ReadFileAtMost(file, 3, "f", "u", "too large"); }).find("too large"),
            std::string::npos);
}

TEST_F(FileRuleTest, ResultsFolderFilesAreNeverReadThroughASymlinkOrFromASpecialFile) {
  const std::string file = Make("rows.csv", "run\n");
  const std::string link = Path("link.csv");
  fs::create_symlink(file, link);
  const std::string fifo = Path("fifo.csv");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_EQ(wsd::ReadFile(file, "DIR"), "run\n");
  EXPECT_NE(InputErrorOf([&] { wsd::ReadFile(link, "DIR"); }).find("is a symlink"), std::string::npos);
  EXPECT_NE(InputErrorOf([&] { wsd::ReadFile(fifo, "DIR"); }).find("is a FIFO"), std::string::npos);
  EXPECT_NE(InputErrorOf([&] { wsd::ReadFile("/dev/null", "DIR"); }).find("is a device"), std::string::npos);
  EXPECT_NE(InputErrorOf([&] { wsd::ReadFile(file, "DIR", 2); }).find("more than 2 bytes"), std::string::npos);
  EXPECT_NE(InputErrorOf([&] { wsd::TruncateRegularFile(link, 0); }).find("symlink"), std::string::npos);
  EXPECT_EQ(Read(file), "run\n");  // the link's target untouched
  wsd::TruncateRegularFile(file, 1);
  EXPECT_EQ(Read(file), "r");
}

TEST_F(FileRuleTest, OutputsAreNeverASymlinkOrASpecialFileAndTheirTargetsStayUntouched) {
  const std::string target = Make("target.csv", "old\n");
  const std::string link = Path("link.csv");
  fs::create_symlink(target, link);
  const std::string dangling = Path("dangling.csv");
  fs::create_symlink(Path("nowhere"), dangling);
  const std::string fifo = Path("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_NE(InputErrorOf([&] { wsd::WriteFileAtomically(link, "new\n", "--out"); }).find("symlink"), std::string::npos);
  EXPECT_NE(InputErrorOf([&] { wsd::WriteFileAtomically(dangling, "new\n", "--out"); }).find("symlink"),
            std::string::npos);
  EXPECT_NE(InputErrorOf([&] { wsd::WriteFileAtomically(fifo, "new\n", "--out"); }).find("FIFO"), std::string::npos);
  EXPECT_NE(InputErrorOf([&] { wsd::WriteFileAtomically("/dev/full", "new\n", "--out"); }).find("device"),
            std::string::npos);
  EXPECT_NE(InputErrorOf([&] { wsd::WriteFileAtomically(dir_.string(), "new\n", "--out"); }).find("folder"),
            std::string::npos);
  EXPECT_EQ(Read(target), "old\n");
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_FALSE(fs::exists(Path("nowhere")));
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  // Appending and folders follow the same rule.
  EXPECT_NE(InputErrorOf([&] { wsd::AppendFile(link, false); }).find("symlink"), std::string::npos);
  const std::string folder_link = Path("folder_link");
  fs::create_directory_symlink(dir_, folder_link);
  EXPECT_NE(InputErrorOf([&] { wsd::MakeDirectories(folder_link, "--out"); }).find("symlink"), std::string::npos);
  EXPECT_NE(InputErrorOf([&] { wsd::MakeDirectories(fifo, "--out"); }).find("not a folder"), std::string::npos);
  // A regular file is replaced whole, through a temporary in its folder, and nothing is left beside it.
  wsd::WriteFileAtomically(target, "new\n");
  EXPECT_EQ(Read(target), "new\n");
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(dir_))
    entries += entry.path().filename().string().find(".tmp.") != std::string::npos;
  EXPECT_EQ(entries, 0);
}

TEST_F(FileRuleTest, AnOutputIsNeverOneOfTheInputsUnderAnySpelling) {
  const std::string shard = Path("s0");
  fs::create_directories(shard + "/sub");
  const std::string file = Make("config.yaml", "a: 1\n");
  fs::create_directory_symlink(shard, Path("s0_link"));
  auto refused = [&](const std::string& output, const std::string& input) {
    return !InputErrorOf([&] { wsd::RefuseOutputOverInputs(output, {input}, "OUT"); }).empty();
  };
  EXPECT_TRUE(refused(shard, shard));
  EXPECT_TRUE(refused(dir_.string() + "/./s0/", shard));       // another spelling
  EXPECT_TRUE(refused(dir_.string() + "/s0/sub/../", shard));  // and another
  EXPECT_TRUE(refused(Path("s0_link"), shard));                // through a symlink
  EXPECT_TRUE(refused(dir_.string(), shard));                  // holds the input (--force would empty it)
  EXPECT_TRUE(refused(shard + "/sub/new", shard));             // inside the input
  EXPECT_TRUE(refused(dir_.string(), file));                   // a folder holding the input file
  EXPECT_TRUE(refused(file, file));
  EXPECT_FALSE(refused(Path("s1"), shard));
  EXPECT_FALSE(refused(Path("s00"), shard));           // a common prefix is not containment
  EXPECT_FALSE(refused(Path("out"), Path("absent")));  // an absent input is no input
  const std::string message = InputErrorOf([&] { wsd::RefuseOutputOverInputs(shard, {shard}, "OUT"); });
  EXPECT_NE(message.find("OUT"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos);
}

TEST_F(FileRuleTest, AFolderHasOneWriterAndTheRefusalNamesTheHolder) {
  const std::string folder = dir_.string();
  {
    wsd::FolderLock writer(folder, "--resume");
    const std::string message = InputErrorOf([&] { wsd::FolderLock second(folder, "--out"); });
    EXPECT_NE(message.find("in use by process " + std::to_string(::getpid())), std::string::npos) << message;
    EXPECT_NE(message.find("--out"), std::string::npos) << message;
    EXPECT_FALSE(InputErrorOf([&] { wsd::FolderLock reader(folder, "DIR", wsd::FolderLock::Mode::kShared); }).empty());
  }
  {  // readers share the lock; a writer is refused while one reads
    wsd::FolderLock reader(folder, "DIR", wsd::FolderLock::Mode::kShared);
    wsd::FolderLock another(folder, "DIR", wsd::FolderLock::Mode::kShared);
    EXPECT_FALSE(InputErrorOf([&] { wsd::FolderLock writer(folder, "--out"); }).empty());
  }
  EXPECT_NO_THROW(wsd::FolderLock(folder, "--out"));  // released with its holder
  // A lock is never a file: nothing is left in the folder.
  EXPECT_TRUE(fs::is_empty(folder));
  // Not a folder: refused by name.
  const std::string file = Make("file", "x");
  EXPECT_NE(InputErrorOf([&] { wsd::FolderLock lock(file, "--resume"); }).find("not a folder"), std::string::npos);
}

TEST_F(FileRuleTest, AKilledHoldersLockNeverBlocks) {
  const std::string folder = dir_.string();
  for (int round = 0; round < 3; ++round) {
    int ready[2];
    ASSERT_EQ(::pipe(ready), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
      if (fd < 0 || ::flock(fd, LOCK_EX) != 0) ::_exit(1);
      (void)!::write(ready[1], "x", 1);
      ::pause();
      ::_exit(0);
    }
    char byte = 0;
    ASSERT_EQ(::read(ready[0], &byte, 1), 1);
    const std::string message = InputErrorOf([&] { wsd::FolderLock lock(folder, "--resume"); });
    EXPECT_NE(message.find("process " + std::to_string(child)), std::string::npos) << message;
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    ::close(ready[0]);
    ::close(ready[1]);
    EXPECT_NO_THROW(wsd::FolderLock(folder, "--resume"));  // the kernel released the killed holder's lock
  }
}

std::string Nested(size_t depth, const std::string& filler = "") {
  std::string text = "<?xml version=\"1.0\"?>\n<!-- <a><a><a> -->\n";
  for (size_t i = 0; i < depth; ++i) text += "<a x=\"1 > 0\">" + filler;
  text += "<leaf/>";
  for (size_t i = 0; i < depth; ++i) text += "</a>";
  return text;
}

TEST(XmlGuard, NestingAtTheLimitPassesAndOneBeyondIsRefusedNamingTheByte) {
  EXPECT_NO_THROW(wsd::CheckXmlDepth(Nested(wsd::kMaxXmlDepth), "robot.urdf"));
  try {
    wsd::CheckXmlDepth(Nested(wsd::kMaxXmlDepth + 1), "robot.urdf");
    ADD_FAILURE() << "one level beyond the limit was accepted";
  } catch (const wsd::InputError& error) {
    EXPECT_EQ(error.source(), "robot.urdf");
    EXPECT_EQ(error.key().rfind("byte ", 0), 0u) << error.what();
    EXPECT_NE(std::string(error.what()).find(std::to_string(wsd::kMaxXmlDepth)), std::string::npos);
  }
  // Siblings, empty elements, comments, CDATA and quoted '>' do not nest.
  std::string wide = "<robot>";
  for (int i = 0; i < 10000; ++i) wide += "<link name=\"a>b\"/><!-- <x> --><![CDATA[<y><y>]]><joint></joint>";
  EXPECT_NO_THROW(wsd::CheckXmlDepth(wide + "</robot>", "wide.urdf"));
  // 50 000 nested elements (the probe's 350 KB file) are refused by the scan, without recursion.
  EXPECT_THROW(wsd::CheckXmlDepth(Nested(50000), "deep.urdf"), wsd::InputError);
  EXPECT_NO_THROW(wsd::CheckXmlDepth(Nested(5), "small.urdf", 5));
  EXPECT_THROW(wsd::CheckXmlDepth(Nested(5), "small.urdf", 4), wsd::InputError);
}

}  // namespace
