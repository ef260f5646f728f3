// The child-process measurement of the step tables: fork, the run in the child, its result back
// through a pipe, its peak memory from wait4.
#include "child.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <exception>

#include "torslip/input/scene.hpp"
#include "torslip/normal/profile_contact.hpp"
#include "torslip/run/simulation.hpp"

namespace torslip::bench {

namespace {

// In the child: runs the scene and times its steps.
StepRun measure_run(const std::string& yaml) {
  StepRun c;
  try {
    const SceneConfig scene = parse_scene(yaml, "bench.yaml");
    Simulation sim(scene);
    c.elements = sim.grid().size();
    c.setup = sim.setup_time();
    if (const ProfileContact* pc = sim.profile()) {
      c.normal_time = pc->normal.wall_time;
      c.normal_iterations = pc->normal.iterations;
    }
    std::string message;
    const RunStatus status = sim.run(
        [&](const StepData& d) {
          ++c.steps;
          c.iterations += d.iterations;
          c.linear_iterations += d.linear_iterations;
          c.step_sum += d.wall_time;
          c.step_max = std::max(c.step_max, d.wall_time);
        },
        nullptr, message);
    c.twist = sim.state().motion.twist;
    c.ok = status == RunStatus::done;
    if (!c.ok) std::snprintf(c.why, sizeof c.why, "%s", message.c_str());
  } catch (const std::exception& e) {
    std::snprintf(c.why, sizeof c.why, "%s", e.what());
  }
  return c;
}

}  // namespace

StepRun run_in_child(const std::string& yaml) {
  StepRun r;
  int fd[2];
  if (pipe(fd) != 0) {
    std::snprintf(r.why, sizeof r.why, "pipe failed");
    return r;
  }
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    const StepRun c = measure_run(yaml);
    const ssize_t w = write(fd[1], &c, sizeof c);
    _exit(w == static_cast<ssize_t>(sizeof c) ? 0 : 1);
  }
  close(fd[1]);
  if (pid < 0) {
    close(fd[0]);
    std::snprintf(r.why, sizeof r.why, "fork failed");
    return r;
  }
  StepRun c;
  const ssize_t got = read(fd[0], &c, sizeof c);
  close(fd[0]);
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  if (got != static_cast<ssize_t>(sizeof c)) {
    std::snprintf(r.why, sizeof r.why, "the child process ended without a result (status %d)", status);
    return r;
  }
  c.peak_mib = ru.ru_maxrss / 1024.0;  // KiB on Linux
  return c;
}

}  // namespace torslip::bench
