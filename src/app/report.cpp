#include "app/report.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

extern char** environ;

namespace flume::app {
namespace fs = std::filesystem;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}
}  // namespace

int Table::col(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return int(i);
  return -1;
}

const std::vector<double>& Table::operator[](const std::string& name) const {
  const int i = col(name);
  if (i < 0) throw Error("table: no column \"" + name + "\"");
  return cols[std::size_t(i)];
}

Table Table::where(const std::string& key, const std::string& value) const {
  Table out;
  out.names = names;
  out.cols.resize(cols.size());
  out.text.resize(cols.size());
  const int k = col(key);
  if (k < 0) return out;
  for (std::size_t r = 0; r < rows(); ++r) {
    if (text[std::size_t(k)][r] != value) continue;
    for (std::size_t c = 0; c < cols.size(); ++c) {
      out.cols[c].push_back(cols[c][r]);
      out.text[c].push_back(text[c][r]);
    }
  }
  return out;
}

Table read_csv(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read " + path.string());
  Table t;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = split(line);
    if (header) {
      t.names = cells;
      t.cols.resize(cells.size());
      t.text.resize(cells.size());
      header = false;
      continue;
    }
    for (std::size_t c = 0; c < t.names.size(); ++c) {
      const std::string cell = c < cells.size() ? cells[c] : std::string();
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      t.cols[c].push_back(end != cell.c_str() && *end == '\0' ? v : kNaN);
      t.text[c].push_back(cell);
    }
  }
  return t;
}

double rmse(const std::vector<double>& s, const std::vector<double>& e) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.size() && i < e.size(); ++i) {
    if (!std::isfinite(s[i]) || !std::isfinite(e[i])) continue;
    sum += (s[i] - e[i]) * (s[i] - e[i]);
    ++n;
  }
  return n ? std::sqrt(sum / double(n)) : kNaN;
}

double percent_deviation(const std::vector<double>& s, const std::vector<double>& e, double floor) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.size() && i < e.size(); ++i) {
    if (!std::isfinite(s[i]) || !std::isfinite(e[i]) || std::abs(e[i]) < floor) continue;
    sum += std::abs((s[i] - e[i]) / e[i]);
    ++n;
  }
  return n ? 100 * sum / double(n) : kNaN;
}

double interp(const std::vector<double>& x, const std::vector<double>& y, double xq) {
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    if (x[i] <= xq && xq <= x[i + 1]) {
      const double w = x[i + 1] > x[i] ? (xq - x[i]) / (x[i + 1] - x[i]) : 0;
      return y[i] + w * (y[i + 1] - y[i]);
    }
  return kNaN;
}

namespace {
// index of the largest finite sample (0 when there is none)
std::size_t argmax_finite(const std::vector<double>& y) {
  std::size_t k = 0;
  for (std::size_t i = 0; i < y.size(); ++i)
    if (std::isfinite(y[i]) && (!std::isfinite(y[k]) || y[i] > y[k])) k = i;
  return k;
}
}  // namespace

std::pair<double, double> peak(const std::vector<double>& t, const std::vector<double>& y) {
  const std::size_t k = argmax_finite(y);
  if (y.empty() || !std::isfinite(y[k])) return {kNaN, kNaN};
  if (k == 0 || k + 1 >= y.size()) return {t[k], y[k]};
  // parabola through (t[k-1], t[k], t[k+1]) on a uniform sampling
  const double a = y[k - 1], b = y[k], c = y[k + 1];
  const double den = a - 2 * b + c;
  if (!(std::abs(den) > 0)) return {t[k], b};
  const double s = 0.5 * (a - c) / den;  // offset in samples, |s| <= 0.5
  const double dt = 0.5 * (t[k + 1] - t[k - 1]);
  return {t[k] + s * dt, b - 0.25 * (a - c) * s};
}

