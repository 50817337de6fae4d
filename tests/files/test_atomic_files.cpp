// files/: a target is replaced whole or not at all; a pair of files in a folder is
// replaced as one; temporaries are unique and never left behind.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "files/atomic_file.h"
#include "files/atomic_folder.h"

namespace has::files {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> listing(const fs::path& folder) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(folder)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

class AtomicFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("has_files_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

// A file-size limit makes write() fail with EFBIG past `bytes`, as a full disk fails
// with ENOSPC; SIGXFSZ, which would kill the process, is ignored meanwhile.
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    old_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    getrlimit(RLIMIT_FSIZE, &old_);
    rlimit limited = old_;
    limited.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &limited);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_handler_);
  }

 private:
  rlimit old_{};
  void (*old_handler_)(int) = nullptr;
};

TEST_F(AtomicFiles, TheTargetChangesOnlyOnCommit) {
  const fs::path target = dir_ / "a.txt";
  write_text(target, "old\n");
  {
    StagedFile staged(target.string());
    staged.write("new, and longer\n");
    staged.sync();
    EXPECT_EQ(read_text(target), "old\n");
    EXPECT_EQ(fs::path(staged.temporary()).parent_path(), dir_) << "not beside the target";
    EXPECT_EQ(read_text(staged.temporary()), "new, and longer\n");
    staged.commit();
  }
  EXPECT_EQ(read_text(target), "new, and longer\n");
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"a.txt"});
}

TEST_F(AtomicFiles, AnUncommittedFileLeavesTheTargetAndNothingElse) {
  const fs::path target = dir_ / "a.txt";
  write_text(target, "old\n");
  {
    StagedFile staged(target.string());
    staged.write("never committed\n");
  }
  EXPECT_EQ(read_text(target), "old\n");
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"a.txt"});
}

// The old fixed name "X.partial" let two writers of one target share a temporary.
TEST_F(AtomicFiles, TwoWritersOfOneTargetHaveTheirOwnTemporaries) {
  const fs::path target = dir_ / "a.txt";
  StagedFile first(target.string()), second(target.string());
  EXPECT_NE(first.temporary(), second.temporary());
  first.write("first\n");
  second.write("second\n");
  first.commit();
  EXPECT_EQ(read_text(target), "first\n");
  second.commit();
  EXPECT_EQ(read_text(target), "second\n");
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"a.txt"});
}

TEST_F(AtomicFiles, TheFileGetsThePermissionsOfAPlainCreate) {
  const mode_t old_mask = ::umask(022);
  write_file_atomically((dir_ / "a.txt").string(), "x");
  ::umask(old_mask);
  struct stat st {};
  ASSERT_EQ(::stat((dir_ / "a.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
}

TEST_F(AtomicFiles, AWriteThatFailsHalfWayLeavesTheOldFile) {
  const fs::path target = dir_ / "a.txt";
  write_text(target, "old\n");
  try {
    FileSizeLimit limit(1000);
    write_file_atomically(target.string(), std::string(5000, 'n'));
    FAIL() << "no FileError";
  } catch (const FileError& e) {
    EXPECT_EQ(e.error(), EFBIG);
    EXPECT_EQ(e.path(), target.string());
    EXPECT_NE(std::string(e.what()).find("cannot write"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_text(target), "old\n");
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"a.txt"});
}

TEST_F(AtomicFiles, ANewPairReplacesTheOldPairAsOne) {
  const fs::path folder = dir_ / "plan";
  replace_folder_files(folder.string(), {{"a.json", "old a\n"}, {"b.csv", "old b\n"}});
  replace_folder_files(folder.string(), {{"a.json", "new a\n"}, {"b.csv", "new b\n"}});
  EXPECT_EQ(read_text(folder / "a.json"), "new a\n");
  EXPECT_EQ(read_text(folder / "b.csv"), "new b\n");
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"plan"}) << "a swap folder was left behind";
  EXPECT_EQ(listing(folder), (std::vector<std::string>{"a.json", "b.csv"}));
}

// Writing the pair file by file (the old write_plan_files) leaves a new a.json beside
// the old b.csv when the second write fails: the mix the swap exists to prevent.
TEST_F(AtomicFiles, ASecondFileThatFailsLeavesTheOldPairWhole) {
  const fs::path folder = dir_ / "plan";
  replace_folder_files(folder.string(), {{"a.json", "old a\n"}, {"b.csv", "old b\n"}});
  try {
    FileSizeLimit limit(1000);
    replace_folder_files(folder.string(), {{"a.json", "new a\n"}, {"b.csv", std::string(5000, 'b')}});
    FAIL() << "no FileError";
  } catch (const FileError& e) {
    EXPECT_EQ(e.error(), EFBIG);
    EXPECT_EQ(e.path(), (folder / "b.csv").string()) << e.what();
  }
  EXPECT_EQ(read_text(folder / "a.json"), "old a\n");
  EXPECT_EQ(read_text(folder / "b.csv"), "old b\n");
  EXPECT_EQ(listing(dir_), std::vector<std::string>{"plan"});
}

TEST_F(AtomicFiles, AFolderHoldingOtherFilesIsNotReplaced) {
  const fs::path folder = dir_ / "plan";
  fs::create_directories(folder);
  write_text(folder / "notes.txt", "mine\n");
  EXPECT_EQ(foreign_entries(folder.string(), {"a.json"}), std::vector<std::string>{"notes.txt"});
  try {
    replace_folder_files(folder.string(), {{"a.json", "x"}});
    FAIL() << "no FileError";
  } catch (const FileError& e) {
    EXPECT_EQ(e.error(), ENOTEMPTY);
    EXPECT_NE(std::string(e.what()).find("notes.txt"), std::string::npos) << e.what();
  }
  EXPECT_EQ(listing(folder), std::vector<std::string>{"notes.txt"});
}

// A file derived from the old set (a plan's figure) goes away with it, so it never
// stands beside a set it was not drawn from; any other file still stops the swap.
// Catches a derived file outliving the swap, or `derived` letting anything through.
TEST_F(AtomicFiles, ADerivedFileGoesWithTheOldSet) {
  const fs::path folder = dir_ / "plan";
  replace_folder_files(folder.string(), {{"a.json", "old a\n"}});
  write_text(folder / "figure.png", "drawn from old a\n");
  replace_folder_files(folder.string(), {{"a.json", "new a\n"}}, {"figure.png"});
  EXPECT_EQ(listing(folder), std::vector<std::string>{"a.json"});
  EXPECT_EQ(read_text(folder / "a.json"), "new a\n");
  write_text(folder / "notes.txt", "mine\n");
  EXPECT_THROW(replace_folder_files(folder.string(), {{"a.json", "x"}}, {"figure.png"}), FileError);
  EXPECT_EQ(read_text(folder / "notes.txt"), "mine\n");
}

// A symlink to the plan folder stays a symlink: the folder it names is replaced.
TEST_F(AtomicFiles, ASymlinkToTheFolderIsFollowed) {
  const fs::path real = dir_ / "real", link = dir_ / "link";
  replace_folder_files(real.string(), {{"a.json", "old\n"}});
  fs::create_directory_symlink(real, link);
  replace_folder_files((link.string() + "/"), {{"a.json", "new\n"}});
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(read_text(real / "a.json"), "new\n");
}

}  // namespace
}  // namespace has::files
