// PNG files of Images (libpng). Writing is atomic: the picture goes to a temporary
// file beside the target, which is renamed over it only when complete, so a reader
// never sees half a file. Errors are RenderError and name the path.
#pragma once

#include <string>

#include "render/image.h"
#include "render/render_error.h"

namespace has {

void write_png(const Image& image, const std::string& path);

// Reads an 8-bit RGB(A/grey) PNG as RGB (alpha dropped): for tests and comparisons.
Image read_png(const std::string& path);

}  // namespace has
