#include "render/png_writer.h"

#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include <png.h>
#include <sys/stat.h>

#include "core/io/atomic_file.h"

namespace vmsim::render {

void writePng(const std::string& path, const std::uint8_t* rgb, int width, int height) {
  if (width <= 0 || height <= 0) {
    std::ostringstream msg;
    msg << "png '" << path << "': bad size " << width << "x" << height;
    throw std::runtime_error(msg.str());
  }
  const std::string tmp = temporaryPathFor(path, ".png");
  png_image image;
  std::memset(&image, 0, sizeof(image));
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = PNG_FORMAT_RGB;
  const png_int_32 stride = static_cast<png_int_32>(width) * 3;
  if (png_image_write_to_file(&image, tmp.c_str(), 0, rgb, stride, nullptr) == 0) {
    const std::string why = image.message;
    png_image_free(&image);
    discardFile(tmp);
    throw std::runtime_error("cannot write png '" + path + "': " + why);
  }
  publishFile(tmp, path);
}

PngSequenceSink::PngSequenceSink(const std::string& dir, int width, int height, const std::string& prefix)
    : dir_(dir), prefix_(prefix), width_(width), height_(height) {
  struct stat st {};
  if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
    throw std::runtime_error("png sequence: directory '" + dir + "' does not exist");
  }
  if (width <= 0 || height <= 0) {
    std::ostringstream msg;
    msg << "png sequence '" << dir << "': bad size " << width << "x" << height;
    throw std::runtime_error(msg.str());
  }
}

std::string PngSequenceSink::framePath(long index) const {
  char number[32];
  std::snprintf(number, sizeof(number), "%06ld", index);
  return dir_ + "/" + prefix_ + number + ".png";
}

void PngSequenceSink::write(const std::uint8_t* rgb) {
  writePng(framePath(frames_), rgb, width_, height_);
  ++frames_;
}

}  // namespace vmsim::render
