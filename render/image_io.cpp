#include "render/image_io.h"

#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace has {

void write_png(const Image& image, const std::string& path) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != static_cast<std::size_t>(image.width) * image.height * 3)
    throw RenderError("cannot write " + path + ": the image is empty or its pixel buffer (" +
                      std::to_string(image.rgb.size()) + " bytes) does not match " +
                      std::to_string(image.width) + "x" + std::to_string(image.height) + " RGB");
  const std::filesystem::path target(path);
  std::filesystem::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec))
    throw RenderError("cannot write " + path + ": the folder " + dir.string() + " does not exist");

  std::string tmp = (dir / (std::string(".") + target.filename().string() + ".tmp-XXXXXX")).string();
  const int fd = mkstemp(tmp.data());
  if (fd < 0)
    throw RenderError("cannot write " + path + ": cannot create a file in " + dir.string() +
                      ": " + std::strerror(errno));
  FILE* file = fdopen(fd, "wb");
  if (file == nullptr) {
    const int err = errno;
    close(fd);
    unlink(tmp.c_str());
    throw RenderError("cannot write " + path + ": " + std::strerror(err));
  }

  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  const bool encoded = png_image_write_to_stdio(&png, file, 0, image.rgb.data(),
                                                image.width * 3, nullptr) != 0;
  const std::string png_message = png.message;
  png_image_free(&png);
  const bool flushed = std::fflush(file) == 0 && fsync(fileno(file)) == 0;
  const int err = errno;
  const bool closed = std::fclose(file) == 0;
  if (!encoded || !flushed || !closed) {
    unlink(tmp.c_str());
    throw RenderError("cannot write " + path + ": " +
                      (!encoded ? "libpng: " + png_message : std::string(std::strerror(err))));
  }
  // The temporary file is 0600 (mkstemp); give the picture the usual permissions.
  const mode_t mask = umask(0);
  umask(mask);
  chmod(tmp.c_str(), 0666 & ~mask);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int rename_err = errno;
    unlink(tmp.c_str());
    throw RenderError("cannot write " + path + ": " + std::strerror(rename_err));
  }
}

Image read_png(const std::string& path) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&png, path.c_str()))
    throw RenderError("cannot read " + path + ": " + png.message);
  png.format = PNG_FORMAT_RGB;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) {
    const std::string message = png.message;
    png_image_free(&png);
    throw RenderError("cannot read " + path + ": " + message);
  }
  return image;
}

}  // namespace has
