// scheme = "paper" resolves to the paper's choices (Ren et al. 2025: pure FLIP, Eq. 30 on the
// point spacing and the sound speed at rest, contact forces spread with the point's shape
// functions); `apic` to flume's; each key switches one back.
#include <doctest/doctest.h>

#include <string>

#include "core/error.hpp"
#include "scene/load.hpp"
#include "sim/model.hpp"

using namespace flume;

namespace {

Model model_of(const std::string& solver, const std::string& contact = "") {
  const std::string src =
      "flume { length = 2.5, height = 0.6, dx = 0.02, ppc = 9 }\n"
      "water { depth = 0.2 }\n"
      "wall { x = 2.5, name = \"seawall\" }\n"
      "output { until_t = 1 }\n" +
      solver + "\n" + contact + "\n";
  return compile(scene::load_scene_string(src, "t.lua", {}));
}

}  // namespace

TEST_CASE("paper is the paper's scheme: pure FLIP, Eq. 30 on the point spacing, shape spread") {
  const Model m = model_of("solver { scheme = \"paper\" }");
  CHECK(m.engine.flip == 1.0);
  CHECK(m.engine.contact_spread == mpm::ContactSpread::shape);
  CHECK_FALSE(m.step_sound_local);
  // Eq. 30: kappa h_s / Cs with h_s = dx / 3 at 9 points per cell
  CHECK(m.step_length() == doctest::Approx(0.02 / 3).epsilon(1e-12));
  CHECK(m.dt_acoustic == doctest::Approx(0.4 * (0.02 / 3) / m.sound_speed).epsilon(1e-12));
}

TEST_CASE("apic takes flume's choices: Eq. 30 on the cell and the local sound, surface spread") {
  const Model m = model_of("solver { scheme = \"apic\" }");
  CHECK(m.engine.contact_spread == mpm::ContactSpread::surface);
  CHECK(m.step_sound_local);
  CHECK(m.step_length() == doctest::Approx(0.02).epsilon(1e-12));
  CHECK(m.dt_acoustic == doctest::Approx(0.4 * 0.02 / m.sound_speed).epsilon(1e-12));
  // FLIP transfers under another scheme keep flume's 0.1 % PIC share
  CHECK(model_of("solver { scheme = \"apic\", transfer = \"flip\" }").engine.flip == 0.999);
}

TEST_CASE("each fidelity key switches one choice of paper to flume's") {
  const Model m = model_of(
      "solver { scheme = \"paper\", flip = 0.999, step_length = \"cell\", step_sound = \"local\" }",
      "contact { spread = \"surface\" }");
  CHECK(m.engine.flip == 0.999);
  CHECK(m.step_length() == doctest::Approx(0.02).epsilon(1e-12));
  CHECK(m.step_sound_local);
  CHECK(m.engine.contact_spread == mpm::ContactSpread::surface);
  // and back: apic with the paper's choices
  const Model a = model_of(
      "solver { scheme = \"apic\", step_length = \"spacing\", "
      "step_sound = \"rest\" }",
      "contact { spread = \"shape\" }");
  CHECK(a.step_length() == doctest::Approx(0.02 / 3).epsilon(1e-12));
  CHECK_FALSE(a.step_sound_local);
  CHECK(a.engine.contact_spread == mpm::ContactSpread::shape);
}

TEST_CASE("the fidelity keys are located errors where they do not apply or are misspelt") {
  auto error_of = [](const std::string& solver, const std::string& contact = "") {
    try {
      model_of(solver, contact);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK(error_of("solver { scheme = \"projection\", step_length = \"cell\" }") ==
        "t.lua:5: solver.step_length: only the weakly compressible schemes (paper, apic) read "
        "it; scheme \"projection\" is incompressible and has no sound speed");
  CHECK(error_of("solver { step_sound = \"fast\" }")
            .find("t.lua:5: solver.step_sound: expected one of rest, local, got \"fast\"") == 0);
  CHECK(error_of("", "contact { spread = \"nodes\" }")
            .find("t.lua:6: contact.spread: expected one of shape, surface, got \"nodes\"") == 0);
}
