#include "torslip/errors.hpp"

namespace torslip {

namespace {
std::string format(const Mark& m, const std::string& key, const std::string& what) {
  std::string s = m.file.empty() ? std::string("<scene>") : m.file;
  if (m.line > 0) s += ":" + std::to_string(m.line) + ":" + std::to_string(m.column);
  s += ": ";
  if (!key.empty()) s += "key '" + key + "': ";
  return s + what;
}
}  // namespace

InputError::InputError(const Mark& mark, const std::string& key, const std::string& what)
    : std::runtime_error(format(mark, key, what)), mark_(mark), key_(key) {}

}  // namespace torslip
