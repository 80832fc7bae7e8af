#include "core/data/dataset_format.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/base/input_error.h"
#include "core/data/ind_format.h"
#include "core/data/interaction_format.h"
#include "core/data/ngsim_format.h"
#include "core/base/atomic_file.h"

namespace gdch {

namespace fs = std::filesystem;

namespace {

bool EndsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

bool IsTrackFile(const std::string& name, DatasetFormat format) {
  switch (format) {
    case DatasetFormat::kInd:
      return EndsWith(name, "_tracks.csv");
    case DatasetFormat::kInteraction:
      return name.rfind("vehicle_tracks_", 0) == 0 && EndsWith(name, ".csv");
    case DatasetFormat::kNgsim:
      return EndsWith(name, ".csv") || EndsWith(name, ".txt");
  }
  return false;
}

}  // namespace

const char* DatasetFormatName(DatasetFormat format) {
  switch (format) {
    case DatasetFormat::kInd:
      return "ind";
    case DatasetFormat::kInteraction:
      return "interaction";
    case DatasetFormat::kNgsim:
      return "ngsim";
  }
  return "ind";
}

bool ParseDatasetFormat(const std::string& name, DatasetFormat* format) {
  for (DatasetFormat f : {DatasetFormat::kInd, DatasetFormat::kInteraction, DatasetFormat::kNgsim})
    if (name == DatasetFormatName(f)) {
      *format = f;
      return true;
    }
  return false;
}

std::vector<RecordingSource> FindRecordings(const std::string& path, DatasetFormat format) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "no such file or folder");
  std::vector<RecordingSource> found;
  if (!fs::is_directory(path, ec)) {
    found.push_back({format, path});
    return found;
  }
  for (const fs::directory_entry& e : fs::directory_iterator(path, ec)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file(ec) || !IsTrackFile(name, format)) continue;
    // NGSIM files have no fixed name: keep those whose header names Vehicle_ID
    if (format == DatasetFormat::kNgsim) {
      std::ifstream in(e.path(), std::ios::binary);
      std::string header;
      std::getline(in, header);
      if (header.find("Vehicle_ID") == std::string::npos) continue;
    }
    found.push_back({format, e.path().string()});
  }
  std::sort(found.begin(), found.end(), [](const RecordingSource& a, const RecordingSource& b) {
    return a.tracks_path < b.tracks_path;
  });
  if (found.empty()) {
    const char* what = format == DatasetFormat::kInd ? "XX_tracks.csv"
                       : format == DatasetFormat::kInteraction
                           ? "vehicle_tracks_*.csv"
                           : "*.csv or *.txt with a Vehicle_ID column";
    throw InputError(path, std::string("no ") + DatasetFormatName(format) +
                               " recording here (looked for " + what + ")");
  }
  return found;
}

Recording ReadRecording(const RecordingSource& source) {
  switch (source.format) {
    case DatasetFormat::kInd:
      return ReadIndRecording(source.tracks_path);
    case DatasetFormat::kInteraction:
      return ReadInteractionRecording(source.tracks_path);
    case DatasetFormat::kNgsim:
      return ReadNgsimRecording(source.tracks_path);
  }
  throw InputError(source.tracks_path, "unknown format");
}

std::vector<std::string> WriteRecording(const Recording& recording, DatasetFormat format,
                                        const std::string& dir) {
  fs::create_directories(dir);
  std::vector<std::pair<std::string, std::string>> files;
  switch (format) {
    case DatasetFormat::kInd: {
      const std::vector<std::string> text = IndFiles(recording);
      const std::string prefix = (fs::path(dir) / (recording.id + "_")).string();
      files = {{prefix + "recordingMeta.csv", text[0]},
               {prefix + "tracksMeta.csv", text[1]},
               {prefix + "tracks.csv", text[2]}};
      break;
    }
    case DatasetFormat::kInteraction: {
      const std::string stem = recording.id.rfind("vehicle_tracks_", 0) == 0
                                   ? recording.id
                                   : "vehicle_tracks_" + recording.id;
      files = {{(fs::path(dir) / (stem + ".csv")).string(), InteractionFile(recording)}};
      break;
    }
    case DatasetFormat::kNgsim:
      files = {{(fs::path(dir) / (recording.id + ".csv")).string(), NgsimFile(recording)}};
      break;
  }
  std::vector<std::string> written;
  for (const auto& [path, text] : files) {
    WriteFileAtomic(path, text);
    written.push_back(path);
  }
  return written;
}

}  // namespace gdch
