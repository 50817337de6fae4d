// Shared by the app tests: a fresh temporary folder per test (removed afterwards),
// reading and writing small text files, and splitting the CSV files the app writes.
#pragma once

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace has::test {

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// A folder of its own under the system's temporary folder, named after the running
// test and this process, so that tests run in parallel (ctest -j) never share one.
class TempFolder {
 public:
  TempFolder() {
    static std::atomic<int> counter{0};
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string label = info ? std::string(info->test_suite_name()) + "." + info->name() : "suite";
    for (char& c : label) {
      if (c == '/') c = '_';
    }
    path_ = std::filesystem::temp_directory_path() /
            ("has_app_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" +
             label);
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

inline std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string::size_type begin = 0;
  for (;;) {
    const auto end = text.find(separator, begin);
    parts.push_back(text.substr(begin, end == std::string::npos ? std::string::npos : end - begin));
    if (end == std::string::npos) return parts;
    begin = end + 1;
  }
}

// The lines of a file that ends with a newline (the empty piece after it dropped).
inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines = split(text, '\n');
  if (!lines.empty() && lines.back().empty()) lines.pop_back();
  return lines;
}

// {width, height} from the IHDR chunk of a whole PNG file, or {-1, -1}.
inline std::pair<long, long> png_size(const std::string& path) {
  const std::string png = read_text(path);
  const std::string signature = "\x89PNG\r\n\x1a\n";
  const std::string end = std::string("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  if (png.size() < 33 + end.size() || png.compare(0, 8, signature) != 0 ||
      png.compare(12, 4, "IHDR") != 0 || png.compare(png.size() - 12, 12, end) != 0) {
    return {-1, -1};
  }
  const auto be32 = [&](std::size_t at) {
    long v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = v * 256 + static_cast<unsigned char>(png[at + k]);
    return v;
  };
  return {be32(16), be32(20)};
}

inline const char* kCsvHeader = "t,theta,omega,P1,P2,i,vv1,vv2,vm,tau_a,tau_m,h1,h2";

#ifndef HAS_STUDIO_EXE
#error "HAS_STUDIO_EXE must name the hybrid-studio executable"
#endif

inline std::string quoted(const std::string& word) {
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

struct Exited {
  int exit_code = -1;  // -1: did not exit normally
  std::string out, err;
};

// Runs hybrid-studio with the (already quoted) arguments, after `prefix` (environment
// assignments, a wrapper such as xvfb-run); stdout and stderr go to files in `tmp`,
// outside any output folder the test looks at.
inline Exited studio(const std::string& arguments, const TempFolder& tmp,
                     const std::string& prefix = "") {
  const std::string out = tmp / "_stdout.txt", err = tmp / "_stderr.txt";
  const std::string command = prefix + quoted(HAS_STUDIO_EXE) + " " + arguments + " >" +
                              quoted(out) + " 2>" + quoted(err) + " </dev/null";
  const int status = std::system(command.c_str());
  Exited run;
  if (status != -1 && WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
  run.out = read_text(out);
  run.err = read_text(err);
  return run;
}

}  // namespace has::test
