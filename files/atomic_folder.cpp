#include "files/atomic_folder.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <system_error>

#include "files/atomic_file.h"

namespace has::files {
namespace {

namespace fs = std::filesystem;

std::string parent_of(const fs::path& folder) {
  const fs::path parent = folder.parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

// The new set, complete and on disk, in a fresh hidden sibling of `folder`.
std::string stage_sibling(const fs::path& folder, const std::vector<NamedContent>& files) {
  std::string name = ".";  // appended, not "." + ...: GCC 12 warns falsely on that (-Wrestrict)
  name += folder.filename().string();
  name += ".swap-XXXXXX";
  std::string sibling = (folder.parent_path() / name).string();
  if (!::mkdtemp(sibling.data()))
    throw FileError(folder.string(), "cannot create a folder beside it", errno);
  ::chmod(sibling.c_str(), creation_mode(0777));
  try {
    for (const auto& [name, content] : files) {
      StagedFile file(sibling + "/" + name);
      file.write(content);
      file.commit();
    }
  } catch (const FileError& e) {
    std::error_code ignored;
    fs::remove_all(sibling, ignored);
    throw FileError((folder / fs::path(e.path()).filename()).string(), e.step(), e.error());
  }
  return sibling;
}

// Puts `sibling` at `folder`; afterwards `sibling` holds the old folder, if there was one.
void swap_in(const std::string& sibling, const std::string& folder) {
  if (::renameat2(AT_FDCWD, sibling.c_str(), AT_FDCWD, folder.c_str(), RENAME_EXCHANGE) == 0) return;
  if (errno == ENOENT && ::rename(sibling.c_str(), folder.c_str()) == 0) return;
  throw FileError(folder, "cannot swap the new files into place", errno);
}

}  // namespace

std::vector<std::string> foreign_entries(const std::string& folder,
                                         const std::vector<std::string>& names) {
  std::vector<std::string> out;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    const std::string name = entry.path().filename().string();
    if (std::find(names.begin(), names.end(), name) == names.end()) out.push_back(name);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void replace_folder_files(const std::string& folder, const std::vector<NamedContent>& files,
                          const std::vector<std::string>& derived) {
  std::vector<std::string> names = derived;
  for (const auto& file : files) names.push_back(file.first);
  if (const auto foreign = foreign_entries(folder, names); !foreign.empty())
    throw FileError(folder, "holds \"" + foreign.front() + "\", which replacing it would take away",
                    ENOTEMPTY);
  // The real folder: a symlink to it is followed, not replaced; "dir/" is "dir".
  std::error_code error;
  const fs::path target = fs::weakly_canonical(fs::absolute(folder), error);
  if (error) throw FileError(folder, "cannot resolve the folder's path", error.value());
  if (target == target.root_path()) throw FileError(folder, "cannot replace the root folder", EINVAL);
  const std::string sibling = stage_sibling(target, files);
  try {
    swap_in(sibling, target.string());
  } catch (const FileError&) {
    std::error_code ignored;
    fs::remove_all(sibling, ignored);
    throw;
  }
  sync_folder(parent_of(target));
  std::error_code ignored;
  fs::remove_all(sibling, ignored);  // the old set: nothing refers to it any more
}

}  // namespace has::files
