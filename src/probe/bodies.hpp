// bodies.csv: the motion of every body that moves (free bodies and driven pistons).
//
//   bodies.csv  t, body, x, z, angle, u, w, omega, Fx, Fz, M, Cx, Cz
//     x, z [m]       centroid of the dilated shape
//     angle [rad]    counter-clockwise rotation from the pose the polygon was drawn in
//     u, w [m/s]     centroid velocity, omega [rad/s] counter-clockwise, all at the row's time
//                    (the integrator's half-step velocity brought to the time level with the
//                    forces at t: RigidBody::synced_velocity)
//     Fx, Fz [N/m]   the water's contact force on the body, M [N m/m] its moment about the
//                    centroid (the sum of the coupling forces, Ren et al. Eqs. 28-29; body-body
//                    contacts and gravity are not in it)
//     Cx, Cz [N/m]   the force of the other bodies' contacts on it (SDEM, dem/world.hpp): a
//                    block's impact on a wall is minus its Cx
// Rows at the output cadence, like forces.csv; the series grows row by row (SeriesFile), so a
// killed run leaves every row whole. The run's extremes (highest centroid, farthest from the
// start along x, fastest, the largest body contact force) go to summary.json under "bodies".
#pragma once

#include <cstddef>
#include <vector>

#include "core/binary.hpp"
#include "core/json.hpp"
#include "probe/series_probe.hpp"
#include "sim/state.hpp"

namespace flume {

template <class T>
class BodyTrack : public SeriesProbe {
 public:
  explicit BodyTrack(const Model& model);
  // one row per tracked body; the state's loads and body forces must be current (sense())
  void record(const State<T>& s);
  json::Value summary() const;

 private:
  struct Extremes {
    double x0 = 0, z0 = 0;  // [m] centroid at the start
    double z_max, t_z_max = 0;
    double x_far, t_x_far = 0;  // the x farthest from x0
    double speed_max = 0, t_speed_max = 0;
    double x_last = 0, z_last = 0;
    double contact_max = 0, t_contact_max = 0;  // [N/m] largest |C|
  };
  void update(Extremes& e, double t, double x, double z, double speed, double contact) const;
  // checkpoints: the extremes
  std::size_t items() const override { return bodies_.size(); }
  void save_state(ByteWriter& w) const override;
  void load_state(ByteReader& r) override;

  const Model& model_;
  std::vector<int> bodies_;  // indices into Model::bodies
  std::vector<Extremes> ext_;
};

extern template class BodyTrack<float>;
extern template class BodyTrack<double>;

}  // namespace flume
