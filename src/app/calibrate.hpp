// Piston calibration: the wave height a paddle is programmed for, chosen so that the crest it
// makes is the height asked for at a stated distance from the paddle.
//
// A rigid piston moving with a solitary wave's depth-mean velocity, c eta / (d + eta) (Goring
// 1978), displaces the wave's exact volume, but its uniform velocity cannot match the wave's
// velocity profile, which is faster at the surface than at the bed: the near field at the paddle
// releases part of the volume late, and the pulse settles into a lower solitary wave and a
// trailing tail. flume measures the exact flux paddle's crest 2.5 m out at H/d = 0.5, dx = 0.01
// m, 1.2 % low with 9 points per cell and 3.8 % low with the paper's 4 (which also lose the
// wave 0.3-0.7 % of H per metre on its way), independent of the contact constants. A wave
// flume in the laboratory is calibrated the same way: the stroke is adjusted until the gauge
// reads the target.
//
// piston{ calibrate = x } asks for it: before the run, flume runs the paddle alone in a flume
// of the scene's depth, resolution and solver (in double precision), long enough for the crest
// to pass x from the paddle's rest face, reads the crest at five gauges 0.1 m apart around that
// point (a parabola through the top tenth of each series, averaged over the five), and corrects
// the programmed height by the secant method until the crest is the target to 0.25 % (at most
// four runs). The scene's run then uses the programmed height; summary.json reports both, with
// each trial. x must lie past the paddle's stroke and three depths, where the wave has formed;
// a height the paddle cannot be driven for is bad input naming piston.calibrate.
#pragma once

#include <string>
#include <vector>

#include "sim/scene_desc.hpp"

namespace flume::app {

struct CalibrationTrial {
  double programmed = 0;  // [m] height the paddle was driven for
  double measured = 0;    // [m] crest at the calibration point
  double wall_s = 0;      // [s]
};

struct Calibration {
  std::string piston;   // its name
  double target = 0;    // [m] the height asked for
  double distance = 0;  // [m] from the paddle's rest face
  std::vector<CalibrationTrial> trials;
  double programmed = 0;  // [m] the height the scene runs with
  bool converged = false;
};

// Calibrates every piston of desc that asks for it, in place (its wave height becomes the
// programmed one). `log` prints each trial. Throws InputError or NumericalError as a run would.
std::vector<Calibration> calibrate_pistons(SceneDesc& desc, bool log);

}  // namespace flume::app
