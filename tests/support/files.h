// Files as the tests write and read them: whole, in binary, with nothing converted.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace lookout::test {

// The whole file ("" if it cannot be read).
std::string readText(const std::filesystem::path& path);
// The whole file as bytes (none if it cannot be read).
std::vector<uint8_t> readBytes(const std::filesystem::path& path);

void writeText(const std::filesystem::path& path, const std::string& text);
// Throws std::runtime_error naming the path unless every byte was written.
void writeBytes(const std::filesystem::path& path, std::span<const std::byte> bytes);
void writeBytes(const std::filesystem::path& path, std::string_view bytes);

// The names of the entries directly in `dir`.
std::set<std::string> filesIn(const std::filesystem::path& dir);

bool contains(const std::string& text, const std::string& part);

}  // namespace lookout::test
