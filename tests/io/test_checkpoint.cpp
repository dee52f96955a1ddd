// Restart files: the checksum's test vectors, a round trip of every section, every damaged or
// truncated file refused, unknown sections passed over, the header's differences named, two
// checkpoints kept, and a state saved, read back and stepped on equal bit for bit to the state
// that was never saved.
#include <doctest/doctest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.hpp"
#include "io/checkpoint.hpp"
#include "scene/load.hpp"
#include "sim/solver.hpp"

using namespace flume;
namespace fs = std::filesystem;

namespace {

Sections sample() {
  Sections s;
  ByteWriter w;
  w.put(1.5), w.put(42LL), w.put_vector(std::vector<float>{1, 2, 3}), w.put_string("abc");
  s.add("time", w.take());
  s.add("empty", "");
  return s;
}

CheckpointHeader header() {
  CheckpointHeader h;
  h.version = "0.1.0", h.precision = "f64", h.scheme = "apic", h.scene = "splash";
  h.scene_file = "splash.lua", h.source_hash = 7, h.params = {{"h", "0.1"}, {"scheme", "apic"}};
  h.t_end = 0.4, h.model_hash = 9;
  return h;
}

// A free box let go in still water off its floating draft: points, contacts and a free body's
// integrator (weakly compressible), or its coupling in the pressure solve (projection).
std::string box_scene(const std::string& scheme) {
  return R"(
flume  { length = 0.8, height = 0.5, dx = 0.02 }
water  { box = { 0, 0, 0.8, 0.2 } }
body   { polygon = { {0.3, 0.16}, {0.45, 0.16}, {0.45, 0.24}, {0.3, 0.24} }, density = 600,
         fixed = false, name = "box" }
output { until_t = 1 }
solver { scheme = ")" +
         scheme + "\" }\n";
}

template <class T>
bool same_points(const State<T>& a, const State<T>& b) {
  const auto &p = a.mpm.points(), &q = b.mpm.points();
  auto eq = [](const std::vector<T>& x, const std::vector<T>& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(T)) == 0;
  };
  bool ok = eq(p.mass, q.mass) && eq(p.dJ, q.dJ) && eq(p.pressure, q.pressure);
  for (int d = 0; d < 2; ++d) ok = ok && eq(p.x[d], q.x[d]) && eq(p.v[d], q.v[d]);
  for (int k = 0; k < 4; ++k) ok = ok && eq(p.C[k], q.C[k]);
  return ok;
}

}  // namespace

TEST_CASE("FNV-1a 64 gives the published test vectors") {
  CHECK(fnv1a64("") == 0xcbf29ce484222325ull);
  CHECK(fnv1a64("a") == 0xaf63dc4c8601ec8cull);
  CHECK(fnv1a64("foobar") == 0x85944171f73967e8ull);
  CHECK(fnv1a64("bar", fnv1a64("foo")) == fnv1a64("foobar"));
}

TEST_CASE("a checkpoint's sections come back as written; other tags are passed over") {
  Sections s = sample();
  s.add("projection", std::string(100, 'p'));  // a scheme's own section
  const Sections back = decode_checkpoint(encode_checkpoint(s), "x.ckpt");
  REQUIRE(back.list().size() == 3);
  ByteReader r = back.reader("time");
  CHECK(r.get<double>() == 1.5);
  CHECK(r.get<long long>() == 42);
  std::vector<float> v;
  r.get_vector(v);
  CHECK(v == std::vector<float>{1, 2, 3});
  CHECK(r.get_string() == "abc");
  r.finish();
  CHECK_THROWS_WITH_AS(back.reader("mpm"), doctest::Contains("no section \"mpm\""), Error);
  CHECK_THROWS_AS(s.add("time", ""), Error);
}

TEST_CASE("every flipped byte and every truncation of a checkpoint is refused") {
  const std::string good = encode_checkpoint(sample());
  for (std::size_t i = 0; i < good.size(); ++i) {
    CAPTURE(i);
    std::string bad = good;
    bad[i] ^= 0x01;
    CHECK_THROWS_AS(decode_checkpoint(bad, "x.ckpt"), Error);
    CHECK_THROWS_AS(decode_checkpoint(good.substr(0, i), "x.ckpt"), Error);
  }
  std::string bad = good;
  bad[good.size() - 1] ^= 0x40;
  CHECK_THROWS_WITH_AS(decode_checkpoint(bad, "x.ckpt"), doctest::Contains("damaged"), Error);
  CHECK_THROWS_WITH_AS(decode_checkpoint(good.substr(0, good.size() - 3), "x.ckpt"),
                       doctest::Contains("truncated"), Error);
  // another format number (an older flume's, a newer one's) is refused by name
  bad = good;
  bad[12] = char(kCheckpointFormat - 1);
  const std::string older = "checkpoint format " + std::to_string(kCheckpointFormat - 1) +
                            ", this flume reads " + std::to_string(kCheckpointFormat) +
                            " (written by an older flume";
  CHECK_THROWS_WITH_AS(decode_checkpoint(bad, "x.ckpt"), doctest::Contains(older.c_str()), Error);
  bad[12] = char(kCheckpointFormat + 1);
  CHECK_THROWS_WITH_AS(decode_checkpoint(bad, "x.ckpt"), doctest::Contains("by a newer flume"),
                       Error);
  // a reader never reads past its section
  ByteReader r(std::string_view("\x05\0\0\0\0\0\0\0ab", 10), "s");
  CHECK_THROWS_WITH_AS(r.get_string(), doctest::Contains("ends early"), Error);
}

