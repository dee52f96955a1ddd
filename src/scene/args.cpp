#include "scene/args.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/segments.hpp"

namespace flume::scene {

// --- words ------------------------------------------------------------------------------------

namespace {

// Optimal string alignment distance (edits, with adjacent swaps), case-insensitive.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  auto eq = [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) ==
           std::tolower(static_cast<unsigned char>(y));
  };
  std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      std::size_t cost = eq(a[i - 1], b[j - 1]) ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && eq(a[i - 1], b[j - 2]) && eq(a[i - 2], b[j - 1]))
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

}  // namespace

std::string closest(std::string_view word, const std::vector<std::string>& choices) {
  if (word.size() > 64) return {};
  std::size_t limit = std::max<std::size_t>(1, std::min<std::size_t>(3, word.size() / 3));
  std::string best;
  std::size_t best_d = limit + 1;
  for (const std::string& c : choices) {
    std::size_t d = edit_distance(word, c);
    if (d < best_d) best_d = d, best = c;
  }
  return best;
}

std::string join(const std::vector<std::string>& words, std::string_view sep) {
  std::string s;
  for (std::size_t i = 0; i < words.size(); ++i) {
    if (i) s += sep;
    s += words[i];
  }
  return s;
}

bool is_valid_name(std::string_view s) {
  if (s.empty() || s.size() > 64) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return false;
  return true;
}

// --- Args -------------------------------------------------------------------------------------

Args::Args(std::string call, SourceLoc loc, const Value& table,
           std::initializer_list<const char*> keys)
    : call_(std::move(call)), loc_(std::move(loc)), table_(table) {
  std::vector<std::string> valid(keys.begin(), keys.end());
  std::string form = call_ + "{ key = value, ... }";
  if (table_.type != Value::Type::table) fail("", "a table " + form, describe(table_));
  if (!table_.key_problem.empty())
    fail("", "named keys, " + form, "a table with " + table_.key_problem);
  if (!table_.items.empty())
    fail("", "named keys, " + form,
         describe(table_.items[0]) + " at position 1 (give it a name, e.g. " +
             (valid.empty() ? "key" : valid[0]) + " = ...)");
  // unknown keys, in sorted order so the first one reported does not depend on the hash
  for (const std::string& k : table_.keys) {
    if (std::find(valid.begin(), valid.end(), k) != valid.end()) continue;
    std::string hint = closest(k, valid);
    std::string msg = "unknown key";
    if (!hint.empty()) msg += ", did you mean " + hint + "?";
    msg += " (valid keys: " + join(valid) + ")";
    fail_msg(k, msg);
  }
}

std::string Args::path(std::string_view key) const {
  if (key.empty()) return call_;
  // keys that are not plain words (a stray "x y" or a huge string) read as call["..."]
  bool word = key.size() <= 64;
  for (char c : key)
    word = word && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '[' ||
                    c == ']' || c == '.');
  if (!word) return call_ + "[" + quote(std::string(key)) + "]";
  return call_ + "." + std::string(key);
}

void Args::fail(std::string_view key, std::string_view expected, std::string_view got) const {
  throw InputError(loc_,
                   path(key) + ": expected " + std::string(expected) + ", got " + std::string(got));
}

void Args::fail_value(std::string_view key, std::string_view expected, const Value& got) const {
  fail(key, expected, describe(got));
}

void Args::fail_msg(std::string_view key, std::string_view message) const {
  throw InputError(loc_, path(key) + ": " + std::string(message));
}

double Args::check_number(std::string_view key, const Value& v, const Range& r) const {
  if (v.type != Value::Type::number) fail_value(key, r.what, v);
  if (!std::isfinite(v.number) || !r.contains(v.number)) fail(key, r.what, format_number(v.number));
  return v.number;
}

double Args::number(const char* key, const Range& r) const {
  const Value* v = get(key);
  if (!v) fail(key, r.what, std::string("nothing (") + key + " is required)");
  return check_number(key, *v, r);
}

double Args::number(const char* key, double def, const Range& r) const {
  const Value* v = get(key);
  return v ? check_number(key, *v, r) : def;
}

std::optional<double> Args::opt_number(const char* key, const Range& r) const {
  const Value* v = get(key);
  if (!v) return std::nullopt;
  return check_number(key, *v, r);
}

long long Args::integer(const char* key, long long def, long long lo, long long hi) const {
  const Value* v = get(key);
  if (!v) return def;
  std::string what = "an integer from " + std::to_string(lo) + " to " + std::to_string(hi);
  if (v->type != Value::Type::number) fail_value(key, what, *v);
  double x = v->number;
  if (!std::isfinite(x) || std::floor(x) != x || x < double(lo) || x > double(hi))
    fail(key, what, format_number(x));
  return static_cast<long long>(x);
}

bool Args::boolean(const char* key, bool def) const {
  const Value* v = get(key);
  if (!v) return def;
  if (v->type != Value::Type::boolean) fail_value(key, "true or false", *v);
  return v->boolean;
}

