// A folder whose files are replaced as one: a reader (or a crash, a full disk, a kill)
// sees the complete old set or the complete new set, never a mix.
//
// The new files are written into a fresh hidden sibling folder (mkdtemp beside
// `folder`), each fsynced, the sibling fsynced; then the two folders are swapped with
// renameat2(RENAME_EXCHANGE) (a plain rename when `folder` does not exist yet) and the
// parent fsynced; the old files, now in the sibling, are removed last. A leftover
// hidden sibling (".NAME.swap-XXXXXX") after a kill holds only a complete old or new
// set, never anything the folder still needs.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace has::files {

using NamedContent = std::pair<std::string, std::string>;  // file name, bytes

// Names in `folder` that replace_folder_files would take away: everything except
// `names`. Empty when the folder is missing.
std::vector<std::string> foreign_entries(const std::string& folder,
                                         const std::vector<std::string>& names);

// Replaces the folder by one holding exactly `files`. Throws FileError, and then the
// folder is untouched. Refuses (FileError, ENOTEMPTY) when the folder holds anything
// else, which the swap would take away, except the names in `derived`: files made
// from the old set (a plan's figure), which must go with it rather than outlive it.
void replace_folder_files(const std::string& folder, const std::vector<NamedContent>& files,
                          const std::vector<std::string>& derived = {});

}  // namespace has::files