std::pair<double, double> crest(const std::vector<double>& t, const std::vector<double>& y,
                                double frac) {
  const auto [tp, yp] = peak(t, y);
  if (!std::isfinite(yp) || !(yp > 0)) return {tp, yp};
  const std::size_t k = argmax_finite(y);
  std::size_t lo = k, hi = k;
  while (lo > 0 && std::isfinite(y[lo - 1]) && y[lo - 1] >= frac * y[k]) --lo;
  while (hi + 1 < y.size() && std::isfinite(y[hi + 1]) && y[hi + 1] >= frac * y[k]) ++hi;
  if (hi - lo + 1 < 5) return {tp, yp};
  // normal equations of y = a + b s + c s^2, s = t - t[k]
  double S[5] = {0}, T[3] = {0};
  for (std::size_t i = lo; i <= hi; ++i) {
    const double s = t[i] - t[k];
    double p = 1;
    for (int m = 0; m < 5; ++m) S[m] += p, p *= s;
    p = 1;
    for (int m = 0; m < 3; ++m) T[m] += p * y[i], p *= s;
  }
  // Cramer's rule on the 3x3 system
  auto det3 = [](double a, double b, double c, double d, double e, double f, double g, double h,
                 double i) {
    return a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  };
  const double D = det3(S[0], S[1], S[2], S[1], S[2], S[3], S[2], S[3], S[4]);
  if (!(std::abs(D) > 0)) return {tp, yp};
  const double a = det3(T[0], S[1], S[2], T[1], S[2], S[3], T[2], S[3], S[4]) / D;
  const double b = det3(S[0], T[0], S[2], S[1], T[1], S[3], S[2], T[2], S[4]) / D;
  const double c = det3(S[0], S[1], T[0], S[1], S[2], T[1], S[2], S[3], T[2]) / D;
  if (!(c < 0)) return {tp, yp};
  const double sv = -b / (2 * c);
  if (!(t[k] + sv >= t[lo] && t[k] + sv <= t[hi])) return {tp, yp};
  return {t[k] + sv, a + b * sv + c * sv * sv};
}

std::string plot(const Figure& f, const fs::path& png) {
  const fs::path dat = fs::path(png).replace_extension(".dat");
  const fs::path gp = fs::path(png).replace_extension(".gp");
  std::string data;
  for (const Series& s : f.series) {
    data += "# " + s.title + "\n";
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      char buf[64];
      std::snprintf(buf, sizeof buf, "%.8g %.8g\n", s.x[i], s.y[i]);
      data += buf;
    }
    data += "\n\n";
  }
  write_file_atomic(dat, data);
  std::string script;
  script += "set terminal pngcairo size 960,600 noenhanced font 'DejaVu Sans,11'\n";
  script += "set output '" + png.filename().string() + "'\n";
  script += "set title \"" + f.title + "\"\nset xlabel \"" + f.xlabel + "\"\nset ylabel \"" +
            f.ylabel + "\"\n";
  script += "set grid lc rgb '#dddddd'\nset key top left box opaque\n";
  script += f.extra + "\n";
  script += "plot ";
  for (std::size_t i = 0; i < f.series.size(); ++i) {
    if (i) script += ", \\\n     ";
    // appended piecewise: GCC 12 warns falsely on "literal" + std::string
    script += '\'';
    script += dat.filename().string();
    script += "' index " + std::to_string(i) + " using 1:2 with " + f.series[i].style;
    script += " title \"" + f.series[i].title + "\"";
  }
  script += "\n";
  write_file_atomic(gp, script);
  // gnuplot runs in the figure's folder so the script's relative names resolve
  std::vector<std::string> args = {"sh", "-c",
                                   "cd \"" + png.parent_path().string() + "\" && gnuplot \"" +
                                       gp.filename().string() + "\" 2>&1"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, "sh", nullptr, nullptr, argv.data(), environ) != 0)
    return "cannot start sh";
  int status = 0;
  waitpid(pid, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::exists(png))
    return "gnuplot failed or is not installed (apt-get install gnuplot-nox); the data and script "
           "are in " +
           gp.filename().string();
  return "";
}

std::string md_table(const std::vector<std::string>& header,
                     const std::vector<std::vector<std::string>>& rows) {
  std::string out = "|";
  for (const auto& h : header) out += " " + h + " |";
  out += "\n|";
  for (std::size_t i = 0; i < header.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& r : rows) {
    out += "|";
    for (const auto& c : r) out += " " + c + " |";
    out += "\n";
  }
  return out;
}

std::string num(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

}  // namespace flume::app
