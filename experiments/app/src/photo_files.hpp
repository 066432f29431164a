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

struct SessionPhoto {
  std::filesystem::path path;
  double focusMm = 0.0;
  std::string focusSource; // "session" or "exif"
};

struct SessionPhotos {
  std::string protocolSha256; // every row's (they must agree)
  std::vector<SessionPhoto> photos;
  // Where a photo's EXIF distance and the row's differ by more than 2 %: the EXIF one is
  // used, and the note says so.
  std::vector<std::string> notes;
};

// Every row of the focus-squares session `session` and its photo in `dir`: the one file
// whose name starts with trial_NNN (the row's trial, three digits, then '_' or '.') and ends
// in .png, .jpg, .jpeg, .tif or .tiff (any case). The focus distance is the photo's EXIF
// SubjectDistance where a JPEG or TIFF has one, else the row's response (or, when that is
// empty, its focusSetting level). InputError "SESSION:LINE: ..." for a row of another
// experiment or protocol, a focus that is not a distance, no or several photos.
SessionPhotos sessionPhotos(const std::string& session, const std::filesystem::path& dir);

// The photo as grey values in [0, 1]: PNG through libpng (luma of RGB), JPEG and TIFF through
// Qt's image reader where depthcue has its GUI (else an error saying so).
analysis::GreyImage readPhotoGrey(const std::filesystem::path& path);

} // namespace depthcue::app
