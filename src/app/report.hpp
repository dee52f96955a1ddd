// Pieces of `flume validate`'s report: reading the run's CSV series and the reference data,
// error metrics (Ren et al. Eqs. 31-32), markdown tables and gnuplot figures.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace flume::app {

// A CSV file as columns of numbers (a non-numeric cell, e.g. a body name, reads as NaN and
// keeps its text in `text`). Lines starting with '#' are comments.
struct Table {
  std::vector<std::string> names;
  std::vector<std::vector<double>> cols;
  std::vector<std::vector<std::string>> text;
  int col(const std::string& name) const;                                // -1 if absent
  const std::vector<double>& operator[](const std::string& name) const;  // throws if absent
  std::size_t rows() const { return cols.empty() ? 0 : cols.front().size(); }
  // the rows whose text in column `key` equals `value`
  Table where(const std::string& key, const std::string& value) const;
};
Table read_csv(const std::filesystem::path& path);

// Ren et al. Eq. (31): root mean square of s - e.
double rmse(const std::vector<double>& s, const std::vector<double>& e);
// Eq. (32): mean |s - e| / |e| over the entries where |e| >= floor [%].
double percent_deviation(const std::vector<double>& s, const std::vector<double>& e, double floor);

// Linear interpolation of y(x) at xq (x ascending); NaN outside.
double interp(const std::vector<double>& x, const std::vector<double>& y, double xq);
// Time and value of the maximum of y(t), refined by a parabola through the three samples
// around the largest sample.
std::pair<double, double> peak(const std::vector<double>& t, const std::vector<double>& y);
// Time and value of the crest of a noisy hump y(t): the vertex of a least-squares parabola
// through the samples around the largest one that stay above `frac` of it (at least 5; else
// peak()). A gauge's column integral jitters by ~1 % of H as points cross the column's edges;
// the largest sample picks the jitter up, the fit averages it out. On a sech^2 crest the
// parabola over its top tenth reads the height 0.2 % low.
std::pair<double, double> crest(const std::vector<double>& t, const std::vector<double>& y,
                                double frac = 0.9);

// A figure drawn by gnuplot into a PNG. Each series is a data block; style is a gnuplot
// "with ..." clause ("lines lw 2", "points pt 7 ps 1.2", ...).
struct Series {
  std::string title;
  std::vector<double> x, y;
  std::string style = "lines lw 2";
};
struct Figure {
  std::string title, xlabel, ylabel;
  std::vector<Series> series;
  std::string extra;  // more gnuplot commands (ranges, key position)
};
// Writes FILE.dat and FILE.gp next to `png` and runs gnuplot. Returns "" when the PNG was
// made, else why not (gnuplot missing or failed): the report says so instead of the figure.
std::string plot(const Figure& f, const std::filesystem::path& png);

// A markdown table.
std::string md_table(const std::vector<std::string>& header,
                     const std::vector<std::vector<std::string>>& rows);
std::string num(double v, int digits = 4);

}  // namespace flume::app
