#include "fft_wisdom.hpp"

#include <fcntl.h>
#include <fftw3.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace torslip {

std::string fftw_wisdom_path() {
  if (const char* env = std::getenv("TORSLIP_FFTW_WISDOM")) {
    const std::string p = env;
    return p == "off" ? std::string() : p;
  }
  std::filesystem::path dir;
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg)
    dir = xdg;
  else if (const char* home = std::getenv("HOME"); home && *home)
    dir = std::filesystem::path(home) / ".cache";
  else
    return {};
  char host[256] = "host";
  gethostname(host, sizeof host - 1);
  return (dir / "torslip" / (std::string("fftw-wisdom-") + host)).string();
}

WisdomSession::WisdomSession() : path_(fftw_wisdom_path()) {
  if (path_.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path_).parent_path(), ec);
  // The lock is on a file of its own that is never replaced (the cache itself is renamed over).
  fd_ = open((path_ + ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) return;
  if (flock(fd_, LOCK_EX) != 0) {
    close(fd_);
    fd_ = -1;
    return;
  }
  fftw_import_wisdom_from_filename(path_.c_str());  // an empty or foreign file imports nothing
  before_ = wisdom_text();
}

std::string WisdomSession::wisdom_text() {
  char* text = fftw_export_wisdom_to_string();
  std::string s = text ? text : "";
  fftw_free(text);
  return s;
}

WisdomSession::~WisdomSession() {
  if (fd_ < 0) return;
  // Rewritten only when planning added to it (a warm cache is read, never written); beside the
  // file and renamed over it, so that a reader never sees half a file.
  if (wisdom_text() != before_) {
    const std::string tmp = path_ + ".tmp" + std::to_string(getpid());
    if (fftw_export_wisdom_to_filename(tmp.c_str()) != 0)
      std::rename(tmp.c_str(), path_.c_str());
    else
      std::remove(tmp.c_str());
  }
  flock(fd_, LOCK_UN);
  close(fd_);
}

}  // namespace torslip
