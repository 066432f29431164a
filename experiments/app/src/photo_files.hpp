#pragma once

// The photos of a focus-squares session: which file belongs to which row, at what focus
// distance, read as grey images for `depthcue analyze focus-stack`.

#include "depthcue/analysis/focus_stack.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace depthcue::app {

// "600", "600 mm", "60 cm", "0.6 m" (spaces optional) -> 600; nullopt for anything else or a
// distance <= 0.
std::optional<double> parseFocusDistanceMm(std::string_view text);

struct SessionPhoto {
  std::filesystem::path path;
  double focusMm = 0.0;
  std::string focusSource; // "session" or "exif"
};

struct SessionPhotos {
  std::string protocolSha256; // of the first row
  std::vector<SessionPhoto> photos;
};

// Every row of the focus-squares session `session` and its photo in `dir`: the one file
// whose name starts with trial_NNN (the row's trial, three digits, then '_' or '.') and ends
// in .png, .jpg, .jpeg, .tif or .tiff (any case). The focus distance is the photo's EXIF
// SubjectDistance where a JPEG or TIFF has one, else the row's response (or, when that is
// empty, its focusSetting level). InputError "SESSION:LINE: ..." for a row of another
// experiment, a focus that is not a distance, no or several photos.
SessionPhotos sessionPhotos(const std::string& session, const std::filesystem::path& dir);

// The photo as grey values in [0, 1]: PNG through libpng (luma of RGB), JPEG and TIFF through
// Qt's image reader where depthcue has its GUI (else an error saying so).
analysis::GreyImage readPhotoGrey(const std::filesystem::path& path);

} // namespace depthcue::app
