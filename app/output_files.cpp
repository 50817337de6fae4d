#include "app/output_files.h"

#include "files/atomic_file.h"

#include <charconv>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace has {

void ensure_output_folder(const std::string& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error || !std::filesystem::is_directory(folder)) {
    throw OutputError("cannot create output folder " + folder + ": " +
                      (error ? error.message() : "a file of that name exists"));
  }
}

void write_file_atomically(const std::string& path, const std::string& content) {
  try {
    files::write_file_atomically(path, content);
  } catch (const files::FileError& e) {
    throw OutputError("cannot write " + path + ": " + e.step() + ": " + std::strerror(e.error()));
  }
}

std::string format_double(double value) {
  char text[32];
  const auto [end, error] = std::to_chars(text, text + sizeof text, value);
  return error == std::errc() ? std::string(text, end) : std::string("nan");
}

}  // namespace has
