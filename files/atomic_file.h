// Files that appear whole or not at all. A StagedFile is written under a unique hidden
// name beside its target (mkstemp: ".NAME.XXXXXX" in the same folder, so the final
// rename stays on one file system and two writers never share a temporary), fsynced,
// renamed onto the target, and the folder fsynced so the rename itself survives a
// crash. A staged file that is never committed is removed: the target keeps its old
// content, whatever failed (a full disk, a kill of the writer, a folder in the way).
#pragma once

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>

namespace has::files {

// A file-system call that failed: what() is "PATH: STEP: strerror(error)".
class FileError : public std::runtime_error {
 public:
  FileError(const std::string& path, const std::string& step, int error);
  const std::string& path() const { return path_; }
  const std::string& step() const { return step_; }
  int error() const { return error_; }  // the errno

 private:
  std::string path_, step_;
  int error_;
};

class StagedFile {
 public:
  // Creates the temporary beside `target` (mode 0666 less the umask, like a plain
  // create). Throws FileError when the folder does not allow it.
  explicit StagedFile(std::string target);
  ~StagedFile();  // removes the temporary unless committed
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;

  const std::string& target() const { return target_; }
  const std::string& temporary() const { return temporary_; }

  // Appends bytes. Throws FileError (e.g. ENOSPC).
  void write(std::string_view bytes);
  // fsync and close: the content is on disk. Throws FileError. Idempotent.
  void sync();
  // sync(), rename onto the target, fsync the folder. Throws FileError (then the
  // temporary is removed and the target untouched).
  void commit();

 private:
  std::string target_, temporary_;
  int fd_ = -1;
  bool committed_ = false;
};

// Writes `content` to `path` through a StagedFile. Throws FileError.
void write_file_atomically(const std::string& path, std::string_view content);

// Syncs every file first, then renames them in the order given: no target changes
// unless every content is safely on disk. (Between two renames the set is mixed for
// as long as one rename takes; use replace_folder_files for a pair that must never
// be seen mixed.)
void commit_together(std::initializer_list<StagedFile*> files);

// The permission bits a plain create with `requested` would give (less the umask):
// mkstemp and mkdtemp make their files private, which a result file should not be.
unsigned creation_mode(unsigned requested);

// fsync of a folder, so that the names created or renamed in it are durable.
void sync_folder(const std::string& folder);

}  // namespace has::files
