#include "io/checkpoint.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace flume {
namespace fs = std::filesystem;

namespace {

constexpr char kMagic[8] = {'F', 'L', 'U', 'M', 'E', 'C', 'K', 'P'};
constexpr std::uint32_t kByteOrder = 0x01020304;
constexpr std::size_t kPreamble = 8 + 4 + 4 + 8 + 8;

void put_pairs(ByteWriter& w, const std::vector<std::pair<std::string, std::string>>& v) {
  w.put(std::uint64_t(v.size()));
  for (const auto& [k, x] : v) w.put_string(k), w.put_string(x);
}

std::vector<std::pair<std::string, std::string>> get_pairs(ByteReader& r) {
  const std::uint64_t n = r.get<std::uint64_t>();
  if (n > r.left()) r.fail("a list longer than the data left");
  std::vector<std::pair<std::string, std::string>> v;
  for (std::uint64_t i = 0; i < n; ++i) {
    std::string k = r.get_string();
    v.emplace_back(std::move(k), r.get_string());
  }
  return v;
}

std::string hex(std::uint64_t h) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "%016llx", (unsigned long long)h);
  return buf;
}

std::string errno_text() {
  return std::strerror(errno);
}

// fsync of a folder, so a rename in it survives a power cut
void sync_dir(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  if (::fsync(fd) != 0) {
    // some file systems cannot sync a folder; the rename itself has happened
  }
  ::close(fd);
}

// Checkpoint files in dir, oldest first (their names are the zero-padded step).
std::vector<fs::path> checkpoint_files(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.path().extension() == ".ckpt" && e.path().filename().string()[0] != '.')
      files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

std::string CheckpointHeader::encode() const {
  ByteWriter w;
  w.put_string(version), w.put_string(precision), w.put_string(scheme);
  w.put_string(scene), w.put_string(scene_file), w.put(source_hash);
  put_pairs(w, params);
  put_pairs(w, overrides);
  w.put(t_end), w.put(model_hash), w.put(std::uint8_t(frames)), w.put_string(until);
  w.put(std::int32_t(threads)), w.put(checkpoint_every), w.put(checkpoint_steps);
  w.put(t), w.put(step);
  return w.take();
}

CheckpointHeader CheckpointHeader::decode(ByteReader& r) {
  CheckpointHeader h;
  h.version = r.get_string(), h.precision = r.get_string(), h.scheme = r.get_string();
  h.scene = r.get_string(), h.scene_file = r.get_string(), h.source_hash = r.get<std::uint64_t>();
  h.params = get_pairs(r);
  h.overrides = get_pairs(r);
  h.t_end = r.get<double>(), h.model_hash = r.get<std::uint64_t>();
  h.frames = r.get<std::uint8_t>() != 0, h.until = r.get_string();
  h.threads = r.get<std::int32_t>();
  h.checkpoint_every = r.get<double>(), h.checkpoint_steps = r.get<long long>();
  h.t = r.get<double>(), h.step = r.get<long long>();
  r.finish();
  return h;
}

std::string checkpoint_difference(const CheckpointHeader& a, const CheckpointHeader& b) {
  auto differs = [](const std::string& what, const std::string& x, const std::string& y) {
    return what + ": " + x + " in the checkpoint, " + y + " now";
  };
  if (a.version != b.version) return differs("flume version", a.version, b.version);
  if (a.precision != b.precision) return differs("precision", a.precision, b.precision);
  if (a.scheme != b.scheme) return differs("scheme", a.scheme, b.scheme);
  if (a.scene != b.scene) return differs("scene", a.scene, b.scene);
  if (a.source_hash != b.source_hash)
    return "scene file: " + b.scene_file + " is not the file the checkpoint was written from (" +
           a.scene_file + ", FNV-1a " + hex(a.source_hash) + " in the checkpoint, " +
           hex(b.source_hash) + " now)";
  for (const auto& [name, value] : a.params) {
    auto it = std::find_if(b.params.begin(), b.params.end(),
                           [&](const auto& p) { return p.first == name; });
    if (it == b.params.end()) return differs("parameter " + name, value, "absent");
    if (it->second != value) return differs("parameter " + name, value, it->second);
  }
  for (const auto& [name, value] : b.params)
    if (std::none_of(a.params.begin(), a.params.end(),
                     [&](const auto& p) { return p.first == name; }))
      return differs("parameter " + name, "absent", value);
  if (a.t_end != b.t_end) {
    char x[32], y[32];
    std::snprintf(x, sizeof x, "%g s", a.t_end);
    std::snprintf(y, sizeof y, "%g s", b.t_end);
    return differs("end time (output.until_t or --until)", x, y);
  }
  if (a.frames != b.frames)
    return differs("frames", a.frames ? "on" : "off", b.frames ? "on" : "off");
  if (a.model_hash != b.model_hash)
    return "the resolved scene (flume info) differs from the checkpoint's (FNV-1a " +
           hex(a.model_hash) + " then, " + hex(b.model_hash) + " now)";
  return {};
}

