// The scene API's calls: the table of calls and one function per call, each checking its table
// and adding a def to the SceneDesc (param() is in params.cpp, solitary{} and a wave's
// quantities in waves.cpp).
#include "scene/api.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include "scene/args.hpp"

namespace flume::scene {

namespace {

constexpr std::array<CallInfo, 21> kCalls{{
    {"param", Call::param},
    {"flume", Call::flume},
    {"water", Call::water},
    {"solitary", Call::solitary},
    {"piston", Call::piston},
    {"wall", Call::wall},
    {"slope", Call::slope},
    {"body", Call::body},
    {"gauge", Call::gauge},
    {"probe", Call::probe},
    {"force", Call::force},
    {"runup", Call::runup},
    {"control_volume", Call::control_volume},
    {"front", Call::front},
    {"pressure", Call::pressure},
    {"overtopping", Call::overtopping},
    {"breaking", Call::breaking},
    {"contact", Call::contact},
    {"output", Call::output},
    {"solver", Call::solver},
    {"render", Call::render},
}};

// Limits on how much a scene may declare (a loop could otherwise add millions).
constexpr std::size_t kMaxProbePoints = 1024;

// Per-body contact keys: sphero_radius, kn, gn, gt (paper Eqs. 28-29; Table 2 by default) and
// guard (couple/coupling.hpp; not in the paper, on by default).
ContactDef read_contact(const Args& a) {
  ContactDef c;
  c.sphero_radius = a.opt_number("sphero_radius", kPositive);
  c.kn = a.opt_number("kn", kPositive);
  c.gn = a.opt_number("gn", kNonNegative);
  c.gt = a.opt_number("gt", kNonNegative);
  if (a.has("guard")) c.guard = a.boolean("guard", true);
  c.manning =
      a.opt_number("manning", Range{0, 1, false, false, "Manning's n in s/m^(1/3), 0 to 1"});
  c.loc = a.loc();
  return c;
}

// A call that a scene may make at most once.
void once(const char* call, bool given_before, const SourceLoc& first, const SourceLoc& loc) {
  if (given_before)
    throw InputError(loc, std::string(call) + ": " + call + "{} is given twice (first at " +
                              first.str() + "); merge the two calls");
}

// "G3": default names of gauges, probes and control volumes
std::string numbered(const char* prefix, std::size_t n) {
  std::string s = prefix;
  s += std::to_string(n);
  return s;
}

}  // namespace

std::span<const CallInfo> scene_calls() {
  return kCalls;
}

std::vector<std::string> scene_call_names() {
  std::vector<std::string> names;
  for (const CallInfo& c : kCalls) names.push_back(c.name);
  return names;
}

SceneBuilder::SceneBuilder(std::string file, Overrides overrides)
    : overrides_(std::move(overrides)) {
  desc_.name = std::filesystem::path(file).stem().string();
  desc_.file = std::move(file);
}

// --- calls ------------------------------------------------------------------------------------

void SceneBuilder::call(Call c, const SourceLoc& loc, const Value& t) {
  // a loop could otherwise declare millions of defs
  std::size_t defs = desc_.water.size() + desc_.pistons.size() + desc_.walls.size() +
                     desc_.slopes.size() + desc_.bodies.size() + desc_.gauges.size() +
                     desc_.probes.size() + desc_.forces.size() + desc_.runups.size() +
                     desc_.control_volumes.size() + desc_.fronts.size() + desc_.pressures.size() +
                     desc_.overtoppings.size() + desc_.breakings.size();
  if (defs >= 100000)
    throw InputError(loc, std::string(kCalls[std::size_t(c)].name) +
                              ": the scene declares more than 100000 objects");
  switch (c) {
    case Call::flume:
      return flume(loc, t);
    case Call::water:
      return water(loc, t);
    case Call::piston:
      return piston(loc, t);
    case Call::wall:
      return wall(loc, t);
    case Call::slope:
      return slope(loc, t);
    case Call::body:
      return body(loc, t);
    case Call::gauge:
      return gauge(loc, t);
    case Call::probe:
      return probe(loc, t);
    case Call::force:
      return force(loc, t);
    case Call::runup:
      return runup(loc, t);
    case Call::control_volume:
      return control_volume(loc, t);
    case Call::front:
      return front(loc, t);
    case Call::pressure:
      return pressure(loc, t);
    case Call::overtopping:
      return overtopping(loc, t);
    case Call::breaking:
      return breaking(loc, t);
    case Call::contact:
      return contact(loc, t);
    case Call::output:
      return output(loc, t);
    case Call::solver:
      return solver(loc, t);
    case Call::render:
      return render(loc, t);
    case Call::param:
    case Call::solitary:
      break;
  }
  throw Error("scene call dispatched wrongly");
}

std::string SceneBuilder::default_body_name(const std::string& base) const {
  auto taken = [&](const std::string& n) {
    for (const auto& d : desc_.pistons)
      if (d.name == n) return true;
    for (const auto& d : desc_.walls)
      if (d.name == n) return true;
    for (const auto& d : desc_.slopes)
      if (d.name == n) return true;
    for (const auto& d : desc_.bodies)
      if (d.name == n) return true;
    return false;
  };
  if (!taken(base)) return base;
  for (int i = 2;; ++i)
    if (!taken(base + "_" + std::to_string(i))) return base + "_" + std::to_string(i);
}

void SceneBuilder::flume(const SourceLoc& loc, const Value& t) {
  once("flume", desc_.flume.has_value(), desc_.flume ? desc_.flume->loc : loc, loc);
  Args a("flume", loc, t, {"length", "height", "dx", "ppc", "boundary"});
  FlumeDef f;
  f.length = a.number("length", kPositive);
  f.height = a.number("height", kPositive);
  f.dx = a.number("dx", f.dx, kPositive);
  long long ppc = a.integer("ppc", f.ppc, 1, 64);
  long long side = std::llround(std::sqrt(double(ppc)));
  if (side * side != ppc)
    a.fail("ppc", "a square number of points per cell (1, 4, 9, 16, 25, 36, 49 or 64)",
           std::to_string(ppc));
  f.ppc = int(ppc);
  f.boundary =
      a.choice("boundary", FlumeDef::Boundary::slip,
               {{"slip", FlumeDef::Boundary::slip}, {"no_slip", FlumeDef::Boundary::no_slip}});
  f.loc = loc;
  desc_.flume = f;
}

void SceneBuilder::water(const SourceLoc& loc, const Value& t) {
  Args a("water", loc, t, {"depth", "box", "polygon", "density", "viscosity", "wave", "crest"});
  std::vector<std::string> given;
  for (const char* k : {"depth", "box", "polygon"})
    if (a.has(k)) given.push_back(k);
  if (given.size() != 1)
    a.fail("", "exactly one of depth, box, polygon",
           given.empty() ? std::string("none of them") : join(given, " and "));
  WaterDef w;
  if (a.has("depth")) {
    w.kind = WaterDef::Kind::depth;
    w.depth = a.number("depth", kPositive);
  } else if (a.has("box")) {
    w.kind = WaterDef::Kind::box;
    w.box = a.box("box");
  } else {
    w.kind = WaterDef::Kind::polygon;
    w.polygon = a.polygon("polygon");
  }
  w.density = a.number("density", w.density, kPositive);
  w.viscosity = a.number("viscosity", w.viscosity, kNonNegative);
  // an initial solitary wave on still water of this depth
  if (const Value* v = a.get("wave")) {
    const char* form = "a wave made by solitary{ height = ..., depth = ..., theory = \"exact\" }";
    if (v->type != Value::Type::wave) a.fail_value("wave", form, *v);
    if (w.kind != WaterDef::Kind::depth)
      a.fail("wave", "no wave with " + given.front() + " (an initial wave needs water{ depth })",
             "a wave");
    w.wave = read_wave("water.wave", v->wave, SolitaryDef::Theory::exact);
    if (w.wave->theory != SolitaryDef::Theory::exact &&
        w.wave->theory != SolitaryDef::Theory::third)
      throw InputError(
          w.wave->loc,
          "water.wave: expected theory \"exact\" or \"third\" for a wave in the "
          "water at the start (goring and kdv are paddle motions), got \"" +
              std::string(w.wave->theory == SolitaryDef::Theory::goring ? "goring" : "kdv") + "\"");
    if (std::abs(w.wave->depth - w.depth) > 1e-9 * w.depth)
      throw InputError(w.wave->loc, "water.wave.depth: expected the water's depth " +
                                        format_number(w.depth) + ", got " +
                                        format_number(w.wave->depth));
    w.crest = a.number("crest");
    place_wave(v->wave, "water", loc, w.crest, 0);
  } else if (a.has("crest")) {
    a.fail("crest", "no crest without a wave (water{ wave = solitary{...}, crest = x })",
           format_number(a.number("crest")));
  }
  w.loc = loc;
  bytes_ += sizeof(WaterDef) + w.polygon.size() * sizeof(Vec2);
  desc_.water.push_back(std::move(w));
}

void SceneBuilder::piston(const SourceLoc& loc, const Value& t) {
  Args a("piston", loc, t,
         {"x", "wave", "thickness", "top", "start", "calibrate", "name", "sphero_radius", "guard",
          "kn", "gn", "gt"});
  PistonDef p;
  p.x = a.number("x", p.x);
  const Value* w = a.get("wave");
  const char* wave_form = "a wave made by solitary{ height = ..., depth = ... }";
  if (!w) a.fail("wave", wave_form, "nothing (wave is required)");
  if (w->type != Value::Type::wave) a.fail_value("wave", wave_form, *w);
  p.thickness = a.number("thickness", p.thickness, kPositive);
  p.top = a.opt_number("top", kPositive);
  p.start = a.number("start", p.start, kNonNegative);
  p.calibrate = a.opt_number("calibrate", kPositive);
  p.name = a.name("name", default_body_name("piston"));
  p.contact = read_contact(a);
  p.loc = loc;
  // the wave reports at the line of its own solitary{} call
  p.wave = read_wave("piston.wave", w->wave, SolitaryDef::Theory::goring);
  place_wave(w->wave, "piston", loc, p.x, p.start);
  bytes_ += sizeof(PistonDef);
  desc_.pistons.push_back(std::move(p));
}

void SceneBuilder::wall(const SourceLoc& loc, const Value& t) {
  Args a("wall", loc, t,
         {"x", "name", "thickness", "top", "bottom", "sphero_radius", "guard", "kn", "gn", "gt",
          "manning"});
  WallDef w;
  w.x = a.number("x");
  w.name = a.name("name", default_body_name("wall"));
  w.thickness = a.number("thickness", w.thickness, kPositive);
  w.top = a.opt_number("top", kPositive);
  w.bottom = a.number("bottom", w.bottom, kNonNegative);
  if (w.top && w.bottom >= *w.top)
    a.fail("bottom", "a number below top = " + format_number(*w.top), format_number(w.bottom));
  w.contact = read_contact(a);
  w.loc = loc;
  bytes_ += sizeof(WallDef);
  desc_.walls.push_back(std::move(w));
}

void SceneBuilder::slope(const SourceLoc& loc, const Value& t) {
  Args a("slope", loc, t,
         {"x0", "gradient", "x1", "thickness", "name", "sphero_radius", "guard", "kn", "gn", "gt",
          "manning"});
  SlopeDef s;
  s.x0 = a.number("x0");
  s.gradient =
      a.number("gradient", Range{0, 1e308, true, false, "a positive rise over run, e.g. 1/15"});
  s.x1 = a.opt_number("x1");
  if (s.x1 && *s.x1 <= s.x0)
    a.fail("x1", "a number greater than x0 = " + format_number(s.x0), format_number(*s.x1));
  s.thickness = a.number("thickness", s.thickness, kPositive);
  s.name = a.name("name", default_body_name("slope"));
  s.contact = read_contact(a);
  s.loc = loc;
  bytes_ += sizeof(SlopeDef);
  desc_.slopes.push_back(std::move(s));
}

void SceneBuilder::body(const SourceLoc& loc, const Value& t) {
  Args a("body", loc, t,
         {"polygon", "density", "fixed", "velocity", "omega", "name", "sphero_radius", "guard",
          "kn", "gn", "gt", "manning"});
  BodyDef b;
  b.name = a.name("name", "");
  b.polygon = a.polygon("polygon");
  b.density = a.number("density", b.density, kPositive);
  b.fixed = a.boolean("fixed", b.fixed);
  if (a.has("velocity")) b.velocity = a.point("velocity", "a velocity {u, w}");
  b.omega = a.number("omega", b.omega);
  for (const char* k : {"velocity", "omega"})
    if (b.fixed && a.has(k))
      a.fail(k, "no initial motion for a fixed body (set fixed = false to let it move)",
             describe(*a.get(k)));
  b.contact = read_contact(a);
  b.loc = loc;
  bytes_ += sizeof(BodyDef) + b.polygon.size() * sizeof(Vec2);
  desc_.bodies.push_back(std::move(b));
}

void SceneBuilder::gauge(const SourceLoc& loc, const Value& t) {
  Args a("gauge", loc, t, {"x", "name"});
  GaugeDef g;
  g.x = a.number("x");
  g.name = a.name("name", numbered("G", desc_.gauges.size() + 1));
  g.loc = loc;
  bytes_ += sizeof(GaugeDef);
  desc_.gauges.push_back(std::move(g));
}

void SceneBuilder::probe(const SourceLoc& loc, const Value& t) {
  Args a("probe", loc, t, {"x", "z", "name"});
  ProbeDef p;
  p.x = a.number("x");
  p.z = a.number_or_list("z", kMaxProbePoints);
  p.name = a.name("name", numbered("V", desc_.probes.size() + 1));
  p.loc = loc;
  bytes_ += sizeof(ProbeDef) + p.z.size() * sizeof(double);
  desc_.probes.push_back(std::move(p));
}

void SceneBuilder::force(const SourceLoc& loc, const Value& t) {
  Args a("force", loc, t, {"body", "about"});
  ForceDef f;
  f.body = a.name("body", "");
  if (a.has("about")) f.about = a.point("about");
  f.loc = loc;
  bytes_ += sizeof(ForceDef);
  desc_.forces.push_back(std::move(f));
}

// A sensor whose only key is the body it reads (runup{}, overtopping{}).
template <class Def>
void SceneBuilder::body_sensor(const char* call, const SourceLoc& loc, const Value& t,
                               std::vector<Def>& defs) {
  Args a(call, loc, t, {"body"});
  Def d;
  d.body = a.name("body", "");
  d.loc = loc;
  bytes_ += sizeof(Def);
  defs.push_back(std::move(d));
}

void SceneBuilder::runup(const SourceLoc& loc, const Value& t) {
  body_sensor("runup", loc, t, desc_.runups);
}

void SceneBuilder::pressure(const SourceLoc& loc, const Value& t) {
  Args a("pressure", loc, t, {"body", "z", "diameter", "face", "name"});
  PressureDef p;
  p.body = a.name("body", "");
  p.z = a.number_or_list("z", kMaxProbePoints);
  p.diameter = a.opt_number("diameter", kPositive);
  p.face = a.choice_word("face", "left", {"left", "right"});
  p.name = a.name("name", numbered("P", desc_.pressures.size() + 1));
  p.loc = loc;
  bytes_ += sizeof(PressureDef) + p.z.size() * sizeof(double);
  desc_.pressures.push_back(std::move(p));
}

void SceneBuilder::overtopping(const SourceLoc& loc, const Value& t) {
  body_sensor("overtopping", loc, t, desc_.overtoppings);
}

void SceneBuilder::breaking(const SourceLoc& loc, const Value& t) {
  Args a("breaking", loc, t, {"slope", "from", "to"});
  BreakingDef b;
  b.slope = a.name("slope", "");
  b.from = a.opt_number("from", kAnyNumber);
  b.to = a.opt_number("to", kAnyNumber);
  b.loc = loc;
  bytes_ += sizeof(BreakingDef);
  desc_.breakings.push_back(std::move(b));
}

void SceneBuilder::control_volume(const SourceLoc& loc, const Value& t) {
  Args a("control_volume", loc, t, {"box", "name"});
  ControlVolumeDef c;
  c.box = a.box("box");
  c.name = a.name("name", numbered("CV", desc_.control_volumes.size() + 1));
  c.loc = loc;
  bytes_ += sizeof(ControlVolumeDef);
  desc_.control_volumes.push_back(std::move(c));
}

void SceneBuilder::front(const SourceLoc& loc, const Value& t) {
  Args a("front", loc, t, {"name", "below"});
  FrontDef f;
  f.name = a.name("name", numbered("F", desc_.fronts.size() + 1));
  f.below = a.opt_number("below", kPositive);
  f.loc = loc;
  bytes_ += sizeof(FrontDef);
  desc_.fronts.push_back(std::move(f));
}

void SceneBuilder::contact(const SourceLoc& loc, const Value& t) {
  once("contact", !desc_.contact.loc.empty(), desc_.contact.loc, loc);
  Args a("contact", loc, t,
         {"kn", "gn", "gt", "sphero_radius", "guard", "thickness", "spread", "manning"});
  ContactDef c = read_contact(a);
  c.thickness = a.opt_number("thickness", kPositive);
  if (a.has("spread"))
    c.spread =
        a.choice("spread", ContactDef::Spread::shape,
                 {{"shape", ContactDef::Spread::shape}, {"surface", ContactDef::Spread::surface}});
  desc_.contact = c;
}

void SceneBuilder::output(const SourceLoc& loc, const Value& t) {
  once("output", desc_.has_output, desc_.output.loc, loc);
  Args a("output", loc, t, {"until_t", "every", "frames", "vtk", "color"});
  OutputDef o;
  o.until_t = a.number("until_t", kPositive);
  o.every = a.number("every", o.every, kPositive);
  o.frames = a.boolean("frames", o.frames);
  o.vtk = a.boolean("vtk", o.vtk);
  o.color = a.choice_word("color", o.color, {"speed", "pressure", "vorticity", "w", "contact"});
  o.loc = loc;
  desc_.output = o;
  desc_.has_output = true;
}

void SceneBuilder::solver(const SourceLoc& loc, const Value& t) {
  once("solver", desc_.has_solver, desc_.solver.loc, loc);
  Args a(
      "solver", loc, t,
      {"scheme", "shape", "transfer", "precision", "flip", "sound_speed", "courant", "cfl",
       "step_length", "step_sound", "smoothing", "gamma", "r_extend", "tolerance", "volume_gain"});
  using S = SolverDef;
  S s;
  s.scheme = a.choice("scheme", s.scheme,
                      {{"paper", S::Scheme::paper},
                       {"apic", S::Scheme::apic},
                       {"projection", S::Scheme::projection}});
  // the keys of one family are errors in the other
  if (s.scheme == S::Scheme::projection) {
    for (const char* k : {"shape", "transfer", "sound_speed", "courant", "step_length",
                          "step_sound", "smoothing", "gamma"}) {
      const std::string key = k;
      const bool acoustic = key == "sound_speed" || key == "gamma" || key == "courant" ||
                            key == "step_length" || key == "step_sound";
      if (a.has(k))
        a.fail_msg(k, std::string("only the weakly compressible schemes (paper, apic) read it; "
                                  "scheme \"projection\" is incompressible and has no ") +
                          (acoustic ? "sound speed" : "such option"));
    }
  } else {
    for (const char* k : {"tolerance", "volume_gain"})
      if (a.has(k)) a.fail_msg(k, "only scheme \"projection\" reads it");
  }
  if (a.has("shape"))
    s.shape = a.choice(
        "shape", S::Shape::gimp,
        {{"gimp", S::Shape::gimp}, {"quadratic", S::Shape::quadratic}, {"cubic", S::Shape::cubic}});
  if (a.has("transfer"))
    s.transfer = a.choice("transfer", S::Transfer::flip,
                          {{"flip", S::Transfer::flip}, {"apic", S::Transfer::apic}});
  s.precision =
      a.choice("precision", s.precision, {{"f64", S::Precision::f64}, {"f32", S::Precision::f32}});
  s.flip = a.opt_number("flip", kFraction);
  s.sound_speed = a.opt_number("sound_speed", kPositive);
  s.courant = a.number("courant", s.courant, kUnitInterval);
  s.cfl = a.number("cfl", s.cfl, kUnitInterval);
  if (a.has("step_length"))
    s.step_length = a.choice("step_length", S::StepLength::spacing,
                             {{"spacing", S::StepLength::spacing}, {"cell", S::StepLength::cell}});
  if (a.has("step_sound"))
    s.step_sound = a.choice("step_sound", S::StepSound::rest,
                            {{"rest", S::StepSound::rest}, {"local", S::StepSound::local}});
  if (a.has("smoothing"))
    s.smoothing = a.choice("smoothing", S::Smoothing::none,
                           {{"none", S::Smoothing::none}, {"grid_j", S::Smoothing::grid_j}});
  s.gamma = a.number("gamma", s.gamma, kPositive);
  s.r_extend = a.number("r_extend", s.r_extend, kNonNegative);
  s.tolerance = a.number("tolerance", s.tolerance, kPositive);
  s.volume_gain = a.number("volume_gain", s.volume_gain, kFraction);
  if (s.scheme == S::Scheme::projection && a.has("cfl")) s.projection_cfl = s.cfl;
  // projection: FLIP 0.99 unless the scene asks otherwise (0 = APIC): APIC's transfer loses a
  // travelling wave step by step (H/d 0.5 at dx 0.01: crest -3.0 % at 7.5 m, FLIP -1.0 %, both
  // with steps on the long-wave celerity)
  if (s.scheme == S::Scheme::projection) s.projection_flip = s.flip ? *s.flip : 0.99;
  s.loc = loc;
  desc_.solver = s;
  desc_.has_solver = true;
}

void SceneBuilder::render(const SourceLoc& loc, const Value& t) {
  once("render", desc_.has_render, desc_.render.loc, loc);
  Args a("render", loc, t, {"region", "size", "field", "range", "exaggeration", "water", "follow"});
  RenderDef r;
  if (a.has("region")) r.region = a.box("region");
  if (a.has("size")) {
    auto sz = a.numbers<2>("size", "a frame size {width, height} in pixels");
    for (int i = 0; i < 2; ++i) {
      if (std::floor(sz[i]) != sz[i] || sz[i] < 16 || sz[i] > 16384)
        a.fail(i == 0 ? "size[1]" : "size[2]", "an integer from 16 to 16384 pixels",
               format_number(sz[i]));
      r.size[i] = int(sz[i]);
    }
  }
  r.field = a.choice_word("field", r.field, {"speed", "pressure", "vorticity", "w", "contact"});
  r.water = a.choice_word("water", r.water, {"automatic", "points", "surface"});
  if (a.has("follow")) r.follow = a.name("follow", "");
  if (a.has("range")) {
    auto rg = a.numbers<2>("range", "a colour range {lo, hi}");
    if (!(rg[1] > rg[0]))
      a.fail("range", "a colour range {lo, hi} with hi > lo", describe(*a.get("range")));
    r.range = rg;
  }
  // given, it is taken as it is: 1 is true scale (the region fitted to the frame, the rest padded)
  static constexpr Range kExaggeration{1, 1e308, false, false, "1 (true scale) or more"};
  if (a.has("exaggeration")) r.exaggeration = a.number("exaggeration", kExaggeration);
  r.loc = loc;
  desc_.render = r;
  desc_.has_render = true;
}

// --- after the script -------------------------------------------------------------------------

void SceneBuilder::finish() {
  for (std::size_t i = 0; i < waves_.size(); ++i)
    if (waves_[i].uses == 0) read_wave("solitary", int(i), SolitaryDef::Theory::goring);

  std::vector<std::string> names;
  for (const ParamDef& p : desc_.params) names.push_back(p.name);
  for (const auto& [name, value] : overrides_) {
    if (std::find(names.begin(), names.end(), name) != names.end()) continue;
    std::string msg =
        "--set " + (name.size() > 64 ? name.substr(0, 64) + "..." : name) + ": unknown parameter";
    std::string hint = closest(name, names);
    if (!hint.empty()) msg += ", did you mean " + hint + "?";
    if (names.empty())
      msg += " (the scene declares no parameters)";
    else
      msg += " (the scene's parameters are " + join(names) + ")";
    throw InputError(SourceLoc{desc_.file, 0}, msg);
  }
}

}  // namespace flume::scene
