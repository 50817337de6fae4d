// Writing the command line's result files safely: a folder that cannot be made or
// written is an error naming it, and a file appears whole or not at all.
#pragma once

#include <stdexcept>
#include <string>

namespace has {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Creates the folder (and parents) if needed; throws OutputError naming it otherwise.
void ensure_output_folder(const std::string& folder);

// files::write_file_atomically (a unique temporary beside `path`, fsync, rename,
// fsync of the folder), its failure an OutputError naming `path`.
void write_file_atomically(const std::string& path, const std::string& content);

// The shortest decimal text that reads back as the same double.
std::string format_double(double value);

}  // namespace has
