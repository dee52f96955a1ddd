// Bodies as solid boundaries of the projection: the open fraction of every cell face and the
// solids' velocity on it (the variational framework of Batty, Bertails & Bridson 2007, ACM TOG
// 26(3)), so a 1:15 slope or a paddle between two faces enters the pressure solve with the part
// of each face it covers, not as a staircase.
//
// A body's solid is its dilated surface (core polygon + sphero-radius), the surface the water
// meets in the contact scheme too. A face's open fraction is measured along it: the signed
// distance to the dilated surface at 5 points, and on each of the 4 pieces between them the
// part where it is positive (linear between the ends: exact for a straight boundary). Bodies that
// overlap one face add their covered fractions (capped at 1); the face's solid velocity is their
// covered-fraction-weighted mean rigid velocity at the face centre, and the face is attributed
// to the body covering most of it (for the force on that body). Fixed bodies are rasterised once;
// moving ones (the paddle) every step, over their bounding box only.
//
// A cell the boundary cuts also carries its solid fraction in kSubLayers horizontal slices
// (the same exact measure on each), so the free surface can tell a bed below the water from a
// wall beside it (projection.hpp).
#pragma once

#include <span>
#include <vector>

#include "dem/rigid_body.hpp"
#include "flow/mac_grid.hpp"

namespace flume::flow {

// The cut cells' solid fraction by horizontal slice: slice j of a cut cell c (j = 0 at its
// bottom) is slices[kSubLayers * at[c] + j]; at[c] < 0 for a cell all open or all solid.
struct CutSlices {
  static constexpr int kSubLayers = 8;
  std::vector<int> at;
  std::vector<double> slices;  // [-]
};

class Solids {
 public:
  // Fills u, w (open, solid_v, body, blocked), cell_solid [-] (the solid fraction of each
  // cell, exact for a straight boundary) and cut (the cut cells' slices) for the bodies'
  // current poses.
  void update(const MacGrid& g, std::span<const dem::RigidBody> bodies, FaceField& u, FaceField& w,
              std::vector<double>& cell_solid, CutSlices& cut);

 private:
  struct Layer {
    std::vector<double> u_blocked, w_blocked;  // summed covered fraction
    std::vector<double> u_sv, w_sv;            // covered-fraction-weighted solid velocity
    std::vector<int> u_body, w_body;
    std::vector<double> u_best, w_best;
    std::vector<double> u_facing, w_facing;  // of the body covering most of the face
    std::vector<double> cell;
    CutSlices cut;  // summed covered fraction per slice
    void resize(const MacGrid& g);
  };
  static void rasterise(const MacGrid& g, const dem::RigidBody& b, int index, Layer& out);
  Layer fixed_, work_;
  bool fixed_done_ = false;
  int nbodies_ = -1;
};

}  // namespace flume::flow
