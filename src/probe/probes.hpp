// Probes: what a run measures, written as CSV time series while it goes.
//
//   gauges.csv          t, then eta [m] per gauge: free-surface elevation above still water
//                       (over a slope: the column's depth plus the slope's height, bed_height())
//   probes.csv          t, probe, z, u, w: grid velocity [m/s] at each probe point
//   forces.csv          t, body, Fx, Fy, M: coupling force on the body [N/m] (Fy vertical) and
//                       its moment [N m/m] about the sensor's point
//   runup.csv           t, body, elevation: highest point of the body's surface the water wets
//                       above still water [m]: a vertical face's water top, a beach's shoreline
//                       (summary.json's runup_max: the highest over every step, see sense())
//   control_volumes.csv t, cv, points, volume, mean_speed, depth, froude
//   fronts.csv          t, front, x: the farthest water within a band above the bed [m]
//   bodies.csv          t, body, x, z, angle, u, w, omega, Fx, Fz, M: every body that moves
//                       (probe/bodies.hpp)
//   pressures.csv       t, sensor, x, z, p: wall pressure sensors (probe/pressures.hpp)
//   overtopping.csv     t, body, volume, discharge, volume_flux: water over a crest
//                       (probe/overtopping.hpp)
//   breaking.csv        t, slope, x, eta, depth, celerity, u_crest: a wave's crest up a slope,
//                       and where it breaks (probe/breaking.hpp)
//
// A gauge cannot be fooled by a splash: it measures the water column's mass, not its highest
// point. The local depth is the points' mass as still water, m_p/rho0 (their volume at rest, so
// the column's compression, ~0.3 % of H under a crest, does not read as a lower surface), spread
// along x with a hat of half-width b = kGaugeHalfWidth dx: h(x) = sum_p (m_p/rho0) W(x_p - x),
// W(s) = (1 - |s|/b)/b, so eta = h - d. Drops above the surface add only their own mass. The hat
// spans 8 columns of points (ppc 4): narrower, points crossing its edges make the series jitter
// by ~1 % of H; it lowers a solitary crest by (k b)^2/6 of H, 4e-4 at H/d = 0.5, dx = 0.01 m.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/json.hpp"
#include "probe/bodies.hpp"
#include "probe/breaking.hpp"
#include "probe/overtopping.hpp"
#include "probe/pressures.hpp"
#include "sim/state.hpp"

namespace flume {

// Half-width of a gauge's averaging hat, in cells [-] (see the top of this file).
inline constexpr double kGaugeHalfWidth = 2.0;

struct ForceSample {
  double t;       // [s]
  double fx, fz;  // [N/m]
  double m;       // [N m/m]
};

// Column-mass free-surface elevation above `still` [m] at x [m] (see header).
template <class T>
double gauge_elevation(const State<T>& s, double x, double half_width, double still);

// The height of the scene's bathymetry (its slopes' surfaces) above the flume's bed at x [m]:
// the column a gauge there weighs stands on it, so its surface is the column's depth plus this.
double bed_height(const SceneDesc& d, double x);

template <class T>
class Probes {
 public:
  explicit Probes(const Model& model);

  // Creates the CSV files in `dir` (only those the scene asks for) with their headers.
  void open(const std::filesystem::path& dir);
  // Restart files (io/checkpoint.hpp): the extremes, the force histories of the frames' inset
  // and the byte length of every series, exactly as they are now (after flush()).
  void save(ByteWriter& w) const;
  // After a restart: reads what save() wrote and reopens the series in `dir`, each cut to the
  // length it had at the checkpoint, so the rows after it are dropped and written again.
  void resume(const std::filesystem::path& dir, ByteReader& r);
  // After every step: what the coupler reported (the state's loads, at State::loads_t) into
  // the extremes that must not miss a peak between output times: the highest water on each
  // run-up sensor's body. The solver only computes the loads; the sensing is here.
  void sense(const State<T>& s);
  // One row of every series at the state's time. The state's loads must be current (the
  // solver's sense()).
  void record(const State<T>& s);
  void flush();
  void close();

  // for frames: force history per sensor, the latest gauge elevations
  const std::vector<std::vector<ForceSample>>& force_history() const { return force_hist_; }
  const std::vector<double>& gauge_eta() const { return last_eta_; }
  // per run-up sensor, the highest water touching its body over the steps sensed so far [m
  // above the bed] (-inf before any)
  const std::vector<double>& runup_top_max() const { return top_max_; }
  // the crest of the breaking{} sensor on `slope` at the last row, or where it broke [m] (NaN:
  // none yet)
  double breaking_crest_x(const std::string& slope) const { return breaking_.crest_x(slope); }
  // extremes over the run, for summary.json
  json::Value summary() const;

 private:
  template <class Self, class F>
  static void each_series(Self& self, F&& f);

  const Model& model_;
  SeriesFile gauges_, probes_, forces_, runup_, cvs_, fronts_;
  BodyTrack<T> bodies_;
  PressureSensors<T> pressures_;
  Overtopping<T> overtopping_;
  Breaking<T> breaking_;
  std::vector<std::vector<ForceSample>> force_hist_;
  std::vector<double> last_eta_;
  std::vector<double> bed_;  // [m] bed_height() under each gauge
  // extremes
  std::vector<double> eta_max_, eta_max_t_;
  std::vector<double> runup_max_, runup_max_t_;
  std::vector<double> top_max_, top_max_t_;  // [m], [s] per run-up sensor, every step (sense())
  std::vector<double> force_max_, force_max_t_;
  std::vector<double> froude_max_, froude_max_t_;
  std::vector<double> front_last_;
  std::vector<int> force_body_, runup_body_;
  std::vector<Vec2> force_about_;
};

extern template class Probes<float>;
extern template class Probes<double>;

}  // namespace flume
