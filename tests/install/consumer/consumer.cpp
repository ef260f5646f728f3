// An outside program on the installed library: a scene from text, its history stepped one target
// at a time, then run whole; the two must reach the same state, bit for bit (same solver, same
// steps). Exit 0 when they do.
#include <torslip/input/scene.hpp>
#include <torslip/run/simulation.hpp>

#include <cstdio>

int main() {
  const char* text =
      "bodies: [{E: 207.0e9, nu: 0.3}, {E: 207.0e9, nu: 0.3}]\n"
      "friction: 0.1\n"
      "contact: {hertz: {R1: 0.025, R2: 0.025, P: 9600.0}}\n"
      "grid: {n: 10}\n"
      "history: {control: moment, segments: [{ramp: {to: 0.1, steps: 3}}]}\n";
  const torslip::SceneConfig scene = torslip::parse_scene(text, "consumer.yaml");
  torslip::Simulation stepped(scene);
  for (const torslip::Target& t : stepped.targets())
    if (stepped.step(t).status != torslip::RunStatus::done) return 1;
  torslip::Simulation whole(scene);
  std::string message;
  if (whole.run(nullptr, nullptr, message) != torslip::RunStatus::done) return 1;
  const double a = stepped.state().motion.twist, b = whole.state().motion.twist;
  std::printf("twist stepped %.17g, run %.17g\n", a, b);
  return a == b && a > 0.0 ? 0 : 1;
}
