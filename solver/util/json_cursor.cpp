#include "solver/util/json_cursor.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <set>

#include "solver/util/error.h"
#include "solver/util/format.h"
#include "solver/util/input_file.h"
#include "solver/util/memory_cap.h"

namespace strad {

using nlohmann::json;

// RFC 6901: '~' and '/' inside a reference token are written "~0" and "~1".
static std::string escapePointerToken(std::string_view token) {
  std::string escaped;
  for (char c : token) {
    if (c == '~')
      escaped += "~0";
    else if (c == '/')
      escaped += "~1";
    else
      escaped += c;
  }
  return escaped;
}

// "a number" rather than nlohmann's bare "number", for messages.
static std::string describeType(const json& value) {
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    case json::value_t::string:
      return "a string";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return "a number";
    default:
      return "an unknown value";
  }
}

// nlohmann's messages start with "[json.exception.parse_error.101] "; the user needs the rest.
static std::string withoutExceptionId(const std::string& message) {
  if (message.starts_with("[json.exception.")) {
    const std::size_t end = message.find("] ");
    if (end != std::string::npos) return message.substr(end + 2);
  }
  return message;
}

// A heap string's characters beyond the 15 a std::string holds inline, with malloc's header.
static uint64_t heapCharacters(size_t length) {
  return length > 15 ? length + 1 + 16 : 0;
}

uint64_t jsonValueBytes() {
  return 32;
}
uint64_t jsonStringBytes(size_t length) {
  return jsonValueBytes() + 48 + heapCharacters(length);
}
uint64_t jsonObjectBytes() {
  return jsonValueBytes() + 64;
}
uint64_t jsonArrayBytes() {
  return jsonValueBytes() + 32;
}
uint64_t jsonKeyBytes(size_t length) {
  return 96 + 80 + 2 * heapCharacters(length);
}

namespace {

// The estimated bytes of a document being built, checked against the memory cap each time they
// grow by kUncheckedEstimateBytes (memory_cap.h), so that a large input stops at --max-memory
// rather than at the machine's end of memory.
class ParseBudget {
 public:
  ParseBudget(uint64_t capBytes, uint64_t textBytes, const std::string& file)
      : capBytes_(capBytes), accounted_(textBytes), file_(file) {}

  void add(uint64_t bytes) {
    accounted_ += bytes;
    if (capBytes_ == 0 || accounted_ < nextCheck_) return;
    nextCheck_ = accounted_ + kUncheckedEstimateBytes;
    enforceMemoryCap(capBytes_, accounted_, "the JSON of " + file_ + ", parsed so far (estimated)");
  }

 private:
  uint64_t capBytes_, accounted_, nextCheck_ = kUncheckedEstimateBytes;
  const std::string& file_;
};

// nlohmann's own DOM builder, watched to know the JSON pointer of the value being read, so
// that a parse error can say where in the document it is and not just at which byte.
class LocatingDomBuilder {
 public:
  LocatingDomBuilder(json& result, const std::string& file, ParseBudget& budget)
      : dom_(result, false), file_(file), budget_(budget) {}

  bool null() { return scalar(dom_.null()); }
  bool boolean(bool b) { return scalar(dom_.boolean(b)); }
  bool number_integer(json::number_integer_t n) { return scalar(dom_.number_integer(n)); }
  bool number_unsigned(json::number_unsigned_t n) { return scalar(dom_.number_unsigned(n)); }
  bool number_float(json::number_float_t x, const json::string_t& s) {
    return scalar(dom_.number_float(x, s));
  }
  bool string(json::string_t& s) {
    budget_.add(jsonStringBytes(s.size()));
    return valueDone(dom_.string(s));
  }
  bool binary(json::binary_t& b) {
    budget_.add(jsonStringBytes(b.size()));
    return valueDone(dom_.binary(b));
  }
  bool start_object(std::size_t n) {
    budget_.add(jsonObjectBytes());
    containers_.push_back({});
    return dom_.start_object(n);
  }
  bool key(json::string_t& k) {
    budget_.add(jsonKeyBytes(k.size()));
    Container& object = containers_.back();
    object.key = k;
    // nlohmann keeps the last of repeated keys; a scene or report that repeats one is a
    // mistake whichever value was meant.
    if (!object.keys.insert(k).second) throw InputError(where(), "duplicate key \"" + k + "\"");
    return dom_.key(k);
  }
  bool end_object() {
    containers_.pop_back();
    return valueDone(dom_.end_object());
  }
  bool start_array(std::size_t n) {
    budget_.add(jsonArrayBytes());
    Container array;
    array.isArray = true;
    containers_.push_back(array);
    return dom_.start_array(n);
  }
  bool end_array() {
    containers_.pop_back();
    return valueDone(dom_.end_array());
  }
  bool parse_error(std::size_t, const std::string&, const json::exception& e) {
    throw InputError(where(), withoutExceptionId(e.what()));
  }

 private:
  struct Container {
    bool isArray = false;
    std::size_t index = 0;       // of the element being read, in an array
    std::string key;             // of the member being read, in an object
    std::set<std::string> keys;  // read so far, in an object
  };

  // The file and the JSON pointer of the value being read.
  std::string where() const {
    std::string pointer;
    for (const Container& c : containers_) {
      pointer += '/';
      pointer += c.isArray ? std::to_string(c.index) : escapePointerToken(c.key);
    }
    return pointer.empty() ? file_ : file_ + ":" + pointer;
  }

