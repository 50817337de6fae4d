// Screenshots and videos from the panel and the keys never overwrite each other: the
// name in the panel ("studio.png") is a base, and each picture gets the next number
// after the highest already in that folder: studio-0001.png, studio-0002.png, ...
#pragma once

#include <string>

namespace has::studio {

// The absolute path of the next free numbered file for `base` (its folder, stem and
// extension): one more than the highest STEM-NNNN.EXT there, from 0001.
std::string next_numbered_path(const std::string& base);

}  // namespace has::studio
