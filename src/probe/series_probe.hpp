// What bodies.csv and pressures.csv share: a probe that writes one CSV series at the output
// cadence and keeps a running state for summary.json (extremes, peaks). A probe with nothing to
// track writes no file. Checkpoints hold the series' length, the number of things tracked and the
// probe's own state; resume() checks the number, reads the state back and cuts the series to
// the saved length, then continues it.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>

#include "core/atomic_file.hpp"
#include "core/binary.hpp"

namespace flume {

class SeriesProbe {
 public:
  bool empty() const { return items() == 0; }

  void open(const std::filesystem::path& dir);
  void save(ByteWriter& w) const;
  void resume(const std::filesystem::path& dir, ByteReader& r);
  void flush() { file_.flush(); }
  void close() { file_.close(); }

 protected:
  // file: the series' name in the run folder; header: its first line; items: what it tracks,
  // for the error when a checkpoint holds another number of them ("tracked bodies")
  SeriesProbe(std::string file, std::string header, std::string items);
  ~SeriesProbe() = default;

  // how many things it tracks (bodies, sensors); the probe's state after the series' length
  virtual std::size_t items() const = 0;
  virtual void save_state(ByteWriter& w) const = 0;
  virtual void load_state(ByteReader& r) = 0;

  SeriesFile file_;

 private:
  std::string file_name_, header_, items_name_;
};

}  // namespace flume