std::string Args::name(const char* key, const std::string& def) const {
  const Value* v = get(key);
  if (!v) {
    if (def.empty()) fail(key, kNameRule, std::string("nothing (") + key + " is required)");
    return def;
  }
  if (v->type != Value::Type::string || !is_valid_name(v->string)) fail_value(key, kNameRule, *v);
  return v->string;
}

std::string Args::check_choice(const char* key, const Value& v,
                               const std::vector<std::string>& words) const {
  if (v.type != Value::Type::string ||
      std::find(words.begin(), words.end(), v.string) == words.end())
    fail_value(key, "one of " + join(words), v);
  return v.string;
}

std::string Args::choice_word(const char* key, const std::string& def,
                              const std::vector<std::string>& words) const {
  const Value* v = get(key);
  return v ? check_choice(key, *v, words) : def;
}

std::vector<double> Args::list(const char* key, const char* what, std::size_t min_n,
                               std::size_t max_n) const {
  const Value* v = get(key);
  if (!v) fail(key, what, std::string("nothing (") + key + " is required)");
  if (v->type != Value::Type::table || !v->keys.empty() || !v->key_problem.empty() ||
      v->items.size() < min_n || v->items.size() > max_n)
    fail_value(key, what, *v);
  std::vector<double> out;
  out.reserve(v->items.size());
  for (std::size_t i = 0; i < v->items.size(); ++i) {
    std::string item = std::string(key) + "[" + std::to_string(i + 1) + "]";
    out.push_back(check_number(item, v->items[i], Range{.what = "a finite number"}));
  }
  return out;
}

std::array<double, 4> Args::box(const char* key) const {
  const char* what = "a box {x0, z0, x1, z1}";
  auto b = numbers<4>(key, what);
  if (!(b[2] > b[0]) || !(b[3] > b[1]))
    fail(key, "a box {x0, z0, x1, z1} with x1 > x0 and z1 > z0", describe(*get(key)));
  return b;
}

Vec2 Args::point(const char* key, const char* what) const {
  auto p = numbers<2>(key, what);
  return {p[0], p[1]};
}

std::vector<double> Args::number_or_list(const char* key, std::size_t max_items) const {
  const Value* v = get(key);
  if (v && v->type == Value::Type::number)
    return {check_number(key, *v, Range{.what = "a finite number"})};
  return list(key, "a number or a list of numbers", 1, max_items);
}

std::vector<Vec2> Args::polygon(const char* key) const {
  const Value* v = get(key);
  const std::string what = "a polygon {{x, z}, {x, z}, {x, z}, ...} of 3 to " +
                           std::to_string(kMaxPolygonVertices) + " vertices";
  if (!v) fail(key, what, std::string("nothing (") + key + " is required)");
  if (v->type != Value::Type::table || !v->keys.empty() || !v->key_problem.empty() ||
      v->items.size() < 3 || v->items.size() > kMaxPolygonVertices + 1)
    fail_value(key, what, *v);

  std::vector<Vec2> p;
  for (std::size_t i = 0; i < v->items.size(); ++i) {
    const Value& it = v->items[i];
    std::string item = std::string(key) + "[" + std::to_string(i + 1) + "]";
    if (it.type != Value::Type::table || !it.keys.empty() || !it.key_problem.empty() ||
        it.items.size() != 2)
      fail_value(item, "a vertex {x, z}", it);
    Range finite{.what = "a finite number"};
    double x = check_number(item + "[1]", it.items[0], finite);
    double z = check_number(item + "[2]", it.items[1], finite);
    p.emplace_back(x, z);
  }
  // a closing vertex that repeats the first is dropped
  if (p.size() > 3 && p.front() == p.back()) p.pop_back();
  if (p.size() < 3 || p.size() > kMaxPolygonVertices) fail_value(key, what, *v);
  const std::size_t n = p.size();
  auto vtx = [&](std::size_t i) {
    std::string s = "{";
    s += format_number(p[i].x()) + ", " + format_number(p[i].y()) + "}";
    return s;
  };
  for (std::size_t i = 0; i < n; ++i)
    if (p[i] == p[(i + 1) % n])
      fail(std::string(key) + "[" + std::to_string((i + 1) % n + 1) + "]",
           "a vertex different from the one before it", vtx(i) + " twice");

  // a simple outline: no edge touches a non-adjacent edge, no edge folds back on its neighbour
  auto edge = [&](std::size_t i) {
    return std::to_string(i + 1) + "-" + std::to_string((i + 1) % n + 1);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 &a = p[i], &b = p[(i + 1) % n], &c = p[(i + 2) % n];
    if (cross(b - a, c - b) == 0 && (b - a).dot(c - b) < 0)
      fail(key, "a simple outline",
           "edges " + edge(i) + " and " + edge((i + 1) % n) + " folding back on each other");
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the wrap
      if (segments_touch(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n]))
        fail(key, "a simple outline", "edges " + edge(i) + " and " + edge(j) + " crossing");
    }

  double area2 = 0;
  for (std::size_t i = 0; i < n; ++i) area2 += cross(p[i], p[(i + 1) % n]);
  if (area2 == 0) fail(key, "a polygon with an area", "all vertices on one line");
  if (area2 < 0) std::reverse(p.begin(), p.end());  // clockwise -> counter-clockwise
  return p;
}

}  // namespace flume::scene
