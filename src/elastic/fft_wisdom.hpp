// FFTW plans kept between runs: the planner's wisdom in a cache file, so that every run on this
// machine transforms each lattice size with the same algorithm (bit-identical series from run to
// run) and pays the FFTW_MEASURE planning of a size once, not in every process.
#pragma once
#include <string>

namespace torslip {

// The cache file: $TORSLIP_FFTW_WISDOM when set (empty or "off": no cache, plans measured afresh
// in every process), else $XDG_CACHE_HOME/torslip/fftw-wisdom-<host>, else
// $HOME/.cache/torslip/fftw-wisdom-<host>; empty when there is none.
std::string fftw_wisdom_path();

// Held around planning: takes an exclusive lock on the cache file (so that concurrent processes
// measure a lattice size once between them), imports its wisdom, and on destruction exports the
// wisdom of the plans made meanwhile (when there are new ones) and releases the lock. Every failure to read
// or write the cache is silent: planning then simply measures.
class WisdomSession {
 public:
  WisdomSession();
  ~WisdomSession();
  WisdomSession(const WisdomSession&) = delete;
  WisdomSession& operator=(const WisdomSession&) = delete;

 private:
  static std::string wisdom_text();  // the planner's wisdom, as FFTW writes it
  int fd_ = -1;
  std::string path_;
  std::string before_;  // the wisdom after the import
};

}  // namespace torslip
