#include "probe/bodies.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "probe/format.hpp"

namespace flume {
namespace {

using probe_format::num;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

template <class T>
BodyTrack<T>::BodyTrack(const Model& model)
    : SeriesProbe("bodies.csv", "t,body,x,z,angle,u,w,omega,Fx,Fz,M,Cx,Cz", "tracked bodies"),
      model_(model) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i)
    if (model.bodies[i].motion != Motion::fixed) bodies_.push_back(int(i));
  ext_.assign(bodies_.size(), Extremes{kNaN, kNaN, kNaN, 0, kNaN, 0, 0, 0, kNaN, kNaN, 0, 0});
}

template <class T>
void BodyTrack<T>::update(Extremes& e, double t, double x, double z, double speed,
                          double contact) const {
  if (std::isnan(e.x0)) e.x0 = x, e.z0 = z, e.z_max = z, e.x_far = x;
  if (z > e.z_max) e.z_max = z, e.t_z_max = t;
  if (std::abs(x - e.x0) > std::abs(e.x_far - e.x0)) e.x_far = x, e.t_x_far = t;
  if (speed > e.speed_max) e.speed_max = speed, e.t_speed_max = t;
  if (contact > e.contact_max) e.contact_max = contact, e.t_contact_max = t;
  e.x_last = x, e.z_last = z;
}

template <class T>
void BodyTrack<T>::save_state(ByteWriter& w) const {
  for (const Extremes& e : ext_)
    for (double v : {e.x0, e.z0, e.z_max, e.t_z_max, e.x_far, e.t_x_far, e.speed_max, e.t_speed_max,
                     e.x_last, e.z_last, e.contact_max, e.t_contact_max})
      w.put(v);
}

template <class T>
void BodyTrack<T>::load_state(ByteReader& r) {
  for (Extremes& e : ext_)
    for (double* v : {&e.x0, &e.z0, &e.z_max, &e.t_z_max, &e.x_far, &e.t_x_far, &e.speed_max,
                      &e.t_speed_max, &e.x_last, &e.z_last, &e.contact_max, &e.t_contact_max})
      *v = r.get<double>();
}

template <class T>
void BodyTrack<T>::record(const State<T>& s) {
  const std::string t = probe_format::time_text(s.t);
  const Vec2 g = s.world.gravity();
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const int b = bodies_[k];
    const dem::RigidBody& body = s.world.body(b);
    const Vec2 x = body.position(), v = body.synced_velocity(g);
    const couple::BodyContact& c = s.loads[std::size_t(b)];
    // the other bodies' contacts: each acts on its vertex's body a and, opposite, on b
    Vec2 contact(0, 0);
    for (const dem::Collision& bc : s.world.collisions())
      contact += bc.a == b ? bc.force : bc.b == b ? Vec2(-bc.force) : Vec2(0, 0);
    update(ext_[k], s.t, x.x(), x.y(), v.norm(), contact.norm());
    file_.append_line(t + "," + body.name() + "," + num(x.x()) + "," + num(x.y()) + "," +
                      num(body.angle()) + "," + num(v.x()) + "," + num(v.y()) + "," +
                      num(body.synced_omega()) + "," + num(c.force.x()) + "," + num(c.force.y()) +
                      "," + num(c.torque) + "," + num(contact.x()) + "," + num(contact.y()));
  }
}

template <class T>
json::Value BodyTrack<T>::summary() const {
  json::Value out = json::Value::array();
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const Extremes& e = ext_[k];
    out.push_back({{"name", model_.bodies[std::size_t(bodies_[k])].name},
                   {"x_start", e.x0},
                   {"z_start", e.z0},
                   {"z_max", e.z_max},
                   {"t_z_max", e.t_z_max},
                   {"x_farthest", e.x_far},
                   {"t_x_farthest", e.t_x_far},
                   {"speed_max", e.speed_max},
                   {"t_speed_max", e.t_speed_max},
                   {"x_final", e.x_last},
                   {"z_final", e.z_last},
                   {"contact_max", e.contact_max},
                   {"t_contact_max", e.t_contact_max}});
  }
  return out;
}

template class BodyTrack<float>;
template class BodyTrack<double>;

}  // namespace flume
