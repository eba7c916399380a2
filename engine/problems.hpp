#pragma once
// Helpers of the definitions' validate(): each problem is one readable line naming its field.

#include <sstream>
#include <string>
#include <vector>

namespace moonpool {

// add `what` to the problems unless ok
inline void need(std::vector<std::string>& problems, bool ok, const std::string& what) {
  if (!ok) problems.push_back(what);
}

// a number as a message shows it: 4 significant digits
inline std::string shortNumber(double x) {
  std::ostringstream s;
  s.precision(4);
  s << x;
  return s.str();
}

}  // namespace moonpool
