#include "solver/util/format.h"

#include <sstream>

namespace strad {

std::string formatNumber(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string inQuotes(std::string_view text) {
  // Built by appending: GCC 12 warns (-Wrestrict, wrongly) on "\"" + std::string(text).
  std::string quoted;
  quoted.reserve(text.size() + 2);
  quoted += '"';
  quoted += text;
  quoted += '"';
  return quoted;
}

std::string commaList(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace strad
