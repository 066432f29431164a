#include "front_ends_gui.hpp"

#include "depthcue/core/error.hpp"

#include <QImage>
#include <QImageReader>
#include <QRgba64>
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
  // 16 bits per channel, then the same Rec. 709 luma as PNG photos get (greyOf), so a photo
  // measures the same whichever format it was saved in.
  const QImage rgb = image.convertToFormat(QImage::Format_RGBX64);
  analysis::GreyImage out;
  out.width = rgb.width();
  out.height = rgb.height();
  out.pixels.resize(static_cast<std::size_t>(out.width) * out.height);
  for (int y = 0; y < out.height; ++y) {
    const auto* line = reinterpret_cast<const QRgba64*>(rgb.constScanLine(y));
    for (int x = 0; x < out.width; ++x) {
      const QRgba64 p = line[x];
      out.pixels[static_cast<std::size_t>(y) * out.width + x] =
          static_cast<float>((0.2126 * p.red() + 0.7152 * p.green() + 0.0722 * p.blue()) / 65535.0);
    }
  }
  return out;
}

} // namespace depthcue::app
