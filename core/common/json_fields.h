#pragma once

// Reading Cicerone's JSON files field by field, with errors that say where: "session.cicerone:
// nodes[3]: "x" must be a number". Header-only, for the modules that link nlohmann_json.

#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/common/result.h"

namespace cicerone::json {

/// Thrown by the readers below; decode() turns it into an Error, so it never leaves a decoder.
struct FormatError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One JSON object and the place it came from.
class Fields {
 public:
  Fields(const nlohmann::json& value, std::string where) : value_(value), where_(std::move(where)) {
    if (!value_.is_object()) fail("expected an object");
  }

  const std::string& where() const { return where_; }
  bool has(const char* key) const { return value_.contains(key); }
  /// There and not null (null stands for "none", e.g. no corrected pose).
  bool hasValue(const char* key) const { return has(key) && !value_.at(key).is_null(); }

  double number(const char* key) const {
    const auto& v = field(key, "a number");
    if (!v.is_number()) fail(quoted(key) + " must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) fail(quoted(key) + " must be finite");
    return d;
  }
  /// An integer in min .. max (both within int's range).
  int integer(const char* key, int min, int max) const {
    const auto& v = field(key, "an integer");
    if (!v.is_number_integer()) fail(quoted(key) + " must be an integer");
    // Unsigned values above int64's range would wrap: compare them as unsigned.
    const bool in_range = v.is_number_unsigned()
                              ? max >= 0 && v.get<std::uint64_t>() <= std::uint64_t(max) &&
                                    std::int64_t(v.get<std::uint64_t>()) >= min
                              : v.get<std::int64_t>() >= min && v.get<std::int64_t>() <= max;
    if (!in_range)
      fail(quoted(key) + " must be in " + std::to_string(min) + " .. " + std::to_string(max));
    return int(v.get<std::int64_t>());
  }
  std::string string(const char* key) const {
    const auto& v = field(key, "a string");
    if (!v.is_string()) fail(quoted(key) + " must be a string");
    return v.get<std::string>();
  }
  bool boolean(const char* key) const {
    const auto& v = field(key, "true or false");
    if (!v.is_boolean()) fail(quoted(key) + " must be true or false");
    return v.get<bool>();
  }
  const nlohmann::json& array(const char* key) const {
    const auto& v = field(key, "an array");
    if (!v.is_array()) fail(quoted(key) + " must be an array");
    return v;
  }
  Fields object(const char* key) const {
    return Fields(field(key, "an object"), where_ + ": " + key);
  }
  /// Element i of the array under `key`.
  static Fields element(const nlohmann::json& array, std::size_t i, const std::string& where) {
    return Fields(array[i], where + "[" + std::to_string(i) + "]");
  }

  [[noreturn]] void fail(const std::string& what) const { throw FormatError(where_ + ": " + what); }

 private:
  static std::string quoted(const char* key) { return std::string("\"") + key + "\""; }
  const nlohmann::json& field(const char* key, const char* expected) const {
    const auto it = value_.find(key);
    if (it == value_.end()) fail(quoted(key) + " must be " + expected + " (it is missing)");
    return *it;
  }

  const nlohmann::json& value_;
  std::string where_;
};

/// Parses `text` and hands the document to `read` (which uses Fields and may throw
/// FormatError); every failure comes back as an Error that starts with `origin`.
template <typename Read>
auto decode(const std::string& text, const std::string& origin, Read read)
    -> Result<decltype(read(std::declval<const nlohmann::json&>()))> {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    return Error{origin + ": not valid JSON (at byte " + std::to_string(e.byte) + ")"};
  } catch (const nlohmann::json::exception& e) {  // e.g. a number too large for a double
    return Error{origin + ": not valid JSON (" + e.what() + ")"};
  }
  try {
    return read(doc);
  } catch (const FormatError& e) {
    return Error{e.what()};
  } catch (const nlohmann::json::exception& e) {
    return Error{origin + ": " + e.what()};
  }
}

/// Checks the "format" and "version" fields that every Cicerone JSON file starts with.
inline void expectFormat(const Fields& doc, const char* format, int version) {
  if (doc.string("format") != format)
    doc.fail(std::string("\"format\" must be \"") + format + "\"");
  const int v = doc.integer("version", 1, 1'000'000);
  if (v > version)
    doc.fail("version " + std::to_string(v) + " is newer than this Cicerone reads (" +
             std::to_string(version) + ")");
}

/// A file that holds one list: {"format": format, "version": version, key: [items]}.
inline std::string listDocument(const char* format, int version, const char* key,
                                nlohmann::json items) {
  return nlohmann::json{{"format", format}, {"version", version}, {key, std::move(items)}}.dump(1) +
         "\n";
}

/// Reads what listDocument wrote, each item by `read_item(Fields)`.
template <typename ReadItem>
auto decodeList(const std::string& text, const std::string& origin, const char* format, int version,
                const char* key, ReadItem read_item) {
  using Item = decltype(read_item(std::declval<const Fields&>()));
  return decode(text, origin, [&](const nlohmann::json& value) {
    const Fields doc(value, origin);
    expectFormat(doc, format, version);
    const nlohmann::json& items = doc.array(key);
    std::vector<Item> out;
    for (std::size_t i = 0; i < items.size(); ++i)
      out.push_back(read_item(Fields::element(items, i, origin + ": " + key)));
    return out;
  });
}

}  // namespace cicerone::json
