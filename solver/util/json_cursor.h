// A JSON value together with where it sits: the file it came from and its JSON pointer
// (RFC 6901). Every accessor checks the value's type and range and, when the check fails,
// throws InputError with where = "<file>:<pointer>", so that a reader of a JSON format never
// needs to build locations or catch nlohmann's exceptions itself.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "solver/util/geometry.h"

namespace strad {

// Parses strict JSON. A syntax error or a number that overflows to infinity throws InputError
// naming `file` and the JSON pointer of the value being read when it happened. The document's
// bytes are estimated as it is built (jsonValueBytes and the like) and, from 1 MiB on
// (kUncheckedEstimateBytes), checked
// against the memory cap `maxMemoryBytes` (--max-memory; 0: no cap), throwing ResourceError.
nlohmann::json parseJson(const std::string& text, const std::string& file,
                         uint64_t maxMemoryBytes = 0);

// readInputFile's check of a JSON file of 1 MiB or more: its text against the cap, before it
// is read.
std::function<void(uint64_t)> jsonTextCheck(const std::string& file, uint64_t maxMemoryBytes);

// The JSON file at `path` (readInputFile, with jsonTextCheck), parsed as parseJson; `file`
// names it in errors.
nlohmann::json readJsonFile(const std::filesystem::path& path, const std::string& file,
                            uint64_t maxMemoryBytes = 0);

// Bytes a parsed document holds for each value and what comes with it, from measurements with
// nlohmann 3.11 (20 million numbers in an array: 32 bytes each, 16 per value with room for the
// vector's growth; 13 million empty objects: 94 each): a value, a string (its heap object and
// the characters beyond the 15 held inline), an object, an array, and an object's key (its map
// node with the key and value, and the parser's own copy, kept to refuse a repeated key).
uint64_t jsonValueBytes();
uint64_t jsonStringBytes(size_t length);
uint64_t jsonObjectBytes();
uint64_t jsonArrayBytes();
uint64_t jsonKeyBytes(size_t length);

class JsonCursor {
 public:
  // `file` must outlive the cursor and every cursor made from it.
  JsonCursor(const nlohmann::json& value, const std::string& file, std::string pointer = "");

  const nlohmann::json& value() const { return *value_; }
  const std::string& pointer() const { return pointer_; }
  // "<file>:<pointer>", or just the file for the whole document.
  std::string where() const { return pointer_.empty() ? *file_ : *file_ + ":" + pointer_; }
  [[noreturn]] void fail(const std::string& what) const;

  // Objects. operator[] fails when the key is missing; find() returns nothing instead.
  JsonCursor operator[](std::string_view key) const;
  std::optional<JsonCursor> find(std::string_view key) const;
  // Fails on the first member whose key is not listed, so that a misspelt optional key is
  // reported rather than silently ignored. "comment" is always allowed.
  void allowOnlyKeys(std::initializer_list<std::string_view> keys) const;
  std::vector<std::pair<std::string, JsonCursor>> members() const;

  // Arrays.
  std::vector<JsonCursor> elements() const;
  // The elements of an array that must have exactly `count` of them (`what` names them in the
  // error message, e.g. "vertices").
  std::vector<JsonCursor> elements(std::size_t count, std::string_view what) const;

  // Leaves.
  double number() const;             // any finite number
  double nonNegativeNumber() const;  // a finite number >= 0 (a time, a ratio)
  int integer() const;               // an integer that fits an int
  uint64_t count() const;            // a non-negative integer below 2^53 (exact in a double)
  bool boolean() const;
  const std::string& string() const;
  Vec3 vec3() const;  // [x, y, z], finite
  Vec3 rgb() const;   // [r, g, b], finite

 private:
  void requireType(nlohmann::json::value_t type, std::string_view expected) const;
  JsonCursor child(const nlohmann::json& value, std::string_view token) const;

  const nlohmann::json* value_;
  const std::string* file_;
  std::string pointer_;
};

}  // namespace strad
