// app/output_files.h: the shortest round-trip number text, atomic writes that leave
// nothing behind when they fail, and output folders that cannot be made.
#include <gtest/gtest.h>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <random>

#include "app/output_files.h"
#include "test_support.h"

namespace has {
namespace {

namespace fs = std::filesystem;
using test::read_text;
using test::TempFolder;
using test::write_text;

// strtod of the whole text, and the text is nothing but the number.
::testing::AssertionResult reads_back_bitwise(double value) {
  const std::string text = format_double(value);
  char* end = nullptr;
  const double back = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size()) {
    return ::testing::AssertionFailure() << "\"" << text << "\" is not one whole number";
  }
  if (std::bit_cast<std::uint64_t>(back) != std::bit_cast<std::uint64_t>(value)) {
    return ::testing::AssertionFailure()
           << "\"" << text << "\" reads back as " << std::hexfloat << back << ", not " << value;
  }
  return ::testing::AssertionSuccess();
}

// What an OutputError says, or "" when none is thrown.
template <typename F>
std::string output_error(F&& f) {
  try {
    f();
  } catch (const OutputError& e) {
    return e.what();
  }
  return "";
}

TEST(FormatDouble, AwkwardDoublesReadBackBitForBit) {
  const double awkward[] = {0.1,
                            0.1 + 0.2,
                            1.0 / 3.0,
                            -2.0 / 3.0,
                            std::numbers::pi,
                            1e23,
                            9007199254740993.0,  // 2^53 + 1 rounds to 2^53
                            std::nextafter(1.0, 2.0),
                            std::nextafter(1.0, 0.0),
                            DBL_MAX,
                            -DBL_MAX,
                            DBL_MIN,
                            std::numeric_limits<double>::denorm_min(),
                            -std::numeric_limits<double>::denorm_min(),
                            2.2250738585072009e-308,  // largest subnormal
                            0.0,
                            -0.0,
                            1e-7,
                            123456789012345678.0,
                            0.010000000000000009,
                            std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity()};
  for (double v : awkward) EXPECT_TRUE(reads_back_bitwise(v));
}

TEST(FormatDouble, RandomBitPatternsReadBackBitForBit) {
  std::mt19937_64 random(20110509);
  int checked = 0;
  for (int n = 0; n < 200000; ++n) {
    const double v = std::bit_cast<double>(random());
    if (!std::isfinite(v)) continue;
    ++checked;
    ASSERT_TRUE(reads_back_bitwise(v)) << "after " << checked << " good ones";
  }
  EXPECT_GT(checked, 190000);
}

TEST(FormatDouble, IsTheShortestText) {
  EXPECT_EQ(format_double(0.1), "0.1");
  EXPECT_EQ(format_double(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(format_double(1.0), "1");
  EXPECT_EQ(format_double(-0.0), "-0");
  EXPECT_EQ(format_double(1e23), "1e+23");
  EXPECT_EQ(format_double(std::numeric_limits<double>::denorm_min()), "5e-324");
  EXPECT_EQ(format_double(DBL_MAX), "1.7976931348623157e+308");
}

TEST(FormatDouble, NanIsWrittenAsNan) {
  const std::string text = format_double(std::numeric_limits<double>::quiet_NaN());
  EXPECT_TRUE(std::isnan(std::strtod(text.c_str(), nullptr))) << text;
}

TEST(WriteFileAtomically, WritesAndReplacesTheWholeFileWithNothingLeftBeside) {
  TempFolder tmp;
  const std::string path = tmp / "out.txt";
  write_file_atomically(path, "first version, rather long\n");
  write_file_atomically(path, "second\n");
  EXPECT_EQ(read_text(path), "second\n");
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(tmp.path())) {
    ++entries;
    EXPECT_EQ(entry.path().filename(), "out.txt");
  }
  EXPECT_EQ(entries, 1);
}

TEST(WriteFileAtomically, UnderARegularFileThrowsNamingThePathAndLeavesNoFile) {
  TempFolder tmp;
  const std::string file = tmp / "plain_file";
  write_text(file, "not a folder\n");
  const std::string path = file + "/summary.json";
  const std::string error = output_error([&] { write_file_atomically(path, "{}\n"); });
  ASSERT_FALSE(error.empty()) << "no OutputError";
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_EQ(read_text(file), "not a folder\n");
  EXPECT_TRUE(fs::is_regular_file(file));
  int entries = 0;
  for (const auto& entry : fs::directory_iterator(tmp.path())) {
    ++entries;
    static_cast<void>(entry);
  }
  EXPECT_EQ(entries, 1);
}

TEST(WriteFileAtomically, IntoProcThrowsNamingThePathAndLeavesNoFile) {
  const std::string path = "/proc/has_app_test_no_such_file";
  const std::string error = output_error([&] { write_file_atomically(path, "x\n"); });
  ASSERT_FALSE(error.empty()) << "no OutputError";
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

// The temporary file can be written but not renamed over a folder: the temporary
// must be removed again, and the folder left alone.
TEST(WriteFileAtomically, OverAFolderThrowsAndRemovesItsTemporaryFile) {
  TempFolder tmp;
  const std::string path = tmp / "a_folder";
  fs::create_directory(path);
  write_text(path + "/inside.txt", "keep\n");
  const std::string error = output_error([&] { write_file_atomically(path, "x\n"); });
  ASSERT_FALSE(error.empty()) << "no OutputError";
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_TRUE(fs::is_directory(path));
  EXPECT_EQ(read_text(path + "/inside.txt"), "keep\n");
  for (const auto& entry : fs::directory_iterator(tmp.path())) {
    EXPECT_EQ(entry.path().filename(), "a_folder") << "left behind";
  }
}

TEST(EnsureOutputFolder, CreatesMissingParents) {
  TempFolder tmp;
  const std::string folder = tmp / "a/b/c";
  ensure_output_folder(folder);
  EXPECT_TRUE(fs::is_directory(folder));
  ensure_output_folder(folder);  // already there: fine
  EXPECT_TRUE(fs::is_directory(folder));
}

TEST(EnsureOutputFolder, APathThatIsAFileThrowsNamingItAndKeepsTheFile) {
  TempFolder tmp;
  const std::string file = tmp / "taken";
  write_text(file, "data\n");
  const std::string error = output_error([&] { ensure_output_folder(file); });
  ASSERT_FALSE(error.empty()) << "no OutputError";
  EXPECT_NE(error.find(file), std::string::npos) << error;
  EXPECT_EQ(read_text(file), "data\n");
}

TEST(EnsureOutputFolder, APathUnderAFileThrowsNamingIt) {
  TempFolder tmp;
  const std::string file = tmp / "taken";
  write_text(file, "data\n");
  const std::string folder = file + "/sub";
  const std::string error = output_error([&] { ensure_output_folder(folder); });
  ASSERT_FALSE(error.empty()) << "no OutputError";
  EXPECT_NE(error.find(folder), std::string::npos) << error;
}

}  // namespace
}  // namespace has
