#include "files/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <utility>

namespace has::files {
namespace {

std::string folder_of(const std::string& path) {
  const std::string parent = std::filesystem::path(path).parent_path().string();
  return parent.empty() ? std::string(".") : parent;
}

// ".NAME.XXXXXX" beside the target: hidden, and never the target's own name.
std::string temporary_template(const std::string& target) {
  const std::filesystem::path path(target);
  std::string name = ".";  // appended, not "." + ...: GCC 12 warns falsely on that (-Wrestrict)
  name += path.filename().string();
  name += ".XXXXXX";
  return (path.parent_path() / name).string();
}

}  // namespace

FileError::FileError(const std::string& path, const std::string& step, int error)
    : std::runtime_error(path + ": " + step + ": " + std::strerror(error)),
      path_(path),
      step_(step),
      error_(error) {}

StagedFile::StagedFile(std::string target) : target_(std::move(target)) {
  if (std::filesystem::path(target_).filename().empty())
    throw FileError(target_, "the path names a folder, not a file", EISDIR);
  temporary_ = temporary_template(target_);
  fd_ = ::mkostemp(temporary_.data(), O_CLOEXEC);
  if (fd_ < 0) throw FileError(target_, "cannot create a file in its folder", errno);
  // mkstemp makes the file 0600; a plain create would give 0666 less the umask.
  ::fchmod(fd_, creation_mode(0666));
}

StagedFile::~StagedFile() {
  if (fd_ >= 0) ::close(fd_);
  if (!committed_) ::unlink(temporary_.c_str());
}

void StagedFile::write(std::string_view bytes) {
  if (fd_ < 0) throw FileError(target_, "cannot write after the file was synced", EBADF);
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw FileError(target_, "cannot write", errno);
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

void StagedFile::sync() {
  if (fd_ < 0) return;
  // Without fsync a crash soon after the rename can leave an empty file on some file
  // systems (ext4 delayed allocation), which is what the temporary is meant to prevent.
  const int synced = ::fsync(fd_) == 0 ? 0 : errno;
  const int closed = ::close(fd_) == 0 ? 0 : errno;
  fd_ = -1;
  if (synced != 0) throw FileError(target_, "cannot write it to disk (fsync)", synced);
  if (closed != 0) throw FileError(target_, "cannot write it to disk (close)", closed);
}

void StagedFile::commit() {
  sync();
  if (::rename(temporary_.c_str(), target_.c_str()) != 0)
    throw FileError(target_, "cannot move the new file into place", errno);
  committed_ = true;
  sync_folder(folder_of(target_));
}

void write_file_atomically(const std::string& path, std::string_view content) {
  StagedFile file(path);
  file.write(content);
  file.commit();
}

void commit_together(std::initializer_list<StagedFile*> files) {
  for (StagedFile* f : files) f->sync();
  for (StagedFile* f : files) f->commit();
}

unsigned creation_mode(unsigned requested) {
  // umask can only be read by setting it; this process is the only one that sets it.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  return requested & ~static_cast<unsigned>(mask);
}

void sync_folder(const std::string& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) throw FileError(folder, "cannot open the folder to sync it", errno);
  const int synced = ::fsync(fd) == 0 ? 0 : errno;
  ::close(fd);
  // Some file systems cannot fsync a folder (EINVAL): the rename is as durable as
  // they make it, which is not an error of the write.
  if (synced != 0 && synced != EINVAL) throw FileError(folder, "cannot sync the folder", synced);
}

}  // namespace has::files
