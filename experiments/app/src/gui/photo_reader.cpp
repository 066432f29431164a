#include "front_ends_gui.hpp"

#include "depthcue/core/error.hpp"

#include <QImage>
#include <QImageReader>
#include <QString>
#include <fmt/format.h>

namespace depthcue::app {

analysis::GreyImage readPhotoWithQt(const std::filesystem::path& path) {
  QImageReader reader(QString::fromStdString(path.string()));
  // Camera JPEGs carry their orientation in EXIF; the photo is measured as it was taken.
  reader.setAutoTransform(false);
  const QImage image = reader.read();
  if (image.isNull()) {
    throw InputError(fmt::format("{}: cannot read the photo: {}", path.string(),
                                 reader.errorString().toStdString()));
  }
  const QImage grey = image.convertToFormat(QImage::Format_Grayscale16);
  analysis::GreyImage out;
  out.width = grey.width();
  out.height = grey.height();
  out.pixels.resize(static_cast<std::size_t>(out.width) * out.height);
  for (int y = 0; y < out.height; ++y) {
    const auto* line = reinterpret_cast<const quint16*>(grey.constScanLine(y));
    for (int x = 0; x < out.width; ++x) {
      out.pixels[static_cast<std::size_t>(y) * out.width + x] =
          static_cast<float>(line[x] / 65535.0);
    }
  }
  return out;
}

} // namespace depthcue::app
