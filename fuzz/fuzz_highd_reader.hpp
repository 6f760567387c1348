#pragma once
/// \file fuzz_highd_reader.hpp
/// Fuzz check: the highD trajectory reader (apps/intent/highd_reader.cpp). An input holds the
/// three files of one recording, NN_tracks.csv, NN_tracksMeta.csv and NN_recordingMeta.csv,
/// separated by form feeds ('\f'); they are written to a private temporary directory and read
/// with readHighdRecording. Bad input must throw core::InputError and nothing else; tracks it
/// accepts hold finite values, one per frame in every series, frames consecutive, and a
/// positive frame rate (highd_reader.hpp).
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "apps/intent/highd_reader.hpp"
#include "core/error.hpp"
#include "fuzz/fuzz_check.hpp"

namespace discern::fuzz {

/// The private directory of this process: made on first use, removed at exit.
struct HighdFuzzDir {
  std::filesystem::path path = std::filesystem::temp_directory_path() /
                               ("discern-fuzz-highd-" + std::to_string(static_cast<long>(::getpid())));
  HighdFuzzDir() { std::filesystem::create_directories(path); }
  ~HighdFuzzDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};
inline const std::filesystem::path& highdFuzzDir() {
  static const HighdFuzzDir dir;
  return dir.path;
}

inline bool fuzzHighdReader(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const char* names[3] = {"01_tracks.csv", "01_tracksMeta.csv", "01_recordingMeta.csv"};
  std::size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    const std::size_t end = k < 2 ? text.find('\f', start) : std::string::npos;
    std::ofstream(highdFuzzDir() / names[k], std::ios::binary | std::ios::trunc)
        << text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    start = end == std::string::npos ? text.size() : end + 1;
  }
  apps::intent::HighdData d;
  try {
    d = apps::intent::readHighdRecording((highdFuzzDir() / names[0]).string(),
                                         (highdFuzzDir() / names[1]).string(),
                                         (highdFuzzDir() / names[2]).string());
  } catch (const core::InputError&) {
    return false;
  }
  for (const apps::intent::VehicleTrack& t : d.tracks) {
    const std::size_t n = t.frame.size();
    require(t.frame_rate > 0.0 && std::isfinite(t.frame_rate), "frame rate");
    require(t.px.size() == n && t.py.size() == n && t.vx.size() == n && t.vy.size() == n &&
                t.ax.size() == n && t.ay.size() == n && t.lane.size() == n,
            "series lengths");
    for (std::size_t k = 0; k < n; ++k) {
      require(std::isfinite(t.px[k]) && std::isfinite(t.py[k]) && std::isfinite(t.vx[k]) &&
                  std::isfinite(t.vy[k]) && std::isfinite(t.ax[k]) && std::isfinite(t.ay[k]),
              "track value not finite");
      if (k > 0) require(t.frame[k] == t.frame[k - 1] + 1, "frames not consecutive");
    }
  }
  return true;
}

}  // namespace discern::fuzz
