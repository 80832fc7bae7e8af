#include "core/data/dataset_format.h"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/base/input_error.h"
#include "core/data/commonroad_format.h"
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
    case DatasetFormat::kCommonRoad:
      return EndsWith(name, ".xml");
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
    case DatasetFormat::kCommonRoad:
      return "commonroad";
  }
  return "ind";
}

bool ParseDatasetFormat(const std::string& name, DatasetFormat* format) {
  for (DatasetFormat f : {DatasetFormat::kInd, DatasetFormat::kInteraction, DatasetFormat::kNgsim,
                          DatasetFormat::kCommonRoad})
    if (name == DatasetFormatName(f)) {
      *format = f;
      return true;
    }
  return false;
}

namespace {

// the name of the folder holding `file`, made absolute first so that "." has one
std::string HoldingFolderName(const fs::path& file) {
  std::error_code ec;
  fs::path holder = fs::absolute(file, ec).parent_path();
  while (!holder.empty() && (holder.filename() == "." || holder.filename().empty()) &&
         holder != holder.root_path())
    holder = holder.parent_path();
  return holder.filename().string();
}

// NGSIM files have no fixed name: those whose header names Vehicle_ID
bool HasNgsimHeader(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string header;
  std::getline(in, header);
  return header.find("Vehicle_ID") != std::string::npos;
}

// hidden folders (INTERACTION ships a .TestScenarioForScripts/) are not recordings
bool InHiddenFolder(const fs::path& relative) {
  for (const fs::path& part : relative.parent_path())
    if (!part.empty() && part.string()[0] == '.' && part != "." && part != "..") return true;
  return false;
}

// the locations of recordings found under one root: their folders relative to it, less the
// leading folders all share (recorded_trackfiles/ of INTERACTION); a recording directly in
// the root (or in the one folder all share) keeps the name of the folder holding it
void NameLocations(const std::vector<fs::path>& folders, std::vector<RecordingSource>* found) {
  std::vector<std::vector<std::string>> parts;
  for (const fs::path& f : folders) {
    parts.emplace_back();
    for (const fs::path& p : f) parts.back().push_back(p.string());
  }
  size_t common = 0;
  while (!parts.empty() && std::all_of(parts.begin(), parts.end(), [&](const auto& p) {
    return p.size() > common && p[common] == parts[0][common];
  }))
    ++common;
  for (size_t k = 0; k < parts.size(); ++k) {
    const std::vector<std::string>& p = parts[k];
    if (p.empty()) continue;  // (the holding folder's name, set already)
    std::string location;
    for (size_t c = std::min(common, p.size() - 1); c < p.size(); ++c)
      location += (location.empty() ? "" : "/") + p[c];
    (*found)[k].location = location;
  }
}

}  // namespace

std::vector<RecordingSource> FindRecordings(const std::string& path, DatasetFormat format) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw InputError(path, "no such file or folder");
  std::vector<RecordingSource> found;
  if (!fs::is_directory(path, ec)) {
    found.push_back({format, path, HoldingFolderName(path)});
  } else {
    const fs::path root(path);
    std::vector<fs::path> folders;  // each recording's folder relative to the root
    for (auto it = fs::recursive_directory_iterator(
             root, fs::directory_options::skip_permission_denied, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (ec) throw InputError(path, "cannot search the folder: " + ec.message());
      const fs::path relative = it->path().lexically_relative(root);
      const std::string name = it->path().filename().string();
      if (!it->is_regular_file(ec) || !IsTrackFile(name, format) || InHiddenFolder(relative))
        continue;
      if (format == DatasetFormat::kNgsim && !HasNgsimHeader(it->path())) continue;
      if (format == DatasetFormat::kCommonRoad && !IsCommonRoadFile(it->path().string())) continue;
      found.push_back({format, it->path().string(), HoldingFolderName(it->path())});
      folders.push_back(relative.parent_path());
    }
    NameLocations(folders, &found);
  }
  std::sort(found.begin(), found.end(), [](const RecordingSource& a, const RecordingSource& b) {
    return a.tracks_path < b.tracks_path;
  });
  // inD names its location in the recording meta file
  if (format == DatasetFormat::kInd)
    for (RecordingSource& source : found) {
      const std::string location = IndLocationOf(source.tracks_path);
      if (!location.empty()) source.location = location;
    }
  if (found.empty()) {
    const char* what = format == DatasetFormat::kInd ? "XX_tracks.csv"
                       : format == DatasetFormat::kInteraction ? "vehicle_tracks_*.csv"
                       : format == DatasetFormat::kNgsim       ? "*.csv or *.txt with a Vehicle_ID column"
                                                               : "*.xml with a <commonRoad> root";
    throw InputError(path, std::string("no ") + DatasetFormatName(format) +
                               " recording here or in its subfolders (looked for " + what + ")");
  }
  return found;
}

std::string FlatName(const std::string& text) {
  std::string out = text;
  for (char& c : out)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
          c == '.' || c == '_' || c == '-'))
      c = '-';
  return out;
}

std::vector<RecordingSource> SelectLocations(const std::vector<RecordingSource>& sources,
                                             const std::vector<std::string>& locations) {
  std::vector<std::string> known;
  for (const RecordingSource& s : sources)
    if (std::find(known.begin(), known.end(), s.location) == known.end())
      known.push_back(s.location);
  auto matches = [](const std::string& wanted, const std::string& location) {
    return wanted == location || wanted == FlatName(location);
  };
  for (const std::string& wanted : locations) {
    bool any = false;
    for (const std::string& k : known) any = any || matches(wanted, k);
    if (!any) {
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError("--locations", "no recording of location \"" + wanted +
                                          "\" (locations found: " + list + ")");
    }
  }
  std::vector<RecordingSource> selected;
  for (const RecordingSource& s : sources)
    for (const std::string& wanted : locations)
      if (matches(wanted, s.location)) {
        selected.push_back(s);
        break;
      }
  return selected;
}

Recording ReadRecording(const RecordingSource& source) {
  Recording rec;
  switch (source.format) {
    case DatasetFormat::kInd:
      rec = ReadIndRecording(source.tracks_path);
      break;
    case DatasetFormat::kInteraction:
      rec = ReadInteractionRecording(source.tracks_path);
      break;
    case DatasetFormat::kNgsim:
      rec = ReadNgsimRecording(source.tracks_path);
      break;
    case DatasetFormat::kCommonRoad:
      rec = ReadCommonRoadRecordingFile(source.tracks_path);
      break;
  }
  if (rec.location.empty()) rec.location = source.location;
  return rec;
}

std::vector<std::string> WriteRecording(const Recording& recording, DatasetFormat format,
                                        const std::string& dir) {
  if (format == DatasetFormat::kCommonRoad)
    throw InputError("--format", "commonroad recordings are read, not written (use ind, interaction or ngsim)");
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
    case DatasetFormat::kCommonRoad:
      break;  // (refused above)
  }
  std::vector<std::string> written;
  for (const auto& [path, text] : files) {
    WriteFileAtomic(path, text);
    written.push_back(path);
  }
  return written;
}

}  // namespace gdch