TEST_CASE("a header of another run names what differs") {
  const CheckpointHeader a = header();
  CHECK(checkpoint_difference(a, a).empty());
  CheckpointHeader b = a;
  b.threads = 2, b.checkpoint_steps = 5, b.t = 3, b.step = 100;  // how it runs: not compared
  CHECK(checkpoint_difference(a, b).empty());
  auto diff = [&](auto change) {
    CheckpointHeader c = a;
    change(c);
    return checkpoint_difference(a, c);
  };
  CHECK(diff([](auto& c) { c.version = "0.2.0"; }) ==
        "flume version: 0.1.0 in the checkpoint, 0.2.0 now");
  CHECK(diff([](auto& c) { c.precision = "f32"; }) == "precision: f64 in the checkpoint, f32 now");
  CHECK(diff([](auto& c) { c.scheme = "paper"; }) == "scheme: apic in the checkpoint, paper now");
  CHECK(diff([](auto& c) { c.params[0].second = "0.2"; }) ==
        "parameter h: 0.1 in the checkpoint, 0.2 now");
  CHECK(diff([](auto& c) {
          c.params.push_back({"d", "1"});
        }) == "parameter d: absent in the checkpoint, 1 now");
  CHECK(diff([](auto& c) { c.source_hash = 8; }).find("scene file") == 0);
  CHECK(diff([](auto& c) { c.t_end = 1; }).find("end time") == 0);
  CHECK(diff([](auto& c) { c.model_hash = 1; }).find("the resolved scene") == 0);
  ByteWriter w;
  const std::string bytes = a.encode();
  ByteReader r(bytes, "header");
  CHECK(checkpoint_difference(a, CheckpointHeader::decode(r)).empty());
}

TEST_CASE("write_checkpoint keeps the newest two; the newest whole one is read back") {
  const fs::path dir = fs::temp_directory_path() / "flume_test_checkpoint";
  fs::remove_all(dir);
  for (long long step : {10, 20, 30}) write_checkpoint(dir, sample(), step);
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) (void)e, ++n;
  CHECK(n == 2);
  CHECK(read_newest_checkpoint(dir).file.filename() == "000000000030.ckpt");
  // the newest damaged: the one before it is used, and the refusal says why
  {
    std::ofstream f(dir / "000000000030.ckpt", std::ios::binary | std::ios::trunc);
    f << "FLUMECKP garbage";
  }
  const CheckpointRead r = read_newest_checkpoint(dir);
  CHECK(r.file.filename() == "000000000020.ckpt");
  REQUIRE(r.refused.size() == 1);
  CHECK(r.refused[0].find("000000000030.ckpt") != std::string::npos);
  fs::remove(dir / "000000000020.ckpt");
  CHECK_THROWS_WITH_AS(read_newest_checkpoint(dir), doctest::Contains("no whole checkpoint"),
                       InputError);
  fs::remove_all(dir);
}

TEST_CASE("a state saved mid-run and read back steps on bit for bit like the one never saved") {
  for (const std::string scheme : {"apic", "projection"}) {
    CAPTURE(scheme);
    const SceneDesc d = scene::load_scene_string(box_scene(scheme), "box.lua");
    const Model m = compile(d);
    // not a multiple of reorder_every: order matters; the projection's steps are some 40 times
    // longer, and both runs stay before the scene's end
    const int before = scheme == "projection" ? 33 : 333, after = scheme == "projection" ? 20 : 200;
    State<double> a = make_state<double>(m);
    Solver<double> sa(m, a);
    sa.prime();
    sa.set_stop(1.0);
    for (int i = 0; i < before; ++i) sa.step();
    Sections sec;
    save_state(a, sec);
    const Sections back = decode_checkpoint(encode_checkpoint(sec), "mid.ckpt");
    State<double> b = make_state<double>(m);
    load_state(b, back);
    Solver<double> sb(m, b);
    sb.set_stop(1.0);
    CHECK(same_points(a, b));
    for (int i = 0; i < after; ++i) sa.step(), sb.step();
    CHECK(a.t == b.t);
    CHECK(a.dt == b.dt);
    CHECK(a.step == b.step);
    CHECK(same_points(a, b));
    const dem::RigidBody &ba = a.world.body(0), &bb = b.world.body(0);
    CHECK(ba.position().x() == bb.position().x());
    CHECK(ba.position().y() == bb.position().y());
    CHECK(ba.angle() == bb.angle());
    CHECK(ba.velocity().y() == bb.velocity().y());
    // the box moved: the test is not of a body at rest
    CHECK(std::abs(ba.position().y() - 0.2) > 1e-4);
    if (scheme != "apic") continue;
    // a state of another scene is refused
    const SceneDesc d2 = scene::load_scene_string(
        "flume { length = 0.8, height = 0.5, dx = 0.02 } water { box = { 0, 0, 0.3, 0.25 } } "
        "output { until_t = 1 } solver { scheme = \"apic\" }",
        "nobody.lua");
    const Model m2 = compile(d2);
    State<double> c = make_state<double>(m2);
    CHECK_THROWS_WITH_AS(load_state(c, back), doctest::Contains("number of bodies"), Error);
    State<float> f = make_state<float>(m);
    CHECK_THROWS_WITH_AS(load_state(f, back), doctest::Contains("precision"), Error);
  }
}
