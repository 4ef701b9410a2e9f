#pragma once

// The export tests read the XML they write with Python's ElementTree (tests/tools/xml_summary.py),
// a parser that shares nothing with the writers, and walk its element tree here.

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace cicerone::test_support {

/// The element tree of an XML file ({"tag", "namespace", "attrib", "text", "children"}), or a
/// discarded value (with a test failure) if Python cannot parse it.
inline nlohmann::json readXml(const std::string& path) {
  const std::string command = std::string("'") + CICERONE_PYTHON3 + "' '" + CICERONE_XML_SUMMARY +
                              "' '" + path + "' 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) {
    ADD_FAILURE() << "cannot run " << command;
    return nlohmann::json::value_t::discarded;
  }
  std::string out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  if (pclose(pipe) != 0) {
    ADD_FAILURE() << "not well-formed XML: " << out;
    return nlohmann::json::value_t::discarded;
  }
  return nlohmann::json::parse(out, nullptr, false);
}

/// Every element below (and including) `root` for which `match` holds, in document order.
inline std::vector<nlohmann::json> findElements(
    const nlohmann::json& root, const std::function<bool(const nlohmann::json&)>& match) {
  std::vector<nlohmann::json> found;
  std::function<void(const nlohmann::json&)> walk = [&](const nlohmann::json& e) {
    if (match(e)) found.push_back(e);
    for (const auto& child : e["children"]) walk(child);
  };
  walk(root);
  return found;
}

/// Elements with this tag (and, if given, this class attribute).
inline std::vector<nlohmann::json> findElements(const nlohmann::json& root, const std::string& tag,
                                                const std::string& css_class = {}) {
  return findElements(root, [&](const nlohmann::json& e) {
    return e["tag"] == tag &&
           (css_class.empty() || e["attrib"].value("class", std::string()) == css_class);
  });
}

inline double numberAttribute(const nlohmann::json& element, const char* name) {
  return std::stod(element["attrib"].value(name, std::string("nan")));
}

}  // namespace cicerone::test_support
