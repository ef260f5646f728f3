// The one memory guard: grids and dense operators that would not fit this process are refused
// against it before they are allocated.
#pragma once
#include <limits>
#include <string>

namespace torslip {

// Memory this process can use: the smaller of the machine's memory and its address-space limit
// (RLIMIT_AS), bytes; 0 or less when the machine's memory cannot be read.
double usable_memory_bytes();

// One allocation to check, and the words for the message when it does not fit.
struct MemoryNeed {
  double bytes = 0.0;  // what it would take, bytes
  std::string what;    // the message's subject: "the dense operator for 40000 elements"
  std::string detail;  // after the size: "of memory", "(32 N^2 bytes)"; may be empty
  std::string advice;  // what to change instead: "choose a larger h or a smaller n"
  // A limit of the caller's own below this process's memory, bytes.
  double cap = std::numeric_limits<double>::infinity();
};

// Empty when the allocation fits, else why not: "<what> would need about X GiB <detail>, more
// than the Y GiB this process can use; <advice>". It fits when it takes at most 90 % of
// usable_memory_bytes() (the rest is the program's own, its libraries' and the system's; when the
// machine's memory cannot be read, no limit) and at most `cap`.
std::string memory_shortfall(const MemoryNeed& need);

}  // namespace torslip
