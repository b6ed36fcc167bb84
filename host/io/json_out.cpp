#include "io/json_out.h"

#include "io/atomic_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace lookout::io {

namespace {

bool holdsContainer(const Json& j) {
  for (const Json& v : j)
    if (v.is_structured()) return true;
  return false;
}

std::string scalarText(const Json& j, JsonDigits digits) {
  if (j.is_number_float()) {
    const double v = j.get<double>();
    if (!std::isfinite(v)) return "null";
    char buf[32];
    if (digits == JsonDigits::All17) {
      std::snprintf(buf, sizeof buf, "%.17g", v);
      return buf;
    }
    return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
  }
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);  // strings, integers, bools, null
}

void append(std::string& text, const Json& j, JsonLayout layout, JsonDigits digits, int depth) {
  if (!j.is_structured()) {
    text += scalarText(j, digits);
    return;
  }
  const bool object = j.is_object();
  const bool expand = layout == JsonLayout::Pretty && holdsContainer(j);
  const char* const between = layout == JsonLayout::Compact ? "," : expand ? ",\n" : ", ";
  const std::string indent = expand ? std::string(size_t(2 * (depth + 1)), ' ') : "";
  text += object ? '{' : '[';
  if (expand) text += '\n';
  bool first = true;
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (!first) text += between;
    first = false;
    text += indent;
    if (object) {
      text += scalarText(Json(it.key()), digits);
      text += layout == JsonLayout::Compact ? ":" : ": ";
    }
    append(text, it.value(), layout, digits, depth + 1);
  }
  if (expand) text += '\n' + std::string(size_t(2 * depth), ' ');
  text += object ? '}' : ']';
}

}  // namespace

std::string jsonText(const Json& j, JsonLayout layout, JsonDigits digits) {
  std::string text;
  append(text, j, layout, digits, 0);
  return text;
}

void writeJsonFile(const std::string& path, const Json& j) {
  const std::string text = jsonText(j, JsonLayout::Pretty, JsonDigits::Shortest) + "\n";
  writeAtomically(path, [&](std::FILE* f) { std::fwrite(text.data(), 1, text.size(), f); });
}

}  // namespace lookout::io
