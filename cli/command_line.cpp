#include "cli/command_line.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <sstream>

#include "solver/util/atomic_file.h"
#include "solver/util/error.h"

namespace strad {

CommandLine::CommandLine(std::string usage, std::string description)
    : usage_(std::move(usage)), description_(std::move(description)) {
  addSwitch("--help", "print this help and exit", nullptr);
}

void CommandLine::addPositional(std::string name, std::string help, std::string* target) {
  positionals_.push_back({std::move(name), std::move(help), target});
}

void CommandLine::addOption(std::string flag, std::string valueName, std::string help,
                            std::function<void(const std::string&)> apply) {
  options_.push_back({std::move(flag), std::move(valueName), std::move(help), std::move(apply)});
}

void CommandLine::addSwitch(std::string flag, std::string help, bool* target) {
  options_.push_back({std::move(flag), "", std::move(help), {}, target});
}

std::vector<std::string> CommandLine::givenFlags() const {
  std::vector<std::string> flags;
  for (const Option& option : options_)
    if (option.seen) flags.push_back(option.flag);
  return flags;
}

CommandLine::Option* CommandLine::find(const std::string& flag) {
  for (Option& option : options_)
    if (option.flag == flag) return &option;
  return nullptr;
}

bool CommandLine::parse(const std::vector<std::string>& arguments) {
  // --help wins over every other mistake on the line: asking for help must always work.
  for (const std::string& argument : arguments) {
    if (argument == "--") break;
    if (argument == "--help" || argument == "-h") {
      // Written directly: a stream that fails in its buffer loses the error's errno.
      writeStdout(helpText());
      return false;
    }
  }
  size_t positional = 0;
  bool flagsEnded = false;
  for (size_t i = 0; i < arguments.size(); ++i) {
    const std::string& argument = arguments[i];
    const bool isFlag = !flagsEnded && argument.size() > 1 && argument[0] == '-';
    if (!isFlag) {
      if (positional == positionals_.size())
        throw InputError(argument, "unexpected argument (see --help)");
      *positionals_[positional++].target = argument;
      continue;
    }
    if (argument == "--") {
      flagsEnded = true;
      continue;
    }
    const size_t equals = argument.find('=');
    const std::string flag = argument.substr(0, equals);
    Option* option = find(flag);
    if (!option) throw InputError(flag, "unknown flag (see --help)");
    if (option->seen) throw InputError(flag, "given more than once");
    option->seen = true;
    if (!option->apply) {
      if (equals != std::string::npos) throw InputError(flag, "takes no value");
      if (option->switchTarget) *option->switchTarget = true;
      continue;
    }
    std::string value;
    if (equals != std::string::npos) {
      value = argument.substr(equals + 1);
    } else {
      // "--report --eps 1" means a forgotten value, not a report named "--eps".
      if (i + 1 == arguments.size() || arguments[i + 1].rfind("--", 0) == 0)
        throw InputError(flag, "missing value " + option->valueName);
      value = arguments[++i];
    }
    option->apply(value);
  }
  if (positional < positionals_.size())
    throw InputError(positionals_[positional].name, "missing argument (see --help)");
  return true;
}

namespace {

// Text indented by indent spaces and wrapped at 80 columns.
std::string wrapped(const std::string& text, size_t indent = 6) {
  constexpr size_t kWidth = 80;
  std::istringstream words(text);
  std::string result(indent, ' '), word;
  size_t column = indent;
  while (words >> word) {
    if (column > indent && column + 1 + word.size() > kWidth) {
      result += "\n" + std::string(indent, ' ');
      column = indent;
    } else if (column > indent) {
      result += ' ';
      ++column;
    }
    result += word;
    column += word.size();
  }
  return result + "\n";
}

}  // namespace

std::string CommandLine::helpText() const {
  std::ostringstream text;
  text << "usage: strad " << usage_ << "\n\n" << wrapped(description_, 0);
  if (!positionals_.empty()) {
    text << "\narguments:\n";
    for (const Positional& p : positionals_) text << "  " << p.name << "\n" << wrapped(p.help);
  }
  text << "\noptions:\n";
  for (const Option& option : options_) {
    text << "  " << option.flag;
    if (!option.valueName.empty()) text << " " << option.valueName;
    text << "\n" << wrapped(option.help);
  }
  return text.str();
}

namespace {

// Decimal numbers only: strtod and strtoll also take leading blanks, and strtod hexadecimal
// ("0x10" is 16) and "nan(...)", which no flag means.
bool isDecimal(const std::string& text) {
  static const std::regex kDecimal(R"([+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?)");
  return std::regex_match(text, kDecimal);
}

// "inf" and "infinity", in any case: numbers, if not finite ones.
bool isInfinity(const std::string& text) {
  static const std::regex kInfinity("[+-]?inf(inity)?", std::regex::icase);
  return std::regex_match(text, kInfinity);
}

bool isDecimalInteger(const std::string& text) {
  static const std::regex kInteger("[+-]?[0-9]+");
  return std::regex_match(text, kInteger);
}

}  // namespace

double parseFiniteNumber(const std::string& flag, const std::string& text) {
  if (!isDecimal(text) && !isInfinity(text))
    throw InputError(flag, "\"" + text + "\" is not a number");
  errno = 0;
  const double value = std::strtod(text.c_str(), nullptr);
  // strtod sets ERANGE on underflow too, where the value is still a number: subnormal, or 0.
  if (std::isinf(value))
    throw InputError(flag, "\"" + text + "\" is not a finite number" +
                               (errno == ERANGE ? " (beyond the range of a double, 1.8e308)" : ""));
  if (value == 0 && errno == ERANGE)
    throw InputError(flag, "\"" + text + "\" is too small for a double: it rounds to 0");
  return value;
}

double parsePositiveNumber(const std::string& flag, const std::string& text) {
  const double value = parseFiniteNumber(flag, text);
  if (!(value > 0)) throw InputError(flag, "must be > 0, got " + text);
  return value;
}

double parseNonNegativeNumber(const std::string& flag, const std::string& text) {
  const double value = parseFiniteNumber(flag, text);
  if (value < 0) throw InputError(flag, "must be >= 0, got " + text);
  return value;
}

int parseInteger(const std::string& flag, const std::string& text, int minimum, int maximum) {
  if (!isDecimalInteger(text)) throw InputError(flag, "\"" + text + "\" is not an integer");
  errno = 0;
  const long long value = std::strtoll(text.c_str(), nullptr, 10);
  // Below the minimum of an unbounded flag: its minimum; else the range, which says how large
  // an int may be.
  if (errno != ERANGE && value < minimum && maximum == INT_MAX)
    throw InputError(flag, "must be >= " + std::to_string(minimum) + ", got " + text);
  if (errno == ERANGE || value < minimum || value > maximum)
    throw InputError(flag, "must lie in [" + std::to_string(minimum) + ", " +
                               std::to_string(maximum) + "], got " + text);
  return static_cast<int>(value);
}

uint64_t parseByteCount(const std::string& flag, const std::string& text) {
  const std::string suffixes = "KMG";
  const size_t suffix = text.empty() ? std::string::npos : suffixes.find(text.back());
  const std::string number = suffix == std::string::npos ? text : text.substr(0, text.size() - 1);
  const double scale = suffix == std::string::npos ? 1.0 : std::ldexp(1.0, 10 * int(suffix + 1));
  const double bytes = parsePositiveNumber(flag, number) * scale;
  if (!(bytes >= 1 && bytes < 0x1p63))
    throw InputError(flag, "must lie between 1 byte and 8 EiB, got " + text);
  return uint64_t(bytes);
}

std::string parseChoice(const std::string& flag, const std::string& text,
                        const std::vector<std::string>& choices) {
  std::string list;
  for (const std::string& choice : choices) {
    if (text == choice) return text;
    list += (list.empty() ? "" : ", ") + choice;
  }
  throw InputError(flag, "unknown value \"" + text + "\" (known: " + list + ")");
}

}  // namespace strad
