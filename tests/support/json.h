// JSON files the commands write, read back with the library that wrote them, keys in file order.
#pragma once

#include <nlohmann/json.hpp>

#include <filesystem>

namespace lookout::test {

// Throws (and so fails the test) unless the file is one JSON document.
nlohmann::ordered_json readJson(const std::filesystem::path& path);

}  // namespace lookout::test
