// A small parser for one subcommand's arguments: positionals, `--flag value`, `--flag=value`
// and switches, with the help text generated from the same declarations so they cannot drift.
#pragma once

#include <algorithm>
#include <climits>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "solver/util/error.h"
#include "solver/util/format.h"

namespace strad {

class CommandLine {
 public:
  // `usage` is the synopsis after "strad", e.g. "solve SCENE --mode static|spacetime [options]".
  CommandLine(std::string usage, std::string description);

  // A required positional argument, stored in *target.
  void addPositional(std::string name, std::string help, std::string* target);
  // A flag taking a value; `apply` parses it and throws InputError(flag, ...) when it is bad.
  void addOption(std::string flag, std::string valueName, std::string help,
                 std::function<void(const std::string& value)> apply);
  // A flag without a value.
  void addSwitch(std::string flag, std::string help, bool* target);

  // Parses `arguments` (without the program and subcommand names). Returns false when --help
  // was given: the help text is then printed to stdout and nothing else is checked. Throws
  // InputError for an unknown flag, a missing or repeated value, or a missing or extra
  // positional argument.
  bool parse(const std::vector<std::string>& arguments);

  std::string helpText() const;

  // The flags parse() saw, in the order they were declared.
  std::vector<std::string> givenFlags() const;

 private:
  struct Option {
    std::string flag, valueName, help;
    std::function<void(const std::string&)> apply;  // empty for a switch
    bool* switchTarget = nullptr;
    bool seen = false;
  };
  struct Positional {
    std::string name, help;
    std::string* target;
  };

  Option* find(const std::string& flag);

  std::string usage_, description_;
  std::vector<Positional> positionals_;
  std::vector<Option> options_;
};

// Value parsers for options; each throws InputError(flag, ...) naming what was expected.
// Numbers too small for a double's normal range are numbers still (subnormal); those that
// round to 0 are refused rather than read as 0.
double parseFiniteNumber(const std::string& flag, const std::string& text);
double parsePositiveNumber(const std::string& flag, const std::string& text);     // > 0
double parseNonNegativeNumber(const std::string& flag, const std::string& text);  // >= 0
// A decimal integer in [minimum, maximum]; the message gives the range (a value below the
// minimum of a flag without a maximum, only the minimum). Numbers are decimal: no hexadecimal,
// no blanks.
int parseInteger(const std::string& flag, const std::string& text, int minimum,
                 int maximum = INT_MAX);
// A number of bytes > 0, with an optional suffix K, M or G (powers of 1024): "1.5G", "800M".
uint64_t parseByteCount(const std::string& flag, const std::string& text);
// One of `choices`, e.g. --mode static|spacetime.
std::string parseChoice(const std::string& flag, const std::string& text,
                        const std::vector<std::string>& choices);

// A comma-separated list, "0.001,0.002": each item parsed by `parseItem(flag, item)`; an empty
// list or an empty item ("0.1,,0.2", "0.1,") throws InputError(flag, ...).
template <typename Parse>
auto parseList(const std::string& flag, const std::string& text, Parse parseItem) {
  std::vector<decltype(parseItem(flag, text))> items;
  size_t begin = 0;
  while (true) {
    const size_t comma = text.find(',', begin);
    const std::string item = text.substr(begin, comma - begin);
    if (item.empty())
      throw InputError(flag, "expected a comma-separated list, got \"" + text + "\"");
    items.push_back(parseItem(flag, item));
    if (comma == std::string::npos) return items;
    begin = comma + 1;
  }
}

// A list (parseList) whose items are each given once: an item given twice throws
// InputError(flag, "ITEM is given twice: " + why), `show` writing the item. A repeat is a slip
// on the command line, refused rather than done twice.
template <typename Parse, typename Show>
auto parseDistinctList(const std::string& flag, const std::string& text, Parse parseItem, Show show,
                       const std::string& why) {
  const auto items = parseList(flag, text, parseItem);
  for (auto item = items.begin(); item != items.end(); ++item)
    if (std::find(items.begin(), item, *item) != item)
      throw InputError(flag, show(*item) + " is given twice: " + why);
  return items;
}

}  // namespace strad
