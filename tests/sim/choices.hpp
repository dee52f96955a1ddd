// flume's four choices of the fidelity table (src/app/validate/text.cpp), the `apic` scheme's
// defaults, set on a scene that runs `paper`'s GIMP + FLIP: the tests whose bounds were measured
// with them before `paper` took the paper's own choices.
#pragma once

#include "sim/scene_desc.hpp"

namespace flume::test {

inline void use_flume_choices(SceneDesc& d) {
  d.solver.flip = 0.999;
  d.solver.step_length = SolverDef::StepLength::cell;
  d.solver.step_sound = SolverDef::StepSound::local;
  d.contact.spread = ContactDef::Spread::surface;
}

}  // namespace flume::test