std::string encode_checkpoint(const Sections& sections) {
  ByteWriter payload;
  payload.put(std::uint32_t(sections.list().size()));
  for (const auto& [tag, bytes] : sections.list())
    payload.put_string(tag), payload.put_string(bytes);
  const std::string& p = payload.bytes();
  ByteWriter file;
  for (char c : kMagic) file.put(c);
  file.put(kByteOrder), file.put(kCheckpointFormat);
  file.put(std::uint64_t(p.size())), file.put(fnv1a64(p));
  std::string out = file.take();
  out += p;
  return out;
}

Sections decode_checkpoint(const std::string& bytes, const std::string& what) {
  if (bytes.size() < kPreamble || std::memcmp(bytes.data(), kMagic, 8) != 0)
    throw Error(what + ": not a flume checkpoint");
  ByteReader pre(std::string_view(bytes).substr(8, kPreamble - 8), what);
  if (pre.get<std::uint32_t>() != kByteOrder)
    throw Error(what + ": written on a machine of another byte order");
  const std::uint32_t format = pre.get<std::uint32_t>();
  if (format != kCheckpointFormat)
    throw Error(what + ": checkpoint format " + std::to_string(format) + ", this flume reads " +
                std::to_string(kCheckpointFormat) + " (written by " +
                (format < kCheckpointFormat ? "an older" : "a newer") +
                " flume: resume it with the flume that wrote it, or run again)");
  const std::uint64_t n = pre.get<std::uint64_t>(), sum = pre.get<std::uint64_t>();
  if (bytes.size() - kPreamble != n)
    throw Error(what + ": truncated or damaged (" + std::to_string(bytes.size() - kPreamble) +
                " payload bytes, the header says " + std::to_string(n) + ")");
  const std::string_view payload = std::string_view(bytes).substr(kPreamble);
  if (fnv1a64(payload) != sum)
    throw Error(what + ": damaged (checksum " + hex(fnv1a64(payload)) + ", the header says " +
                hex(sum) + ")");
  ByteReader r(payload, what);
  const std::uint32_t count = r.get<std::uint32_t>();
  Sections s;
  for (std::uint32_t i = 0; i < count; ++i) {
    std::string tag = r.get_string();
    s.add(std::move(tag), r.get_string());
  }
  r.finish();
  return s;
}

CheckpointWrite write_checkpoint(const fs::path& dir, const Sections& sections, long long step) {
  const auto t0 = std::chrono::steady_clock::now();
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error("cannot create " + dir.string() + ": " + ec.message());
  char name[32];
  std::snprintf(name, sizeof name, "%012lld.ckpt", step);
  const fs::path file = dir / name, tmp = dir / (std::string(".") + name + ".tmp");
  const std::string bytes = encode_checkpoint(sections);
  {
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw Error("cannot create " + tmp.string() + ": " + errno_text());
    const char* p = bytes.data();
    std::size_t left = bytes.size();
    std::string why;
    while (left > 0 && why.empty()) {
      const ssize_t k = ::write(fd, p, left);
      if (k < 0 && errno != EINTR) why = errno_text();
      if (k > 0) p += k, left -= std::size_t(k);
    }
    if (why.empty() && ::fsync(fd) != 0) why = errno_text();
    if (::close(fd) != 0 && why.empty()) why = errno_text();
    if (!why.empty()) {
      fs::remove(tmp, ec);
      throw Error("cannot write checkpoint " + tmp.string() + ": " + why);
    }
  }
  fs::rename(tmp, file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw Error("cannot rename checkpoint into " + file.string() + ": " + ec.message());
  }
  sync_dir(dir);
  // keep this one and the one before it
  std::vector<fs::path> files = checkpoint_files(dir);
  const auto self = std::find(files.begin(), files.end(), file);
  if (self != files.end() && self - files.begin() >= 2)
    for (auto it = files.begin(); it != self - 1; ++it) fs::remove(*it, ec);
  CheckpointWrite out;
  out.file = file;
  out.bytes = bytes.size();
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

CheckpointRead read_newest_checkpoint(const fs::path& dir) {
  std::vector<fs::path> files = checkpoint_files(dir);
  CheckpointRead out;
  for (auto it = files.rbegin(); it != files.rend(); ++it) {
    std::ifstream in(*it, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    try {
      if (!in) throw Error(it->string() + ": cannot read");
      out.sections = decode_checkpoint(ss.str(), it->string());
      out.file = *it;
      return out;
    } catch (const Error& e) {
      out.refused.push_back(e.what());
    }
  }
  std::string msg = "--resume: no whole checkpoint in " + dir.string();
  if (files.empty()) msg += " (no .ckpt files: was the run started with --checkpoint-every 0?)";
  for (const std::string& r : out.refused) msg += "; " + r;
  throw InputError(msg);
}

}  // namespace flume
