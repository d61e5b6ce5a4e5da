// Numbers and names as people read them in messages and help texts.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace strad {

// "0.02", "1e-05": the shortest default stream form.
std::string formatNumber(double value);

// "name" with its quotes, for names and words quoted in messages.
std::string inQuotes(std::string_view text);

// "bf, bf-uniform": names as a message lists them.
std::string commaList(const std::vector<std::string>& names);

}  // namespace strad
