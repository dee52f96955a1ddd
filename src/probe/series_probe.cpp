#include "probe/series_probe.hpp"

#include <cstdint>
#include <utility>

namespace flume {

SeriesProbe::SeriesProbe(std::string file, std::string header, std::string items)
    : file_name_(std::move(file)), header_(std::move(header)), items_name_(std::move(items)) {}

void SeriesProbe::open(const std::filesystem::path& dir) {
  if (!empty()) file_.open(dir / file_name_, header_);
}

void SeriesProbe::save(ByteWriter& w) const {
  w.put(std::uint64_t(empty() ? 0 : file_.bytes()));
  w.put(std::uint64_t(items()));
  save_state(w);
}

void SeriesProbe::resume(const std::filesystem::path& dir, ByteReader& r) {
  const auto bytes = r.get<std::uint64_t>();
  if (r.get<std::uint64_t>() != items()) r.fail("another number of " + items_name_);
  load_state(r);
  if (!empty()) file_.reopen_at(dir / file_name_, bytes);
}

}  // namespace flume
