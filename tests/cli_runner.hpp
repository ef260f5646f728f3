// Running the built program from a test: capture a command's output and exit status, and the
// temporary folders and files the cases write.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace torslip::testing {

struct CommandResult {
  int status = -1;     // exit status, -1 when the command did not exit normally
  std::string output;  // what it printed (the command line decides which streams)
};

// Runs a /bin/sh command line through popen and reads all it prints.
inline CommandResult capture(const std::string& command) {
  CommandResult r;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) r.output += buf;
  const int st = pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

// An empty folder torslip_<prefix>_<name>_<pid> in the system's temporary folder.
inline std::filesystem::path temp_dir(const std::string& prefix, const std::string& name) {
  namespace fs = std::filesystem;
  fs::path d =
      fs::temp_directory_path() / ("torslip_" + prefix + "_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Writes `text` to `p` byte for byte; returns the path.
inline std::string write_file(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

}  // namespace torslip::testing
