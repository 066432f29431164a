#include "photo_files.hpp"

#include "focus_distance.hpp"
#include "focus_layout.hpp"

#include "depthcue/app/front_ends.hpp"
#include "depthcue/core/error.hpp"
#include "depthcue/core/quoted_text.hpp"
#include "depthcue/core/text.hpp"
#include "depthcue/renderer/image.hpp"
#include "depthcue/results/session_writer.hpp"
#include "depthcue/results/trial_record.hpp"

#include <algorithm>
#include <cctype>
#include <fmt/format.h>

namespace depthcue::app {

namespace fs = std::filesystem;

namespace {

bool isPhotoExtension(const std::string& extension) {
  const std::string e = asciiLowercase(extension);
  return e == ".png" || e == ".jpg" || e == ".jpeg" || e == ".tif" || e == ".tiff";
}

} // namespace

SessionPhotos sessionPhotos(const std::string& session, const fs::path& dir) {
  const results::SessionFileContents contents = results::readSessionFile(session);
  results::requireColumns(session, contents.header,
                          {"trial", "experiment", "response", "protocol_sha256"});
  const std::vector<results::TrialRecord> records = results::recordsOf(session, contents);
  if (records.empty()) {
    throw InputError(fmt::format("{}: has no rows", session));
  }
  if (!fs::is_directory(dir)) {
    throw IoError(fmt::format("{}: not a folder of photos", dir.string()));
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && isPhotoExtension(entry.path().extension().string())) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  SessionPhotos out;
  out.protocolSha256 = records.front().protocolSha256;
  for (std::size_t r = 0; r < records.size(); ++r) {
    const results::TrialRecord& record = records[r];
    const int line = static_cast<int>(r + 2);
    if (record.protocolSha256 != out.protocolSha256) {
      throw InputError(fmt::format("{}, but row 1's is {}: one session, one protocol",
                                   record.protocolSha256, out.protocolSha256),
                       SourceLocation{session, line, 0, "column 'protocol_sha256'"});
    }
    if (record.experiment != "focus-squares") {
      throw InputError(fmt::format("{}; a focus stack is a focus-squares session",
                                   quotedText(record.experiment)),
                       SourceLocation{session, line, 0, "column 'experiment'"});
    }
    const std::string prefix = fmt::format("trial_{:03d}", record.trial);
    std::vector<fs::path> matches;
    for (const auto& f : files) {
      const std::string stem = f.stem().string();
      if (stem == prefix || stem.starts_with(prefix + "_")) {
        matches.push_back(f);
      }
    }
    if (matches.size() != 1) {
      throw InputError(fmt::format("trial {}: {} photos in {} named {}* (.png, .jpg, .jpeg, .tif, "
                                   ".tiff); need exactly one",
                                   record.trial, matches.size(), dir.string(), prefix),
                       SourceLocation{session, line, 0, "column 'trial'"});
    }
    SessionPhoto photo;
    photo.path = matches.front();
    std::string text = record.response;
    std::string column = "response";
    if (text.empty()) {
      for (const auto& [factor, level] : record.conditions) {
        if (factor == "focusSetting") {
          text = level;
          column = "focusSetting";
        }
      }
    }
    const auto entered = parseFocusDistanceMm(text);
    if (const auto exif = exifSubjectDistanceMm(photo.path)) {
      photo.focusMm = *exif;
      photo.focusSource = "exif";
      if (entered && std::abs(*entered - *exif) > 0.02 * *exif) {
        out.notes.push_back(fmt::format("{}:{}: trial {}: {} says {:g} mm, the session {:g} mm; "
                                        "using the photo's EXIF distance",
                                        session, line, record.trial, photo.path.filename().string(),
                                        *exif, *entered));
      }
    } else {
      const auto& mm = entered;
      if (!mm) {
        throw InputError(fmt::format("{} is not a focus distance (a number in mm, or with mm, cm "
                                     "or m), and {} has no EXIF SubjectDistance",
                                     quotedText(text), photo.path.filename().string()),
                         SourceLocation{session, line, 0, fmt::format("column '{}'", column)});
      }
      photo.focusMm = *mm;
      photo.focusSource = "session";
    }
    out.photos.push_back(std::move(photo));
  }
  return out;
}

analysis::GreyImage readPhotoGrey(const fs::path& path) {
  const std::string extension = asciiLowercase(path.extension().string());
  if (extension != ".png") {
    if (frontEnds().readPhoto == nullptr) {
      throw InputError(
          fmt::format("{}: {}", path.string(), builtWithoutGui("reading JPEG and TIFF photos")));
    }
    return frontEnds().readPhoto(path);
  }
  return greyOf(renderer::readPng(path));
}

} // namespace depthcue::app
