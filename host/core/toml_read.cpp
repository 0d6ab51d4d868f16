// toml_read.cpp — reading typed, range-checked values out of a TOML document with file:line errors.
#include "core/toml_read.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace toml_read {

static constexpr size_t kMaxShownValue = 40; // longer values are cut in messages

bool fail(ParseContext& ctx, int line, const std::string& message) {
  ctx.error = ctx.source + ":" + std::to_string(line < 1 ? 1 : line) + ": " + message;
  return false;
}

int lineOf(const toml::node& node, int fallback) {
  int line = int(node.source().begin.line);
  return line > 0 ? line : fallback;
}

const char* typeName(const toml::node& node) {
  switch (node.type()) {
  case toml::node_type::string: return "a string";
  case toml::node_type::integer: return "an integer";
  case toml::node_type::floating_point: return "a float";
  case toml::node_type::boolean: return "a boolean";
  case toml::node_type::array: return "an array";
  case toml::node_type::table: return "a table";
  default: return "a date/time";
  }
}

// A string in double quotes, as the scene files write it (toml++ would print a 'literal' string).
static std::string quoteString(const std::string& value) {
  std::string text = "\"";
  for (char c : value) {
    if (c == '"' || c == '\\')
      text += '\\';
    text += (unsigned char)c < 0x20 ? '?' : c; // control characters would break the one-line message
  }
  return text + "\"";
}

// The value as TOML text, cut to a readable length.
std::string showValue(const toml::node& node) {
  std::string text;
  if (auto s = node.as_string()) {
    text = quoteString(s->get());
  } else {
    std::ostringstream out;
    node.visit([&](const auto& n) { out << n; });
    text = out.str();
  }
  if (text.size() > kMaxShownValue)
    text = text.substr(0, kMaxShownValue) + "...";
  return text;
}

// "[camera] fov_y_deg = 190" — the key and its value, as error messages start.
std::string keyValue(const std::string& what, const toml::node& node) {
  return what + " = " + showValue(node);
}

std::string joinNames(std::initializer_list<const char*> names) {
  std::string text;
  for (const char* name : names)
    text += (text.empty() ? "" : ", ") + std::string(name);
  return text;
}

// Rejects any key of `table` not in `allowed`: "unknown table" for sub-tables, "unknown key" otherwise.
bool checkKeys(ParseContext& ctx, const toml::table& table, const std::string& tableName,
               std::initializer_list<const char*> allowed) {
  for (auto&& [key, node] : table) {
    bool known = false;
    for (const char* name : allowed)
      known = known || key.str() == name;
    if (known)
      continue;
    int line = lineOf(node, int(key.source().begin.line));
    std::string prefix = tableName.empty() ? "" : tableName + " ";
    const char* what = node.is_table() || node.is_array_of_tables() ? "unknown table" : "unknown key";
    return fail(ctx, line, prefix + std::string(key.str()) + ": " + what + " (expected one of " +
                               joinNames(allowed) + ")");
  }
  return true;
}

bool readFloat(ParseContext& ctx, const toml::node& node, const std::string& what, float& out) {
  double value = 0.0;
  if (auto i = node.as_integer())
    value = double(i->get());
  else if (auto f = node.as_floating_point())
    value = f->get();
  else
    return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": expected a number, got " + typeName(node));
  // Values beyond float range would become inf after the conversion.
  if (!std::isfinite(value) || std::fabs(value) > double(std::numeric_limits<float>::max()))
    return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": must be a finite number");
  out = float(value);
  return true;
}

bool readInt(ParseContext& ctx, const toml::node& node, const std::string& what, int lo, int hi, int& out) {
  auto i = node.as_integer();
  if (!i)
    return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": expected an integer, got " + typeName(node));
  int64_t value = i->get();
  if (value < lo || value > hi)
    return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": must be in [" + std::to_string(lo) + ", " +
                                          std::to_string(hi) + "]");
  out = int(value);
  return true;
}

bool readBool(ParseContext& ctx, const toml::node& node, const std::string& what, bool& out) {
  auto b = node.as_boolean();
  if (!b)
    return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": expected true or false, got " + typeName(node));
  out = b->get();
  return true;
}

bool readString(ParseContext& ctx, const toml::node& node, const std::string& what, std::string& out) {
  auto s = node.as_string();
  if (!s)
    return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": expected a string, got " + typeName(node));
  out = s->get();
  return true;
}

// Reads a string that must be one of `names`; index is its position in the list.
bool readEnum(ParseContext& ctx, const toml::node& node, const std::string& what,
              std::initializer_list<const char*> names, int& index) {
  std::string value;
  if (!readString(ctx, node, what, value))
    return false;
  int i = 0;
  for (const char* name : names) {
    if (value == name) {
      index = i;
      return true;
    }
    ++i;
  }
  std::string expected;
  for (const char* name : names)
    expected += (expected.empty() ? "\"" : " | \"") + std::string(name) + "\"";
  return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": expected " + expected);
}

// Reads an array of exactly n numbers.
bool readFloats(ParseContext& ctx, const toml::node& node, const std::string& what, int n, float* out) {
  auto array = node.as_array();
  if (!array || int(array->size()) != n)
    return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": expected an array of " + std::to_string(n) +
                                          " numbers");
  for (int i = 0; i < n; ++i)
    if (!readFloat(ctx, (*array)[size_t(i)], what + "[" + std::to_string(i) + "]", out[i]))
      return false;
  return true;
}

bool readVec3(ParseContext& ctx, const toml::node& node, const std::string& what, glm::vec3& out) {
  return readFloats(ctx, node, what, 3, &out.x);
}

bool readVec2(ParseContext& ctx, const toml::node& node, const std::string& what, glm::vec2& out) {
  return readFloats(ctx, node, what, 2, &out.x);
}

bool requirePositive(ParseContext& ctx, const toml::node& node, const std::string& what, float value) {
  if (value > 0.0f)
    return true;
  return fail(ctx, lineOf(node, 1), keyValue(what, node) + ": must be > 0");
}

// The table under `key` of the document, or nullptr when absent; a non-table is an error.
bool getTable(ParseContext& ctx, const toml::table& doc, const char* key, const toml::table*& out) {
  out = nullptr;
  const toml::node* node = doc.get(key);
  if (!node)
    return true;
  out = node->as_table();
  if (!out)
    return fail(ctx, lineOf(*node, 1), keyValue(key, *node) + ": expected a table [" + key + "]");
  return true;
}

} // namespace toml_read
