// The memory guard (torslip/common/memory.hpp).
#include "torslip/common/memory.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace torslip {

double usable_memory_bytes() {
  double available =
      static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGESIZE));
  struct rlimit lim;
  if (getrlimit(RLIMIT_AS, &lim) == 0 && lim.rlim_cur != RLIM_INFINITY)
    available = std::min(available, static_cast<double>(lim.rlim_cur));
  return available;
}

std::string memory_shortfall(const MemoryNeed& need) {
  const double available = usable_memory_bytes();
  const bool beyond_process = available > 0.0 && need.bytes > 0.9 * available;
  if (!beyond_process && !(need.bytes > need.cap)) return "";
  const double GiB = std::ldexp(1.0, 30);
  std::ostringstream msg;
  msg.precision(3);
  msg << need.what << " would need about " << need.bytes / GiB << " GiB";
  if (!need.detail.empty()) msg << " " << need.detail;
  if (beyond_process)
    msg << ", more than the " << available / GiB << " GiB this process can use";
  else
    msg << ", more than the limit of " << need.cap / GiB << " GiB";
  msg << "; " << need.advice;
  return msg.str();
}

}  // namespace torslip