  bool scalar(bool ok) {
    budget_.add(jsonValueBytes());
    return valueDone(ok);
  }

  bool valueDone(bool ok) {
    if (!containers_.empty() && containers_.back().isArray) ++containers_.back().index;
    return ok;
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  const std::string& file_;
  ParseBudget& budget_;
  std::vector<Container> containers_;
};

}  // namespace

json parseJson(const std::string& text, const std::string& file, uint64_t maxMemoryBytes) {
  json result;
  ParseBudget budget(maxMemoryBytes, text.size(), file);
  LocatingDomBuilder builder(result, file, budget);
  if (!json::sax_parse(text, &builder)) throw InputError(file, "not valid JSON");
  return result;
}

std::function<void(uint64_t)> jsonTextCheck(const std::string& file, uint64_t maxMemoryBytes) {
  return [file, maxMemoryBytes](uint64_t size) {
    if (size >= kUncheckedEstimateBytes)
      enforceMemoryCap(maxMemoryBytes, size, "the JSON file " + file);
  };
}

json readJsonFile(const std::filesystem::path& path, const std::string& file,
                  uint64_t maxMemoryBytes) {
  return parseJson(readInputFile(path, jsonTextCheck(file, maxMemoryBytes)), file, maxMemoryBytes);
}

JsonCursor::JsonCursor(const json& value, const std::string& file, std::string pointer)
    : value_(&value), file_(&file), pointer_(std::move(pointer)) {}

void JsonCursor::fail(const std::string& what) const {
  throw InputError(where(), what);
}

void JsonCursor::requireType(json::value_t type, std::string_view expected) const {
  if (value_->type() != type)
    fail("expected " + std::string(expected) + ", found " + describeType(*value_));
}

JsonCursor JsonCursor::child(const json& value, std::string_view token) const {
  return JsonCursor(value, *file_, pointer_ + "/" + escapePointerToken(token));
}

JsonCursor JsonCursor::operator[](std::string_view key) const {
  if (std::optional<JsonCursor> member = find(key)) return *member;
  // The missing member's own pointer says best where it should have been.
  child(*value_, key).fail("missing required key \"" + std::string(key) + "\"");
}

std::optional<JsonCursor> JsonCursor::find(std::string_view key) const {
  requireType(json::value_t::object, "an object");
  auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return child(*it, key);
}

void JsonCursor::allowOnlyKeys(std::initializer_list<std::string_view> keys) const {
  requireType(json::value_t::object, "an object");
  for (const auto& [key, value] : value_->items()) {
    if (key == "comment" || std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
    std::string known;
    for (std::string_view k : keys) known += (known.empty() ? "" : ", ") + std::string(k);
    child(value, key).fail("unknown key \"" + key + "\" (expected one of: " + known + ")");
  }
}

std::vector<std::pair<std::string, JsonCursor>> JsonCursor::members() const {
  requireType(json::value_t::object, "an object");
  std::vector<std::pair<std::string, JsonCursor>> result;
  for (const auto& [key, value] : value_->items()) result.emplace_back(key, child(value, key));
  return result;
}

std::vector<JsonCursor> JsonCursor::elements() const {
  requireType(json::value_t::array, "an array");
  std::vector<JsonCursor> result;
  result.reserve(value_->size());
  for (std::size_t i = 0; i < value_->size(); ++i)
    result.push_back(child((*value_)[i], std::to_string(i)));
  return result;
}

std::vector<JsonCursor> JsonCursor::elements(std::size_t count, std::string_view what) const {
  std::vector<JsonCursor> result = elements();
  if (result.size() != count)
    fail("expected " + std::to_string(count) + " " + std::string(what) + ", found " +
         std::to_string(result.size()));
  return result;
}

double JsonCursor::number() const {
  if (!value_->is_number()) fail("expected a number, found " + describeType(*value_));
  const double x = value_->get<double>();
  // Strict JSON has no NaN or infinity and nlohmann rejects overflow, but a json built in
  // memory can hold them: check anyway.
  if (!std::isfinite(x)) fail("number is not finite");
  return x;
}

double JsonCursor::nonNegativeNumber() const {
  const double x = number();
  if (x < 0) fail("must not be negative, found " + value_->dump());
  return x;
}

int JsonCursor::integer() const {
  const double x = number();
  if (x != std::floor(x)) fail("expected an integer, found " + value_->dump());
  if (x < double(INT_MIN) || x > double(INT_MAX)) fail("integer out of range: " + value_->dump());
  return int(x);
}

uint64_t JsonCursor::count() const {
  const double x = number();
  if (x != std::floor(x) || x < 0)
    fail("expected a count (an integer >= 0), found " + value_->dump());
  if (x >= 0x1p53) fail("count out of range: " + value_->dump());
  return uint64_t(x);
}

bool JsonCursor::boolean() const {
  requireType(json::value_t::boolean, "true or false");
  return value_->get<bool>();
}

const std::string& JsonCursor::string() const {
  requireType(json::value_t::string, "a string");
  return value_->get_ref<const std::string&>();
}

static Vec3 threeNumbers(const std::vector<JsonCursor>& c) {
  return Vec3(c[0].number(), c[1].number(), c[2].number());
}

Vec3 JsonCursor::vec3() const {
  return threeNumbers(elements(3, "coordinates"));
}

Vec3 JsonCursor::rgb() const {
  return threeNumbers(elements(3, "components (r, g, b)"));
}

}  // namespace strad
